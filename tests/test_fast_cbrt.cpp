// fast_cbrt (runtime/include/adhroll/detail/family.hpp), the cube root of the table's hot path: its
// documented bound, a relative error of at most 7e-15, from 1e-300 to 1e300. (Above ~9e307, 2w overflows
// and it returns NaN; the hot path's w = sqrt(delta - delta_s) is many decades smaller.)
// Tag [table][cbrt].
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "adhroll/detail/family.hpp"

using adhroll::detail::fast_cbrt;

namespace {

/// |fast_cbrt(w) - cbrt(w)| / cbrt(w), against the long-double cube root (64-bit mantissa: its own error,
/// ~5e-20, is far below the bound tested).
double rel_error(double w) {
  const long double ref = std::cbrt(static_cast<long double>(w));
  return static_cast<double>(std::fabs(static_cast<long double>(fast_cbrt(w)) - ref) / ref);
}

}  // namespace

TEST_CASE("fast_cbrt is within 7e-15 of the cube root from 1e-300 to 1e300", "[table][cbrt]") {
  // The first guess's error depends on the exponent (mod 3) and the mantissa: 10^6 points log-spaced over
  // 600 decades visit every exponent, and a dense mantissa sweep over [1, 8) covers one period of both.
  double worst = 0;
  for (int i = 0; i <= 1000000; ++i) worst = std::max(worst, rel_error(std::pow(10.0, -300.0 + 600.0 * i / 1e6)));
  for (int i = 0; i < 1000000; ++i) worst = std::max(worst, rel_error(1.0 + 7.0 * i / 1e6));
  INFO("max relative error " << worst);
  CHECK(worst <= 7e-15);
  CHECK(worst > 0.0);  // the sweep does reach the approximation's own error (it is not std::cbrt)
}

TEST_CASE("fast_cbrt hands tiny, zero and subnormal inputs to std::cbrt", "[table][cbrt]") {
  for (double w : {0.0, 1e-290, std::nextafter(1e-290, 0.0), 1e-300, std::numeric_limits<double>::denorm_min(),
                   std::numeric_limits<double>::min()})
    CHECK(fast_cbrt(w) == std::cbrt(w));
  CHECK(rel_error(std::nextafter(1e-290, 1.0)) <= 7e-15);  // the first input on the fast path
  CHECK(fast_cbrt(1.0) == Approx(1.0).epsilon(7e-15).margin(0));
  CHECK(fast_cbrt(27.0) == Approx(3.0).epsilon(7e-15).margin(0));
}
