// The command line of adhroll-generate and adhroll-report (internal; not installed): CLI11 parses, --help
// and --version answer on stdout with exit 0, and every error goes to stderr as "NAME: error: ...", a
// usage error ending with the hint to --help, with exit 1. (Its users link CLI11::CLI11.)
#pragma once
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "adhroll/error.hpp"

namespace adhroll::tools {

/// A program's CLI11 parser with -h/--help and --version ("NAME VERSION") set.
inline void add_help_and_version(CLI::App& app, const std::string& version) {
  app.set_help_flag("-h,--help", "print this help and exit");
  app.set_version_flag("--version", app.get_name() + " " + version, "print the version and exit");
}

/// Parses argv with `app`. Returns false once it printed the help or the version (the program exits 0);
/// a parse error raises adhroll::Error(bad_argument).
inline bool parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return false;
  } catch (const CLI::CallForVersion& e) {
    std::cout << e.what() << '\n';
    return false;
  } catch (const CLI::ParseError& e) {
    throw Error(ErrorKind::bad_argument, e.what());
  }
  return true;
}

/// A tool's main(): parse() (false: nothing to do) then run() (its exit code). Errors from parse() are usage
/// errors and end with the hint to --help; errors from run() are reported as they are. Both exit 1.
template <class Parse, class Run>
int tool_main(const std::string& name, Parse&& parse, Run&& run) {
  try {
    if (!parse()) return 0;
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << "\nRun '" << name << " --help' for usage.\n";
    return 1;
  }
  try {
    return run();
  } catch (const std::exception& e) {
    std::cerr << name << ": error: " << e.what() << '\n';
    return 1;
  }
}

}  // namespace adhroll::tools
