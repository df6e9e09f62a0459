#include "figures_command.hpp"

#include "options.hpp"
#include "output.hpp"  // paper/

namespace adhroll::cli {

Command figures_command() {
  Command c;
  c.name = "figures";
  c.summary =
      "The paper's figures 3-7, and Fig. 8 (the load averaged over the lattice phase): writes DIR/fig3.csv .. "
      "fig8.csv and fig5_gaussian.csv (the data, docs/figures/ holds a copy) and DIR/fig3.png .. fig8.png (drawn by "
      "gnuplot with the scripts in paper/), and prints a JSON summary of their key numbers. Needs gnuplot on PATH "
      "(scripts/install-deps.sh installs it).";
  c.example = "adhroll figures --out docs/figures";
  c.add_flags = [](CLI::App& s) {
    add_value(s, "out", "DIR", "the directory to write into (created with its parents if missing)", true);
  };
  c.run = [](const Args& a) { return paper::write_figures(a.get("out")); };
  return c;
}

}  // namespace adhroll::cli
