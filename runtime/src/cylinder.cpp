// Non-template parts of the rough cylinder (adhroll/cylinder.hpp).
#include "adhroll/cylinder.hpp"

#include <boost/math/tools/toms748_solve.hpp>
#include <cstdint>
#include <string>

namespace adhroll {

void validate(const Geometry& g) {
  if (!(std::isfinite(g.rho_over_R) && g.rho_over_R > 0.0 && g.rho_over_R < 1.0))
    detail::fail(ErrorKind::bad_argument, "rho/R = " + detail::format_double(g.rho_over_R) +
                                              " is outside the valid range (0, 1)");
  if (!(g.N >= 1 && g.N <= Geometry::max_N))
    detail::fail(ErrorKind::bad_argument, "N = " + std::to_string(g.N) + " is outside the valid range [1, " +
                                              std::to_string(Geometry::max_N) + "]");
}

const char* to_string(Side s) noexcept {
  switch (s) {
    case Side::left: return "left";
    case Side::center: return "center";
    case Side::right: return "right";
  }
  return "?";
}

namespace detail {

double solve_bracketed(const std::function<double(double)>& g, double a, double b, double ga, double gb,
                       double abs_tol) {
  if (ga == 0.0) return a;
  if (gb == 0.0) return b;
  if ((ga < 0.0) == (gb < 0.0))
    fail(ErrorKind::internal, "solve_bracketed: no sign change on [" + format_double(a) + ", " + format_double(b) + "]");
  const auto tol = [abs_tol](double x, double y) {
    return std::fabs(y - x) <= 2e-15 * std::fmax(std::fabs(x), std::fabs(y)) + abs_tol;
  };
  // Remember the last values so that picking the better end of the final bracket costs nothing.
  double x_last[2] = {a, b}, g_last[2] = {ga, gb};
  int k = 0;
  const auto gm = [&](double x) {
    const double v = g(x);
    x_last[k] = x;
    g_last[k] = v;
    k ^= 1;
    return v;
  };
  std::uintmax_t iters = 200;
  const auto r = boost::math::tools::toms748_solve(gm, a, b, ga, gb, tol, iters);
  const auto value = [&](double x) {
    for (int j = 0; j < 2; ++j)
      if (x_last[j] == x) return g_last[j];
    return g(x);
  };
  // The end with the smaller residual is the better root of the final bracket.
  return std::fabs(value(r.first)) <= std::fabs(value(r.second)) ? r.first : r.second;
}

}  // namespace detail
}  // namespace adhroll
