// What the checker's subcommands share: printing one line per check and counting the failures.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace adhroll_check {

inline int& failure_count() {
  static int n = 0;
  return n;
}
inline int failures() { return failure_count(); }

/// Prints "ok  : what" or "FAIL: what" and counts a failure.
inline void expect(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failure_count();
}

inline std::string g(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

/// Adds the pair-style subcommands (check_pair.cpp); the result runs whichever of them was given.
std::function<void()> add_pair_checks(CLI::App& app);

}  // namespace adhroll_check
