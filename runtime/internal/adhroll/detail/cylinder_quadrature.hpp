// Quadrature for the cylinder's expectations and phase averages (docs/model.md §8). Included by
// detail/cylinder_impl.hpp.
//
// Adaptive Gauss-Kronrod (Boost's 15-point rule): a panel is accepted when its rule and the sum of the rule on
// its two halves agree to its share of the tolerance, and the difference is added to the error estimate (a
// conservative one for the halves' sum, which is returned). The tolerance is relative to the integrand's L1
// norm, so that integrals that cancel (forces of both signs along the arc) do not subdivide forever. This
// difference, unlike K15 - G7, tracks the real error for the table model, whose cells are polynomials fitted one
// by one, so that the integrand is smooth only within a cell, where K15 - G7 can overestimate the error by
// orders of magnitude and subdivide needlessly.
#pragma once
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <complex>
#include <cstddef>
#include <type_traits>
#include <utility>

namespace adhroll::detail {

/// Gaussian heights are cut at |z| <= kGaussianCut standard deviations: 2 Phi(-8) = 1.2e-15 of the mass
/// is left out.
constexpr double kGaussianCut = 8.0;

/// Standard normal CDF, Phi(z) = erfc(-z/sqrt 2)/2 (accurate in both tails).
inline double normal_cdf(double z) noexcept {
  return 0.5 * std::erfc(-z * boost::math::double_constants::one_div_root_two);
}

/// Standard normal density.
inline double normal_pdf(double z) noexcept {
  return boost::math::double_constants::one_div_root_two_pi * std::exp(-0.5 * z * z);
}

/// The relative tolerance of every cylinder integral, against the L1 norm of its integrand: the order of the
/// default table's own error (max 9.8e-11 of the force scale, tables/README.md).
constexpr double kQuadratureTolerance = 1e-10;

/// K15 on [a, b]; L1 receives the rule's estimate of int |g|. g may return double or std::complex<double>
/// (two real integrands on the same nodes).
template <class G>
auto kronrod15(G& g, double a, double b, double* L1 = nullptr) {
  double e = 0;
  return boost::math::quadrature::gauss_kronrod<double, 15>::integrate(g, a, b, 0, 0.0, &e, L1);
}

/// Refines the panel [a, b] whose K15 is q until it and its halves agree to abs_tol (at most depth levels).
/// The error estimate of an accepted pair of halves is the larger of that difference and their K15 - G7
/// differences: the first tracks smooth integrands, the second bounds the table's piecewise ones, for which two
/// K15 sums can agree by chance and understate the error.
template <class G, class V>
V kronrod_refine(G& g, double a, double b, V q, double abs_tol, int depth, double& err) {
  using std::abs;
  const double m = 0.5 * (a + b);
  double el = 0, er = 0;
  const V ql = boost::math::quadrature::gauss_kronrod<double, 15>::integrate(g, a, m, 0, 0.0, &el, nullptr);
  const V qr = boost::math::quadrature::gauss_kronrod<double, 15>::integrate(g, m, b, 0, 0.0, &er, nullptr);
  const V q2 = ql + qr;
  const double d = abs(q2 - q);
  if (d <= abs_tol || depth == 0 || !(m > a && b > m)) {
    err += std::max(d, el + er);
    return q2;
  }
  return kronrod_refine(g, a, m, ql, 0.5 * abs_tol, depth - 1, err) +
         kronrod_refine(g, m, b, qr, 0.5 * abs_tol, depth - 1, err);
}

/// Bounds (which add their error estimate as a margin) need far less: 1e-6 of the L1 norm.
constexpr double kBoundTolerance = 1e-6;

/// int_a^b g to tol of int_a^b |g|; adds its error estimate to err.
template <class G>
auto integrate(G&& g, double a, double b, double& err, double tol = kQuadratureTolerance) {
  using V = decltype(g(a));
  if (!(b > a)) return V(0);
  double L1 = 0;
  const V q = kronrod15(g, a, b, &L1);
  return kronrod_refine(g, a, b, q, tol * L1, 20, err);
}

/// int_a^b g for a panel on which K15 is expected to be exact to rounding (a smooth integrand on a short
/// panel): K15 with Boost's |K15 - G7| as its (conservative) error estimate, refined as in integrate() only if
/// that exceeds tol of the L1 norm.
template <class G>
auto integrate_panel(G&& g, double a, double b, double& err, double tol) {
  using V = decltype(g(a));
  if (!(b > a)) return V(0);
  double e = 0, L1 = 0;
  const V q = boost::math::quadrature::gauss_kronrod<double, 15>::integrate(g, a, b, 0, 0.0, &e, &L1);
  if (e <= tol * L1) {
    err += e;
    return q;
  }
  return kronrod_refine(g, a, b, q, tol * L1, 20, err);
}

/// int_a^b g where g(x) ~ g(b) + k sqrt(b - x) at the upper end (a fold crossed there): with x = b - tau^2 the
/// integrand 2 tau g(b - tau^2) is smooth.
template <class G>
auto integrate_sqrt_at_upper(G&& g, double a, double b, double& err, double tol = kQuadratureTolerance) {
  using V = decltype(g(a));
  if (!(b > a)) return V(0);
  return integrate([&](double tau) { return 2.0 * tau * g(b - tau * tau); }, 0.0, std::sqrt(b - a), err, tol);
}

/// int_a^b g where g(x) ~ g(a) + k sqrt(x - a) at the lower end: x = a + tau^2.
template <class G>
auto integrate_sqrt_at_lower(G&& g, double a, double b, double& err, double tol = kQuadratureTolerance) {
  using V = decltype(g(a));
  if (!(b > a)) return V(0);
  return integrate([&](double tau) { return 2.0 * tau * g(a + tau * tau); }, 0.0, std::sqrt(b - a), err, tol);
}

}  // namespace adhroll::detail
