// Material parameters of one asperity and the Maugis (1992) similarity scales.
#pragma once
#include "adhroll/error.hpp"

namespace adhroll {

/// The Maugis scales in rho units (rho = 1, E* = 1). K = 4E*/3, w = gamma.
///   L = (pi w rho^2 / K)^(1/3), D = L^2/rho, F = pi w rho, energy = F D   (docs/model.md §2)
struct MaugisScales {
  double lambda;             ///< Maugis parameter, lambda = 2 p0bar^(2/3) (9/(16 pi gammabar))^(1/3)
  double L_over_rho;         ///< radius scale L/rho
  double D_over_rho;         ///< penetration scale D/rho
  double F_over_Estar_rho2;  ///< force scale F/(E* rho^2)
  double energy_over_Estar_rho3() const noexcept { return F_over_Estar_rho2 * D_over_rho; }
};

/// Where the model is solved (docs/model.md §14), for every material and so for the exact model and the tables:
///   - lambda in [1e-4, 1e4]: two decades beyond the default table on either side, deep into the DMT limit (the
///     hysteresis loop is (16/(9 pi)) lambda^3 of gammabar wide, 6e-13 at the end) and the JKR limit (the pull-off
///     within 1e-6 of -1.5 F);
///   - p0/E* in [1e-9, 1]: a cohesive stress above the contact modulus leaves linear elasticity, and below 1e-9
///     (weak long-range adhesion on the stiffest solids) no physical pair lies.
/// gamma/(p0 rho) = 9 p0bar^2/(2 pi lambda^3) follows from the two.
struct ModelDomain {
  static constexpr double lambda_min = 1e-4, lambda_max = 1e4;
  static constexpr double p0_bar_min = 1e-9, p0_bar_max = 1.0;
  /// True when Material(gamma_over_p0rho, p0_over_Estar) accepts the pair.
  static bool contains(double gamma_over_p0rho, double p0_over_Estar) noexcept;
};

/// gammabar = gamma/(p0 rho) = h0/rho and p0bar = p0/E*, validated on construction.
class Material {
 public:
  /// Throws adhroll::Error(bad_argument) naming the value and the range unless gamma/(p0 rho) is finite and > 0,
  /// p0/E* lies in ModelDomain's range and the two give a lambda in it.
  Material(double gamma_over_p0rho, double p0_over_Estar);

  double gamma_bar() const noexcept { return gamma_bar_; }
  double p0_bar() const noexcept { return p0_bar_; }
  /// Work of adhesion w/(E* rho) = gammabar * p0bar.
  double work_over_Estar_rho() const noexcept { return gamma_bar_ * p0_bar_; }
  const MaugisScales& scales() const noexcept { return scales_; }
  double lambda() const noexcept { return scales_.lambda; }

 private:
  double gamma_bar_;
  double p0_bar_;
  MaugisScales scales_;
};

/// lambda of (gammabar, p0bar) without validation (docs/model.md §2).
double maugis_lambda(double gamma_over_p0rho, double p0_over_Estar) noexcept;

}  // namespace adhroll
