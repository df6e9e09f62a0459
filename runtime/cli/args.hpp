// Command-line parsing for the `adhroll` tool: `adhroll COMMAND --flag VALUE ... [--switch]`.
// Every flag takes exactly one value (which may start with '-', so `--c -0.015` works), except the
// declared switches. `--flag=VALUE` is accepted too. Unknown flags, missing values and repeated flags
// raise adhroll::Error (exit code 1).
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

namespace adhroll::cli {

struct Args {
  std::string command;
  std::map<std::string, std::string> values;  // flag (without "--") -> value
  std::set<std::string> switches;             // present switches

  bool has(const std::string& flag) const { return values.count(flag) != 0; }
  /// The flag's value; throws adhroll::Error if absent.
  const std::string& get(const std::string& flag) const;
  /// The flag's value as a finite double; throws adhroll::Error naming the flag if absent or not a number.
  double number(const std::string& flag) const;
  /// Comma-separated finite doubles.
  std::vector<double> numbers(const std::string& flag) const;
  /// A whole number >= 1 (e.g. N).
  long long count(const std::string& flag) const;
};

struct CommandSpec {
  std::set<std::string> flags;     // flags that take a value
  std::set<std::string> switches;  // flags without a value
};

/// Parses argv[1..argc). The command must be a key of `commands`.
Args parse(int argc, const char* const* argv, const std::map<std::string, CommandSpec>& commands);

/// Parses a whole string as a finite double (no trailing junk); throws adhroll::Error naming `what`.
double parse_double(const std::string& text, const std::string& what);

}  // namespace adhroll::cli
