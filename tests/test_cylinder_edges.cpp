// Edges of the cylinder's results that a shifted constant or a miscounted name would move without any other test
// noticing: the long-range warning's threshold |c^l|/R = 0.01 (docs/model.md §9), and the phase range's pieces,
// named by their number of interacting asperities, across the lattice phase 0 (docs/model.md §8). Tags [cylinder].
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/model.hpp"
#include "adhroll/table.hpp"

using namespace adhroll;

namespace {

bool has_long_range(const std::vector<Warning>& w) {
  return std::any_of(w.begin(), w.end(), [](const Warning& x) { return x.kind == WarningKind::long_adhesive_range; });
}

}  // namespace

TEST_CASE("the long-range warning switches on at |c^l|/R = 0.01: silent at 0.0099, raised at 0.0101",
          "[cylinder][warnings]") {
  // rho/R chosen so that |c^l|/R = |c^l/rho| rho/R is 0.0099 or 0.0101 (to a rounding), for a table and an exact
  // model; the threshold is the documented 0.01, so these two sit 1 % on either side of it.
  for (const ModelSource source : {ModelSource::table, ModelSource::exact}) {
    const AsperityModel m = AsperityModel::bind(source, 0.5, 0.1);
    for (const double ratio : {0.0099, 0.0101}) {
      const Cylinder cyl(m, Geometry{ratio / std::fabs(m.c_l()), 500});
      INFO(to_string(source) << ": |c^l|/R = " << std::fabs(cyl.c_l_over_R()));
      REQUIRE(std::fabs(std::fabs(cyl.c_l_over_R()) - ratio) <= 1e-15);
      const bool expected = ratio > 0.01;
      CHECK(has_long_range(cyl.scene_warnings()) == expected);
      CHECK(has_long_range(cyl.warnings(-1.0)) == expected);  // nothing interacts: the scene's warning alone
      CHECK(has_long_range(cyl.warnings(0.5 * cyl.c_r_over_R() + 0.01)) == expected);
    }
  }
}

TEST_CASE("a phase-range piece keeps its count across the lattice phase 0, so its extreme is found across it",
          "[cylinder][phase]") {
  // At phase 0 one asperity sits at the centre, in neither N_r nor N_l; at any other phase none does. A piece of
  // roots is named by the number of asperities interacting on it, centre included: the same number on both sides
  // of phase 0. Here (gammabar 0.5, p0bar 0.05 on rho/R = 0.05, N = 300) the lowest root at the grid's phase 0 lies
  // on a piece whose minimum is inside it at phase 0.9706 (-0.029): phase_range must follow the piece across 0 to
  // it. A name that left the centre out at phase 0 would cut the piece there, and the search would end short of
  // the minimum (at phase 0.984, 1.8e-7 R above it).
  const Cylinder cyl(AsperityModel::bind(ModelSource::table, 0.5, 0.05), Geometry{0.05, 300});
  const double P = 1.124e-4;
  const auto at = [&](double phase) {
    Evaluation e;
    e.phase = phase;
    return e;
  };
  // The count is continuous at fixed c across phase 0, once the centre is counted at phase 0.
  for (const double c : {0.012, 0.0175, 0.0176}) {
    const CylinderState s0 = cyl.state(c, at(0.0)), after = cyl.state(c, at(1e-9)),
                        before = cyl.state(c, at(std::nextafter(1.0, 0.0)));
    INFO("c/R = " << c);
    CHECK(s0.N_r + s0.N_l + 1.0 == after.N_r + after.N_l);
    CHECK(s0.N_r + s0.N_l + 1.0 == before.N_r + before.N_l);
  }
  // The lowest root over phases within a grid cell (1/32) of 0, on a dense scan: an upper bound of the true minimum.
  double scan = HUGE_VAL, at_zero = HUGE_VAL;
  for (int k = -400; k <= 400; ++k) {
    const double phase = k < 0 ? 1.0 + k / (32.0 * 400.0) : k / (32.0 * 400.0);
    for (const double c : cyl.solve_load(P, at(phase)).c_over_R) {
      scan = std::min(scan, c);
      if (k == 0) at_zero = std::min(at_zero, c);
    }
  }
  const PhaseRange r = cyl.phase_range(P);
  REQUIRE(r.reached);
  INFO("lowest root: " << at_zero << " at phase 0, " << scan << " on the scan, " << r.c_min_over_R
                       << " reported at phase " << r.phase_at_min);
  REQUIRE(scan < at_zero - 1e-7);  // the case has its minimum away from phase 0 (by 2.5e-7 R)
  // Brent's minimum on the piece lies at or below the scan's (1e-12 R: the roots' own tolerance), and is attained.
  CHECK(r.c_min_over_R <= scan + 1e-12);
  CHECK(r.phase_at_min > 0.9);
  const std::vector<double> roots = cyl.solve_load(P, at(r.phase_at_min)).c_over_R;
  CHECK(std::find(roots.begin(), roots.end(), r.c_min_over_R) != roots.end());
}
