// adhroll-report's Lennard-Jones section: the default Lennard-Jones table against the exact model over seeded
// materials across the table's domain, the exact model against its own converged reference, and the cost of a
// state (the table beside the Maugis-Dugdale table for the same material, and the exact solve).
//
// Errors are normalised per point as the rest of the report does, with the Lennard-Jones scales: q by
// max(|q_exact|, pi w rho), a by max(a_exact, sqrt(rho eps)).
#include "lennard_jones.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/asperity.hpp"
#include "adhroll/error.hpp"
#include "adhroll/lennard_jones.hpp"
#include "adhroll/lj_table.hpp"
#include "adhroll/table.hpp"
#include "sampling.hpp"

namespace adhroll::bench {

namespace {

using boost::math::double_constants::pi;
using Clock = std::chrono::steady_clock;

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2e", x);
  return b;
}
std::string fix(double x, int d) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", d, x);
  return b;
}

double gamma_for_mu(double mu, double p0) {
  return p0 * p0 * std::pow(9.0 * std::sqrt(3.0) / 16.0, 3) / (mu * mu * mu);
}

/// c/rho at which to compare: half over the loop (or, single-valued, the pull-off region), half log-spread above
/// it to c_max, and a few just below the cut and in the far tail. At small mu eps exceeds c_max (eps/rho ~ 76 at
/// mu = 0.05, p0/E* = 0.1), so every draw is held below c_max.
std::vector<double> draws(Rng& r, const ExactLJAsperity& e, std::size_t n) {
  const double eps = lj_range_over_rho(e.material().gamma_bar()), top = e.c_max_over_rho();
  const double lo = e.c_l().value_or(-2.0 * eps), hi = e.c_r().value_or(0.0);
  std::vector<double> c;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = r.uniform();
    if (u < 0.45 || !(hi + 1e-3 * eps < top))
      c.push_back(r.uniform(lo - eps, std::fmin(hi + eps, top)));
    else if (u < 0.9)
      c.push_back(std::fmin(hi + r.log_uniform(1e-3 * eps, top - hi), top));
    else
      c.push_back(r.uniform(e.c_cut(), lo - eps));
  }
  return c;
}

double error_of(const AsperityState& t, const AsperityState& x, double F, double A) {
  return std::max(std::fabs(t.q_over_Estar_rho2 - x.q_over_Estar_rho2) / std::max(std::fabs(x.q_over_Estar_rho2), F),
                  std::fabs(t.a_over_rho - x.a_over_rho) / std::max(x.a_over_rho, A));
}

template <class F>
double ns_per_call(F f, std::size_t n, int reps) {
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) {
    const auto t0 = Clock::now();
    for (std::size_t i = 0; i < n; ++i) f(i);
    t.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / static_cast<double>(n));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

/// The exact model against its converged reference (panel order 20, finest panel halved) at a few mu.
double exact_against_converged(bool quick) {
  double conv = 0.0;
  for (const double mu : quick ? std::vector<double>{1.0} : std::vector<double>{0.3, 1.5, 6.0}) {
    LennardJonesNumerics fine;
    fine.panel_order = 20;
    fine.edge_cell = 0.05;
    const LennardJonesCurve a(mu, 20.0), b(mu, 20.0, fine);
    for (const double delta : {-4.0, -1.5, 0.0, 3.0, 15.0})
      for (const bool up : {true, false}) {
        const LJPoint x = up ? a.approach(delta) : a.withdrawal(delta),
                      y = up ? b.approach(delta) : b.withdrawal(delta);
        conv = std::max(
            {conv, std::fabs(x.P - y.P) / std::max(1.0, std::fabs(y.P)), std::fabs(x.A - y.A) / std::max(1.0, y.A)});
      }
    conv = std::max(conv, std::fabs(a.dw() - b.dw()) / std::max(1.0, b.dw()));
  }
  return conv;
}

}  // namespace

