// adhroll::Cylinder: the rough cylinder (docs/model.md §6-§9; GM2007 sections 2-4): N identical asperities
// of tip radius rho around one cross-section of a rigid cylinder of radius R, rolling on an elastic
// half-space.
//
// Units. The cylinder works in R units: c/R, x/R, a/R, P/(E* R^2), S/R^2, M/(E* R^3), all per row (one
// pitch l of cylinder length). The asperity model works in rho units; the conversions are
//   c_i/rho = (c_i/R) / (rho/R),  q/(E* R^2) = (q/(E* rho^2)) (rho/R)^2,  a/R = (a/rho)(rho/R),
//   dw/(E* R^3) = (dw/(E* rho^3)) (rho/R)^3.
//
// Index order. Asperity i >= 0 is counted from the central one (i = 0, penetration c). Right (x > 0,
// approaching, q^r) and left (x < 0, leaving, q^l) neighbours both run i = 1, 2, ...; profile() lists them
// by increasing x: left i = N^l..1, centre, right i = 1..N^r. At a lattice phase phi > 0
// (Evaluation::phase) no asperity sits at the bottom: N^r counts every approaching one, Side::center does
// not occur and S_n = l^2 (N^r + N^l). Every asperity still passes the bottom at penetration c, so the
// moment does not depend on phi.
//
// Choices (docs/model.md §10 lists every one):
//  * c < c^r: no asperity ever jumped in during steady rolling, so nothing interacts: P = 0,
//    N^r = N^l = 0, S_r = S_n = 0 and the single-level moment is 0.
//  * Domain: c/R is finite and c/R <= max_c_over_R() = min(max_c_over_rho rho/R, 1 + c^l/R): the second
//    bound keeps the interacting arc within 90 degrees of the centre. Gaussian heights need
//    c/R + 8 sigma/R <= max_c_over_R().
//  * S_n counts every interacting asperity (a > 0 or not), as the paper's formula does.
//
// How each state is evaluated (heights, lattice phase, phase average) is one adhroll::Evaluation
// (adhroll/evaluation.hpp) that every call takes. The class holds the bound engine (a template over the
// asperity model, inside the library) and dispatches to it once per call. Immutable, cheap to copy,
// every call const and thread-safe; state, load and moment allocate nothing at phase 0.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "adhroll/evaluation.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/model.hpp"

namespace adhroll {

/// The cylinder's roughness geometry. Validated by validate(Geometry) (and by every cylinder constructor).
struct Geometry {
  double rho_over_R = 0;  ///< asperity tip radius over cylinder radius, finite, in (0, 1)
  long long N = 0;        ///< asperities around one cross-section, in [1, max_N]; pitch l/R = 2 pi/N
  static constexpr long long max_N = 10'000'000;
};

/// Throws adhroll::Error (bad_argument) naming the value and the valid range unless 0 < rho/R < 1
/// (finite) and 1 <= N <= Geometry::max_N.
void validate(const Geometry& g);

/// Where an asperity of the lattice sits: left (x < 0, leaving, q^l), at the bottom, or right (x > 0,
/// approaching, q^r).
enum class Side { left, center, right };
const char* to_string(Side s) noexcept;

/// Everything the cylinder sums at one central penetration, in R units. The counts are whole numbers for
/// single-level heights at one phase (Evaluation::single_level()), expectations or averages otherwise.
struct CylinderState {
  double c_over_R = 0;
  double load_over_EstarR2 = 0;        ///< P/(E* R^2), GM2007 (2.13)
  double N_r = 0, N_l = 0;             ///< GM2007 (2.11)-(2.12), corrected (at phase 0 N_r leaves out the centre)
  double real_area_over_R2 = 0;        ///< S_r/R^2 = pi (a0^2 + sum a_i^2)
  double nominal_area_over_R2 = 0;     ///< S_n/R^2 = (l/R)^2 (number of interacting asperities)
  double moment_over_EstarR3 = 0;      ///< M/(E* R^3), GM2007 (4.2)-(4.4)
  double load_error_over_EstarR2 = 0;  ///< estimated quadrature and tail-cut error of the load (0: exact sum)
};

/// Deprecated name of CylinderState (whose counts are now real numbers), kept for one version.
using MeanCylinderState [[deprecated("use adhroll::CylinderState")]] = CylinderState;

/// One interacting asperity of the profile.
struct ProfilePoint {
  long long index = 0;  ///< i >= 0 from the central asperity
  Side side = Side::center;
  double x_over_R = 0;        ///< +i l/R on the right (approaching), -i l/R on the left
  double c_over_R = 0;        ///< c_i/R, GM2007 (2.1)
  double q_over_EstarR2 = 0;  ///< force, > 0 compressive
  double a_over_R = 0;        ///< contact radius
  ContactKind kind = ContactKind::none;
};

/// How c/R moves over the lattice phase at a fixed load: how much a steadily rolling cylinder bobs.
struct PhaseRange {
  double load_over_EstarR2 = 0;               ///< the load
  bool reached = false;                       ///< some phase has a root; the rest is meaningful only then
  double c_min_over_R = 0, c_max_over_R = 0;  ///< the lowest and the highest root over all phases
  double phase_at_min = 0, phase_at_max = 0;  ///< where they occur
  long long solves = 0;                       ///< single-phase solve_load calls spent (a cost diagnostic)
};

/// An assumption of the model that a scene stretches (docs/model.md §9).
enum class WarningKind {
  spots_overlap,         ///< contact radius a > l/2: neighbouring spots overlap, the asperities interact
  large_contact_radius,  ///< a/rho > 0.2: Hertz's small-slope (paraboloid) assumption fails
  long_adhesive_range,   ///< |c^l|/R > 0.01: the adhesive range is not small against the cylinder
  step_law_loss,         ///< Maugis-Dugdale at lambda < 0.8: its loss is the step law's (Lennard-Jones has none)
};
const char* to_string(WarningKind k) noexcept;

/// One stretched assumption, with the value that stretches it and the limit it passes.
struct Warning {
  WarningKind kind = WarningKind::spots_overlap;
  double value = 0;     ///< a/R, a/rho, |c^l|/R or lambda
  double limit = 0;     ///< l/(2R), 0.2, 0.01 or 0.8
  std::string message;  ///< names the assumption and both numbers
};

/// The limits the warnings use (docs/model.md §9 gives the reasons).
struct WarningLimits {
  /// a/rho above which the paraboloid tip r^2/(2 rho) that Hertz (and Maugis) use is off the sphere's gap by
  /// more than a^2/(4 rho^2) = 1 % at the contact edge, where the surface slope reaches 0.2 (11 degrees).
  static constexpr double max_a_over_rho = 0.2;
  /// |c^l|/R above which tips hang on more than 1 % of R away from the surface.
  static constexpr double max_jump_out_over_R = 0.01;
  /// lambda below which the Maugis-Dugdale loss is the step law's own: the Lennard-Jones law with the same w and
  /// p0 has no loop below Tabor's mu = 0.697, lambda = 0.806 (docs/model.md §15).
  static constexpr double min_maugis_dugdale_lambda = 0.8;
};

/// A jump of P(c) over the target: P(c-) and P(c+) lie on opposite sides of it.
struct LoadGap {
  double c_over_R = 0;                 ///< where the jump happens (an asperity enters at c^r or c^l)
  double load_below_over_EstarR2 = 0;  ///< P just below c (the limit from the left)
  double load_above_over_EstarR2 = 0;  ///< P at c (P is continuous from the right)
};

/// Every solution of P(c) = target within the supported domain.
struct LoadSolutions {
  double load_over_EstarR2 = 0;  ///< the target
  std::vector<double> c_over_R;  ///< every root, ascending (empty: the target is never reached)
  std::vector<LoadGap> gaps;     ///< every jump over the target, ascending
  /// The target is 0: besides the roots above, every c < c^r (nothing interacts) also gives P = 0.
  bool zero_without_contact = false;
  long long asperity_evaluations = 0;  ///< model calls spent by the solve (a cost diagnostic)
};

class Cylinder {
 public:
  /// Validates the geometry and binds the engine to the model: tabulates the lattice and finds the
  /// stable branch's fold force, zero and minimum that the inverse's bounds use. Throws adhroll::Error
  /// naming the value for a bad geometry, or when the model's adhesive range is not small against R
  /// (c^l/R <= -1/2).
  Cylinder(const AsperityModel& model, const Geometry& geometry);

