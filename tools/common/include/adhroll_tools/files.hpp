// Whole-file reading and writing for adhroll's programs (internal; not installed). Failures raise
// adhroll::Error(ErrorKind::io) naming the path and the system's reason.
#pragma once
#include <string>

namespace adhroll::tools {

/// The file's bytes. Throws adhroll::Error(io) if it cannot be opened or read.
std::string read_text(const std::string& path);

/// Replaces the file's contents with `text`. Throws adhroll::Error(io) if it cannot be written completely.
void write_text(const std::string& path, const std::string& text);

}  // namespace adhroll::tools
