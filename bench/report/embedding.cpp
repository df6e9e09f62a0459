// Section "Embedding surfaces": the C API and the Python module beside the C++ batch call, from one run of
// adhroll-bench-embed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adhroll_tools/io_error.hpp"
#include "adhroll_tools/process.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

/// Time per item of the benchmark called `name`, or NaN when that row is missing.
double embed_ns(const std::vector<EmbedRow>& rows, const std::string& name) {
  for (const EmbedRow& e : rows)
    if (e.name == name) return e.ns_per_item;
  return nan_v;
}

}  // namespace

/// Runs adhroll-bench-embed (beside this program; built with the Python module) once, so that C++, C and
/// Python are timed side by side in one process, and returns its medians. Empty when it is not built.
std::vector<EmbedRow> embed_rows(const Context& cx) {
  const std::string exe = self_dir() + "/adhroll-bench-embed";
  if (!fs::exists(exe)) return {};
  cx.say("timing the C API and the Python module (adhroll-bench-embed)");
  const std::vector<std::string> argv = {exe, "--benchmark_format=json",
                                         "--benchmark_repetitions=" + std::to_string(cx.opt.quick ? 2 : 5),
                                         "--benchmark_report_aggregates_only=true",
                                         std::string("--benchmark_min_time=") + (cx.opt.quick ? "0.01" : "0.2")};
  const tools::ProcessResult r = tools::run_process(argv);
  if (r.exit_code != 0) throw tools::IoError(tools::command_line(argv) + " failed:\n" + r.err);
  std::vector<EmbedRow> rows;
  const nlohmann::json doc = nlohmann::json::parse(r.out);  // named: a range-for over a temporary's member dangles
  for (const nlohmann::json& b : doc.at("benchmarks")) {
    if (b.value("aggregate_name", "") != "median") continue;
    // Every embed benchmark counts its items (points, or calls of a Python loop): time per item = 1/rate.
    rows.push_back(EmbedRow{b.at("run_name").get<std::string>(), 1e9 / b.at("items_per_second").get<double>()});
  }
  return rows;
}

/// The SI functions: one array call over 256 points against a Python loop of 256 scalar calls.
void md_si_arrays(std::ostream& md, const std::vector<EmbedRow>& rows) {
  md << "\nThe SI functions of `adhroll.si` (Fig. 4's cylinder and asperity in SI units), ns per point over 256 "
        "points: one call with a NumPy array against a Python loop of 256 calls with floats (the loop's time "
        "includes the interpreter's).\n\n"
        "| function | array call | Python loop | loop / array |\n|---|---|---|---|\n";
  for (const char* f :
       {"rolling_resistance", "at_load", "state", "load_per_length", "sphere_force", "maugis_parameter"}) {
    const double array = embed_ns(rows, std::string("BM_EmbedSiArray/") + f),
                 loop = embed_ns(rows, std::string("BM_EmbedSiLoop/") + f);
    if (!std::isfinite(array)) continue;
    md << "| `"
       << (std::string(f) == "sphere_force"       ? "Sphere.force"
           : std::string(f) == "maugis_parameter" ? "maugis_parameter"
                                                  : "Cylinder." + std::string(f))
       << "` | " << ns3(array) << " | " << ns3(loop) << " | " << fixed(loop / array, 1) << " |\n";
  }
}

void md_embedding(std::ostream& md, const std::vector<EmbedRow>& rows) {
  if (rows.empty()) return;
  md << "\n## Embedding surfaces\n\n"
        "One asperity (γ̄ = 0.01, p̄0 = 0.1) from the default table, withdrawal branch, through the C++ batch call, the "
        "C API's `adhroll_asperity_eval` and the Python module's `asp.q(array, \"withdrawal\")`, timed side by side in "
        "one "
        "run of `adhroll-bench-embed` (CPU-time medians, ns per point; the ratio is to the C++ batch call of the same "
        "size).\n\n"
        "| points per call | C++ batch | C batch | Python array | C / C++ | Python / C++ "
        "|\n|---|---|---|---|---|---|\n";
  for (double n : {1.0, 64.0, 4096.0, 65536.0}) {
    const std::string size = "/" + std::to_string(static_cast<long long>(n));
    const double cxx = embed_ns(rows, "BM_EmbedCxxBatch" + size), c = embed_ns(rows, "BM_EmbedCBatch" + size),
                 py = embed_ns(rows, "BM_EmbedPythonArray" + size);
    if (!std::isfinite(cxx)) continue;
    md << "| " << static_cast<long long>(n) << " | " << ns3(cxx) << " | " << ns3(c) << " | " << ns3(py) << " | "
       << fixed(c / cxx, 2) << " | " << fixed(py / cxx, 2) << " |\n";
  }
  md << "\nScalar calls, ns per call:";
  for (const EmbedRow& e : rows)
    if (e.name.find('/') == std::string::npos) md << " `" << e.name << "` " << ns3(e.ns_per_item) << ";";
  md << " `BM_EmbedPythonScalar` is a Python loop calling `asp.q(x, 'withdrawal')`, and `BM_EmbedPythonLoopBaseline` "
        "the "
        "same loop calling `abs(x)`: the interpreter's own share.\n";
  md_si_arrays(md, rows);
}

}  // namespace adhroll::report
