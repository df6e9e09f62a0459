// The exact Maugis-Dugdale asperity model (docs/model.md §3-§4; GM2007 (2.8)-(2.10), corrected).
//
// Units. MaugisCurve works in Maugis units, where the whole curve depends on lambda alone:
//   delta = c/D, P = q/F, A = a/L, B = b/L, energies /(F D).
// ExactAsperity works in rho units (rho = 1, E* = 1): c/rho, q/(E* rho^2), a/rho, energy/(E* rho^3).
//
// The curve. Its parameter s runs up the no-contact branch (parameter beta = b/L in [0, beta0]) and
// then along the contact branch (parameter theta = arccos(a/b) from pi/2 down towards 0, the Hertz
// tail). theta is used instead of alpha = a/b so that 1 - alpha is never formed (docs/model.md §11).
// A state is stable where d delta/ds > 0; the curve has exactly one fold (the minimum of delta).
#pragma once
#include "adhroll/error.hpp"
#include "adhroll/material.hpp"

namespace adhroll {

enum class ContactKind {
  none,        ///< no interaction: q = a = b = 0
  no_contact,  ///< adhesive disc of radius b, no contact (a = 0), GM2007 (2.10)
  contact      ///< contact disc of radius a inside an adhesive ring, GM2007 (2.8)-(2.9)
};

const char* to_string(ContactKind b) noexcept;

/// Which branch of the hysteresis loop a query follows: approach (q^r, c increasing, nothing below c^r) or
/// withdrawal (q^l, c decreasing, attached down to c^l). adhroll::step() picks the branch itself from a
/// contact's history.
enum class Branch { approach, withdrawal };

const char* to_string(Branch b) noexcept;

/// One point of the equilibrium curve in Maugis units, with derivatives along its parameter
/// (beta on the no-contact branch, theta on the contact branch).
struct MaugisPoint {
  double param;   ///< beta (no_contact) or theta (contact)
  double delta;   ///< c/D
  double P;       ///< q/F
  double A;       ///< a/L
  double B;       ///< b/L
  double ddelta;  ///< d delta / d param
  double dP;      ///< d P / d param
  double dA;      ///< d A / d param
  ContactKind kind;
};

/// The lambda family of Maugis-Dugdale curves (Maugis 1992), in Maugis units.
class MaugisCurve {
 public:
  /// Binds lambda and solves for the fold, landing, loss and pull-off once. Throws adhroll::Error(bad_argument)
  /// unless lambda lies in [ModelDomain::lambda_min, lambda_max].
  explicit MaugisCurve(double lambda);

  double lambda() const noexcept { return lambda_; }

  /// No-contact branch at b/L = beta: delta = beta^2/2 - (8/(3pi)) lambda beta - 2/(pi lambda),
  /// P = -(pi/2) lambda beta^2 (GM2007 (2.10) in Maugis units).
  MaugisPoint no_contact(double beta) const noexcept;
  /// Contact branch at theta = arccos(a/b) in (0, pi/2] (GM2007 (2.8)-(2.9), corrected).
  MaugisPoint contact(double theta) const noexcept;

  /// b/L of the no-contact fold, beta* = 8 lambda/(3 pi) (d delta/d beta = 0).
  double beta_star() const noexcept { return beta_star_; }
  /// b/L where the branches join (alpha = 0): the contact branch's stable root of (2.8) at theta = pi/2.
  double beta0() const noexcept { return beta0_; }
  /// True when beta* < beta0: the fold (c^l) lies on the no-contact branch (lambda < 0.93795).
  bool fold_on_no_contact() const noexcept { return beta_star_ < beta0_; }
  /// True when 2 beta* <= beta0: the jump-in lands on the no-contact branch (lambda <= 0.65519). Decided on
  /// (32/9) lambda^3 - 1, which has the sign of 2 beta* - beta0 and is computed to an ulp however close lambda_2 is,
  /// so that the landing's side is right even within rounding of the switch.
  bool lands_on_no_contact() const noexcept { return lands_on_no_contact_; }

  /// c^r/D = -2/(pi lambda): the gap at the tip reaches h0 (docs/model.md §4).
  double delta_r() const noexcept { return delta_r_; }
  /// c^l/D: the minimum of delta over the curve (jump-out).
  double delta_l() const noexcept { return fold_.delta; }
  /// delta at contact onset (alpha = 0), on the stable or the unstable part.
  double delta_onset() const noexcept { return onset_.delta; }
  /// Lowest delta on the stable branch with a > 0: delta_onset if the fold is on the no-contact branch,
  /// else delta_l.
  double delta_contact() const noexcept { return fold_on_no_contact() ? onset_.delta : fold_.delta; }

  const MaugisPoint& fold() const noexcept { return fold_; }
  const MaugisPoint& onset() const noexcept { return onset_; }
  /// The stable state the jump-in at delta_r lands on.
  const MaugisPoint& landing() const noexcept { return landing_; }
  /// Loss per approach-separation cycle, dw/(F D) = -integral of P over [delta_l, delta_r] on the stable
  /// branch (GM2007 (4.1), corrected).
  double dw() const noexcept { return dw_; }
  /// Pull-off force: min P over the curve (load control).
  double pull_off() const noexcept { return pull_off_.P; }
  const MaugisPoint& pull_off_point() const noexcept { return pull_off_; }

