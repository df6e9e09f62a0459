// adhroll::detail::AnyAsperity and AnyCylinder: one value type over the table-bound and the exact asperity
// model (and the cylinders on them), for the surfaces that choose the model at run time: the C API, the SI
// classes and the Python module. C++ code that knows its model uses TableAsperity / ExactAsperity and
// BasicCylinder<Model> directly; these wrappers add one dispatch per call (per batch for the batch calls).
// Immutable, cheap to copy (the bound curve is shared), every query const and thread-safe. Units as the
// wrapped types: rho units for the asperity, R units for the cylinder.
#pragma once
#include <cstddef>
#include <variant>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/contact.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"

namespace adhroll::detail {

class AnyAsperity {
 public:
  using Variant = std::variant<TableAsperity, ExactAsperity>;
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;
  static_assert(TableAsperity::max_c_over_rho == ExactAsperity::max_c_over_rho, "both models share the c/rho domain");

  explicit AnyAsperity(TableAsperity a) : m_(std::move(a)) {}
  explicit AnyAsperity(ExactAsperity e) : m_(std::move(e)) {}
  /// Binds (gammabar, p0bar) on `table` (AsperityTable::asperity with `fallback`), or the exact model when
  /// `table` is null. Throws adhroll::Error as those do; an out_of_domain message then says how to ask for
  /// the fallback in the caller's own terms (`fallback_hint`, e.g. "exact_fallback = 1") if one is given.
  static AnyAsperity bind(const AsperityTable* table, double gamma_over_p0rho, double p0_over_Estar, Fallback fallback,
                          const char* fallback_hint = nullptr);

  const Variant& variant() const noexcept { return m_; }
  /// True for the exact model (ExactAsperity); a table-bound asperity on its exact fallback is not.
  bool is_exact_model() const noexcept { return m_.index() == 1; }
  /// True when states are computed by root solves: the exact model, or a table asperity's exact fallback.
  bool evaluates_exactly() const noexcept;

  const Material& material() const noexcept;
  double lambda() const noexcept;
  double c_r() const noexcept;
  double c_l() const noexcept;
  double dw() const noexcept;
  double pull_off() const noexcept;
  AsperityState landing() const noexcept;

  AsperityState approach(double c_over_rho) const;
  AsperityState withdrawal(double c_over_rho) const;
  AsperityState state(Branch d, double c_over_rho) const {
    return d == Branch::approach ? approach(c_over_rho) : withdrawal(c_over_rho);
  }
  /// n states on branch d, written to q and a (either may be null; q may alias c). Validates every c first
  /// and throws before writing anything if one is bad.
  void evaluate(Branch d, const double* c_over_rho, std::size_t n, double* q, double* a) const;
  /// adhroll::step on the wrapped model.
  AsperityState step(ContactHistory& h, double c_over_rho) const;

 private:
  Variant m_;
};

/// How a cylinder's load, areas and counts are evaluated (docs/model.md §8), as the command line's --heights,
/// --sigma-over-R and --phase-average choose it: at the cylinder's lattice phase with single-level heights (the
/// default), as expectations over independent Gaussian heights, averaged over the lattice phase, or both.
struct Averaging {
  double sigma_over_R = 0;     ///< 0: single-level heights; > 0: Gaussian heights of that r.m.s.
  bool phase_average = false;  ///< average over the lattice phase (refused on a cylinder at a phase other than 0)
  bool single() const noexcept { return sigma_over_R == 0.0 && !phase_average; }
};

class AnyCylinder {
 public:
  using Variant = std::variant<BasicCylinder<TableAsperity>, BasicCylinder<ExactAsperity>>;

  /// BasicCylinder(model, geometry) on the wrapped model. Throws adhroll::Error as that does.
  AnyCylinder(const AnyAsperity& model, const Geometry& geometry);

  const Variant& variant() const noexcept { return c_; }
  const Geometry& geometry() const noexcept;
  double c_r_over_R() const noexcept;
  double c_l_over_R() const noexcept;
  double max_c_over_R() const noexcept;
  double dw_over_EstarR3() const noexcept;

  CylinderState state(double c_over_R) const;
  double load_over_EstarR2(double c_over_R) const;
  /// Single-level moment for sigma/R = 0, Gaussian heights (N1 = N Phi((c - c^r)/sigma)) for sigma/R > 0.
  /// Throws adhroll::Error naming sigma/R unless it is finite and >= 0.
  double moment_over_EstarR3(double c_over_R, double sigma_over_R) const;
  LoadSolutions solve_load(double load_over_EstarR2) const;

  // --- Gaussian heights, the lattice phase and the warnings (docs/model.md §8-§9) ---------------------
  /// Throws adhroll::Error (bad_argument) unless sigma/R is finite and >= 0, and phase_average is false or the
  /// cylinder's phase is 0 (the average covers every phase; as the command line, it is refused beside another).
  void check(const Averaging& m) const;
  /// The state as real numbers: BasicCylinder::state(c, heights), phase_average(c[, heights]), or the
  /// single-level state(c) converted (load_error_over_EstarR2 = 0) when m.single().
  MeanCylinderState mean_state(double c_over_R, const Averaging& m) const;
  /// Its load alone (for m.single(), load_over_EstarR2(c), bit for bit).
  double load_over_EstarR2(double c_over_R, const Averaging& m) const;
  /// Every root of that load: solve_load, solve_load(P, heights), solve_load_phase_average(P[, heights]).
  LoadSolutions solve_load(double load_over_EstarR2, const Averaging& m) const;
  /// BasicCylinder::phase_range: the range of the single-level roots over the lattice phase.
  PhaseRange phase_range(double load_over_EstarR2) const;
  /// BasicCylinder::warnings(c) for sigma/R = 0, warnings(c, GaussianHeights{sigma/R}) for sigma/R > 0.
  std::vector<Warning> warnings(double c_over_R, double sigma_over_R) const;
  std::vector<Warning> scene_warnings() const;

 private:
  Variant c_;
};

}  // namespace adhroll::detail
