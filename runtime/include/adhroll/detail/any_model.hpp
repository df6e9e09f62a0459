// adhroll::detail::AnyAsperity and AnyCylinder: one value type over the table-bound and the exact asperity
// model (and the cylinders on them), for the surfaces that choose the model at run time: the C API, the SI
// classes and the Python module. C++ code that knows its model uses Asperity / ExactAsperity and
// BasicCylinder<Model> directly; these wrappers add one dispatch per call (per batch for the batch calls).
// Immutable, cheap to copy (the bound curve is shared), every query const and thread-safe. Units as the
// wrapped types: rho units for the asperity, R units for the cylinder.
#pragma once
#include <cstddef>
#include <variant>

#include "adhroll/asperity.hpp"
#include "adhroll/contact.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"

namespace adhroll::detail {

class AnyAsperity {
 public:
  using Variant = std::variant<Asperity, ExactAsperity>;
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;
  static_assert(Asperity::max_c_over_rho == ExactAsperity::max_c_over_rho, "both models share the c/rho domain");

  explicit AnyAsperity(Asperity a) : m_(std::move(a)) {}
  explicit AnyAsperity(ExactAsperity e) : m_(std::move(e)) {}
  /// Binds (gammabar, p0bar) on `table` (TableSet::asperity with `fallback`), or the exact model when
  /// `table` is null. Throws adhroll::Error as those do; an out_of_domain message then says how to ask for
  /// the fallback in the caller's own terms (`fallback_hint`, e.g. "exact_fallback = 1") if one is given.
  static AnyAsperity bind(const TableSet* table, double gamma_over_p0rho, double p0_over_Estar, Fallback fallback,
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
  AsperityState state(Direction d, double c_over_rho) const {
    return d == Direction::approach ? approach(c_over_rho) : withdrawal(c_over_rho);
  }
  /// n states on branch d, written to q and a (either may be null; q may alias c). Validates every c first
  /// and throws before writing anything if one is bad.
  void evaluate(Direction d, const double* c_over_rho, std::size_t n, double* q, double* a) const;
  /// adhroll::step on the wrapped model.
  AsperityState step(ContactHistory& h, double c_over_rho) const;

 private:
  Variant m_;
};

class AnyCylinder {
 public:
  using Variant = std::variant<BasicCylinder<Asperity>, BasicCylinder<ExactAsperity>>;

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

 private:
  Variant c_;
};

}  // namespace adhroll::detail
