// Gaussian heights in the load, the areas and the counts (docs/model.md §8): the quadrature rules, Monte
// Carlo over heights, the single-level limit, the roots, the phase average smoothed, closed forms on parabola
// asperities, and table against exact. Tags [cylinder][gaussian].
#include <boost/math/constants/constants.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_impl.hpp"  // to bind the engine to the tests' own models
#include "adhroll/table.hpp"
#include "cylinder_util.hpp"

using namespace adhroll;
using namespace adhroll::test;

TEST_CASE("the Gauss-Hermite rules integrate the normal moments exactly", "[cylinder][gaussian]") {
  for (int n : {10, 16}) {
    const detail::NormalRule& r = detail::normal_rule(n);
    REQUIRE(r.x.size() == static_cast<std::size_t>(n));
    // E[Z^(2k)] = (2k - 1)!!, exact for 2k < 2n; rounding of n terms of size up to (2k-1)!!: 1e-13 relative.
    double dfact = 1;
    for (int k = 0; 2 * k < 2 * n; ++k) {
      if (k > 0) dfact *= 2 * k - 1;
      double m = 0, odd = 0;
      for (int j = 0; j < n; ++j) {
        m += r.w[j] * std::pow(r.x[j], 2 * k);
        odd += r.w[j] * std::pow(r.x[j], 2 * k + 1);
      }
      INFO("n = " << n << ", E[Z^" << 2 * k << "]");
      CHECK(m == Approx(dfact).epsilon(1e-13));
      CHECK(std::fabs(odd) <= 1e-13 * dfact * 10);  // symmetric nodes: 0 up to rounding
    }
  }
}

TEST_CASE("Gaussian heights: seeded Monte Carlo agrees with the quadrature within 4 standard errors",
          "[cylinder][gaussian]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const double rho = 0.01;
  const long long N = 5000;
  const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, N});
  double worst = 0;
  for (double sigma : {1e-4, 2e-5}) {
    const GaussianHeights h{sigma};
    for (double c : {-1.5e-4, -5e-5, 0.0, 5e-4, 9.27e-4}) {
      INFO("sigma/R = " << sigma << ", c/R = " << c);
      const CylinderState e = cyl.state(c, h);
      const MonteCarlo mc =
          monte_carlo(table, rho, N, c, sigma, 4000, 0x5eed0000 + static_cast<std::uint64_t>(c * 1e7 + 1e4));
      const auto within = [&](double x, double mean, double se) {
        worst = std::max(worst, std::fabs(x - mean) / se);
        return std::fabs(x - mean) <= 4.0 * se;
      };
      CHECK(within(e.load_over_EstarR2, mc.P, mc.P_se));
      CHECK(within(e.real_area_over_R2, mc.S, mc.S_se));
      CHECK(within(e.N_r, mc.Nr, mc.Nr_se));
      CHECK(within(e.N_l, mc.Nl, mc.Nl_se));
      CHECK(e.load_over_EstarR2 == Approx(cyl.load_over_EstarR2(c, h)).epsilon(0));
      // The centre interacts with probability Phi((c - c^r)/sigma), the moment's N1/N: S_n counts it.
      const double centre = 0.5 * std::erfc(-(c - cyl.c_r_over_R()) / (sigma * std::sqrt(2.0)));
      CHECK(e.nominal_area_over_R2 == Approx(std::pow(2 * pi / N, 2) * (centre + e.N_r + e.N_l)).epsilon(1e-12));
      CHECK(cyl.moment_over_EstarR3(c, h) == Approx(N * centre * cyl.dw_over_EstarR3() / (2 * pi)).epsilon(1e-14));
      // The quadrature's error estimate is far below the Monte Carlo's resolution.
      CHECK(e.load_error_over_EstarR2 <= 1e-3 * mc.P_se);
    }
  }
  WARN("Gaussian heights against Monte Carlo (4000 samples): worst |difference| = " << worst << " standard errors");
}

TEST_CASE("Gaussian heights tend to single level as sigma -> 0", "[cylinder][gaussian]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  // Away from breakpoints the single-level P is smooth, and E[P(c + sigma Z)] - P(c) = sigma^2 P''(c)/2 + ...:
  // the difference falls 100 times per decade of sigma until rounding (1e-16 of sum |q_i|) is reached.
  for (double c : {2.5e-4, 9.1e-4}) {
    const CylinderState single = cyl.state(c);
    double prev = std::numeric_limits<double>::infinity();
    for (double sigma : {1e-7, 1e-8, 1e-9}) {
      INFO("c/R = " << c << ", sigma/R = " << sigma);
      const CylinderState g = cyl.state(c, GaussianHeights{sigma});
      const double d = std::fabs(g.load_over_EstarR2 - single.load_over_EstarR2);
      CHECK(d <= std::max(0.02 * prev, 1e-13 * std::fabs(single.load_over_EstarR2)));
      CHECK(d <= 1e-6 * std::fabs(single.load_over_EstarR2));
      prev = d;
      CHECK(g.N_r == Approx(static_cast<double>(single.N_r)).epsilon(1e-12));
      CHECK(g.N_l == Approx(static_cast<double>(single.N_l)).epsilon(1e-12));
      CHECK(g.real_area_over_R2 == Approx(single.real_area_over_R2).epsilon(1e-6));
      CHECK(g.nominal_area_over_R2 == Approx(single.nominal_area_over_R2).epsilon(1e-12));
    }
  }
  // Below c^r - 8 sigma nothing reaches its threshold.
  const CylinderState none = cyl.state(cyl.c_r_over_R() - 9e-6, GaussianHeights{1e-6});
  CHECK(none.load_over_EstarR2 == 0.0);
  CHECK(none.N_l == 0.0);
}