  const AsperityModel& model() const noexcept;
  const Geometry& geometry() const noexcept;
  double pitch_over_R() const noexcept;     ///< l/R = 2 pi/N
  double c_r_over_R() const noexcept;       ///< jump-in c^r/R
  double c_l_over_R() const noexcept;       ///< jump-out c^l/R
  double max_c_over_R() const noexcept;     ///< largest supported c/R (see the top)
  double dw_over_EstarR3() const noexcept;  ///< loss per asperity cycle, R units

  /// Load, counts, areas and moment at c/R. Throws adhroll::Error naming the value for a c/R outside the
  /// domain or a bad evaluation (validate(Evaluation)).
  CylinderState state(double c_over_R, const Evaluation& e = {}) const;
  /// The load alone (only the forces are summed).
  double load_over_EstarR2(double c_over_R, const Evaluation& e = {}) const;
  /// The moment alone: M = N1 dw/(2 pi), N1 = N for c >= c^r with sigma = 0, N1 = N Phi((c - c^r)/sigma)
  /// (or the paper's N Phi(c/sigma)) with sigma > 0 (GM2007 (4.2)-(4.4)). It does not depend on the phase.
  double moment_over_EstarR3(double c_over_R, const Evaluation& e = {}) const;
  /// Every c in the domain with P(c) = target and every jump of P over it: the set is complete (per-asperity
  /// bounds prove that no piece left out can meet the target; docs/model.md §6). The expected load under
  /// Gaussian heights is smooth (no gaps); the phase-averaged one jumps at c^r only.
  LoadSolutions solve_load(double load_over_EstarR2, const Evaluation& e = {}) const;
  /// Every interacting asperity by increasing x: single-level heights at one phase only.
  std::vector<ProfilePoint> profile(double c_over_R, const Evaluation& e = {}) const;
  /// The assumptions stretched at c/R (empty when none is): the spot is the largest one an asperity reaches
  /// at the bottom of its path; with Gaussian heights its r.m.s. radius there (docs/model.md §9).
  std::vector<Warning> warnings(double c_over_R, const Evaluation& e = {}) const;
  /// The warnings that hold at every c (the geometry's own: a long adhesive range).
  std::vector<Warning> scene_warnings() const;
  /// How much a cylinder rolling steadily under the load bobs: the lowest and the highest single-level root
  /// of P(c) = target over every lattice phase (docs/model.md §8). Throws adhroll::Error if the target is
  /// not finite.
  PhaseRange phase_range(double load_over_EstarR2) const;

  struct Engine;  ///< the bound engine (inside the library)
  const Engine& engine() const noexcept { return *engine_; }

 private:
  std::shared_ptr<const Engine> engine_;
};

}  // namespace adhroll
