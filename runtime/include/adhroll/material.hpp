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

/// gammabar = gamma/(p0 rho) = h0/rho and p0bar = p0/E*. Both finite and > 0; validated on construction.
class Material {
 public:
  /// Throws adhroll::Error naming the value if either parameter is not finite and > 0.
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
