// The `adhroll` tool's flags: declared on a CLI11 subcommand, read back as checked numbers. Every flag with
// a value takes exactly one (which may start with '-': `--c -0.015` and `--c=-0.015,0` both work) and may be
// given once; switches take none. Unknown flags, missing values and repeated flags are usage errors
// (adhroll::Error, bad_argument: exit 1), and so are values that are not finite numbers.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace adhroll::cli {

/// Declares `--name VALUE` on a command; `value_name` is what the help shows (e.g. "G", "FILE").
void add_value(CLI::App& command, const std::string& name, const std::string& value_name, const std::string& help,
               bool required = false);
/// Declares the switch `--name`.
void add_switch(CLI::App& command, const std::string& name, const std::string& help);

/// A usage error of `adhroll COMMAND` (or of `adhroll` alone if command is empty): bad_argument, with the
/// message prefixed by the command and ending with the hint to its --help.
[[noreturn]] void usage_error(const std::string& command, const std::string& message);

/// The flags given to one command, after parsing. Flag names are without the leading "--".
class Args {
 public:
  Args(std::string command, const CLI::App& app) : command_(std::move(command)), app_(&app) {}
  const std::string& command() const { return command_; }

  bool has(const std::string& flag) const;                      ///< a flag with a value was given
  bool on(const std::string& flag) const { return has(flag); }  ///< a switch was given
  /// The flag's value; a usage error if it was not given.
  const std::string& get(const std::string& flag) const;
  /// The flag's value as a finite double (a usage error naming the flag and the value otherwise).
  double number(const std::string& flag) const;
  /// Comma-separated finite doubles.
  std::vector<double> numbers(const std::string& flag) const;
  /// A whole number in [1, max] (e.g. N); written as a number, so 5000, 5e3 and 5000.0 are all accepted.
  long long count(const std::string& flag, long long max) const;

 private:
  std::string command_;
  const CLI::App* app_;
};

/// The whole string as a finite double, by strtod (no trailing junk; a tiny number that underflows is
/// kept); otherwise a usage error of `command` naming `what` and the text.
double parse_double(const std::string& command, const std::string& text, const std::string& what);

}  // namespace adhroll::cli
