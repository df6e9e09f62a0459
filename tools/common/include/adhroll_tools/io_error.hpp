// The programs' own error (internal; not installed): a file other than a table (an output, a spec) or a
// program (gnuplot) failed. The library never raises it; the programs exit with 1 on it.
#pragma once
#include <stdexcept>

namespace adhroll::tools {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace adhroll::tools
