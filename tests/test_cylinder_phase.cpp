// The lattice phase (docs/model.md §8): states at any phase against direct sums, the phase average as a
// continuum integral, its roots, and the bobbing range. Tags [cylinder][phase].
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

TEST_CASE("at any lattice phase the state equals a direct sum over the shifted lattice", "[cylinder][phase]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const double rho = 0.01;
  const long long N = 5000;
  const ExactCylinder base(e, Geometry{rho, N});
  for (double phi : {0.0, 0.25, 0.5, 0.9, 0.999}) {
    const ExactCylinder cyl = base.with_phase(phi);
    CHECK(cyl.phase() == phi);
    for (double c : {base.c_r_over_R(), -5e-5, 0.0, 3e-4, 9.27e-4, 2e-3}) {
      INFO("phase " << phi << " c/R = " << c);
      const Direct d = direct_sum_at_phase(e, rho, N, phi, c);
      const CylinderState st = cyl.state(c);
      // The same terms in another order: rounding grows with sum |q_i| (as at phase 0).
      CHECK(std::fabs(st.load_over_EstarR2 - d.P) <= 1e-13 * d.abs_sum);
      CHECK(st.N_r == d.nr);
      CHECK(st.N_l == d.nl);
      CHECK(cyl.counts(c).N_r == d.nr);
      CHECK(st.real_area_over_R2 == Approx(d.area).epsilon(1e-13).margin(1e-300));
      // Every interacting asperity once: at phase 0 the centre plus both sides.
      const double n = static_cast<double>(d.nr + d.nl + (phi == 0.0 ? 1 : 0));
      CHECK(st.nominal_area_over_R2 == Approx(std::pow(2 * pi / N, 2) * n).epsilon(1e-15));
      const std::vector<ProfilePoint> p = cyl.profile(c);
      REQUIRE(p.size() == static_cast<std::size_t>(n));
      for (std::size_t k = 1; k < p.size(); ++k) CHECK(p[k].x_over_R > p[k - 1].x_over_R);
      for (const ProfilePoint& a : p) {
        // x = +(i + phi) l on the approach side, -(i - phi) l on the leaving side; a centre only at phase 0.
        const double t = a.side == Side::left ? -(a.index - phi) : a.index + phi;
        CHECK(a.x_over_R == Approx(t * 2 * pi / N).epsilon(1e-15).margin(1e-300));
        CHECK((a.side == Side::center) == (phi == 0.0 && a.index == 0));
      }
    }
  }
  // Phase 0 through with_phase is the constructor's lattice, bit for bit; just below phase 1 the lattice
  // is nearly the phase-0 one with the centre on the leaving side, where q^l = q^r above c^r: P is continuous.
  const ExactCylinder zero = base.with_phase(0.0), near_one = base.with_phase(1.0 - 1e-9);
  for (double c : {0.0, 9.27e-4}) {
    CHECK(zero.load_over_EstarR2(c) == base.load_over_EstarR2(c));
    // Moving every asperity by 1e-9 pitch changes each c_i by < 2 (1e-9 pi/N) sqrt(2 (c - c_i)): far below
    // 1e-9 of the force scale.
    const Direct d = direct_sum(e, rho, N, c);
    CHECK(std::fabs(near_one.load_over_EstarR2(c) - base.load_over_EstarR2(c)) <= 1e-9 * d.abs_sum);
  }
  // The moment does not depend on the phase (every asperity passes the bottom at penetration c).
  CHECK(base.with_phase(0.3).moment_over_EstarR3(9e-4) == base.moment_over_EstarR3(9e-4));
  for (double bad : {-0.1, 1.0, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    REQUIRE_THROWS_AS(base.with_phase(bad), Error);
    REQUIRE_THROWS_AS(ExactCylinder(e, Geometry{rho, N}, bad), Error);
  }
}

TEST_CASE("solve_load at a lattice phase finds every root and gap that a dense scan finds", "[cylinder][phase][hard]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const ExactAsperity e(Material(0.01, 0.1));
  const double rho = 0.01, c_top = 3e-3;
  const double force = std::fabs(e.pull_off()) * rho * rho;
  for (double phi : {0.3, 0.75}) {
    const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, 5000}, phi);
    const Scan s = dense_scan(cyl, c_top, 48);
    const Targets tg = targets_from(s);
    std::vector<double> targets = tg.t;
    targets.erase(std::remove_if(targets.begin(), targets.end(), [&](double t) { return t > 0.5 * s.P.back().back(); }),
                  targets.end());
    for (double t : {1.25e-4, -1e-6, -1e-5}) targets.push_back(t);
    for (double T : targets) check_against_scan(cyl, s, T, force, c_top);
  }
}

