// The exact self-consistent Lennard-Jones asperity (docs/model.md §15): a rigid paraboloid tip of radius rho
// over an elastic half-space (E*), the two interacting by the Derjaguin 3-9 law
//   p(h) = (8w/(3 eps)) [(eps/h)^9 - (eps/h)^3]      (positive pushes apart),
// with the gap h(r) including the elastic displacement. The law has the work of adhesion w and the peak tension
// p0 of the Maugis-Dugdale law it replaces: eps = 16 w/(9 sqrt(3) p0).
//
// Units. LennardJonesCurve works in LJ units, where the whole curve depends on Tabor's mu alone:
//   Delta = c/eps, P = q/(pi w rho), A = a/sqrt(rho eps), energies /(pi w rho eps),
//   mu = (rho w^2/(E*^2 eps^3))^(1/3)   (Maugis' lambda = 1.1570 mu).
// ExactLJAsperity works in rho units (rho = 1, E* = 1) like ExactAsperity: c/rho, q/(E* rho^2), a/rho,
// dw/(E* rho^3). With gammabar = w/(p0 rho) and p0bar = p0/E*: eps/rho = 16 gammabar/(9 sqrt 3) and
// w/(E* rho) = gammabar p0bar.
//
// Conventions. c = 0 where the undeformed tip sits at the distance eps from the surface, c > 0 pressing in; q is
// compressive positive; a is the radius where the traction changes sign (0 while it is tensile everywhere).
// Under displacement control the approach follows the equilibrium curve from far away and the withdrawal follows
// it back from deep contact, each jumping at every turning point on its way: c_r is the first jump on approach,
// c_l the last on withdrawal, dw the loss per cycle, pull_off the least q on the whole curve. Where the curve is
// single-valued (mu below about 0.70) there is no jump: c_r and c_l are empty and dw = 0.
//
// The tail. The attraction never vanishes: far away q ~ -(8/3) pi w rho (eps/gap)^2. States farther than
// delta_cut (where |q| falls below tail_tolerance pi w rho) are treated as free (q = a = 0), so that a rough
// surface's sum has a finite reach; docs/model.md §15 gives the truncation error.
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "adhroll/exact.hpp"
#include "adhroll/material.hpp"

namespace adhroll {

/// Numerical parameters of the exact Lennard-Jones model. The defaults converge to about 1e-12 (docs/model.md §15
/// gives the convergence table); the others are for convergence studies. Validated by LennardJonesCurve.
struct LennardJonesNumerics {
  int panel_order = 16;    ///< Gauss-Legendre nodes per panel: 8, 12, 16 or 20
  double edge_cell = 0.1;  ///< finest panel at the attraction zone's edge, in sqrt(rho eps) min(1, mu^-3/2), (0, 1]
  double grading = 1.5;    ///< size ratio of neighbouring panels near the edge, in [1.2, 2]
  double reach = 100;      ///< outer radius of the mesh in units of the attraction scale, in [20, 1e4]
  double max_step = 0.25;  ///< largest continuation step (in asinh of c/eps and of the curve parameter), (0, 1]
};

/// One equilibrium state in LJ units.
struct LJPoint {
  double sigma = 0;  ///< the curve parameter: rises along the curve (docs/model.md §15)
  double delta = 0;  ///< c/eps
  double P = 0;      ///< q/(pi w rho), compressive positive
  double A = 0;      ///< a/sqrt(rho eps), where the traction changes sign (0 if nowhere)
  double H0 = 0;     ///< centre gap h(0)/eps
  double slope = 0;  ///< d delta/d sigma: > 0 where the state is stable under displacement control
};

/// The Lennard-Jones curve for one mu, in LJ units, traced at construction from beyond delta_cut to delta_max by
/// pseudo-arc-length continuation through every turning point. Immutable; const calls are thread-safe.
class LennardJonesCurve {
 public:
  static constexpr double mu_min = 0.02;  ///< the solvable range of mu
  static constexpr double mu_max = 20.0;
  /// |q| below which the far tail is cut, in units of pi w rho.
  static constexpr double tail_tolerance = 1e-5;
  /// The largest c/eps a curve is traced to (2^22).
  static constexpr double delta_limit = 4194304.0;

  /// Traces the curve for mu in [mu_min, mu_max] up to c/eps = delta_max (finite, in [1, delta_limit]). Throws
  /// adhroll::Error naming the value and the range for bad input, or Error(internal) if the continuation fails.
  explicit LennardJonesCurve(double mu, double delta_max = 1e3, const LennardJonesNumerics& numerics = {});

  double mu() const noexcept;
  double delta_max() const noexcept;
  /// c/eps below which the tail is cut: 1 - G with (2/3)(4 G^-2 - G^-8) = tail_tolerance (the rigid far field).
  double delta_cut() const noexcept;

  /// The traced states, in order along the curve (sigma rising).
  const std::vector<LJPoint>& points() const noexcept;
  /// The turning points of c (d delta/d sigma = 0), in order along the curve, each solved to ~1e-14 in sigma.
  const std::vector<LJPoint>& turning_points() const noexcept;
  bool single_valued() const noexcept;

