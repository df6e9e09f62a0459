// adhroll::TableAsperity: one material bound to a table ("a scene"), evaluated by lookup.
// Immutable; copies share the bound cells; every query is const, allocation-free and thread-safe.
// Units: rho units (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)), like ExactAsperity.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include "adhroll/exact.hpp"

namespace adhroll {

class AsperityTable;
namespace detail {
struct CurveFamily;
struct CellMap;
class DoubleArray;
struct TableAsperityKernels;
}  // namespace detail

class TableAsperity {
 public:
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;

  const Material& material() const noexcept { return material_; }
  double lambda() const noexcept { return curve_.lambda(); }
  /// True when this scene evaluates the exact model (opt-in fallback outside the table's domain).
  bool uses_exact_fallback() const noexcept { return !cells_; }
  /// True when the state at c/rho is solved exactly rather than looked up: the exact fallback, or a c above
  /// the table's c_max_over_rho (never, for the default table: it reaches max_c_over_rho).
  bool solved_exactly(double c_over_rho) const noexcept;
  /// Bytes this scene holds: its own cells (shared by its copies), or 0 for the exact fallback.
  std::size_t memory_bytes() const noexcept;

  // Scalars: solved exactly at bind time (Maugis-unit closed forms and root solves; not interpolated).
  double c_r() const noexcept { return -material_.gamma_bar(); }
  double c_l() const noexcept { return c_l_; }
  double c_contact() const noexcept { return curve_.delta_contact() * D_; }
  double dw() const noexcept { return curve_.dw() * F_ * D_; }
  double pull_off() const noexcept { return curve_.pull_off() * F_; }
  AsperityState landing() const noexcept;
  /// The state at the jump-out: the fold (c^l, q, a), the last stable state on withdrawal. Solved exactly at bind
  /// time (the root of d c/d(curve parameter) = 0, not an evaluation at a rounded c^l): the reference at the jump.
  AsperityState jump_out_state() const noexcept;
  /// The state at the jump-in: the landing on the stable branch at c^r (c^r, q, a), solved exactly at bind time.
  AsperityState jump_in_state() const noexcept { return landing(); }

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
  /// throws before writing anything if one is bad. The results are those of the scalar calls, bit for bit.
  void approach(const double* c_over_rho, std::size_t n, double* q, double* a) const;
  void withdrawal(const double* c_over_rho, std::size_t n, double* q, double* a) const;
  /// Batch withdrawal forces q (withdrawal()'s, bit for bit) with their slopes dq/dc (both rho units, both
  /// arrays required): the derivative of the interpolant on the cells, of the closed form on the no-contact
  /// piece (infinite at c_l when the fold lies there), 0 below c_l; NaN everywhere for a material whose cells
  /// do not reach max_c_over_rho (the exact fallback, or a table that stops short). Validates c as
  /// withdrawal() does. For Newton steps (BasicCylinder::solve_load).
  void withdrawal_slope(const double* c_over_rho, std::size_t n, double* q, double* dq_dc) const;

 private:
  friend class AsperityTable;
  /// The exact scalars and scales; no cells (the exact fallback) until bind().
  explicit TableAsperity(const Material& m);
  /// Builds this material's cells from the table's curve family.
  void bind(const detail::CurveFamily& f, const detail::CellMap& m);
  /// The hot paths (the scalar and batch queries), one clone per instruction set (src/asperity.cpp).
  friend struct detail::TableAsperityKernels;
  [[noreturn]] void bad_c(double c) const;
  AsperityState exact_state(double c, double delta) const;

  Material material_;
  MaugisCurve curve_;
  std::shared_ptr<const detail::DoubleArray> cells_;  // [n_cells][q, a coefficients]; null = exact
  const double* cell_data_ = nullptr;                 // cells_->data(), kept alive by cells_
  std::uint64_t n_cells_ = 0;
  std::uint64_t max_c_cells_ = 0;  // cells up to max_c_over_rho: == n_cells_ when the table reaches it
  double D_, inv_D_, F_, L_, c_l_;
  double delta_s_, delta_l_, beta_star_, p_no_contact_;  // p_no_contact_ = -(pi/2) lambda
  bool no_contact_piece_;
};

/// Deprecated name of TableAsperity, kept for one version.
using Asperity [[deprecated("use adhroll::TableAsperity")]] = TableAsperity;

}  // namespace adhroll
