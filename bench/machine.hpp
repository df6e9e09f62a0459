// The machine a benchmark ran on, to publish beside its figures.
#pragma once
#include <fstream>
#include <string>

namespace adhroll::bench {

/// The CPU's "model name" from /proc/cpuinfo ("unknown" elsewhere).
inline std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

}  // namespace adhroll::bench
