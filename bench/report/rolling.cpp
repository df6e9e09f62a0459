// Section "Rolling resistance": mu_r = M/(P R) of Fig. 4's cylinder against the load, from the default table and
// from the exact model side by side (their difference is the table's error where users read it), with
// Gaussian heights beside them, and what one mu_r costs: the smallest root of P(c) = P (the cylinder lowered
// under the load, as si::Cylinder::rolling_resistance takes it), then the moment there.
#include <cmath>
#include <string>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/model.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

/// mu_r = M/(P R) = (M/(E* R^3)) / (P/(E* R^2)) at the first root of P(c) = P, or NaN when none is reached.
double mu_r(const Cylinder& cyl, double P, const Evaluation& e, double* c_out = nullptr) {
  const LoadSolutions sol = cyl.solve_load(P, e);
  if (sol.c_over_R.empty()) return nan_v;
  if (c_out) *c_out = sol.c_over_R.front();
  return cyl.moment_over_EstarR3(sol.c_over_R.front(), e) / P;
}

std::vector<double> loads(bool quick) {
  std::vector<double> P;
  const int n = quick ? 4 : 9;
  for (int k = 0; k < n; ++k) P.push_back(2e-5 * std::pow(15.0, static_cast<double>(k) / (n - 1)));  // 2e-5..3e-4
  return P;
}

}  // namespace

std::unique_ptr<Rolling> make_rolling(const Tables& t, bool quick) {
  auto r = std::make_unique<Rolling>();
  const Geometry g{kRhoOverR, kN};
  const auto table = std::make_shared<const Cylinder>(
      AsperityModel::bind(ModelSource::table, t.sets[t.default_index], kPaperGammaBar, kPaperP0Bar), g);
  const auto exact =
      std::make_shared<const Cylinder>(AsperityModel::bind(ModelSource::exact, kPaperGammaBar, kPaperP0Bar), g);
  Evaluation gauss;
  gauss.heights = Heights::gaussian;
  gauss.sigma_over_R = kRollingSigma;
  for (double P : loads(quick)) {
    RollingRow row;
    row.load = P;
    row.mu_gauss = mu_r(*table, P, gauss);
    r->rows.push_back(row);
  }
  Rolling* p = r.get();
  const double n = static_cast<double>(r->rows.size());
  r->table = Timed(
      "rolling/table",
      [p, table] {
        for (RollingRow& row : p->rows) row.mu_table = mu_r(*table, row.load, {}, &row.c_table);
      },
      n);
  r->exact = Timed(
      "rolling/exact",
      [p, exact] {
        for (RollingRow& row : p->rows) row.mu_exact = mu_r(*exact, row.load, {}, &row.c_exact);
      },
      n);
  return r;
}

void md_rolling(std::ostream& md, const Rolling& r, double floor_ns) {
  md << "## Rolling resistance against the load\n\n"
        "Fig. 4's cylinder (γ̄ = 0.01, p̄0 = 0.1, ρ/R = 0.01, N = 5000): μ_r = M/(P R) at the first penetration "
        "that carries the load P (the cylinder lowered onto the surface under it), single-level heights, from the "
        "default table and from the exact model; and with Gaussian heights of σ/R = "
     << sci(kRollingSigma, 1)
     << " (the table). The single-level moment saturates once every passing asperity cycles, so μ_r falls as "
        "1/P; with Gaussian heights fewer asperities cycle. docs/figures/fig9.png plots it over the whole range "
        "(`adhroll-figures`). Table and exact model agree on μ_r to the last digit: above c^r the single-level "
        "moment is N Δw/(2π), and both bind Δw from the exact model; the table's error shows in the root c/R.\n\n"
        "| P/(E* R²) | c/R | Δc/c, table | μ_r, table | μ_r, exact | μ_r, Gaussian σ/R = "
     << sci(kRollingSigma, 1) << " |\n|---|---|---|---|---|---|\n";
  for (const RollingRow& row : r.rows)
    md << "| " << sci(row.load, 3) << " | " << sci(row.c_exact, 6) << " | "
       << sci(std::fabs(row.c_table - row.c_exact) / std::fabs(row.c_exact), 1) << " | " << sci(row.mu_table, 6)
       << " | " << sci(row.mu_exact, 6) << " | " << sci(row.mu_gauss, 4) << " |\n";
  md << "\nOne μ_r (all roots of P(c) = P, then M at the first): **" << ns3(r.table.ns() / 1e3)
     << " µs from the table, " << ns3(r.exact.ns() / 1e3) << " µs from the exact model** ("
     << fixed(r.exact.ns() / r.table.ns(), 0) << "× the table; CPU-time medians; " << ns3(r.table.ns() / floor_ns)
     << "× the floor).\n\n";
}

}  // namespace adhroll::report
