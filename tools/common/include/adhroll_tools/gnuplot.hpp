// Drawing with gnuplot from adhroll's programs (internal; not installed): a checked-in script is given
// its data file names and numbers as variables (gnuplot -e "name = value; ..." script), never built in C++.
#pragma once
#include <string>
#include <vector>

namespace adhroll::tools {

/// The variables a gnuplot script is given: numbers at full precision (%.17g), strings quoted.
class GnuplotVars {
 public:
  GnuplotVars& set(const std::string& name, double value);
  GnuplotVars& set(const std::string& name, const std::string& value);
  GnuplotVars& set(const std::string& name, const char* value) { return set(name, std::string(value)); }
  GnuplotVars& set_array(const std::string& name, const std::vector<double>& values);  ///< name[1..n]
  const std::string& text() const { return text_; }                                    ///< the argument of gnuplot -e

 private:
  std::string text_;
};

/// Runs `gnuplot -e VARS SCRIPT`, where SCRIPT is a file or, if `script_text` is given, that text (read
/// from stdin as a file, so that an error stops it), and checks that it wrote a non-empty `output`.
/// Returns "" or what went wrong, with the command line. Throws adhroll::Error(io) if gnuplot is missing.
std::string run_gnuplot(const GnuplotVars& vars, const std::string& script, const std::string& output,
                        const std::string& script_text = "");

}  // namespace adhroll::tools
