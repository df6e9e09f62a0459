#include "spec.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/schema.hpp"

namespace adhroll::gen {

namespace {
// Shortest decimal text that reads back as the same double.
std::string num(double v) {
  char b[40];
  if (std::floor(v) == v && std::fabs(v) < 1e15) {
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
  }
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}
}  // namespace

std::string Spec::canonical() const {
  std::ostringstream s;
  s << "gamma_bar_min = " << num(gamma_bar_min) << "\n"
    << "gamma_bar_max = " << num(gamma_bar_max) << "\n"
    << "gamma_bar_count = " << gamma_bar_count << "\n"
    << "p0_bar_min = " << num(p0_bar_min) << "\n"
    << "p0_bar_max = " << num(p0_bar_max) << "\n"
    << "p0_bar_count = " << p0_bar_count << "\n"
    << "c_max_over_rho = " << num(c_max_over_rho) << "\n"
    << "lambda_step = " << num(lambda_step) << "\n"
    << "lambda_switch_gap = " << num(lambda_switch_gap) << "\n"
    << "octave_degree = " << octave_degree << "\n"
    << "verify_tolerance = " << num(verify_tolerance) << "\n";
  return s.str();
}

std::string spec_hash(const std::string& text) { return detail::xxh3_64_hex(text); }

Spec parse_spec(const std::string& text, const std::string& origin) {
  Spec s;
  struct Field {
    std::function<void(double)> set;
    double lo, hi;
    bool integer;
  };
  const std::map<std::string, Field> fields = {
      {"gamma_bar_min", {[&](double v) { s.gamma_bar_min = v; }, 1e-12, 1e6, false}},
      {"gamma_bar_max", {[&](double v) { s.gamma_bar_max = v; }, 1e-12, 1e6, false}},
      {"gamma_bar_count", {[&](double v) { s.gamma_bar_count = static_cast<int>(v); }, 1, 10000, true}},
      {"p0_bar_min", {[&](double v) { s.p0_bar_min = v; }, 1e-12, 1e3, false}},
      {"p0_bar_max", {[&](double v) { s.p0_bar_max = v; }, 1e-12, 1e3, false}},
      {"p0_bar_count", {[&](double v) { s.p0_bar_count = static_cast<int>(v); }, 1, 10000, true}},
      {"c_max_over_rho", {[&](double v) { s.c_max_over_rho = v; }, 1e-6, 10, false}},
      {"lambda_step", {[&](double v) { s.lambda_step = v; }, 0.01, 2, false}},
      {"lambda_switch_gap", {[&](double v) { s.lambda_switch_gap = v; }, 1e-12, 1e-2, false}},
      {"octave_degree", {[&](double v) { s.octave_degree = static_cast<int>(v); }, 4, 20, true}},
      {"verify_tolerance", {[&](double v) { s.verify_tolerance = v; }, 1e-12, 1, false}},
  };
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string at = origin + ":" + std::to_string(n) + ": ";
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      detail::fail(ErrorKind::bad_argument, at + "expected 'key = value', got '" + line + "'");
    auto trim = [](std::string t) {
      const auto a = t.find_first_not_of(" \t\r"), b = t.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    const std::string key = trim(line.substr(0, eq)), val = trim(line.substr(eq + 1));
    if (key == "law") {  // the Maugis-Dugdale law is this parser's; law = lj specs are read by parse_lj_spec
      if (val != "md") detail::fail(ErrorKind::bad_argument, at + "law = '" + val + "' is not one of md, lj");
      continue;
    }
    auto it = fields.find(key);
    if (it == fields.end()) detail::fail(ErrorKind::bad_argument, at + "unknown key '" + key + "'");
    char* end = nullptr;
    const double v = std::strtod(val.c_str(), &end);
    if (val.empty() || *end != '\0' || !std::isfinite(v))
      detail::fail(ErrorKind::bad_argument, at + key + " = '" + val + "' is not a finite number");
    if (v < it->second.lo || v > it->second.hi || (it->second.integer && std::floor(v) != v))
      detail::fail(ErrorKind::bad_argument, at + key + " = " + val + " is outside the valid range [" +
                                                num(it->second.lo) + ", " + num(it->second.hi) + "]" +
                                                (it->second.integer ? " (a whole number)" : ""));
    it->second.set(v);
  }
  if (!(s.gamma_bar_min <= s.gamma_bar_max))
    detail::fail(ErrorKind::bad_argument, origin + ": gamma_bar_min > gamma_bar_max");
  if (!(s.p0_bar_min <= s.p0_bar_max)) detail::fail(ErrorKind::bad_argument, origin + ": p0_bar_min > p0_bar_max");
  return s;
}

}  // namespace adhroll::gen
