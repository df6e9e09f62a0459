// The rough sphere (docs/model.md §12): a rigid sphere of radius R whose surface carries Maugis-Dugdale
// asperities of tip radius rho at areal density eta, all at one level, touching an elastic half-space. The
// density is a continuum: every result is an expectation over the asperities' positions, not a lattice.
//
// Geometry. An asperity at (x, y) in the contact plane has penetration d = c - (x^2 + y^2)/(2R) (a paraboloid).
// Motions (docs/model.md §12 gives the rules and their 1-D reductions):
//  * rolling (along +x, steady): ahead (x > 0) an asperity carries nothing until d >= c^r, then the stable
//    branch; behind (x < 0) the stable branch while d >= c^l, provided its line's deepest point c - y^2/(2R)
//    reached c^r. M is the moment of the asperity forces about the contact centre that resists rolling (>= 0).
//  * approach: every asperity with d >= c^r is on the stable branch (a sphere pressed in from far away).
//  * withdrawal after pressing to c_max: on the stable branch iff c_max - r^2/(2R) >= c^r and d >= c^l.
//    M = 0 without rolling.
//
// Units (R units): c/R, P/(E* R^2), M/(E* R^3), S_r/R^2 (real contact area); N is the expected number of
// interacting asperities (a real); mu_r = M/(P R), empty where P <= 0. The density is ETA = eta R^2
// (asperities per R^2 of surface). Everything scales exactly with the geometry: the bound model's integrals
// are computed once per material in rho units (P/(E* R^2) = ETA (rho/R)^3 P(c/rho), and so on), so that
// with_geometry() costs nothing and a state costs a few lookups.
//
// How a state is evaluated is the core's Evaluation (adhroll/evaluation.hpp), as for the cylinder: single-level
// heights (the default), or Heights::gaussian with sigma/R > 0, independent Gaussian heights of that r.m.s.: an
// asperity raised by z behaves as at the sphere penetration c + z (it jumps in iff its own deepest penetration
// reaches c^r, and so on), heights cut at |z| <= 8 sigma. The Evaluation's other fields describe the cylinder's
// lattice (its phase, the phase average, the paper's N1 count) or its mixed model (sigma with single-level heights,
// for the moment alone); a continuum has neither, so validate_for_sphere() refuses them by name rather than
// ignoring them.
//
// P(c) is continuous in every motion (the continuum has no asperity entering with a finite force), so
// solve_load() never reports gaps: LoadSolutions::gaps stays empty. It is, for each motion, falling and then
// rising on the interacting range (docs/model.md §12 proves it), so its roots are at most two and found by
// bracketing on each side of the minimum: the set returned is complete.
//
// This header is the API only. The bound curves are built by the library's detail/sphere_impl.hpp (a template
// over the asperity model, instantiated for TableAsperity and ExactAsperity).
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/evaluation.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/model.hpp"

namespace adhroll {

/// The sphere's roughness geometry. Validated by validate(SphereGeometry) (and by every constructor).
struct SphereGeometry {
  double rho_over_R = 0;  ///< asperity tip radius over sphere radius, finite, in (0, 1)
  double density = 0;     ///< ETA = eta R^2: asperities per R^2 of surface, finite, > 0
};

/// Throws adhroll::Error (bad_argument) naming the value and the valid range unless 0 < rho/R < 1 and
/// 0 < ETA < inf.
void validate(const SphereGeometry& g);

/// validate(Evaluation), then what a continuum of asperities refuses (adhroll::Error, bad_argument, naming the
/// field and its value): a lattice phase other than 0, the phase average, the paper's N1, and sigma/R > 0 with
/// single-level heights (the cylinder's mixed model, a Gaussian moment alone). Heights::gaussian with
/// sigma/R > 0, or single-level heights with sigma/R = 0, pass.
void validate_for_sphere(const Evaluation& e);

/// The three motions (see the top).
enum class MotionKind { rolling, approach, withdrawal };
const char* to_string(MotionKind k) noexcept;
/// "rolling", "approach" or "withdrawal"; anything else is an adhroll::Error naming it and the three names.
MotionKind parse_motion(const std::string& name);

/// A motion and, for withdrawal only, the penetration the sphere was pressed to.
struct Motion {
  MotionKind kind = MotionKind::rolling;
  std::optional<double> c_max_over_R;  ///< withdrawal only (required there, refused elsewhere): c_max/R >= c/R

