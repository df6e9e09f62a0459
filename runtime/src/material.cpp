#include "adhroll/material.hpp"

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

bool ModelDomain::contains(double g, double p) noexcept {
  if (!(std::isfinite(g) && g > 0.0 && p >= p0_bar_min && p <= p0_bar_max)) return false;
  const double lambda = maugis_lambda(g, p);
  return lambda >= lambda_min && lambda <= lambda_max;
}

namespace detail {
std::string outside_the_model(double g, double p) {
  return std::string(" and ") + kExactCannotServe + ": gamma/(p0 rho) = " + format_double(g) +
         ", p0/E* = " + format_double(p) + " give lambda = " + format_double(maugis_lambda(g, p)) +
         ", and the model's range is lambda in [" + format_double(ModelDomain::lambda_min) + ", " +
         format_double(ModelDomain::lambda_max) + "], p0/E* in [" + format_double(ModelDomain::p0_bar_min) + ", " +
         format_double(ModelDomain::p0_bar_max) + "]";
}
}  // namespace detail

Material::Material(double g, double p) : gamma_bar_(g), p0_bar_(p) {
  using detail::format_double;
  using D = ModelDomain;
  detail::require_positive("gamma/(p0 rho)", g);
  if (!(p >= D::p0_bar_min && p <= D::p0_bar_max))
    detail::fail(ErrorKind::bad_argument, "p0/E* = " + format_double(p) +
                                              " is invalid: it must lie in the model's range [" +
                                              format_double(D::p0_bar_min) + ", " + format_double(D::p0_bar_max) + "]");
  const double lambda = maugis_lambda(g, p);
  if (!(lambda >= D::lambda_min && lambda <= D::lambda_max)) {
    // The gammabar range at this p0bar: gammabar = 9 p0bar^2/(2 pi lambda^3) (docs/model.md §2).
    const double g_lo = 9.0 * p * p / (2.0 * pi * D::lambda_max * D::lambda_max * D::lambda_max);
    const double g_hi = 9.0 * p * p / (2.0 * pi * D::lambda_min * D::lambda_min * D::lambda_min);
    detail::fail(ErrorKind::bad_argument, "gamma/(p0 rho) = " + format_double(g) + " at p0/E* = " + format_double(p) +
                                              " gives lambda = " + format_double(lambda) +
                                              ", outside the model's range [" + format_double(D::lambda_min) + ", " +
                                              format_double(D::lambda_max) + "] (gamma/(p0 rho) in [" +
                                              format_double(g_lo) + ", " + format_double(g_hi) + "] at this p0/E*)");
  }
  const double w = g * p;  // w/(E* rho), gamma = p0 h0 (GM2007 (1.3))
  const double K = 4.0 / 3.0;
  const double L = std::cbrt(pi * w / K);  // Maugis 1992: L = (pi w rho^2/K)^(1/3)
  scales_ = MaugisScales{lambda, L, L * L, pi * w};
}

}  // namespace adhroll
