// The stages that set a run up: the tables (generated with adhroll-generate), the query sets and the method
// lists.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll_tools/files.hpp"
#include "adhroll_tools/io_error.hpp"
#include "adhroll_tools/process.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

using bench::spec_value;

/// Generates a table of the given resolution with adhroll-generate (every other key as in the default spec).
TableCase generate_table(const Context& cx, const std::string& generator, double lambda_step, int octave_degree) {
  TableCase tc;
  const std::string stem =
      "t" + std::to_string(static_cast<int>(1000 * lambda_step)) + "x" + std::to_string(octave_degree);
  const fs::path spec = cx.work / (stem + ".spec"), out = cx.work / (stem + ".h5");
  // verify_tolerance = 1: the generator refuses a table whose spot checks exceed it, and the coarse tables are
  // meant to be worse than the default's 1e-9; this report measures their error itself.
  std::ostringstream s;
  s << "lambda_step = " << lambda_step << "\noctave_degree = " << octave_degree << "\nverify_tolerance = 1\n";
  tools::write_text(spec.string(), s.str());
  cx.say("generating table " + stem);
  const auto t0 = Clock::now();
  const std::vector<std::string> argv = {generator, "--spec", spec.string(), "--out", out.string()};
  const tools::ProcessResult r = tools::run_process(argv);
  if (r.exit_code != 0) throw tools::IoError(tools::command_line(argv) + " failed:\n" + r.err);
  tc.generate_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::istringstream lg(r.err);
  for (std::string line; std::getline(lg, line);)
    if (line.find("spot checks") != std::string::npos) tc.generator_note = line.substr(line.find(':') + 2);
  tc.path = out.string();
  return tc;
}

}  // namespace

Tables make_tables(const Context& cx) {
  // (lambda_step, octave_degree): coarser and finer than the default's (0.12, 12).
  const std::vector<std::pair<double, int>> res =
      cx.opt.quick ? std::vector<std::pair<double, int>>{{0.5, 8}}
                   : std::vector<std::pair<double, int>>{{0.3, 8}, {0.2, 10}, {0.09, 14}};
  const std::string generator = cx.opt.generator.empty() ? self_dir() + "/adhroll-generate" : cx.opt.generator;
  std::vector<TableCase> cases;
  for (const auto& r : res) cases.push_back(generate_table(cx, generator, r.first, r.second));
  TableCase shipped;
  shipped.path = ADHROLL_DEFAULT_TABLE_PATH;
  shipped.shipped = true;
  cases.push_back(shipped);
  std::vector<AsperityTable> sets;
  for (TableCase& tc : cases) {
    sets.push_back(AsperityTable::open(tc.path));
    const std::string& spec = sets.back().info().spec;
    tc.lambda_step = std::stod(spec_value(spec, "lambda_step"));
    tc.octave_degree = std::stoi(spec_value(spec, "octave_degree"));
    tc.label = "step " + spec_value(spec, "lambda_step") + ", degree " + spec_value(spec, "octave_degree") +
               (tc.shipped ? " (default)" : "");
  }
  std::vector<std::size_t> order(cases.size());  // coarse to fine
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cases[a].lambda_step > cases[b].lambda_step; });
  Tables t;
  for (std::size_t k : order) {
    if (cases[k].shipped) t.default_index = t.cases.size();
    t.cases.push_back(cases[k]);
    t.sets.push_back(sets[k]);
  }
  return t;
}

Queries make_query_sets(const Context& cx) {
  const std::size_t n_materials = cx.opt.quick ? 40 : 400, n_slice = cx.opt.quick ? 20 : 100;
  cx.say("query set: " + std::to_string(n_materials) + " materials x " + std::to_string(kPointsPerMaterial) +
         " points, exact reference");
  Queries q;
  q.all = make_queries(n_materials, cx.opt.seed, 0.0);
  q.slice = make_queries(n_slice, cx.opt.seed + 1, 0.1);
  q.typical = typical_subset(q.all);  // the same materials: the methods' scenes and interpolants serve both
  return q;
}

/// The methods on the whole set and its typical subset: the exact model, each table, pchip.
std::vector<AsperityMethod> asperity_methods(const Context& cx, const Tables& t, const Queries& q) {
  std::vector<AsperityMethod> m{exact_method(q.all)};
  cx.say("binding scenes");
  for (std::size_t k = 0; k < t.cases.size(); ++k) m.push_back(table_method(t.sets[k], t.cases[k], q.all));
  m.push_back(unbound_method(t.sets[t.default_index], t.cases[t.default_index]));
  cx.say("building pchip baselines (" + std::to_string(kPchipNodes) + " exact nodes per material)");
  m.push_back(pchip_method(q.all, kPchipNodes));
  return m;
}

std::vector<AsperityMethod> slice_methods(const Context& cx, const Tables& t, const Queries& q) {
  const auto [n_gamma, n_c] = bilinear_nodes(cx.opt.quick);
  cx.say("building the naive bilinear table (" + std::to_string(n_gamma) + " x " + std::to_string(n_c) +
         " exact nodes)");
  std::vector<AsperityMethod> m{bilinear_method(0.1, n_gamma, n_c)};
  m.insert(m.begin(), table_method(t.sets[t.default_index], t.cases[t.default_index], q.slice));
  return m;
}

}  // namespace adhroll::report
