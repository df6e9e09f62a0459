// The rough cylinder (adhroll/cylinder.hpp): its non-template parts, and its one instantiation for the table
// (Asperity) and the exact model (ExactAsperity), which the header declares extern.
#include "adhroll/detail/cylinder_impl.hpp"

#include <string>

#include "adhroll/asperity.hpp"
#include "adhroll/exact.hpp"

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

template class BasicCylinder<ExactAsperity>;
template class BasicCylinder<Asperity>;

}  // namespace adhroll
