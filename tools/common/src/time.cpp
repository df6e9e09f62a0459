#include "adhroll_tools/time.hpp"

#include <ctime>

namespace adhroll::tools {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&t, &utc);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return b;
}

}  // namespace adhroll::tools
