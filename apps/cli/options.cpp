#include "options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "adhroll/error.hpp"

namespace adhroll::cli {

void add_value(CLI::App& command, const std::string& name, const std::string& value_name, const std::string& help,
               bool required) {
  CLI::Option* o = command.add_option("--" + name, help);
  o->type_name(value_name)->multi_option_policy(CLI::MultiOptionPolicy::Throw);
  if (required) o->required();
}

void add_switch(CLI::App& command, const std::string& name, const std::string& help) {
  command.add_flag("--" + name, help)->disable_flag_override()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void usage_error(const std::string& command, const std::string& message) {
  const std::string who = command.empty() ? "adhroll" : "adhroll " + command;
  throw Error(ErrorKind::bad_argument, who + ": " + message + "\nRun '" + who + " --help' for usage.");
}

double parse_double(const std::string& command, const std::string& text, const std::string& what) {
  if (text.empty()) usage_error(command, what + ": empty value, expected a number");
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0') usage_error(command, what + " = '" + text + "' is not a number");
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) == HUGE_VAL))  // underflow to a tiny value is fine
    usage_error(command, what + " = '" + text + "' is not a finite number in double range");
  return v;
}

bool Args::has(const std::string& flag) const { return app_->count("--" + flag) > 0; }

const std::string& Args::get(const std::string& flag) const {
  const CLI::Option* o = app_->get_option("--" + flag);
  if (o->count() == 0 || o->results().empty()) usage_error(command_, "missing required --" + flag);
  return o->results().front();
}

double Args::number(const std::string& flag) const { return parse_double(command_, get(flag), "--" + flag); }

std::vector<double> Args::numbers(const std::string& flag) const {
  const std::string& s = get(flag);
  std::vector<double> out;
  for (std::size_t start = 0;;) {
    const std::size_t comma = s.find(',', start);
    out.push_back(parse_double(
        command_, s.substr(start, comma == std::string::npos ? std::string::npos : comma - start), "--" + flag));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

long long Args::count(const std::string& flag, long long max) const {
  const double v = number(flag);
  if (!(v >= 1.0 && v <= static_cast<double>(max) && std::floor(v) == v))
    usage_error(command_,
                "--" + flag + " = " + get(flag) + " must be a whole number in [1, " + std::to_string(max) + "]");
  return static_cast<long long>(v);
}

}  // namespace adhroll::cli
