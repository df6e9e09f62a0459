// Helpers for the reliability tests (test_reliability.cpp, test_threads.cpp): temporary directories,
// whole-file I/O, and running a built program with its stdout and stderr captured.
#pragma once
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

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

inline std::string read_text(const std::string& path) {
  const std::vector<unsigned char> b = read_bytes(path);
  return std::string(b.begin(), b.end());
}

struct RunResult {
  int exit_code = -1;     ///< WEXITSTATUS, or -1 if the program did not exit normally
  int signal = 0;         ///< the terminating signal, if any (a crash shows here)
  bool timed_out = false; ///< killed (SIGKILL) after the time limit
  long max_rss_kb = 0;    ///< the program's peak resident set (getrusage ru_maxrss)
  std::string out, err;
};

/// Runs `exe args...` (no shell, so arguments reach it verbatim), stdout and stderr captured. With
/// timeout_s > 0 the program is killed after that many seconds (timed_out is then set).
inline RunResult run_program(const std::string& exe, const std::vector<std::string>& args, double timeout_s = 0) {
  TempDir io;
  const std::string out_path = io / "stdout", err_path = io / "stderr";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&fa, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<std::string> all{exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : all) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("posix_spawn " + exe + ": " + std::strerror(rc));
  int status = 0;
  struct rusage ru {};
  RunResult r;
  if (timeout_s > 0) {
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
      const pid_t w = ::wait4(pid, &status, WNOHANG, &ru);
      if (w == pid) break;
      if (w < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s) {
        ::kill(pid, SIGKILL);
        r.timed_out = true;
        while (::wait4(pid, &status, 0, &ru) < 0)
          if (errno != EINTR) throw std::runtime_error("waitpid failed");
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  } else {
    while (::wait4(pid, &status, 0, &ru) < 0)
      if (errno != EINTR) throw std::runtime_error("waitpid failed");
  }
  r.max_rss_kb = ru.ru_maxrss;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = read_text(out_path);
  r.err = read_text(err_path);
  return r;
}

/// True if this process can read a file whose mode is 000 (root, or CAP_DAC_OVERRIDE).
inline bool can_read_mode_000(const std::string& dir) {
  const std::string p = dir + "/.probe-000";
  { std::ofstream(p) << "x"; }
  fs::permissions(p, fs::perms::none);
  const bool readable = ::access(p.c_str(), R_OK) == 0;
  fs::permissions(p, fs::perms::owner_all);
  fs::remove(p);
  return readable;
}

}  // namespace adhroll::testing