TEST_CASE("the phase average is the continuum integral: a dense phase scan agrees with it", "[cylinder][phase]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const double rho = 0.01;
  const long long N = 5000;
  const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, N});
  const int M = 4096;  // midpoint rule over phi
  // P(c, phi) is smooth in phi except where an asperity enters: once per side per period, by the threshold
  // force (landing or fold). The midpoint rule's error at a jump J is at most |J|/(2M), plus O(1/M^2) for the
  // smooth rest: the tolerance is twice the jumps' share. The counts jump by 1 there: 2/M.
  const double jumps =
      (std::fabs(table.landing().q_over_Estar_rho2) + std::fabs(table.withdrawal(table.c_l()).q_over_Estar_rho2)) *
      rho * rho;
  const double jumps_a =
      (std::pow(table.landing().a_over_rho, 2) + std::pow(table.withdrawal(table.c_l()).a_over_rho, 2)) * pi * rho *
      rho;
  for (double c : {cyl.c_r_over_R() * (1 - 1e-9), -5e-5, 0.0, 5e-4, 9.27e-4, 2e-3}) {
    INFO("c/R = " << c);
    double P = 0, S = 0, Nr = 0, Nl = 0;
    for (int j = 0; j < M; ++j) {
      const CylinderState st = cyl.with_phase((j + 0.5) / M).state(c);
      P += st.load_over_EstarR2 / M;
      S += st.real_area_over_R2 / M;
      Nr += static_cast<double>(st.N_r) / M;
      Nl += static_cast<double>(st.N_l) / M;
    }
    const CylinderState avg = cyl.phase_average(c);
    CHECK(std::fabs(avg.load_over_EstarR2 - P) <= jumps / M + avg.load_error_over_EstarR2);
    CHECK(std::fabs(avg.real_area_over_R2 - S) <= jumps_a / M + 1e-9 * S);
    CHECK(std::fabs(avg.N_r - Nr) <= 2.0 / M);
    CHECK(std::fabs(avg.N_l - Nl) <= 2.0 / M);
    CHECK(avg.nominal_area_over_R2 == Approx(std::pow(2 * pi / N, 2) * (avg.N_r + avg.N_l)).epsilon(1e-15));
    // The quadrature's own error estimate is far below the scan's resolution.
    CHECK(avg.load_error_over_EstarR2 <= 1e-9 * std::max(std::fabs(P), jumps));
  }
  // Below c^r nothing interacts at any phase.
  const CylinderState none = cyl.phase_average(std::nextafter(cyl.c_r_over_R(), -1.0));
  CHECK(none.load_over_EstarR2 == 0.0);
  CHECK(none.N_r == 0.0);
  CHECK(none.N_l == 0.0);
}

TEST_CASE("roots of the phase-averaged load, and the bobbing range over the phase", "[cylinder][phase]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  // A scan of the averaged P(c) on [c^r, 3e-3] (it is continuous above c^r): every sign change holds a root.
  std::vector<double> cs, Ps;
  const double c0 = cyl.c_r_over_R(), c1 = 3e-3;
  for (int j = 0; j <= 600; ++j) {
    const double t = j / 600.0, c = c0 + (c1 - c0) * t * t;
    cs.push_back(c);
    Ps.push_back(cyl.phase_average(c).load_over_EstarR2);
  }
  for (double T : {1.25e-4, 5e-5, 0.0, -5e-6, -1e-5, -2e-5}) {
    INFO("target " << T);
    const LoadSolutions sol = cyl.solve_load_phase_average(T);
    int changes = 0;
    for (std::size_t j = 0; j + 1 < cs.size(); ++j) changes += (Ps[j] < T) != (Ps[j + 1] < T);
    std::size_t below = 0;
    for (double c : sol.c_over_R) {
      if (c < c1) ++below;
      const CylinderState m = cyl.phase_average(c);
      // Roots are converged to ~1e-15 relative in c; P's slope times that, plus the integrals' error.
      CHECK(std::fabs(m.load_over_EstarR2 - T) <= 1e-12 * std::max(std::fabs(T), 1e-4) + 2 * m.load_error_over_EstarR2);
    }
    CHECK(below == static_cast<std::size_t>(changes));
    // The jump at c^r from 0 to the hanging leaving side is the only gap.
    const double at_cr = cyl.phase_average(c0).load_over_EstarR2;
    const bool over = (0.0 < T && T < at_cr) || (at_cr < T && T < 0.0);
    CHECK(sol.gaps.size() == (over ? 1u : 0u));
  }
  // Bobbing: at the paper's load every phase has its roots within [c_min, c_max], and both ends are roots.
  const PhaseRange r = cyl.phase_range(1.25e-4);
  REQUIRE(r.reached);
  CHECK(r.c_min_over_R < r.c_max_over_R);
  for (int j = 0; j < 40; ++j) {
    const LoadSolutions s = cyl.with_phase((j + 0.37) / 40).solve_load(1.25e-4);
    for (double c : s.c_over_R) {
      CHECK(c >= r.c_min_over_R);
      CHECK(c <= r.c_max_over_R);
    }
  }
  const auto has = [&](double phi, double c) {
    for (double x : cyl.with_phase(phi).solve_load(1.25e-4).c_over_R)
      if (x == c) return true;
    return false;
  };
  CHECK(has(r.phase_at_min, r.c_min_over_R));
  CHECK(has(r.phase_at_max, r.c_max_over_R));
  // An unreachable load is reached at no phase.
  CHECK_FALSE(cyl.phase_range(10.0).reached);
}