  static Motion rolling() noexcept { return Motion{}; }
  static Motion approach() noexcept { return Motion{MotionKind::approach, std::nullopt}; }
  static Motion withdrawal(double c_max_over_R) noexcept { return Motion{MotionKind::withdrawal, c_max_over_R}; }
};

/// Everything the sphere integrates at one penetration, in R units (expectations over positions, and over
/// heights when they are Gaussian).
struct SphereState {
  double c_over_R = 0;
  double load_over_EstarR2 = 0;    ///< P/(E* R^2), > 0 compressive
  double moment_over_EstarR3 = 0;  ///< M/(E* R^3) resisting rolling (0 unless rolling)
  double real_area_over_R2 = 0;    ///< S_r/R^2 = pi E[sum a_i^2]
  double N = 0;                    ///< expected number of interacting asperities
  std::optional<double> mu_r;      ///< M/(P R); empty where P <= 0
  /// Error estimate of the load (quadrature over the heights; 0 for single-level heights, whose integrals are
  /// bound once per material to about 1e-12 of their scale, docs/model.md §12).
  double load_error_over_EstarR2 = 0;
};

/// An assumption of the model that a scene stretches (docs/model.md §12).
enum class SphereWarningKind {
  spots_overlap,             ///< contact radius a > 1/(2 sqrt(eta)), half the mean spacing: spots interact
  large_contact_radius,      ///< a/rho > 0.2: Hertz's small-slope (paraboloid tip) assumption fails
  long_adhesive_range,       ///< |c^l|/R > 0.01: the adhesive range is not small against the sphere
  large_interaction_radius,  ///< r/R > 0.2: the interacting region is not small against the sphere
};
const char* to_string(SphereWarningKind k) noexcept;

struct SphereWarning {
  SphereWarningKind kind = SphereWarningKind::spots_overlap;
  double value = 0;     ///< a/R, a/rho, |c^l|/R or r/R
  double limit = 0;     ///< 1/(2 sqrt(ETA)), 0.2, 0.01 or 0.2
  std::string message;  ///< names the assumption and both numbers
};

/// The limits the warnings use (docs/model.md §12 gives the reasons).
struct SphereWarningLimits {
  /// a/rho above which the tip's paraboloid is off its sphere by more than 1 % at the contact edge.
  static constexpr double max_a_over_rho = 0.2;
  /// |c^l|/R above which tips hang on more than 1 % of R away from the surface.
  static constexpr double max_jump_out_over_R = 0.01;
  /// r/R (the outermost interacting asperity) above which the sphere's paraboloid d = c - r^2/(2R) is off its
  /// sphere by more than r^2/(4 R^2) = 1 % of its own depth there, and the asperity forces tilt by 11 degrees.
  static constexpr double max_interaction_radius_over_R = 0.2;
};

/// The reduced contact state a DEM code keeps per contact (docs/model.md §13): four doubles, all zero meaning
/// "never touched". Plain data, so that it can live in a host code's per-contact history arrays. Beyond the disc
/// d >= c^r, which is always attached, it stands for the asperities that hang on between c^l and c^r: those of
/// the discs d >= c^r of the past, carried back by rolling. Their levels (c - c^r at the time) are taken to vary
/// linearly from the present one at the centre to the anchor level K at the distance X behind it, and to stay K
/// from there to L, where the rolling began.
struct SphereContactHistory {
  double memory_over_R = 0;         ///< K/R: the anchor level (the disc there has radius sqrt(2 K R))
  double memory_offset_over_R = 0;  ///< X/R: the anchor's distance behind the centre
  double band_length_over_R = 0;    ///< L/R: the rolled distance since the memory began (L >= X)
  double c_over_R = 0;              ///< c/R at the last step
};

/// What one step of the reduced contact returns, in R units.
struct SphereContactStep {
  double load_over_EstarR2 = 0;        ///< P/(E* R^2) on the new state
  double moment_over_EstarR3 = 0;      ///< M/(E* R^3), resisting rolling in the direction rolled last
  double dissipated_over_EstarR3 = 0;  ///< energy lost by the asperities that jumped out during the step
};

namespace detail {
struct SphereCurves;
}

/// A rough sphere bound once to an asperity model (its stable branch integrated once, in rho units) and a
/// geometry. Immutable; copies share the bound curves; every query is const and thread-safe.
class RoughSphere {
 public:
  /// Binds a model (the table's or the exact one, adhroll/model.hpp): samples its stable branch once.
  RoughSphere(const AsperityModel& model, const SphereGeometry& geometry);
  /// Binds the table model: samples its stable branch once and integrates the crescent's nodes, so that a state
  /// afterwards costs a few lookups (bench: BM_SphereBind).
  RoughSphere(const TableAsperity& model, const SphereGeometry& geometry);
  /// Binds the exact model: a few ms more (each node is a root solve).
  RoughSphere(const ExactAsperity& model, const SphereGeometry& geometry);
  /// The same bound curves with another geometry (validated; nothing is recomputed).
  RoughSphere with_geometry(const SphereGeometry& geometry) const;

