// The `adhroll` tool's commands, callable in-process (tests, fuzzing): run() parses an argument vector with
// CLI11 and returns what the tool prints on stdout. The contract: docs/design.md ("The adhroll command line").
#pragma once
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace adhroll::cli {

class Args;

/// One command of the tool.
struct Command {
  std::string name;
  std::string summary;  ///< what it does and prints, units included (its help's first lines)
  std::string example;  ///< one complete call (its help's last line)
  std::function<void(CLI::App&)> add_flags;       ///< declares its flags (options.hpp)
  std::function<std::string(const Args&)> run;    ///< its JSON; throws adhroll::Error
};

/// The query commands: asperity, cylinder, info. (`adhroll` itself adds figures: figures_command.hpp.)
std::vector<Command> query_commands();

/// What the tool prints on stdout: a command's JSON, or the help or version text.
struct Output {
  std::string text;
  bool json = false;
};

/// Runs `adhroll argv[1..]` with these commands, plus `help [COMMAND]`, `--help` (on the tool and on each
/// command) and `--version`. Throws adhroll::Error: bad_argument for a usage error (the message ends with a
/// hint to --help), or whatever the command raises.
Output run(int argc, const char* const* argv, const std::vector<Command>& commands = query_commands());

}  // namespace adhroll::cli
