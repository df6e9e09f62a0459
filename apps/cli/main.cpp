// adhroll: the query tool. JSON on stdout; errors on stderr with exit 1 (usage or bad input) or 2 (bad
// table file). The contract is in docs/design.md ("The adhroll command line"); `adhroll --help` lists every
// command and flag.
#include <exception>
#include <iostream>

#include "adhroll/error.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  try {
    std::cout << adhroll::cli::run(argc, argv).text << '\n';
    return 0;
  } catch (const adhroll::Error& e) {
    std::cerr << "adhroll: error: " << e.what() << '\n';
    return e.kind() == adhroll::ErrorKind::bad_table ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "adhroll: error: " << e.what() << '\n';
    return 1;
  }
}
