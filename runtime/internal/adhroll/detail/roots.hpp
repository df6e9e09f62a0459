// adhroll's bracketed 1-D root finders. Both start from a sign-change bracket, never leave it, and refuse a
// bracket without one with adhroll::Error(internal):
//  * bracketed_newton: Newton's method kept inside the bracket, for functions with a cheap derivative (the
//    stable states, landing and fold of the exact curve, src/exact.cpp);
//  * bracketed_root: Boost's TOMS 748 (Alefeld, Potra & Shi), derivative-free, for everything else (the regime
//    switches and the fold and pull-off roots in src/exact.cpp, the cylinder's roots of P(c) = P).
// Boost.Math is header-only; this header is included by sources and by detail/cylinder_impl.hpp only.
#pragma once
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <utility>

#include "adhroll/detail/check.hpp"

namespace adhroll::detail {

/// Root of f on [lo, hi] where f(lo) and f(hi) have opposite signs (or one is 0).
/// fdf(x) returns {f(x), f'(x)}. Converges to the last few ulps of x. Falls back to (geometric, for wide
/// positive brackets) bisection when a Newton step leaves the bracket or stalls.
template <class FdF>
double bracketed_newton(FdF fdf, double lo, double hi, double flo, double fhi, double guess) {
  if (flo == 0.0) return lo;
  if (fhi == 0.0) return hi;
  if ((flo > 0.0) == (fhi > 0.0))
    fail(ErrorKind::internal,
         "bracketed_newton: no sign change on [" + format_double(lo) + ", " + format_double(hi) + "]");
  // Orient so that f(xneg) < 0 < f(xpos).
  double xneg = flo < 0.0 ? lo : hi;
  double xpos = flo < 0.0 ? hi : lo;
  double x = (guess > std::fmin(lo, hi) && guess < std::fmax(lo, hi)) ? guess : 0.5 * (lo + hi);
  double dx_old = std::fabs(hi - lo);
  for (int it = 0; it < 200; ++it) {
    auto [f, df] = fdf(x);
    if (f == 0.0) return x;
    if (f < 0.0)
      xneg = x;
    else
      xpos = x;
    const double a = std::fmin(xneg, xpos), b = std::fmax(xneg, xpos);
    double xn = x - f / df;
    const bool newton_ok = std::isfinite(xn) && xn > a && xn < b && std::fabs(xn - x) < 0.5 * dx_old;
    if (!newton_ok) xn = (a > 0.0 && b > 4.0 * a) ? std::sqrt(a * b) : 0.5 * (a + b);
    const double dx = std::fabs(xn - x);
    dx_old = newton_ok ? dx : std::fabs(b - a);
    x = xn;
    // A tiny Newton step means convergence; a tiny bisection step means the bracket has collapsed.
    if (dx <= 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(x)) return x;
  }
  return x;
}

/// TOMS 748's stopping rule |y - x| <= rel max(|x|, |y|) + abs.
struct RelAbsTolerance {
  double rel = 0, abs = 0;
  bool operator()(double x, double y) const noexcept {
    return std::fabs(y - x) <= rel * std::fmax(std::fabs(x), std::fabs(y)) + abs;
  }
};

/// Which point of TOMS 748's final bracket bracketed_root returns.
enum class RootPick {
  midpoint,          ///< (lo + hi)/2
  smaller_residual,  ///< the end with the smaller |g| (its last two evaluations are remembered: no extra call)
};

/// Root of g on [a < b], where ga = g(a) and gb = g(b) have opposite signs (or one is 0), by TOMS 748 until
/// tol(lo, hi) holds for the bracket [lo, hi] (at most 200 iterations). Boost's own errors become
/// adhroll::Error(internal).
template <class G, class Tol>
double bracketed_root(G&& g, double a, double b, double ga, double gb, Tol tol, RootPick pick) {
  if (ga == 0.0) return a;
  if (gb == 0.0) return b;
  if ((ga < 0.0) == (gb < 0.0))
    fail(ErrorKind::internal, "bracketed_root: no sign change on [" + format_double(a) + ", " + format_double(b) + "]");
  double x_last[2] = {a, b}, g_last[2] = {ga, gb};
  int k = 0;
  const auto gm = [&](double x) {
    const double v = g(x);
    x_last[k] = x;
    g_last[k] = v;
    k ^= 1;
    return v;
  };
  std::pair<double, double> r;
  try {
    std::uintmax_t iters = 200;
    r = boost::math::tools::toms748_solve(gm, a, b, ga, gb, tol, iters);
  } catch (const std::exception& e) {  // Boost's evaluation_error: keep the library's one error type
    fail(ErrorKind::internal, "bracketed_root on [" + format_double(a) + ", " + format_double(b) + "]: " + e.what());
  }
  if (pick == RootPick::midpoint) return 0.5 * (r.first + r.second);
  const auto value = [&](double x) {
    for (int j = 0; j < 2; ++j)
      if (x_last[j] == x) return g_last[j];
    return g(x);
  };
  return std::fabs(value(r.first)) <= std::fabs(value(r.second)) ? r.first : r.second;
}

}  // namespace adhroll::detail
