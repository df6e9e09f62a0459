// Running another program (gnuplot, adhroll-generate) from adhroll's programs and tests (internal; not
// installed). No shell is involved: each argument reaches the program verbatim.
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace adhroll::tools {

struct RunOptions {
  std::string input;     ///< written to the program's stdin (empty: stdin is /dev/null)
  double timeout_s = 0;  ///< > 0: the program is killed (SIGKILL) after that many seconds
  /// Called with each complete line (without its '\n') the program writes to stderr, as it arrives; a
  /// nonzero return is a signal number to send to the program (e.g. SIGINT once a progress line shows).
  std::function<int(const std::string& line)> on_stderr_line;
};

struct ProcessResult {
  int exit_code = -1;      ///< the exit status, or -1 if the program did not exit normally
  int signal = 0;          ///< the signal that ended it, if any
  bool timed_out = false;  ///< killed after RunOptions::timeout_s
  long max_rss_kb = 0;     ///< its peak resident set (getrusage ru_maxrss)
  std::string out, err;    ///< everything it wrote to stdout and to stderr
};

/// Runs argv[0] (looked up on PATH unless it contains a '/') with argv[1..], waits for it and returns
/// what it did. Throws adhroll::Error(io) if the program cannot be started.
ProcessResult run_process(const std::vector<std::string>& argv, const RunOptions& options = {});

/// `word` as one POSIX shell word (single-quoted where needed), for messages that show a command line.
std::string shell_quote(const std::string& word);

/// The words joined by spaces, each shell-quoted: a command line a user can paste.
std::string command_line(const std::vector<std::string>& argv);

}  // namespace adhroll::tools