TEST_CASE("Gaussian roots of P(c) = P satisfy it, and no sign change of the expected load is missed",
          "[cylinder][gaussian]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  for (double sigma : {1e-4, 1e-5}) {
    const GaussianHeights h{sigma};
    // A scan of the expected load (smooth) at sigma/4 over [c^r - 8 sigma, 2e-3].
    const double c0 = cyl.c_r_over_R() - 8 * sigma, c1 = 2e-3;
    std::vector<double> cs, Ps;
    for (double c = c0; c <= c1; c += 0.25 * sigma) {
      cs.push_back(c);
      Ps.push_back(cyl.load_over_EstarR2(c, h));
    }
    for (double T : {1.25e-4, 2e-5, 0.0, -3e-6, -8e-6}) {
      INFO("sigma/R = " << sigma << ", target " << T);
      const LoadSolutions sol = cyl.solve_load(T, h);
      CHECK(sol.gaps.empty());
      CHECK(sol.zero_without_contact == (T == 0.0));
      int changes = 0;
      for (std::size_t j = 0; j + 1 < cs.size(); ++j) changes += (Ps[j] < T) != (Ps[j + 1] < T) && Ps[j] != 0.0;
      std::size_t inside = 0;
      for (double c : sol.c_over_R) {
        if (c > c0 && c < c1) ++inside;
        const CylinderState m = cyl.state(c, h);
        // TOMS 748 stops at 2e-15 of c; P's slope is at most ~1e2 of the load scale per unit c/R.
        CHECK(std::fabs(m.load_over_EstarR2 - T) <=
              1e-12 * std::max(std::fabs(T), 1e-4) + 2 * m.load_error_over_EstarR2);
      }
      CHECK(inside == static_cast<std::size_t>(changes));
    }
  }
}

TEST_CASE("Gaussian heights with the phase: the phase average smoothed, and its roots", "[cylinder][gaussian][phase]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  const double sigma = 5e-5;
  const GaussianHeights h{sigma};
  // Smoothing commutes with averaging: the phase average of the expected load equals the expectation of the
  // phase average. A 64-phase midpoint average of the expected load (smooth in phi once heights are random:
  // its error falls fast) against the smoothed continuum.
  for (double c : {0.0, 9e-4}) {
    double avg = 0;
    for (int j = 0; j < 64; ++j) avg += cyl.with_phase((j + 0.5) / 64).load_over_EstarR2(c, h) / 64;
    const CylinderState m = cyl.phase_average(c, h);
    INFO("c/R = " << c);
    CHECK(std::fabs(m.load_over_EstarR2 - avg) <= 1e-6 * std::fabs(avg));
  }
  const LoadSolutions sol = cyl.solve_load_phase_average(1.25e-4, h);
  REQUIRE(sol.c_over_R.size() == 1);
  CHECK(std::fabs(cyl.phase_average(sol.c_over_R[0], h).load_over_EstarR2 - 1.25e-4) <= 1e-12);
}

TEST_CASE("Gaussian calls reject bad sigma and c beyond the domain less 8 sigma", "[cylinder][gaussian]") {
  const ExactCylinder cyl(ExactAsperity(Material(0.01, 0.1)), Geometry{0.01, 5000});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double sg : {0.0, -1e-4, nan, std::numeric_limits<double>::infinity()}) {
    REQUIRE_THROWS_AS(cyl.state(0.0, GaussianHeights{sg}), Error);
    REQUIRE_THROWS_AS(cyl.solve_load(1e-4, GaussianHeights{sg}), Error);
  }
  const GaussianHeights h{1e-3};
  const double hi = cyl.max_c_over_R() - 8e-3;
  CHECK_NOTHROW(cyl.load_over_EstarR2(hi * (1 - 1e-12), h));
  REQUIRE_THROWS_AS(cyl.load_over_EstarR2(std::nextafter(hi, 1.0) + 1e-12, h), Error);
  REQUIRE_THROWS_AS(cyl.state(nan, h), Error);
  try {
    cyl.state(0.095, h);
    FAIL("no throw");
  } catch (const Error& err) {
    CHECK(err.kind() == ErrorKind::bad_argument);
    CHECK_THAT(err.what(), Catch::Contains("0.095") && Catch::Contains("8 sigma"));
  }
}

