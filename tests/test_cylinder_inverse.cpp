// The inverse of the rough cylinder (docs/model.md §6): solve_load finds every root and every gap that a
// dense scan finds, on the exact model and the table, with Newton steps on the slopes or TOMS 748. Tags
// [cylinder], [hard].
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

TEST_CASE("solve_load finds every root and gap that a dense scan finds (N = 500, whole domain)", "[cylinder][hard]") {
  const double rho = 0.01;
  const long long N = 500;
  for (const double gamma : {0.01, 1.0, 1e-4}) {
    const ExactAsperity e(Material(gamma, 0.1));
    const ExactCylinder cyl(e, Geometry{rho, N});
    const double c_top = cyl.max_c_over_R();
    const Scan s = dense_scan(cyl, c_top, 64);
    const double force = std::fabs(e.pull_off()) * rho * rho;
    const Targets t = targets_from(s);
    CHECK(t.dips >= 1);  // the two-roots-in-one-piece case is exercised
    for (double T : t.t) check_against_scan(cyl, s, T, force, std::numeric_limits<double>::infinity());
    // Targets above every P in the domain: nothing, cleanly.
    const LoadSolutions none = cyl.solve_load(2.0 * cyl.load_over_EstarR2(c_top));
    CHECK(none.c_over_R.empty());
    CHECK(none.gaps.empty());
  }
}

TEST_CASE("solve_load at Fig. 4's geometry against a dense scan, positive and negative targets", "[cylinder][hard]") {
  const double rho = 0.01;
  const long long N = 5000;
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder cyl(e, Geometry{rho, N});
  // The scan covers c/R <= 3e-3 (P there is ~10x the paper's load); targets stay well below P(3e-3).
  const double c_top = 3e-3;
  const Scan s = dense_scan(cyl, c_top, 48);
  const double force = std::fabs(e.pull_off()) * rho * rho;
  const Targets tg = targets_from(s);
  CHECK(tg.dips >= 1);  // the two-roots-in-one-piece case is exercised
  std::vector<double> targets = tg.t;
  targets.erase(std::remove_if(targets.begin(), targets.end(), [&](double t) { return t > 0.5 * s.P.back().back(); }),
                targets.end());
  for (double t : {1.25e-4, 5e-5, -1e-6, -1e-5}) targets.push_back(t);
  for (double T : targets) check_against_scan(cyl, s, T, force, c_top);
  // The paper's load is reached at one c, with a handful of sums (tens of P evaluations, not thousands).
  const LoadSolutions sol = cyl.solve_load(1.25e-4);
  const Counts n = cyl.counts(sol.c_over_R.at(0));
  CHECK(sol.asperity_evaluations < 40 * (1 + n.N_r + n.N_l));
}

TEST_CASE("the same code serves the table model: loads, and every root against a dense scan",
          "[cylinder][table][hard]") {
  const double rho = 0.01;
  const long long N = 5000;
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const ExactAsperity e(Material(0.01, 0.1));
  const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, N});
  const ExactCylinder ref(e, Geometry{rho, N});
  for (double c : {-5e-5, 1e-4, 9.27e-4, 3e-3, 0.05}) {
    const Direct d = direct_sum(e, rho, N, c);
    INFO("c/R = " << c);
    CHECK(cyl.counts(c).N_r == ref.counts(c).N_r);
    CHECK(cyl.counts(c).N_l == ref.counts(c).N_l);
    // Each table state is within 1e-7 of max(|q_i|, F) (the runtime's bound; measured 5e-8), so the sum is
    // within 1e-7 (sum |q_i| + n F), n the interacting asperities: the required "1e-7 normalized".
    const Counts k = ref.counts(c);
    const double F_R = std::fabs(Material(0.01, 0.1).scales().F_over_Estar_rho2) * rho * rho;
    const double n = c >= ref.c_r_over_R() ? static_cast<double>(1 + k.N_r + k.N_l) : 0.0;
    CHECK(std::fabs(cyl.load_over_EstarR2(c) - ref.load_over_EstarR2(c)) <= 1e-7 * (d.abs_sum + n * F_R));
  }
  const double c_top = 3e-3;
  const Scan s = dense_scan(cyl, c_top, 48);
  const double force = std::fabs(e.pull_off()) * rho * rho;
  for (double T : {1.25e-4, 5e-5, 0.0, -1e-6, -1e-5, -1.3e-5}) check_against_scan(cyl, s, T, force, c_top);
  const LoadSolutions a = cyl.solve_load(1.25e-4), b = ref.solve_load(1.25e-4);
  REQUIRE(a.c_over_R.size() == 1);
  REQUIRE(b.c_over_R.size() == 1);
  // dc = dP / P'(c) with dP ~ 1e-7 relative of the sum: ~1e-7 relative in c.
  CHECK(a.c_over_R[0] == Approx(b.c_over_R[0]).epsilon(1e-6));
}

TEST_CASE("Newton steps on the table's slopes find TOMS 748's roots", "[cylinder][table]") {
  const double rho = 0.01;
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const Geometry g{rho, 5000};
  const BasicCylinder<TableAsperity> newton(table, g);
  const BasicCylinder<TableWithoutSlope> toms(TableWithoutSlope{table}, g);
  int roots = 0;
  for (double T : {1.25e-4, 8e-5, 2e-4, 1e-5, 1e-7, -1e-6, -1e-5, -2e-5}) {
    const LoadSolutions a = newton.solve_load(T), b = toms.solve_load(T);
    INFO("P = " << T);
    REQUIRE(a.c_over_R.size() == b.c_over_R.size());
    CHECK(a.gaps.size() == b.gaps.size());
    // Both stop within 2e-15 |c| + 1e-16 rho of the root of the same sums (TOMS 748 by its bracket, Newton by
    // its last step, the error after which is far smaller): twice that apart at most.
    for (std::size_t i = 0; i < a.c_over_R.size(); ++i, ++roots)
      CHECK(std::fabs(a.c_over_R[i] - b.c_over_R[i]) <= 2.0 * (2e-15 * std::fabs(b.c_over_R[i]) + 1e-16 * rho));
  }
  CHECK(roots >= 8);
  // At the paper's load Newton needs fewer sums (a cost diagnostic: two or three per root against five).
  CHECK(newton.solve_load(1.25e-4).asperity_evaluations < toms.solve_load(1.25e-4).asperity_evaluations);
}