  /// The stable state at delta >= delta_l (the withdrawal branch; equal to the approach branch for
  /// delta >= delta_r). Solved to about 1e-15 relative in the curve parameter.
  /// Throws adhroll::Error if delta is not finite or delta < delta_l.
  MaugisPoint stable(double delta) const;
  /// The same, warm-started from a stable contact state `below` with a smaller delta (its theta bounds
  /// the answer): a few Newton steps when the two are close. Used to tabulate consecutive nodes.
  MaugisPoint stable_below(double delta, const MaugisPoint& below) const;

  /// Samples d delta/ds at `samples` points per branch and throws Error(internal) unless it changes
  /// sign exactly once (a single fold). Used by the tests and by the generator on every curve.
  void check_single_fold(int samples = 2000) const;

  /// The contact-branch point with contact radius a/L = A (finite, >= 0): Maugis' curve by its contact radius,
  /// stable or not. A = cos(theta) B(theta) falls strictly from +inf (theta -> 0) to 0 (theta = pi/2, the
  /// onset), so theta is its unique root. Under displacement control the points with A below the fold's
  /// (fold().A) are unstable, under load control those below the pull-off's. Throws adhroll::Error naming A.
  MaugisPoint contact_at_radius(double A) const;

 private:
  /// Landings whose rise delta_r - delta_onset is below this are solved past onset (landing_past_onset).
  static constexpr double kPastOnset = 1e-6;
  // The construction's steps, in order (each reads the members the ones before it set).
  MaugisPoint find_fold() const;
  MaugisPoint find_landing(double rise) const;
  MaugisPoint find_pull_off() const;
  double find_dw() const;
  MaugisPoint landing_past_onset(double rise) const;
  double solve_contact(double delta, double theta_top) const;
  double solve_contact_from(double delta, double theta_hi, double delta_hi, double guess) const;
  double lambda_;
  double beta_star_, beta0_, delta_r_;
  bool lands_on_no_contact_;
  MaugisPoint onset_, fold_, landing_, pull_off_;
  double dw_;
};

/// lambda where the fold leaves the no-contact branch (beta* = beta0), found by the branch logic
/// (a bracketed root of beta0(lambda) - beta*(lambda)); docs/model.md gives 2 (9pi/(128(pi-1)))^(1/3).
double lambda_fold_switch();
/// lambda up to which the jump-in lands on the no-contact branch (2 beta* = beta0); docs/model.md gives
/// 2 (9/256)^(1/3).
double lambda_landing_switch();

/// One asperity state in rho units.
struct AsperityState {
  double c_over_rho = 0;         ///< penetration c/rho
  double q_over_Estar_rho2 = 0;  ///< force q/(E* rho^2), > 0 compressive
  double a_over_rho = 0;         ///< contact radius a/rho
  double b_over_rho = 0;         ///< outer radius of the adhesive zone b/rho
  ContactKind kind = ContactKind::none;
};

/// The exact model for one material, in rho units. Immutable after construction.
class ExactAsperity {
 public:
  /// Largest supported penetration, c/rho.
  static constexpr double max_c_over_rho = 10.0;

  explicit ExactAsperity(const Material& m);

  const Material& material() const noexcept { return material_; }
  const MaugisCurve& curve() const noexcept { return curve_; }
  double lambda() const noexcept { return curve_.lambda(); }

  double c_r() const noexcept;             ///< jump-in c^r/rho = -gammabar (exactly)
  double c_l() const noexcept;             ///< jump-out c^l/rho
  double c_contact() const noexcept;       ///< lowest c/rho on the stable branch with a > 0
  double dw() const noexcept;              ///< loss per cycle dw/(E* rho^3)
  double pull_off() const noexcept;        ///< min q/(E* rho^2) over the curve (< 0)
  AsperityState landing() const noexcept;  ///< the state right after the jump-in at c^r
  /// The state at the jump-out (c^l, q, a): the fold, the last stable state on withdrawal, solved at construction as
  /// the root of d c/d(curve parameter) = 0 rather than evaluated at a rounded c^l. The reference at the jump.
  AsperityState jump_out_state() const noexcept;
  /// The state at the jump-in (c^r, q, a): where the jump lands on the stable branch (landing()).
  AsperityState jump_in_state() const noexcept { return landing(); }

  /// Approach branch q^r: no interaction below c^r, else the stable state (docs/model.md §4).
  AsperityState approach(double c_over_rho) const;
  /// Withdrawal branch q^l: no interaction below c^l, else the stable state.
  AsperityState withdrawal(double c_over_rho) const;
  /// Pressure p/E* at radius r/rho for a state (docs/model.md §3; GM2007 (2.3) outside a).
  double pressure(const AsperityState& s, double r_over_rho) const;

  /// A Maugis-unit curve point converted to rho units.
  AsperityState to_rho_units(const MaugisPoint& p) const noexcept;

  /// The contact-branch state with contact radius a/rho (finite, >= 0), stable or not: c/rho, q/(E* rho^2),
  /// a/rho and b/rho of MaugisCurve::contact_at_radius (no limit on c). Throws adhroll::Error naming a/rho.
  AsperityState at_contact_radius(double a_over_rho) const;

 private:
  void check_c(double c_over_rho) const;
  AsperityState stable_state(double c_over_rho) const;
  Material material_;
  MaugisCurve curve_;
};

}  // namespace adhroll
