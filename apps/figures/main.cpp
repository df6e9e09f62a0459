// adhroll-figures: the paper's figures 3-7, and Fig. 8 (the load averaged over the lattice phase), from the
// library (paper/): writes DIR/fig3.csv .. fig8.csv and fig5_gaussian.csv, draws DIR/fig3.png .. fig8.png
// with gnuplot, and prints a JSON summary of their key numbers on stdout.
#include <iostream>
#include <string>

#include "adhroll/error.hpp"
#include "adhroll/version.hpp"
#include "adhroll_tools/command_line.hpp"
#include "output.hpp"  // paper/

namespace {

const char* const kDescription =
    "adhroll-figures " ADHROLL_VERSION_STRING
    ": the paper's figures 3-7, and Fig. 8 (the load averaged over the lattice phase). Writes DIR/fig3.csv .. "
    "fig8.csv and fig5_gaussian.csv (the data; docs/figures/ holds a copy) and DIR/fig3.png .. fig8.png (drawn by "
    "gnuplot with the scripts in paper/), and prints a JSON summary of their key numbers. Needs gnuplot on PATH "
    "(scripts/install-deps.sh installs it).";

const char* const kFooter =
    "Exit status: 0 written; 1 a usage error, or a figure that could not be written (no gnuplot, an unwritable "
    "directory).\n"
    "Example:\n"
    "  adhroll-figures --out docs/figures";

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  return adhroll::tools::tool_main(
      "adhroll-figures",
      [&] {
        CLI::App app(kDescription, "adhroll-figures");
        adhroll::tools::add_help_and_version(app, ADHROLL_VERSION_STRING);
        app.footer(kFooter);
        app.add_option("--out", out, "the directory to write into (created with its parents if missing)")
            ->type_name("DIR")
            ->required();
        return adhroll::tools::parse_command_line(app, argc, argv);
      },
      [&] {
        std::cout << adhroll::paper::write_figures(out) << '\n';
        return 0;
      });
}
