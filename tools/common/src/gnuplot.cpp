#include "adhroll_tools/gnuplot.hpp"
#include "adhroll_tools/io_error.hpp"

#include <cstdio>
#include <filesystem>

#include "adhroll/error.hpp"
#include "adhroll_tools/process.hpp"

namespace adhroll::tools {
namespace {

std::string full(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

/// A gnuplot single-quoted string ('' escapes a quote).
std::string quoted(const std::string& s) {
  std::string r = "'";
  for (char ch : s) r += ch == '\'' ? std::string("''") : std::string(1, ch);
  return r + "'";
}

}  // namespace

GnuplotVars& GnuplotVars::set(const std::string& name, double value) {
  text_ += name + " = " + full(value) + "; ";
  return *this;
}

GnuplotVars& GnuplotVars::set(const std::string& name, const std::string& value) {
  text_ += name + " = " + quoted(value) + "; ";
  return *this;
}

GnuplotVars& GnuplotVars::set_array(const std::string& name, const std::vector<double>& values) {
  text_ += "array " + name + "[" + std::to_string(values.size()) + "] = [";
  for (std::size_t i = 0; i < values.size(); ++i) text_ += (i ? ", " : "") + full(values[i]);
  text_ += "]; ";
  return *this;
}

std::string run_gnuplot(const GnuplotVars& vars, const std::string& script, const std::string& output,
                        const std::string& script_text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::remove(output, ec);
  const std::vector<std::string> argv = {"gnuplot", "-e", vars.text(), script_text.empty() ? script : "/dev/stdin"};
  RunOptions opt;
  opt.input = script_text;
  ProcessResult r;
  try {
    r = run_process(argv, opt);
  } catch (const IoError&) {
    throw IoError("gnuplot is not on PATH (Debian: apt-get install gnuplot-nox; see scripts/install-deps.sh)");
  }
  const std::string where = script + " (" + command_line(argv) + ")";
  if (r.exit_code != 0)
    return "gnuplot failed on " + where + ", status " + std::to_string(r.exit_code) + ": " + r.err + r.out;
  if (!fs::exists(output, ec) || fs::file_size(output, ec) == 0)
    return "gnuplot did not write " + output + " from " + where + ": " + r.err;
  return "";
}

}  // namespace adhroll::tools
