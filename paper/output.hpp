// `adhroll-figures --out DIR`: the paper's figures 3-8 (figures.hpp) written as DIR/figN.csv, drawn by the
// gnuplot scripts paper/figN.gp (compiled into the program) as DIR/figN.png, and summed up in JSON.
#pragma once
#include <string>

namespace adhroll::paper {

/// Writes fig3..fig7 .csv and .png into out_dir (created with its parents if missing) and returns the JSON
/// summary (the key numbers of each figure) as text. Throws adhroll::Error: bad_argument for an empty
/// out_dir; io if the directory or a file cannot be written, or gnuplot is missing or fails.
std::string write_figures(const std::string& out_dir);

}  // namespace adhroll::paper
