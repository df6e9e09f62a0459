// The options' helpers, the machine and the number formats of REPORT.md (report.hpp).
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll_tools/files.hpp"
#include "adhroll_tools/io_error.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

/// What `/proc` says, or "" where it cannot be read.
std::string proc_text(const std::string& path) {
  try {
    return tools::read_text(path);
  } catch (const tools::IoError&) {
    return "";
  }
}

}  // namespace

std::string load_average() {
  std::string s = proc_text("/proc/loadavg");
  const std::size_t sp = s.find(' ', s.find(' ', s.find(' ') + 1) + 1);  // the three averages
  return sp == std::string::npos ? s : s.substr(0, sp);
}

std::string self_dir() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : p.parent_path().string();
}

std::string sci(double x, int digits) {
  if (std::isnan(x)) return "—";
  if (std::isinf(x)) return "inf";
  if (x == 0) return "0";
  char b[32];
  std::snprintf(b, sizeof b, "%.*e", digits - 1, x);
  return b;
}

std::string fixed(double x, int decimals) {
  if (std::isnan(x)) return "—";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, x);
  return b;
}

std::string ns3(double x) {
  if (std::isnan(x)) return "—";
  char b[32];
  if (x < 10)
    std::snprintf(b, sizeof b, "%.2f", x);
  else if (x < 100)
    std::snprintf(b, sizeof b, "%.1f", x);
  else
    std::snprintf(b, sizeof b, "%.0f", x);
  return b;
}

std::string bytes_h(double b) {
  if (std::isnan(b)) return "—";
  char s[32];
  if (b < 1e3)
    std::snprintf(s, sizeof s, "%.0f B", b);
  else if (b < 1e6)
    std::snprintf(s, sizeof s, "%.1f kB", b / 1e3);
  else
    std::snprintf(s, sizeof s, "%.1f MB", b / 1e6);
  return s;
}

Context::Context(const Options& o)
    : opt(o), work(fs::temp_directory_path() / ("adhroll-report-" + std::to_string(::getpid()))) {
  fs::create_directories(work);
}

Context::~Context() {
  std::error_code ec;
  fs::remove_all(work, ec);
}

void Context::say(const std::string& s) const {
  std::fprintf(stderr, "adhroll-report: [%6.1f s] %s\n", seconds(), s.c_str());
}

}  // namespace adhroll::report
