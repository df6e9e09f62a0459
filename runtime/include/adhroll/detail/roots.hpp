// The one safeguarded root finder of adhroll: Newton's method kept inside a sign-change bracket,
// falling back to (geometric, for wide positive brackets) bisection when a step leaves the bracket or
// stalls. Used for every 1-D solve on the curve (stable states, landing, fold, pull-off).
#pragma once
#include <cmath>
#include <utility>

#include "adhroll/detail/check.hpp"

namespace adhroll::detail {

/// Root of f on [lo, hi] where f(lo) and f(hi) have opposite signs (or one is 0).
/// fdf(x) returns {f(x), f'(x)}. Converges to the last few ulps of x.
template <class FdF>
double bracketed_newton(FdF fdf, double lo, double hi, double flo, double fhi, double guess) {
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  if ((flo > 0.0) == (fhi > 0.0))
    fail(ErrorKind::internal, "bracketed_newton: no sign change on [" + format_double(lo) + ", " +
                                  format_double(hi) + "]");
  // Orient so that f(xneg) < 0 < f(xpos).
  double xneg = flo < 0.0 ? lo : hi;
  double xpos = flo < 0.0 ? hi : lo;
  double x = (guess > std::fmin(lo, hi) && guess < std::fmax(lo, hi)) ? guess : 0.5 * (lo + hi);
  double dx_old = std::fabs(hi - lo);
  for (int it = 0; it < 200; ++it) {
    auto [f, df] = fdf(x);
    if (f == 0.0) return x;
    if (f < 0.0) xneg = x; else xpos = x;
    const double a = std::fmin(xneg, xpos), b = std::fmax(xneg, xpos);
    double xn = x - f / df;
    const bool newton_ok = std::isfinite(xn) && xn > a && xn < b && std::fabs(xn - x) < 0.5 * dx_old;
    if (!newton_ok) xn = (a > 0.0 && b > 4.0 * a) ? std::sqrt(a * b) : 0.5 * (a + b);
    const double dx = std::fabs(xn - x);
    dx_old = newton_ok ? dx : std::fabs(b - a);
    x = xn;
    // A tiny Newton step means convergence; a tiny bisection step means the bracket has collapsed.
    if (dx <= 4.0 * 2.220446049250313e-16 * std::fabs(x)) return x;
  }
  return x;
}

}  // namespace adhroll::detail
