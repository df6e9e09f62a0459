// `adhroll figures`: the paper's figures 3-7 (paper/output.hpp), a command of the `adhroll` executable only,
// so that the command library the tests and the fuzzer call never writes files or runs gnuplot.
#pragma once
#include "commands.hpp"

namespace adhroll::cli {
Command figures_command();
}