void md_lennard_jones(std::ostream& md, bool quick, std::uint64_t seed) {
  const double conv = exact_against_converged(quick);
  std::optional<LJTable> maybe;
  try {
    maybe = LJTable::embedded();
  } catch (const Error&) {
    md << "\n## Lennard-Jones law\n\n"
       << "This build embeds no Lennard-Jones table (tables/lennard_jones.h5 is made by adhroll-generate from "
          "tables/lennard_jones.spec): the table's rows are not measured.\n\n"
       << "| measure | value |\n|---|---|\n"
       << "| exact vs its converged reference (order 20, finest panel halved) | " << sci(conv) << " |\n";
    return;
  }
  const LJTable& table = *maybe;
  const LJTableDomain& d = table.domain();
  Rng r(seed * 0x51ED + 17);
  const std::size_t n_materials = quick ? 2 : 8, n_points = quick ? 16 : 48;
  const double p0 = 0.1, c_max = quick ? 0.2 : 1.0;
  double worst = 0.0, worst_mu = 0.0, worst_c = 0.0, scal = 0.0;
  std::vector<double> all;
  for (std::size_t k = 0; k < n_materials; ++k) {
    // mu log-uniform over the domain (stratified: one draw per equal slice of ln mu).
    const double f = (static_cast<double>(k) + r.uniform()) / static_cast<double>(n_materials);
    const double mu = d.mu_min * std::pow(d.mu_max / d.mu_min, f);
    const Material m(gamma_for_mu(mu, p0), p0);
    const ExactLJAsperity e(m, c_max);
    const LJTableAsperity t = table.asperity(m.gamma_bar(), m.p0_bar());
    const double F = pi * m.work_over_Estar_rho(), A = std::sqrt(lj_range_over_rho(m.gamma_bar()));
    const auto rel = [](double a, double b, double s) { return std::fabs(a - b) / std::max(std::fabs(b), s); };
    scal =
        std::max({scal, rel(t.dw(), e.dw(), F * lj_range_over_rho(m.gamma_bar())), rel(t.pull_off(), e.pull_off(), F)});
    for (double c : draws(r, e, n_points))
      for (const Branch b : {Branch::approach, Branch::withdrawal}) {
        const double err = error_of(t.state(b, c), e.state(b, c), F, A);
        all.push_back(err);
        if (err > worst) {
          worst = err;
          worst_mu = mu;
          worst_c = c;
        }
      }
  }
  std::sort(all.begin(), all.end());
  const double p99 = all[static_cast<std::size_t>(0.99 * static_cast<double>(all.size() - 1))];
  // Cost of a state: the paper's material (mu = 0.973), the same c for both tables.
  const Material pm(0.01, 0.1);
  const LJTableAsperity lt = table.asperity(0.01, 0.1);
  const TableAsperity mt = AsperityTable::embedded().asperity(0.01, 0.1);
  Rng rc(0xA5BE7171);
  std::vector<double> c(4096);
  for (double& x : c) x = draw_c_mixed(rc, *lt.c_l(), *lt.c_r(), 1.0);
  double sink = 0.0;
  const int reps = quick ? 3 : 9;
  const double t_lj = ns_per_call([&](std::size_t i) { sink += lt.withdrawal(c[i & 4095]).q_over_Estar_rho2; },
                                  quick ? 100000 : 2000000, reps);
  const double t_md = ns_per_call([&](std::size_t i) { sink += mt.withdrawal(c[i & 4095]).q_over_Estar_rho2; },
                                  quick ? 100000 : 2000000, reps);
  const auto b0 = Clock::now();
  const LJTableAsperity bound = table.asperity(0.01, 0.1);
  const double t_bind = std::chrono::duration<double, std::milli>(Clock::now() - b0).count();
  sink += bound.dw();
  md << "\n## Lennard-Jones law\n\n"
     << "The default Lennard-Jones table (" << table.info().n_mu << " nodes in mu over [" << fix(d.mu_min, 2) << ", "
     << fix(d.mu_max, 1) << "], " << table.info().n_panels << " panels of degree " << table.info().degree << ", "
     << fix(static_cast<double>(table.info().bytes) / 1e6, 2) << " MB) against the exact model (ExactLJAsperity), at "
     << n_materials << " materials stratified in ln mu across the domain (p0/E* = 0.1), " << n_points
     << " penetrations each on both branches (over the loop, above it to c = " << fix(c_max, 1)
     << " rho, and in the tail down to the cut): " << all.size() << " states.\n\n"
     << "| measure | value |\n|---|---|\n"
     << "| table vs exact, max normalised error (q, a) | " << sci(worst) << " (mu = " << fix(worst_mu, 3)
     << ", c/rho = " << sci(worst_c) << ") |\n"
     << "| table vs exact, 99th percentile | " << sci(p99) << " |\n"
     << "| table vs exact, dw and pull-off (relative) | " << sci(scal) << " |\n"
     << "| exact vs its converged reference (order 20, finest panel halved) | " << sci(conv) << " |\n"
     << "| state, Lennard-Jones table (paper's material, withdrawal) | " << fix(t_lj, 1) << " ns |\n"
     << "| state, Maugis-Dugdale table (same material and c) | " << fix(t_md, 1) << " ns |\n"
     << "| ratio Lennard-Jones / Maugis-Dugdale table | " << fix(t_lj / t_md, 2) << " |\n"
     << "| binding one material to the Lennard-Jones table | " << fix(t_bind, 1) << " ms |\n\n"
     << "Times are medians of " << reps << " passes with std::chrono (wall clock, scalar calls); "
     << "adhroll-bench's BM_LJTable and BM_AsperityTable time the same calls under Google Benchmark (CPU "
        "time, one hot material).\n";
  if (sink == 12345.678) md << " ";  // keeps the timed loops' results alive
}

}  // namespace adhroll::bench
