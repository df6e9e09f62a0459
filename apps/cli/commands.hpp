// The `adhroll` tool's commands, callable in-process (tests, fuzzing): run() parses an argument vector with
// CLI11 and returns what the tool prints on stdout. The contract: docs/design.md ("The adhroll command line").
//
// A command is a value (Command below): its name, help, flags and a function that turns the parsed flags
// into a Report (output.hpp), which the tool prints in the --format asked for. Adding a command is one file
// that makes its Command (asperity.cpp, cylinder.cpp and info.cpp are the examples) and one line in
// query_commands(); the flag groups it shares with the others are in flags.hpp.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "output.hpp"

namespace CLI {
class App;
}

namespace adhroll::cli {

class Args;

/// One command of the tool.
struct Command {
  std::string name;
  std::string summary;                       ///< what it does and prints, units included (its help's first lines)
  std::string example;                       ///< one complete call (its help's last line)
  std::function<void(CLI::App&)> add_flags;  ///< declares its flags (options.hpp, flags.hpp); --format is the tool's
  std::function<Report(const Args&)> run;    ///< its output; throws adhroll::Error
};

Command asperity_command();  // asperity.cpp
Command cylinder_command();  // cylinder.cpp
Command info_command();      // info.cpp

/// The query commands: asperity, cylinder, info. (`adhroll-figures` is a program of its own.)
std::vector<Command> query_commands();

/// What the tool prints on stdout: a command's output (JSON unless --format says otherwise), or the help or
/// version text.
struct Output {
  std::string text;
  bool json = false;
};

/// The tool with a set of commands, plus `help [COMMAND]`, `--help` (on the tool and on each command),
/// `-V`/`--version` and every command's `--format json|table|csv`. Its parser is built once: a caller that runs
/// many argument vectors (the fuzzer) keeps one. Not thread-safe: one per thread.
class Tool {
 public:
  explicit Tool(std::vector<Command> commands = query_commands());
  ~Tool();
  Tool(const Tool&) = delete;
  Tool& operator=(const Tool&) = delete;
  /// Runs `adhroll argv[1..]`. Throws adhroll::Error: bad_argument for a usage error (the message ends with
  /// a hint to --help), or whatever the command raises.
  Output run(int argc, const char* const* argv);

 private:
  struct Parser;
  std::vector<Command> commands_;
  std::unique_ptr<Parser> parser_;
};

/// Tool(commands).run(argc, argv).
Output run(int argc, const char* const* argv, const std::vector<Command>& commands = query_commands());

}  // namespace adhroll::cli
