#include "adhroll_tools/files.hpp"
#include "adhroll_tools/io_error.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "adhroll/error.hpp"

namespace adhroll::tools {

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError(path + ": cannot be read (it is a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path + ": cannot be read (" + std::strerror(errno) + ")");
  std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw IoError(path + ": read failed");
  return text;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw IoError(path + ": cannot be written (" + std::strerror(errno) + ")");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw IoError(path + ": write failed (disk full?)");
}

}  // namespace adhroll::tools