  std::optional<double> delta_r() const noexcept;  ///< first jump on approach (c^r/eps)
  std::optional<double> delta_l() const noexcept;  ///< last jump on withdrawal (c^l/eps)
  /// The state the first approach jump lands on (at delta_r, on the branch it jumps to); empty if single-valued.
  std::optional<LJPoint> jump_in_state() const noexcept;
  /// The last state before the last withdrawal jump (the turning point at delta_l); empty if single-valued.
  std::optional<LJPoint> jump_out_state() const noexcept;
  /// Every jump on approach, then every jump on withdrawal: (state before, state after) at the same delta.
  const std::vector<std::pair<LJPoint, LJPoint>>& jumps() const noexcept;

  /// Loss per approach-separation cycle, -closed integral of P d delta, in pi w rho eps: the energy the jumps
  /// release (the total potential energy drops at fixed c; docs/model.md §15).
  double dw() const noexcept;
  double pull_off() const noexcept;  ///< min P over the equilibrium curve
  const LJPoint& pull_off_point() const noexcept;

  /// The approach (withdrawal) state at delta: the first (last) state along the curve with that delta that the
  /// path reaches. Solved to ~1e-13. A state beyond delta_cut is free (P = A = 0). Throws adhroll::Error if delta
  /// is not finite or above delta_max.
  LJPoint approach(double delta) const;
  LJPoint withdrawal(double delta) const;
  /// The state at the curve parameter sigma (within the traced range). Throws adhroll::Error outside it.
  LJPoint at_parameter(double sigma) const;
  /// The states at n rising curve parameters, each solve started from the last (for tabulation).
  std::vector<LJPoint> at_parameters(const std::vector<double>& sigma) const;
  /// The states at n falling centre gaps h(0)/eps in (0, 1.5) (where the centre gap falls along the curve), each
  /// solve started from the last (for tabulation).
  std::vector<LJPoint> at_centre_gaps(const std::vector<double>& H0) const;
  /// The total potential energy (elastic plus interaction) of the state at sigma, in pi w rho eps.
  double energy_at(double sigma) const;
  /// The curve parameter where the centre gap is H0 (in (0, 1.5]: the centre gap falls monotonically once it is
  /// below 1.5 eps), e.g. 1 where the traction's sign change appears. Throws adhroll::Error outside the range.
  double parameter_at_centre_gap(double H0) const;

  struct Impl;

 private:
  std::shared_ptr<const Impl> impl_;
};

/// Tabor's mu of a material (gammabar = w/(p0 rho), p0bar = p0/E*): mu^3 = p0bar^2 (9 sqrt(3)/16)^3 / gammabar.
double tabor_mu(double gamma_over_p0rho, double p0_over_Estar) noexcept;
/// eps/rho = 16 gammabar/(9 sqrt 3).
double lj_range_over_rho(double gamma_over_p0rho) noexcept;
/// c/eps below which every curve's tail is cut (LennardJonesCurve::delta_cut(), the same for every mu): about
/// -515, so that a contact is free farther than about 530 W/p0 from touching.
double lj_delta_cut() noexcept;

/// The exact Lennard-Jones model for one material, in rho units. Immutable after construction; thread-safe.
class ExactLJAsperity {
 public:
  /// Largest supported penetration, c/rho (as ExactAsperity).
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;

  /// Binds a material and traces its curve up to c_max_over_rho (finite, in (0, max_c_over_rho]). Throws
  /// adhroll::Error naming the value and the range if a parameter is bad or mu = tabor_mu(...) is outside
  /// [LennardJonesCurve::mu_min, mu_max].
  explicit ExactLJAsperity(const Material& m, double c_max_over_rho = max_c_over_rho,
                           const LennardJonesNumerics& numerics = {});

  const Material& material() const noexcept { return material_; }
  const LennardJonesCurve& curve() const noexcept { return curve_; }
  double mu() const noexcept { return curve_.mu(); }
  double c_max_over_rho() const noexcept { return c_max_; }

  std::optional<double> c_r() const noexcept;  ///< first jump on approach, c^r/rho
  std::optional<double> c_l() const noexcept;  ///< last jump on withdrawal, c^l/rho
  double c_cut() const noexcept;               ///< c/rho below which the tail is cut (q = 0)
  double dw() const noexcept;                  ///< loss per cycle dw/(E* rho^3)
  double pull_off() const noexcept;            ///< min q/(E* rho^2) over the curve (< 0)
  std::optional<AsperityState> jump_in_state() const noexcept;
  std::optional<AsperityState> jump_out_state() const noexcept;

  /// Approach (withdrawal) branch at c/rho: free below c_cut, else the state the path reaches. b_over_rho is 0
  /// (the law has no outer radius); branch is none (free), no_contact (a = 0) or contact (a > 0). Throws
  /// adhroll::Error if c is not finite or above c_max_over_rho().
  AsperityState approach(double c_over_rho) const;
  AsperityState withdrawal(double c_over_rho) const;
  AsperityState state(Branch b, double c_over_rho) const {
    return b == Branch::approach ? approach(c_over_rho) : withdrawal(c_over_rho);
  }

  /// An LJ-unit state converted to rho units.
  AsperityState to_rho_units(const LJPoint& p) const noexcept;

 private:
  void check_c(double c_over_rho) const;
  Material material_;
  double c_max_, eps_;  // c_max/rho, eps/rho
  LennardJonesCurve curve_;
};

}  // namespace adhroll
