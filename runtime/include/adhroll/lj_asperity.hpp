// adhroll::LJAsperity: one material under the Lennard-Jones law (docs/model.md §15), from the Lennard-Jones table
// or the exact model, as adhroll's rough bodies take it (adhroll/model_concept.hpp).
//
// approach() and withdrawal() are the law's own paths, the far-field attraction included. The rough bodies count
// an asperity from its jump-in c_r() to its jump-out c_l(), as for the Maugis-Dugdale law; where the curve is
// single-valued (mu below about 0.70: no jump, no loss) both thresholds sit at the cut of the tail, so that the
// whole curve is counted and dw() = 0. Where there is a loop, the weak attraction of an asperity outside its
// loop (on approach below c_r, after the jump-out below c_l) is not counted by the rough bodies; the loss and so
// the moment are the law's own.
//
// Immutable and cheap to copy; every query is const and thread-safe. Units: rho units.
#pragma once
#include <optional>
#include <variant>

#include "adhroll/lennard_jones.hpp"
#include "adhroll/lj_table.hpp"
#include "adhroll/table.hpp"

namespace adhroll {

class LJAsperity {
 public:
  static constexpr double max_c_over_rho = ExactLJAsperity::max_c_over_rho;

  /// A table model (source table, or table_or_exact) or the exact model (source exact, or table_or_exact when
  /// the material is outside the table's domain).
  explicit LJAsperity(LJTableAsperity m, ModelSource source = ModelSource::table);
  explicit LJAsperity(ExactLJAsperity m, ModelSource source = ModelSource::exact);

  ModelSource source() const noexcept { return source_; }
  const LJTableAsperity* table_model() const noexcept { return std::get_if<LJTableAsperity>(&m_); }
  const ExactLJAsperity* exact_model() const noexcept { return std::get_if<ExactLJAsperity>(&m_); }

  const Material& material() const noexcept { return material_; }
  double lambda() const noexcept { return material_.lambda(); }
  double mu() const noexcept { return mu_; }
  /// Largest c/rho the states reach (the table's curves may stop below max_c_over_rho for small gamma/(p0 rho)).
  double c_max_over_rho() const noexcept { return c_max_; }

  /// The law's own jumps: empty where the curve is single-valued.
  std::optional<double> jump_in_c() const noexcept { return jump_in_c_; }
  std::optional<double> jump_out_c() const noexcept { return jump_out_c_; }
  bool single_valued() const noexcept { return !jump_in_c_.has_value(); }

  /// The rough bodies' thresholds (see the top): the jumps, or the tail's cut where there is none.
  double c_r() const noexcept { return c_r_; }
  double c_l() const noexcept { return c_l_; }
  double dw() const noexcept { return dw_; }                   ///< loss per cycle dw/(E* rho^3); 0 without a loop
  double pull_off() const noexcept { return pull_off_; }       ///< min q/(E* rho^2) over the curve
  AsperityState landing() const noexcept { return landing_; }  ///< the state at c_r() on the stable branch
  AsperityState jump_in_state() const noexcept { return landing_; }
  /// The state at c_l() before the jump-out (the fold; where single-valued, the curve at the tail's cut).
  AsperityState jump_out_state() const noexcept { return jump_out_; }

  /// The law's paths at c/rho (free below the tail's cut). For c >= c_r() both return the same state, bit for
  /// bit. Throws adhroll::Error naming c unless it is finite and at most c_max_over_rho().
  AsperityState approach(double c_over_rho) const;
  AsperityState withdrawal(double c_over_rho) const;

 private:
  void init();
  std::variant<LJTableAsperity, ExactLJAsperity> m_;
  ModelSource source_;
  Material material_;
  double mu_ = 0, c_max_ = 0, c_r_ = 0, c_l_ = 0, dw_ = 0, pull_off_ = 0;
  std::optional<double> jump_in_c_, jump_out_c_;
  AsperityState landing_, jump_out_;
};

}  // namespace adhroll
