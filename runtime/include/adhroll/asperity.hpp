// adhroll::Asperity: one material bound to a table ("a scene"), evaluated in nanoseconds.
// Immutable; copies share the bound curve; every query is const, allocation-free and thread-safe.
// Units: rho units (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)), like ExactAsperity.
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "adhroll/exact.hpp"

namespace adhroll {

class TableSet;

class Asperity {
 public:
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;

  const Material& material() const noexcept { return material_; }
  double lambda() const noexcept { return curve_.lambda(); }
  /// True when this scene evaluates the exact model (opt-in fallback outside the table's domain).
  bool uses_exact_fallback() const noexcept { return !nodes_; }

  // Scalars: solved exactly at bind time (Maugis-unit closed forms and root solves; not interpolated).
  double c_r() const noexcept { return -material_.gamma_bar(); }
  double c_l() const noexcept { return c_l_; }
  double c_contact() const noexcept { return curve_.delta_contact() * D_; }
  double dw() const noexcept { return curve_.dw() * F_ * D_; }
  double pull_off() const noexcept { return curve_.pull_off() * F_; }
  AsperityState landing() const noexcept;

  /// Approach branch q^r at c/rho (q = a = 0 below c^r). b is not tabulated: b_over_rho is 0.
  /// Throws adhroll::Error if c is not finite or above max_c_over_rho.
  AsperityState approach(double c_over_rho) const;
  /// Withdrawal branch q^l at c/rho (q = a = 0 below c^l).
  AsperityState withdrawal(double c_over_rho) const;

  double q_r(double c_over_rho) const { return approach(c_over_rho).q_over_Estar_rho2; }
  double q_l(double c_over_rho) const { return withdrawal(c_over_rho).q_over_Estar_rho2; }
  double a_r(double c_over_rho) const { return approach(c_over_rho).a_over_rho; }
  double a_l(double c_over_rho) const { return withdrawal(c_over_rho).a_over_rho; }

  /// Batch calls: n states, written to q and a (either may be null). Validates every c first and
  /// throws before writing anything if one is bad.
  void approach(const double* c_over_rho, std::size_t n, double* q, double* a) const;
  void withdrawal(const double* c_over_rho, std::size_t n, double* q, double* a) const;

 private:
  friend class TableSet;
  struct PA { double P, A; };
  Asperity(const Material& m, std::shared_ptr<const std::vector<double>> nodes, std::size_t n_x, double x_step,
           double y_max, double y_exact);
  void check_c(double c) const;
  void check_batch(const double* c, std::size_t n) const;
  /// P, A (Maugis units) on the stable branch at delta >= delta_l.
  PA stable(double delta) const;
  AsperityState state(double c, double delta) const;
  /// delta of an interacting c: interaction is decided on c itself, and the product may land an ulp
  /// below delta_l.
  double delta_of(double c) const noexcept { const double d = c * inv_D_; return d < delta_l_ ? delta_l_ : d; }

  Material material_;
  MaugisCurve curve_;
  std::shared_ptr<const std::vector<double>> nodes_;  // [n_x][4], derivatives times x_step; null = exact
  const double* node_data_ = nullptr;                 // nodes_->data(), kept alive by nodes_
  std::size_t n_x_ = 0;
  double inv_x_step_ = 0, y_max_ = 0, y_exact_ = 0;
  double D_, inv_D_, F_, L_, c_l_;
  double delta_s_, delta_onset_, delta_l_, beta_star_, half_pi_lambda_;
  bool no_contact_piece_;
};

}  // namespace adhroll
