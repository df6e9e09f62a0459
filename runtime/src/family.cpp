// Exact nodes of the tabulated contact piece (detail/family.hpp), shared by the generator and by the
// runtime's bind-time refinement.
#include "adhroll/detail/family.hpp"

#include <cmath>

#include "adhroll/detail/check.hpp"
#include "adhroll/exact.hpp"

namespace adhroll::detail {

PieceStart piece_start(const MaugisCurve& c) {
  constexpr double half_pi = 1.570796326794896619231321691639751442;
  if (c.fold_on_no_contact()) return {c.delta_onset(), half_pi};
  return {c.delta_l(), c.fold().param};
}

void exact_nodes(const MaugisCurve& c, double x_step, std::size_t j0, std::size_t j1, double* out) {
  const PieceStart ps = piece_start(c);
  double theta_prev = 0.0;
  MaugisPoint prev{};
  for (std::size_t j = j0; j < j1; ++j, out += kComponents) {
    const double x = x_step * static_cast<double>(j);
    MaugisPoint p;
    std::array<double, kComponents> nd;
    if (j == 0) {
      // At the piece start every component behaves like x^2 or higher (see above): derivatives 0.
      p = c.contact(ps.theta);
      nd = {p.P, 0.0, p.A, 0.0};
    } else {
      const double delta = ps.delta_s + std::pow(x, 6);
      p = j > j0 ? c.stable_below(delta, prev) : c.stable(delta);
      // d/dy = (d/dtheta)/(d delta/dtheta) on the contact branch, y = delta - delta_s.
      nd = make_node(x, p.P, p.dP / p.ddelta, p.A, p.dA / p.ddelta);
    }
    // The stable branch is monotone in c: its parameter s (falling theta) rises with every node.
    if (j > j0 && !(p.param < theta_prev))
      fail(ErrorKind::internal, "lambda = " + format_double(c.lambda()) + ", x = " + format_double(x) +
                                    ": the stable branch is not monotone in c");
    theta_prev = p.param;
    prev = p;
    for (std::size_t k = 0; k < kComponents; ++k) out[k] = nd[k];
  }
}

}  // namespace adhroll::detail