  const SphereGeometry& geometry() const noexcept { return geom_; }
  double c_r_over_R() const noexcept;       ///< jump-in c^r/R
  double c_l_over_R() const noexcept;       ///< jump-out c^l/R
  double max_c_over_R() const noexcept;     ///< largest supported c/R (the model's c <= max_c_over_rho rho)
  double dw_over_EstarR3() const noexcept;  ///< loss per asperity cycle, R units
  /// Bytes the bound curves hold (shared by the copies).
  std::size_t memory_bytes() const noexcept;

  /// The state at c/R in a motion (docs/model.md §12), at one level or over Gaussian heights (`e`, checked by
  /// validate_for_sphere(); with Gaussian heights c/R + 8 sigma/R, and c_max/R + 8 sigma/R, must not exceed
  /// max_c_over_R()). Throws adhroll::Error naming the value and the range if c is not finite or above
  /// max_c_over_R(), or the motion is not valid (validate(Motion) below).
  SphereState state(double c_over_R, const Motion& motion = Motion::rolling(), const Evaluation& e = {}) const;

  /// Every c with P(c) = target in the motion, ascending (at most two: see the top), with no gaps. A target of 0
  /// is also met by every c at or below the threshold where nothing interacts (zero_without_contact). Single-level
  /// roots are converged to about 4e-15 relative in c; asperity_evaluations counts the loads evaluated. The load
  /// over Gaussian heights is smooth and, like the single-level one, falling then rising. Throws adhroll::Error if
  /// the target is not finite, the motion is not valid or `e` is refused.
  LoadSolutions solve_load(double load_over_EstarR2, const Motion& motion = Motion::rolling(),
                           const Evaluation& e = {}) const;

  /// The assumptions stretched at c/R in the motion (empty when none is): the spot is the deepest asperity's, at
  /// penetration c (with Gaussian heights, its r.m.s. radius there); the interaction radius is that of the
  /// outermost interacting asperity.
  std::vector<SphereWarning> warnings(double c_over_R, const Motion& motion = Motion::rolling(),
                                      const Evaluation& e = {}) const;
  /// The warnings that hold at every c (a long adhesive range).
  std::vector<SphereWarning> scene_warnings() const;

  /// Throws adhroll::Error (bad_argument) naming the value and the valid range unless the motion's kind is one of
  /// the three, c_max/R is given exactly for withdrawal, finite, at most max_c_over_R() and not below c/R.
  void validate(const Motion& motion, double c_over_R) const;

  /// Advances a reduced contact state (docs/model.md §13) to penetration c/R after rolling a further distance
  /// rolled/R >= 0 (the magnitude of the rolling displacement in this step), and returns the load, the moment
  /// resisting rolling and the energy dissipated in the step. Throws adhroll::Error, leaving `h` unchanged, if
  /// c is not finite or above max_c_over_R(), rolled is not finite and >= 0, or `h` is not a valid state.
  SphereContactStep step(SphereContactHistory& h, double c_over_R, double rolled_over_R) const;
  /// The load and moment of a state at its own penetration (what its last step returned; dissipated = 0).
  SphereContactStep contact_load(const SphereContactHistory& h) const;

 private:
  RoughSphere(std::shared_ptr<const detail::SphereCurves> curves, const SphereGeometry& geometry);
  void check_c(double c_over_R) const;
  void check_heights(double c_over_R, const Motion& motion, double sigma_over_R) const;
  SphereState single_state(double c_over_R, const Motion& motion) const;
  SphereState gaussian_state(double c_over_R, const Motion& motion, double sigma_over_R) const;
  LoadSolutions single_solve(double load_over_EstarR2, const Motion& motion) const;
  LoadSolutions gaussian_solve(double load_over_EstarR2, const Motion& motion, double sigma_over_R) const;
  std::vector<SphereWarning> single_warnings(double c_over_R, const Motion& motion) const;
  std::vector<SphereWarning> gaussian_warnings(double c_over_R, const Motion& motion, double sigma_over_R) const;
  std::vector<SphereWarning> warnings_for(double a_over_rho, double radius_over_R) const;

  std::shared_ptr<const detail::SphereCurves> curves_;
  SphereGeometry geom_;
  double k_ = 0;        // rho/R
  double sqrt_k_ = 0;   // sqrt(rho/R)
  double scale_P_ = 0;  // ETA (rho/R)^3: P/(E* R^2) and S_r/R^2 from rho-unit integrals
  double scale_N_ = 0;  // ETA rho/R
  double scale_M_ = 0;  // ETA (rho/R)^(7/2)
  double c_max_ = 0;    // max_c_over_R()
};

}  // namespace adhroll
