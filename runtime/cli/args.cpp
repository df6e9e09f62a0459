#include "args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "adhroll/detail/check.hpp"

namespace adhroll::cli {

using detail::fail;

double parse_double(const std::string& text, const std::string& what) {
  if (text.empty()) fail(ErrorKind::bad_argument, what + ": empty value, expected a number");
  const char* s = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (end == s || *end != '\0')
    fail(ErrorKind::bad_argument, what + " = '" + text + "' is not a number");
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) == HUGE_VAL))  // underflow to a tiny value is fine
    fail(ErrorKind::bad_argument, what + " = '" + text + "' is not a finite number in double range");
  return v;
}

const std::string& Args::get(const std::string& flag) const {
  auto it = values.find(flag);
  if (it == values.end()) fail(ErrorKind::bad_argument, "adhroll " + command + ": missing required --" + flag);
  return it->second;
}

double Args::number(const std::string& flag) const { return parse_double(get(flag), "--" + flag); }

std::vector<double> Args::numbers(const std::string& flag) const {
  const std::string& s = get(flag);
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = s.find(',', start);
    out.push_back(parse_double(s.substr(start, comma == std::string::npos ? std::string::npos : comma - start),
                               "--" + flag));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

long long Args::count(const std::string& flag) const {
  const double v = number(flag);
  if (!(v >= 1.0 && v <= 1e12 && std::floor(v) == v))
    fail(ErrorKind::bad_argument, "--" + flag + " = " + get(flag) + " must be a whole number in [1, 1e12]");
  return static_cast<long long>(v);
}

Args parse(int argc, const char* const* argv, const std::map<std::string, CommandSpec>& commands) {
  std::string known;
  for (const auto& kv : commands) known += (known.empty() ? "" : ", ") + kv.first;
  if (argc < 2) fail(ErrorKind::bad_argument, "usage: adhroll COMMAND [flags]; commands: " + known);
  Args a;
  a.command = argv[1];
  auto spec = commands.find(a.command);
  if (spec == commands.end())
    fail(ErrorKind::bad_argument, "unknown command '" + a.command + "'; commands: " + known);
  for (int i = 2; i < argc; ++i) {
    std::string tok = argv[i];
    if (tok.size() < 3 || tok.compare(0, 2, "--") != 0)
      fail(ErrorKind::bad_argument, "adhroll " + a.command + ": unexpected argument '" + tok + "'");
    std::string name = tok.substr(2), value;
    bool inline_value = false;
    if (auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      inline_value = true;
    }
    if (spec->second.switches.count(name)) {
      if (inline_value) fail(ErrorKind::bad_argument, "adhroll " + a.command + ": --" + name + " takes no value");
      a.switches.insert(name);
      continue;
    }
    if (!spec->second.flags.count(name))
      fail(ErrorKind::bad_argument, "adhroll " + a.command + ": unknown flag --" + name);
    if (!inline_value) {
      if (i + 1 >= argc) fail(ErrorKind::bad_argument, "adhroll " + a.command + ": --" + name + " needs a value");
      value = argv[++i];
    }
    if (!a.values.emplace(name, value).second)
      fail(ErrorKind::bad_argument, "adhroll " + a.command + ": --" + name + " given twice");
  }
  return a;
}

}  // namespace adhroll::cli