TEST_CASE("the bobbing range is the infimum and the supremum of the roots over every phase", "[cylinder][phase]") {
  // Fig. 4's asperity on two lattices. At Fig. 4's load the highest root's piece ends (an asperity leaves it
  // at its threshold) between grid phases: the supremum is that end, not a grid phase. On N = 1000 the
  // extremes sit at grid phases 0 and 31/32, so the pieces are followed across the wrap from 1 to 0.
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  struct Scene {
    long long N;
    double P;
  };
  for (const Scene sc : {Scene{5000, 1.25e-4}, Scene{5000, -1e-6}, Scene{1000, 1.25e-4}, Scene{1000, 1e-6}}) {
    INFO("N = " << sc.N << ", P/(E* R^2) = " << sc.P);
    const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, sc.N});
    const PhaseRange r = cyl.phase_range(sc.P);
    REQUIRE(r.reached);
    CHECK(r.load_over_EstarR2 == sc.P);
    // The cost stays within the stated budget: 32 grid phases, two bisections and a Brent search per extreme.
    CHECK(r.solves <= 32 + 2 * (2 * 64 + 60));
    // Both are roots at the phase reported (the search keeps only roots it has solved for).
    const auto has = [&](double phi, double c) {
      const std::vector<double> roots = cyl.with_phase(phi).solve_load(sc.P).c_over_R;
      return std::find(roots.begin(), roots.end(), c) != roots.end();
    };
    CHECK(has(r.phase_at_min, r.c_min_over_R));
    CHECK(has(r.phase_at_max, r.c_max_over_R));
    // No root at any phase lies outside the range: a dense scan of 4000 phases and a fine one (steps of
    // 1e-9) within 2e-7 of each reported phase, where a piece's end is. solve_load converges each root to
    // about 2e-15 relative, so the same root solved at another phase may land that far on either side: the
    // tolerance is twice that.
    const double tol_min = 4e-15 * std::fabs(r.c_min_over_R), tol_max = 4e-15 * std::fabs(r.c_max_over_R);
    const auto roots_at = [&](double phi) { return cyl.with_phase(phi - std::floor(phi)).solve_load(sc.P).c_over_R; };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const auto scan = [&](double phi) {
      for (double c : roots_at(phi)) lo = std::min(lo, c), hi = std::max(hi, c);
    };
    for (int j = 0; j < 4000; ++j) scan((j + 0.5) / 4000);
    for (int j = -200; j <= 200; ++j) {
      scan(r.phase_at_min + j * 1e-9);
      scan(r.phase_at_max + j * 1e-9);
    }
    CHECK(lo >= r.c_min_over_R - tol_min);
    CHECK(hi <= r.c_max_over_R + tol_max);
    // Roots at the phases 1e-9 on either side approach both ends (one side may be off the piece): near the
    // reported phases the roots move by less than 1e-5 R per unit phase (measured: up to 3e-6), so by less
    // than 1e-14 R, plus the solver's tolerance.
    const auto nearest = [&](double phi, double c) {
      double d = std::numeric_limits<double>::infinity();
      for (double x : roots_at(phi - 1e-9)) d = std::min(d, std::fabs(x - c));
      for (double x : roots_at(phi + 1e-9)) d = std::min(d, std::fabs(x - c));
      return d;
    };
    CHECK(nearest(r.phase_at_min, r.c_min_over_R) <= 1e-14 + tol_min);
    CHECK(nearest(r.phase_at_max, r.c_max_over_R) <= 1e-14 + tol_max);
  }
}

// ---------------------------------------------------------------------------------------------------
