// Validity warnings (docs/model.md §9): each appears and disappears where it should. Tags [cylinder][warnings].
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

TEST_CASE("validity warnings appear and disappear where they should", "[cylinder][warnings]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const auto kinds = [](const std::vector<Warning>& w) {
    std::vector<WarningKind> k;
    for (const Warning& x : w) k.push_back(x.kind);
    return k;
  };
  SECTION("Fig. 4 at the paper's load stretches the spot assumptions") {
    const ExactCylinder cyl(e, Geometry{0.01, 5000});
    const std::vector<Warning> w = cyl.warnings(9.27e-4);
    CHECK(kinds(w) == std::vector<WarningKind>{WarningKind::spots_overlap, WarningKind::large_contact_radius});
    const double a = e.approach(9.27e-4 / 0.01).a_over_rho * 0.01;
    CHECK(w[0].value == a);
    CHECK(w[0].limit == Approx(pi / 5000).epsilon(1e-15));
    CHECK(w[1].value == Approx(a / 0.01).epsilon(1e-15));
    CHECK(w[1].limit == 0.2);
    CHECK_THAT(w[0].message,
               Catch::Contains("half the pitch") && Catch::Contains("0.003557") && Catch::Contains("0.0006283"));
    CHECK_THAT(w[1].message, Catch::Contains("a/rho = 0.3557") && Catch::Contains("> 0.2"));
  }
  SECTION("a sparse lattice under a light load stretches nothing") {
    const ExactCylinder cyl(e, Geometry{0.01, 500});
    CHECK(cyl.warnings(1e-5).empty());
    CHECK(cyl.warnings(-1.0).empty());  // nothing interacts
    CHECK(cyl.warnings(1e-5, GaussianHeights{1e-6}).empty());
  }
  SECTION("the spot warnings switch on exactly where a crosses its limit") {
    const double rho = 0.01;
    const long long N = 500;
    const ExactCylinder cyl(e, Geometry{rho, N});
    // a(c) rises with c: bisect for a = l/2 and a = 0.2 rho on the model's own approach branch.
    const auto crossing = [&](double limit) {
      double lo = 0.0, hi = 0.09;
      for (int k = 0; k < 200; ++k) {
        const double m = 0.5 * (lo + hi);
        (e.approach(m / rho).a_over_rho * rho > limit ? hi : lo) = m;
      }
      return std::pair<double, double>(lo, hi);
    };
    for (auto [limit, kind] : {std::pair<double, WarningKind>{pi / N, WarningKind::spots_overlap},
                               {0.2 * rho, WarningKind::large_contact_radius}}) {
      const auto [lo, hi] = crossing(limit);
      const auto has = [&, kind = kind](double c) {
        const std::vector<WarningKind> k = kinds(cyl.warnings(c));
        return std::find(k.begin(), k.end(), kind) != k.end();
      };
      CHECK_FALSE(has(lo));
      CHECK(has(hi));
    }
  }
  SECTION("a long adhesive range is flagged at every c, and only then") {
    const ExactCylinder long_range(ExactAsperity(Material(1.0, 0.1)), Geometry{0.02, 500});  // |c^l| >= 0.02 R
    const std::vector<Warning> w = long_range.warnings(-1.0);
    REQUIRE(w.size() == 1);
    CHECK(w[0].kind == WarningKind::long_adhesive_range);
    CHECK(w[0].value == Approx(-long_range.c_l_over_R()).epsilon(1e-15));
    CHECK(std::string(to_string(w[0].kind)) == "long_adhesive_range");
    const ExactCylinder short_range(e, Geometry{0.02, 500});
    CHECK(short_range.warnings(-1.0).empty());
  }
  SECTION("with Gaussian heights the spot is the r.m.s. one at the bottom") {
    const ExactCylinder cyl(e, Geometry{0.01, 5000});
    // Below c^r single level has no spots; tall asperities reach contact with Gaussian heights.
    const double c = cyl.c_r_over_R() - 2e-4;
    CHECK(cyl.warnings(c).empty());
    CHECK_FALSE(cyl.warnings(c, GaussianHeights{1e-3}).empty());
  }
}
