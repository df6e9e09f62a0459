// Fig. 4's cylinder: P(c) and its inverse on the exact model and on each table, and their rows.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/cylinder_engine.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

using boost::math::double_constants::pi;

struct RootErrors {
  std::vector<double> e;       // per load with matching root counts: max |dc| / D_R
  std::size_t mismatched = 0;  // loads whose root count differs from the exact model's
};

RootErrors root_errors(const CylinderSet& cs, const std::vector<std::vector<double>>& roots) {
  RootErrors re;
  for (std::size_t i = 0; i < cs.loads.size(); ++i) {
    if (roots[i].size() != cs.roots_ref[i].size()) {
      ++re.mismatched;
      continue;
    }
    double e = 0;
    for (std::size_t k = 0; k < roots[i].size(); ++k)
      e = std::max(e, std::fabs(roots[i][k] - cs.roots_ref[i][k]) / cs.D_R);
    re.e.push_back(e);
  }
  return re;
}

std::vector<double> load_errors(const CylinderSet& cs, const std::vector<double>& P) {
  std::vector<double> e;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double d = std::fabs(P[i] - cs.P_ref[i]) / std::max(std::fabs(cs.P_ref[i]), cs.F_R);
    e.push_back(std::isfinite(d) ? d : std::numeric_limits<double>::infinity());
  }
  return e;
}

}  // namespace

/// The penetrations and loads the cylinder methods answer, around Fig. 4's operating point.
CylinderSet make_cylinder_set(std::uint64_t seed, bool quick) {
  CylinderSet cs;
  const ExactAsperity e(Material(kPaperGammaBar, kPaperP0Bar));
  cs.F_R = pi * e.material().work_over_Estar_rho() * kRhoOverR * kRhoOverR;
  cs.D_R = e.material().scales().D_over_rho * kRhoOverR;
  const ExactCylinder ref(e, Geometry{kRhoOverR, kN});
  const LoadSolutions op = ref.solve_load(kPaperLoad);
  if (op.c_over_R.empty())
    throw Error(ErrorKind::internal, "adhroll-report: P = 1.25e-4 has no solution on Fig. 4's cylinder");
  cs.c0_over_R = op.c_over_R.front();
  bench::Rng r(seed);
  const std::size_t n_c = quick ? 50 : 400, n_p = quick ? 16 : 100;
  for (std::size_t i = 0; i < n_c; ++i) cs.c_over_R.push_back(cs.c0_over_R * r.uniform(0.7, 1.3));
  for (std::size_t i = 0; i < n_p; ++i)
    cs.loads.push_back(i % 8 == 7 ? -r.log_uniform(1e-7, 1e-5) : kPaperLoad * r.uniform(0.7, 1.3));
  return cs;
}

template <class Model>
std::unique_ptr<CylinderMethod> cylinder_method(Model model, const CylinderSet& cs, const std::string& method,
                                                const std::string& resolution, const std::string& plot_label,
                                                double table_bytes) {
  const auto t0 = Clock::now();
  auto cyl = std::make_shared<const BasicCylinder<Model>>(std::move(model), Geometry{kRhoOverR, kN});
  auto m = std::make_unique<CylinderMethod>();
  m->setup_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
  m->method = method;
  m->resolution = resolution;
  m->plot_label = plot_label;
  m->table_bytes = table_bytes;
  m->P.assign(cs.c_over_R.size(), 0);
  m->roots.assign(cs.loads.size(), {});
  CylinderMethod* p = m.get();
  const CylinderSet* s = &cs;
  m->load = Timed{"cyl/" + resolution + "/load",
                  [p, s, cyl] {
                    for (std::size_t i = 0; i < s->c_over_R.size(); ++i)
                      p->P[i] = cyl->load_over_EstarR2(s->c_over_R[i]);
                  },
                  static_cast<double>(cs.c_over_R.size())};
  m->inverse = Timed{"cyl/" + resolution + "/inverse",
                     [p, s, cyl] {
                       for (std::size_t i = 0; i < s->loads.size(); ++i)
                         p->roots[i] = cyl->solve_load(s->loads[i]).c_over_R;
                     },
                     static_cast<double>(cs.loads.size())};
  return m;
}

std::vector<Row> cylinder_rows(const CylinderSet& cs, const std::vector<std::unique_ptr<CylinderMethod>>& cyl) {
  std::vector<Row> rows;
  for (const auto& c : cyl)
    rows.push_back(Row{"cylinder P(c)", c->method, c->resolution, c->plot_label, stats_of(load_errors(cs, c->P)),
                       &c->load, nullptr, c->setup_us, c->table_bytes, nan_v, c->reference ? "the reference" : ""});
  for (const auto& c : cyl) {
    const RootErrors re = root_errors(cs, c->roots);
    const std::string n = std::to_string(cs.loads.size());
    const std::string note = c->reference    ? "the reference"
                             : re.mismatched ? std::to_string(re.mismatched) + " of " + n +
                                                   " loads with a different number of roots than the exact model"
                                             : "the number of roots matches the exact model's on all " + n + " loads";
    rows.push_back(Row{"cylinder inverse", c->method, c->resolution, c->plot_label, stats_of(re.e), &c->inverse,
                       nullptr, c->setup_us, c->table_bytes, nan_v, note});
  }
  return rows;
}

/// Fig. 4's cylinder on the exact model (the reference, first) and on each table.
std::vector<std::unique_ptr<CylinderMethod>> cylinder_methods(const Context& cx, const Tables& t,
                                                              const CylinderSet& cs) {
  cx.say("cylinder: exact reference");
  std::vector<std::unique_ptr<CylinderMethod>> m;
  m.push_back(cylinder_method(ExactAsperity(Material(kPaperGammaBar, kPaperP0Bar)), cs, "exact model", "—",
                              "exact (error 0)", 0));
  m.back()->reference = true;
  for (std::size_t k = 0; k < t.cases.size(); ++k)
    m.push_back(cylinder_method(t.sets[k].asperity(kPaperGammaBar, kPaperP0Bar), cs, "adhroll table", t.cases[k].label,
                                plot_label_of(t.cases[k]), static_cast<double>(t.sets[k].info().bytes)));
  return m;
}

}  // namespace adhroll::report
