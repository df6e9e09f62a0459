// adhroll: the query tool. JSON on stdout; errors on stderr with exit 1 (usage, bad input, a file or
// program other than a table failing) or 2 (bad table file). The contract is in docs/design.md ("The
// adhroll command line"); `adhroll --help` lists every command and flag.
#include <exception>
#include <iostream>

#include "adhroll/error.hpp"
#include "commands.hpp"
#include "figures_command.hpp"

int main(int argc, char** argv) {
  try {
    std::vector<adhroll::cli::Command> commands = adhroll::cli::query_commands();
    commands.push_back(adhroll::cli::figures_command());
    std::cout << adhroll::cli::run(argc, argv, commands).text << '\n';
    return 0;
  } catch (const adhroll::Error& e) {
    std::cerr << "adhroll: error: " << e.what() << '\n';
    return e.kind() == adhroll::ErrorKind::bad_table ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "adhroll: error: " << e.what() << '\n';
    return 1;
  }
}
