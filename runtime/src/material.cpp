#include "adhroll/material.hpp"

#include <boost/math/constants/constants.hpp>
#include <cmath>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/check.hpp"

namespace adhroll {

namespace {
using boost::math::double_constants::pi;
}

double maugis_lambda(double g, double p) noexcept {
  // docs/model.md §2: lambda = 2 p0bar^(2/3) (9/(16 pi gammabar))^(1/3)
  return 2.0 * std::cbrt(p * p * 9.0 / (16.0 * pi * g));
}

Material::Material(double g, double p) : gamma_bar_(g), p0_bar_(p) {
  detail::require_positive("gamma/(p0 rho)", g);
  detail::require_positive("p0/E*", p);
  const double w = g * p;  // w/(E* rho), gamma = p0 h0 (GM2007 (1.3))
  const double K = 4.0 / 3.0;
  const double L = std::cbrt(pi * w / K);  // Maugis 1992: L = (pi w rho^2/K)^(1/3)
  scales_ = MaugisScales{maugis_lambda(g, p), L, L * L, pi * w};
  if (!(std::isfinite(scales_.lambda) && scales_.lambda > 0.0 && L > 0.0 && std::isfinite(L)))
    detail::fail(ErrorKind::bad_argument, "gamma/(p0 rho) = " + detail::format_double(g) +
                                              ", p0/E* = " + detail::format_double(p) +
                                              " give a Maugis lambda or length scale outside double range");
}

}  // namespace adhroll
