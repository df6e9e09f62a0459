// The `adhroll` tool's flags: declared on a CLI11 subcommand, read back as checked numbers. Every flag with
// a value takes exactly one (which may start with '-' when it is a number: `--c -0.015` and `--c=-0.015,0`
// both work) and may be given once; switches take none. Before CLI11 parses a command's arguments,
// check_arguments() refuses in plain words what CLI11 would refuse in its own: an unknown flag (with the
// closest known one), a flag given twice, a flag without its value, a switch with one, a stray value. All of
// them are usage errors (adhroll::Error, bad_argument: exit 1), and so are values that are not finite numbers.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace adhroll::cli {

/// Declares `--name VALUE` (and its other spellings, e.g. {"gamma-bar"}) on a command; `value_name` is what the
/// help shows (e.g. "G", "FILE").
void add_value(CLI::App& command, const std::string& name, const std::string& value_name, const std::string& help,
               const std::vector<std::string>& aliases = {});
/// Declares the switch `--name`.
void add_switch(CLI::App& command, const std::string& name, const std::string& help);

/// A usage error of `adhroll COMMAND` (or of `adhroll` alone if command is empty): bad_argument, with the
/// message prefixed by the command and ending with the hint to its --help.
[[noreturn]] void usage_error(const std::string& command, const std::string& message);

/// The usage errors CLI11 would raise for `args` (a command's arguments, after its name), raised first and in
/// the tool's words: "unknown flag '--gama' (did you mean --gamma?)", "--gamma was given twice", "--c needs a
/// value (C1[,C2,...])", "--profile is a switch: it takes no value", "unexpected argument 'x'".
void check_arguments(const CLI::App& command, const std::string& name, const std::vector<std::string>& args);

/// The closest of `known` to `word` within a few edits (or the one `word` begins), or "" if none is close.
std::string closest(const std::string& word, const std::vector<std::string>& known);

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
  /// The flag's value as a finite double > 0 named with its unit ("--radius = -1 is invalid: it must be a
  /// length > 0, in m").
  double positive(const std::string& flag, const std::string& what) const;
  /// Comma-separated finite doubles.
  std::vector<double> numbers(const std::string& flag) const;
  /// A whole number in [1, max] (e.g. N); written as a number, so 5000, 5e3 and 5000.0 are all accepted.
  long long count(const std::string& flag, long long max) const;
  /// The output format: json (the default), table or csv (checked by the tool before the command runs).
  const std::string& format() const;

 private:
  std::string command_;
  const CLI::App* app_;
};

/// The whole string as a finite double, by strtod (no trailing junk; a tiny number that underflows is
/// kept); otherwise a usage error of `command` naming `what` and the text.
double parse_double(const std::string& command, const std::string& text, const std::string& what);

}  // namespace adhroll::cli
