// The rough cylinder's engine (adhroll/detail/cylinder_engine.hpp): its non-template parts, and its one
// instantiation for the table (TableAsperity) and the exact model (ExactAsperity), which the header
// declares extern.
#include "adhroll/detail/cylinder_impl.hpp"

#include <string>

#include "adhroll/asperity.hpp"
#include "adhroll/exact.hpp"

namespace adhroll {

void validate(const Geometry& g) {
  if (!(std::isfinite(g.rho_over_R) && g.rho_over_R > 0.0 && g.rho_over_R < 1.0))
    detail::fail(ErrorKind::bad_argument,
                 "rho/R = " + detail::format_double(g.rho_over_R) + " is outside the valid range (0, 1)");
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

const char* to_string(WarningKind k) noexcept {
  switch (k) {
    case WarningKind::spots_overlap: return "spots_overlap";
    case WarningKind::large_contact_radius: return "large_contact_radius";
    case WarningKind::long_adhesive_range: return "long_adhesive_range";
    case WarningKind::step_law_loss: return "step_law_loss";
  }
  return "?";
}

namespace detail {

void validate_phase(double phase) {
  if (!(std::isfinite(phase) && phase >= 0.0 && phase < 1.0))
    fail(ErrorKind::bad_argument, "lattice phase = " + format_double(phase) + " is outside the valid range [0, 1)");
}

namespace {

// Gauss-Hermite nodes and weights for the weight exp(-t^2) by Newton's method on the orthonormal Hermite
// recurrence (Golub & Welsch's rule computed the classical way; Press et al., "gauher"), mapped to the
// standard normal: x = sqrt 2 t, w = w_t/sqrt(pi).
NormalRule make_normal_rule(int n) {
  const double pim4 = 0.7511255444649425;  // pi^(-1/4)
  std::vector<double> t(static_cast<std::size_t>(n)), w(static_cast<std::size_t>(n));
  double z = 0;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    if (i == 0)
      z = std::sqrt(2.0 * n + 1) - 1.85575 * std::pow(2.0 * n + 1, -0.16667);
    else if (i == 1)
      z -= 1.14 * std::pow(static_cast<double>(n), 0.426) / z;
    else if (i == 2)
      z = 1.86 * z - 0.86 * t[0];
    else if (i == 3)
      z = 1.91 * z - 0.91 * t[1];
    else
      z = 2.0 * z - t[static_cast<std::size_t>(i - 2)];
    double pp = 0;
    for (int it = 0; it < 100; ++it) {
      double p1 = pim4, p2 = 0;
      for (int j = 1; j <= n; ++j) {
        const double p3 = p2;
        p2 = p1;
        p1 = z * std::sqrt(2.0 / j) * p2 - std::sqrt((j - 1.0) / j) * p3;
      }
      pp = std::sqrt(2.0 * n) * p2;
      const double dz = p1 / pp;
      z -= dz;
      if (std::fabs(dz) <= 1e-15 * std::fabs(z)) break;
    }
    t[static_cast<std::size_t>(i)] = z;
    t[static_cast<std::size_t>(n - 1 - i)] = -z;
    w[static_cast<std::size_t>(i)] = w[static_cast<std::size_t>(n - 1 - i)] = 2.0 / (pp * pp);
  }
  NormalRule r;
  for (int i = 0; i < n; ++i) {
    r.x.push_back(boost::math::double_constants::root_two * t[static_cast<std::size_t>(i)]);
    r.w.push_back(w[static_cast<std::size_t>(i)] / boost::math::double_constants::root_pi);
  }
  return r;
}

}  // namespace

const NormalRule& normal_rule(int n) {
  static const NormalRule r10 = make_normal_rule(10), r16 = make_normal_rule(16);
  if (n == 10) return r10;
  if (n == 16) return r16;
  fail(ErrorKind::internal, "normal_rule: no rule with " + std::to_string(n) + " nodes");
}

}  // namespace detail

template class BasicCylinder<ExactAsperity>;
template class BasicCylinder<TableAsperity>;
template class BasicCylinder<CustomAsperity>;
template class BasicCylinder<LJAsperity>;

}  // namespace adhroll
