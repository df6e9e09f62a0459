// adhroll::ContactHistory and adhroll::step: per-contact hysteresis, the state a DEM code keeps per contact.
//
// The rule (docs/model.md §4). From "never touched" (all zero) an asperity carries nothing until c >= c^r
// (jump-in). It then follows the stable branch, which serves both directions, until c < c^l (jump-out);
// then it carries nothing until c >= c^r again. So only one bit of state is needed; the second double counts
// the completed attach-detach loops, each of which dissipated dw. Works along any path of c, not only full
// cycles. Units: rho units, like the asperity models.
#pragma once

#include "adhroll/exact.hpp"

namespace adhroll {

class TableAsperity;

/// Deprecated name of adhroll::Branch (adhroll/exact.hpp), kept for one version.
using Direction [[deprecated("use adhroll::Branch")]] = Branch;

/// What a DEM code stores per contact: two doubles, all zero meaning "never touched".
/// Plain data, so that it can live in a host code's per-contact or per-atom arrays.
struct ContactHistory {
  double attached = 0.0;     ///< 1 while attached (jumped in, not yet jumped out), else 0
  double detachments = 0.0;  ///< completed attach-detach loops (jump-outs) so far
};

/// Advances `h` to penetration c/rho and returns the state there: q = a = 0 (ContactKind::none) when detached.
/// Throws adhroll::Error, leaving `h` unchanged, if c is not finite or above the model's max_c_over_rho, or
/// if `h` does not hold 0 or 1 in `attached` and a finite, non-negative count in `detachments`.
AsperityState step(const TableAsperity& model, ContactHistory& h, double c_over_rho);
AsperityState step(const ExactAsperity& model, ContactHistory& h, double c_over_rho);

/// True when `h` is attached.
inline bool attached(const ContactHistory& h) noexcept { return h.attached != 0.0; }

}  // namespace adhroll
