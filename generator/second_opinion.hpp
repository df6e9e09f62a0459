// A second opinion on the exact model from another library: the fold, the landing, the loss and the pull-off of a
// Maugis-Dugdale curve recomputed with GSL alone (its Brent root finder and minimiser, its QAGP quadrature), from
// the closed forms of docs/model.md §3 written here again in theta = arccos(a/b). It shares no solver, quadrature or
// rearranged formula with runtime/src/exact.cpp (Boost's TOMS 748 and Gauss-Kronrod, series near theta = 0, the
// loss integrated along theta): here the loss is integrated along delta, each state solved at its own delta.
// GSL is GPL-3: this lives in the generator and the tests, never in the runtime library.
#pragma once
#include "build.hpp"

namespace adhroll::gen {

/// The scalars of one curve in Maugis units (c/D, q/F, a/L, energy/(F D)).
struct SecondOpinion {
  double delta_l, P_fold, A_fold;  ///< the fold (jump-out)
  double P_landing, A_landing;     ///< where the jump-in at delta_r lands on the stable branch
  double dw;                       ///< -integral of P over the stable branch from delta_l to delta_r
  double pull_off;                 ///< min P over the curve
};

/// GSL's opinion of the curve at lambda (lambda in [1e-3, 1e3]: the model's range short of its far ends, where
/// the closed forms in theta lose digits that only series restore). Throws adhroll::Error(internal) if a GSL
/// solver fails.
SecondOpinion second_opinion(double lambda);

/// The largest relative differences between the grid's scalars and second_opinion at every grid point.
struct SecondOpinionReport {
  double c_l = 0, dw = 0, pull_off = 0;
  long checks = 0;
};

/// Compares the exact model's scalars at every grid point (c^l, dw, pull-off) with second_opinion and throws
/// adhroll::Error(internal) naming the point beyond 1e-11 relative for c^l and the pull-off (solutions of smooth
/// equations that both sides solve to a few ulps; 1e-11 leaves a thousand) and 1e-9 for dw (GSL's QAGP is asked for
/// 1e-11 over an integrand that has a square root at the fold).
SecondOpinionReport check_grid_second_opinion(const GridScalars& g, int threads);

}  // namespace adhroll::gen
