// Tests of the exact Maugis-Dugdale model (issue: exact model). Tags [exact], [hard].
#include <catch2/catch.hpp>
#include <cmath>

#include "adhroll/exact.hpp"

using namespace adhroll;

TEST_CASE("regime switches found by the branch logic match physics.md's closed forms", "[exact]") {
  const double pi = 3.141592653589793;
  // toms748 to 52 bits on a smooth function: a few ulps of lambda ~ 1e-15 relative; allow 1e-13.
  CHECK(lambda_fold_switch() == Approx(2.0 * std::cbrt(9.0 * pi / (128.0 * (pi - 1.0)))).epsilon(1e-13));
  CHECK(lambda_landing_switch() == Approx(2.0 * std::cbrt(9.0 / 256.0)).epsilon(1e-13));
}
