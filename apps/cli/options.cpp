#include "options.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>

#include "adhroll/error.hpp"
#include "adhroll_tools/edit_distance.hpp"

namespace adhroll::cli {
namespace {

/// The option's spellings as typed: "--gamma", "--gamma-bar", "-h".
std::vector<std::string> spellings(const CLI::Option& o) {
  std::vector<std::string> s;
  for (const std::string& n : o.get_lnames()) s.push_back("--" + n);
  for (const std::string& n : o.get_snames()) s.push_back("-" + n);
  return s;
}

/// "--gamma" or "--gamma (or --gamma-bar)".
std::string spoken(const CLI::Option& o) {
  const std::vector<std::string> s = spellings(o);
  std::string t = s.front();
  for (std::size_t k = 1; k < s.size(); ++k) t += (k == 1 ? " (or " : ", ") + s[k];
  return s.size() > 1 ? t + ")" : t;
}

/// What CLI11 takes as a value rather than a flag: anything not starting with '-', "-" itself, and a
/// negative number ("-0.015", "-1e-3,0").
bool is_value(const std::string& t) {
  return t.empty() || t[0] != '-' || t.size() == 1 || std::isdigit(static_cast<unsigned char>(t[1]));
}

using tools::edit_distance;

struct Known {
  std::map<std::string, const CLI::Option*> by_spelling;
  std::vector<std::string> names;  ///< every spelling, for suggestions
};

Known known_flags(const CLI::App& command) {
  Known k;
  for (const CLI::Option* o : command.get_options())
    for (const std::string& s : spellings(*o)) {
      k.by_spelling[s] = o;
      k.names.push_back(s);
    }
  return k;
}

[[noreturn]] void unknown_flag(const std::string& name, const std::string& flag, const Known& k) {
  const std::string best = closest(flag, k.names);
  std::string list;
  for (const std::string& n : k.names)
    if (n.rfind("--", 0) == 0) list += (list.empty() ? "" : ", ") + n;
  usage_error(name, "unknown flag '" + flag + "'" + (best.empty() ? "" : " (did you mean " + best + "?)") +
                        "; its flags are " + list);
}

}  // namespace

void add_value(CLI::App& command, const std::string& name, const std::string& value_name, const std::string& help,
               const std::vector<std::string>& aliases) {
  std::string names = "--" + name;
  for (const std::string& a : aliases) names += ",--" + a;
  CLI::Option* o = command.add_option(names, help);
  o->type_name(value_name)->multi_option_policy(CLI::MultiOptionPolicy::Throw);
}

void add_switch(CLI::App& command, const std::string& name, const std::string& help) {
  command.add_flag("--" + name, help)->disable_flag_override()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

void usage_error(const std::string& command, const std::string& message) {
  const std::string who = command.empty() ? "adhroll" : "adhroll " + command;
  throw Error(ErrorKind::bad_argument, who + ": " + message + "\nRun '" + who + " --help' for usage.");
}

std::string closest(const std::string& word, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 4 + 1);  // within 2 edits (more for long names)
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(word, k);
    if (d < best_d) best = k, best_d = d;
  }
  if (!best.empty() || word.size() < 4) return best;
  for (const std::string& k : known)  // "--sigma" for "--sigma-over-R"
    if (k.rfind(word, 0) == 0) return k;
  return best;
}

void check_arguments(const CLI::App& command, const std::string& name, const std::vector<std::string>& args) {
  const Known k = known_flags(command);
  std::map<const CLI::Option*, int> uses;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& t = args[i];
    if (is_value(t) || t == "--")
      usage_error(name, "unexpected argument '" + t + "': every value follows its flag (e.g. --c 0.5)");
    const std::size_t eq = t.rfind("--", 0) == 0 ? t.find('=') : std::string::npos;
    const std::string flag = t.substr(0, eq);
    const auto it = k.by_spelling.find(flag);
    if (it == k.by_spelling.end()) unknown_flag(name, flag, k);
    const CLI::Option& o = *it->second;
    if (++uses[&o] > 1) usage_error(name, spoken(o) + " was given twice: give each flag once");
    if (o.get_items_expected_max() == 0) {  // a switch
      if (eq != std::string::npos)
        usage_error(name, flag + " is a switch: it takes no value (write just " + flag + ")");
      continue;
    }
    if (eq != std::string::npos) continue;  // --flag=value
    if (i + 1 == args.size())
      usage_error(name, flag + " needs a value (" + flag + " " + o.get_type_name() + ") and none follows it");
    if (!is_value(args[i + 1]))
      usage_error(name, flag + " needs a value (" + flag + " " + o.get_type_name() + "), but '" + args[i + 1] +
                            "' follows it (a value that starts with '-' is written " + flag + "=VALUE)");
    ++i;
  }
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
  if (o->count() == 0 || o->results().empty()) usage_error(command_, "--" + flag + " is missing");
  return o->results().front();
}

double Args::number(const std::string& flag) const { return parse_double(command_, get(flag), "--" + flag); }

double Args::positive(const std::string& flag, const std::string& what) const {
  const double v = number(flag);
  if (!(v > 0.0)) usage_error(command_, "--" + flag + " = " + get(flag) + " is invalid: it must be " + what);
  return v;
}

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

const std::string& Args::format() const {
  static const std::string json = "json";
  return has("format") ? get("format") : json;
}

}  // namespace adhroll::cli
