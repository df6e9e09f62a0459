#include "adhroll_tools/process.hpp"
#include "adhroll_tools/io_error.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "adhroll/error.hpp"

extern char** environ;

namespace adhroll::tools {
namespace {

/// A pipe whose ends close themselves (and are not inherited by programs started meanwhile).
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() {
    if (::pipe2(fd, O_CLOEXEC) != 0) throw IoError(std::string("pipe: ") + std::strerror(errno));
  }
  ~Pipe() { close(0), close(1); }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  void close(int end) {
    if (fd[end] >= 0) ::close(fd[end]);
    fd[end] = -1;
  }
};

/// Blocks SIGPIPE in this thread while input is written to a program that may have exited, and swallows
/// the one a failed write raised, so that the caller sees EPIPE instead of dying.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    ::pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeGuard() {
    sigset_t pending;
    sigpending(&pending);
    if (sigismember(&pending, SIGPIPE)) {
      const timespec zero{0, 0};
      ::sigtimedwait(&pipe_, nullptr, &zero);
    }
    ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;

 private:
  sigset_t pipe_{}, old_{};
};

pid_t spawn(const std::vector<std::string>& argv, int in_fd, int out_fd, int err_fd) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (in_fd >= 0)
    posix_spawn_file_actions_adddup2(&fa, in_fd, 0);
  else
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa, out_fd, 1);
  posix_spawn_file_actions_adddup2(&fa, err_fd, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw IoError("cannot run " + command_line(argv) + ": " + std::strerror(rc));
  return pid;
}

/// Appends what is readable on fd to `text`; false at end of file.
bool drain(int fd, std::string& text) {
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      text.append(buf, static_cast<std::size_t>(n));
      return true;
    }
    if (n == 0) return false;
    if (errno != EINTR) return false;
  }
}

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const RunOptions& opt) {
  if (argv.empty() || argv[0].empty()) throw IoError("run_process: no program given");
  Pipe out, err, in;
  SigpipeGuard guard;
  const pid_t pid = spawn(argv, opt.input.empty() ? -1 : in.fd[0], out.fd[1], err.fd[1]);
  out.close(1);
  err.close(1);
  in.close(0);
  if (opt.input.empty())
    in.close(1);
  else
    ::fcntl(in.fd[1], F_SETFL, O_NONBLOCK);  // a full pipe must not block reading the program's output

  ProcessResult r;
  std::size_t written = 0, line_start = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (out.fd[0] >= 0 || err.fd[0] >= 0) {
    pollfd fds[3];
    int n = 0;
    for (int fd : {out.fd[0], err.fd[0]})
      if (fd >= 0) fds[n++] = pollfd{fd, POLLIN, 0};
    if (in.fd[1] >= 0) fds[n++] = pollfd{in.fd[1], POLLOUT, 0};
    int wait_ms = -1;
    if (opt.timeout_s > 0) {
      const double left = opt.timeout_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (left <= 0) {
        ::kill(pid, SIGKILL);
        r.timed_out = true;
        break;  // a grandchild may hold the pipes open: stop reading
      }
      wait_ms = static_cast<int>(left * 1000) + 1;
    }
    if (::poll(fds, static_cast<nfds_t>(n), wait_ms) < 0 && errno != EINTR)
      throw IoError(std::string("poll: ") + std::strerror(errno));
    for (int k = 0; k < n; ++k) {
      if (fds[k].revents == 0) continue;
      if (fds[k].fd == in.fd[1]) {
        const ssize_t w = ::write(in.fd[1], opt.input.data() + written, opt.input.size() - written);
        if (w > 0) written += static_cast<std::size_t>(w);
        if ((w < 0 && errno != EINTR && errno != EAGAIN) || written == opt.input.size()) in.close(1);
      } else if (fds[k].fd == out.fd[0]) {
        if (!drain(out.fd[0], r.out)) out.close(0);
      } else {
        if (!drain(err.fd[0], r.err)) err.close(0);
        for (std::size_t nl; opt.on_stderr_line && (nl = r.err.find('\n', line_start)) != std::string::npos;
             line_start = nl + 1)
          if (const int sig = opt.on_stderr_line(r.err.substr(line_start, nl - line_start))) ::kill(pid, sig);
      }
    }
  }
  int status = 0;
  struct rusage ru {};
  while (::wait4(pid, &status, 0, &ru) < 0)
    if (errno != EINTR) throw IoError(std::string("waitpid: ") + std::strerror(errno));
  r.max_rss_kb = ru.ru_maxrss;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

std::string shell_quote(const std::string& word) {
  const bool plain = !word.empty() && word.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-+=/.,:@%") == std::string::npos;
  if (plain) return word;
  std::string r = "'";
  for (char ch : word) r += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return r + "'";
}

std::string command_line(const std::vector<std::string>& argv) {
  std::string s;
  for (const std::string& a : argv) s += (s.empty() ? "" : " ") + shell_quote(a);
  return s;
}

}  // namespace adhroll::tools
