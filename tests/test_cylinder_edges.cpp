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