// ---------------------------------------------------------------------------------------------------

TEST_CASE("Gaussian heights on parabola asperities equal the truncated-normal moments in closed form",
          "[cylinder][gaussian]") {
  // For f(u) = k (u - c_m)^2 + q_min and u = x + sigma Z counted for Z >= beta = (L - x)/sigma:
  //   E[f 1] = k (d^2 P + 2 d sigma phi(beta) + sigma^2 (P + beta phi(beta))) + q_min P,  d = x - c_m,
  //   P = 1 - Phi(beta), and a^2 = u - c_l gives E[a^2 1] = (x - c_l) P + sigma phi(beta)
  // (E[Z 1] = phi(beta), E[Z^2 1] = P + beta phi(beta)). Both Gauss-Hermite (asperities far from their
  // threshold) and the Gauss-Kronrod panels (near it) are checked; rho units inside, R units outside.
  const ParabolaAsperity m;
  const double rho = 0.01;
  const long long N = 2000;
  const BasicCylinder<ParabolaAsperity> cyl(m, Geometry{rho, N});
  const double cr = m.cr, cl = m.cl;  // rho units
  for (double sigma_rho : {0.02, 0.2}) {
    const GaussianHeights h{sigma_rho * rho};
    for (double c_rho : {-0.3, 0.0, 0.2}) {
      double P = 0, S = 0, Nr = 0, Nl = 0, scale = 0;
      const auto add = [&](double x, double L, bool right, long long i) {
        const double beta = (L - x) / sigma_rho, pr = 0.5 * std::erfc(beta / std::sqrt(2.0));
        const double ph = std::exp(-0.5 * beta * beta) / std::sqrt(2 * pi), d = x - m.c_m;
        const double q =
            m.k * (d * d * pr + 2 * d * sigma_rho * ph + sigma_rho * sigma_rho * (pr + beta * ph)) + m.q_min * pr;
        P += q * rho * rho;
        scale += std::fabs(q) * rho * rho;
        S += pi * ((x - cl) * pr + sigma_rho * ph) * rho * rho;
        (right ? Nr : Nl) += (right && i == 0) ? 0.0 : pr;
      };
      for (long long i = 0; 4 * i <= N; ++i) {
        const double x = c_rho - s_of(i, N) / rho;
        if (x + 10 * sigma_rho < cl) break;
        add(x, cr, true, i);
        if (i > 0) add(x, std::max(cl, cr - s_of(i, N) / rho), false, i);
      }
      INFO("sigma/rho = " << sigma_rho << ", c/rho = " << c_rho);
      const CylinderState e = cyl.state(c_rho * rho, h);
      // Quadrature to ~1e-12 of the force scale (Gauss-Hermite is exact for this quadratic; the panels'
      // estimate bounds the rest), and the 8-sigma cut leaves 1e-15 of the mass.
      CHECK(std::fabs(e.load_over_EstarR2 - P) <= 1e-11 * scale + e.load_error_over_EstarR2);
      // The area has no error estimate of its own: the panels accept at 1e-9 of the L1 norm of (q, a^2)
      // together, up to 6 panels per asperity (measured: 4e-9 at the tail-dominated c/rho = -0.3).
      CHECK(e.real_area_over_R2 == Approx(S).epsilon(1e-8));
      CHECK(e.N_r == Approx(Nr).epsilon(1e-12).margin(1e-14));
      CHECK(e.N_l == Approx(Nl).epsilon(1e-12).margin(1e-14));
    }
  }
}

TEST_CASE("Gaussian heights: the exact model and the table agree to the table's accuracy", "[cylinder][gaussian]") {
  const double rho = 0.01;
  const BasicCylinder<TableAsperity> table(AsperityTable::embedded().asperity(0.01, 0.1), Geometry{rho, 5000});
  const ExactCylinder exact(ExactAsperity(Material(0.01, 0.1)), Geometry{rho, 5000});
  const GaussianHeights h{2e-5};
  for (double c : {-5e-5, 5e-4, 9.27e-4}) {
    INFO("c/R = " << c);
    const CylinderState a = table.state(c, h), b = exact.state(c, h);
    // Each table state is within 1e-7 of max(|q|, F) (the runtime's bound), so the expectation of the sum is
    // within 1e-7 (sum E|q_i| + n F); sum E|q_i| <= 2 max(|P|, ...) is bounded here by the single-level scale.
    const double F = Material(0.01, 0.1).scales().F_over_Estar_rho2 * rho * rho;
    const Direct d = direct_sum(exact.model(), rho, 5000, c);
    CHECK(std::fabs(a.load_over_EstarR2 - b.load_over_EstarR2) <= 1e-7 * (2 * d.abs_sum + (b.N_r + b.N_l + 1) * F));
    CHECK(a.N_r == Approx(b.N_r).epsilon(1e-12));
    CHECK(a.N_l == Approx(b.N_l).epsilon(1e-12));
  }
}
