// Builds and verifies the lambda family and the user's grid of scalars from the exact model.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "adhroll/detail/family.hpp"
#include "spec.hpp"

namespace adhroll::gen {

/// The 2-D datasets over (gamma_bar, p0_bar), in rho units; row-major [i_gamma][i_p0].
struct GridScalars {
  std::vector<double> gamma_bar, p0_bar;
  std::vector<double> lambda, c_r, c_l, dw, pull_off, c_contact;
};

struct VerifyReport {
  double max_err_P = 0, max_err_A = 0;   ///< normalized: |dP|/max(|P|,1), |dA|/max(A,1), Maugis units, y >= 1e-10
  double worst_lambda = 0, worst_y = 0;  ///< where the larger of the two is
  double max_floor_excess = 0;           ///< below y = 1e-10: max of (error - the fold floor), see verify_family
  double max_start_ulps = 0;             ///< the piece start without binding (detail::curve_start) vs exact, in ulps
  long checks = 0;
};

/// One line for the log: the family's size and the spot checks' result.
std::string summary(const detail::CurveFamily& f, const VerifyReport& r);

using Progress = std::function<void(const std::string& stage, std::size_t done, std::size_t total)>;

/// lambda range covered by the grid's corners.
void lambda_range(const Spec& s, double& lambda_min, double& lambda_max);

detail::CurveFamily build_family(const Spec& s, int threads, const Progress& progress);
GridScalars build_grid(const Spec& s, int threads, const Progress& progress);

/// Checks every node's stored curve (finite, a contact radius that never shrinks with c) and spot-checks
/// bound materials against the exact model: lambda at every node, at the mid-point between
/// nodes in xi, and next to lambda_1; y at seeded random points of every octave. Each check binds the
/// material exactly as the runtime does (stencil, cells) and compares in Maugis units. Above y = 1e-10 the
/// error must not exceed `tolerance`; below it, `tolerance` plus the fold floor: how much the exact model
/// itself moves within 4 ulps of delta_s. Throws adhroll::Error naming lambda and y otherwise.
VerifyReport verify_family(const detail::CurveFamily& f, int threads, double tolerance, const Progress& progress);

/// Runs f(i) for i in [0, n) on `threads` threads; results must be written to per-i slots so that the
/// output does not depend on the thread count. Rethrows the first exception.
void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f);

}  // namespace adhroll::gen
