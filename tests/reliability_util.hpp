// Helpers for the reliability tests (test_input, test_cli, test_corrupt_tables, test_generator,
// test_fuzz_regressions) and test_threads: temporary directories, whole-file I/O, running a built program
// with its output captured (tools/common), and checking an adhroll::Error's kind and message.
#pragma once
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "adhroll/error.hpp"
#include "adhroll_tools/process.hpp"

namespace adhroll::testing {

namespace fs = std::filesystem;

/// A fresh directory under $TMPDIR (or /tmp), removed with its contents at scope exit.
class TempDir {
 public:
  TempDir() {
    const char* t = std::getenv("TMPDIR");
    std::string tmpl = std::string(t && *t ? t : "/tmp") + "/adhroll-test.XXXXXX";
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data())) throw std::runtime_error("mkdtemp failed: " + std::string(std::strerror(errno)));
    path_ = buf.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline std::vector<unsigned char> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_bytes(const std::string& path, const unsigned char* data, std::size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n));
  if (!out) throw std::runtime_error("short write to " + path);
}

inline void write_bytes(const std::string& path, const std::vector<unsigned char>& v) {
  write_bytes(path, v.data(), v.size());
}

using RunResult = tools::ProcessResult;

/// Runs `exe args...` (no shell, so arguments reach it verbatim), stdout and stderr captured. With
/// timeout_s > 0 the program is killed after that many seconds (timed_out is then set).
inline RunResult run_program(const std::string& exe, const std::vector<std::string>& args, double timeout_s = 0) {
  std::vector<std::string> argv{exe};
  argv.insert(argv.end(), args.begin(), args.end());
  tools::RunOptions o;
  o.timeout_s = timeout_s;
  return tools::run_process(argv, o);
}

/// Runs `call`, which must throw adhroll::Error of `kind` whose message contains every needle.
inline void check_error(const std::function<void()>& call, ErrorKind kind, const std::vector<std::string>& needles) {
  CHECK_THROWS_AS(call(), adhroll::Error);
  try {
    call();
  } catch (const adhroll::Error& e) {
    const std::string what = e.what();
    INFO("message: " << what);
    CHECK(static_cast<int>(e.kind()) == static_cast<int>(kind));
    for (const std::string& n : needles) CHECK_THAT(what, Catch::Matchers::Contains(n));
  } catch (...) {
    // CHECK_THROWS_AS above already reported the wrong type.
  }
}

/// The files of a directory whose names start with `prefix` and end with `suffix`.
inline std::vector<std::string> files_named(const std::string& dir, const std::string& prefix,
                                            const std::string& suffix) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(prefix, 0) == 0 && n.size() >= prefix.size() + suffix.size() &&
        n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      v.push_back(n);
  }
  return v;
}

}  // namespace adhroll::testing
