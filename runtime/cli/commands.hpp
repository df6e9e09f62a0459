// The CLI's commands, callable in-process (tests, fuzzing): run() returns the JSON text or throws.
#pragma once
#include <string>

namespace adhroll::cli {
std::string run(int argc, const char* const* argv);
}
