// adhroll::AsperityModel: one bound asperity model, from the table or the exact model, chosen at run time.
//
// Every surface (C++, C, SI, Python, the command line, LAMMPS) makes its model through AsperityModel::bind
// with a ModelSource (adhroll/table.hpp), so the choice between the table and the exact model is made in one place,
// with one set of messages. A surface that wants to tell its users how to ask for the exact model in its own syntax
// appends that hint to an out_of_domain error (with_hint below); nothing else rewrites messages.
//
// Immutable and cheap to copy (a bound table model shares its cells); every query is const and
// thread-safe, and the scalar and batch states allocate nothing. Units: rho units (c/rho, q/(E* rho^2),
// a/rho, dw/(E* rho^3)), like the models it wraps. The cylinder and the sphere take it as their model.
#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <variant>

#include "adhroll/asperity.hpp"
#include "adhroll/contact.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/law.hpp"
#include "adhroll/lj_asperity.hpp"
#include "adhroll/model_concept.hpp"
#include "adhroll/table.hpp"

namespace adhroll {

/// An out_of_domain error with the surface's own way to ask for the exact model appended to its message,
/// e.g. with_hint(e, "pass --source exact to use the exact model"); any other error, and one for a material outside
/// the model's range (ModelDomain, which the exact model refuses too), unchanged.
Error with_hint(const Error& e, const std::string& hint);

/// A model of your own (adhroll/model_concept.hpp) as the library holds it: shared, immutable, with its
/// queries checked (c finite and at most max_c_over_rho) before they reach it.
class CustomAsperity {
 public:
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;
  /// Throws adhroll::Error (bad_argument) for a null model, or one whose c_l() < c_r() and dw() > 0 fail.
  explicit CustomAsperity(std::shared_ptr<const AsperityModelConcept> model);
  const AsperityModelConcept& concept_model() const noexcept { return *m_; }
  const Material& material() const noexcept { return material_; }
  double lambda() const noexcept { return material_.lambda(); }
  double c_r() const { return m_->c_r(); }
  double c_l() const { return m_->c_l(); }
  double dw() const { return m_->dw(); }
  double pull_off() const { return m_->pull_off(); }
  AsperityState landing() const { return m_->landing(); }
  AsperityState jump_out_state() const { return m_->jump_out_state(); }
  AsperityState jump_in_state() const { return m_->jump_in_state(); }
  AsperityState approach(double c_over_rho) const;
  AsperityState withdrawal(double c_over_rho) const;

 private:
  std::shared_ptr<const AsperityModelConcept> m_;
  Material material_;
};

/// adhroll::step (adhroll/contact.hpp) on a model of your own.
AsperityState step(const CustomAsperity& model, ContactHistory& h, double c_over_rho);
/// adhroll::step under the Lennard-Jones law: outside the loop the state is the law's far-field path.
AsperityState step(const LJAsperity& model, ContactHistory& h, double c_over_rho);

class AsperityModel {
 public:
  /// A material gamma/(p0 rho), p0/E* bound per `source`: on `table` (table, table_or_exact), or the exact
  /// model (the table is not used). Throws adhroll::Error naming the value for a bad parameter, and
  /// out_of_domain for a material outside the table with ModelSource::table.
  static AsperityModel bind(ModelSource source, const AsperityTable& table, double gamma_over_p0rho,
                            double p0_over_Estar);
  /// The same on the embedded default table.
  static AsperityModel bind(ModelSource source, double gamma_over_p0rho, double p0_over_Estar);
  /// A material under either law: maugis_dugdale is bind(source, gamma, p0) (the same model, bit for bit);
  /// lennard_jones binds the embedded Lennard-Jones table, or the exact Lennard-Jones model (exact, and
  /// table_or_exact outside the table's domain or without an embedded table). Throws out_of_domain naming mu
  /// and the table's domain with ModelSource::table.
  static AsperityModel bind(AdhesionLaw law, ModelSource source, double gamma_over_p0rho, double p0_over_Estar);
  /// The Lennard-Jones law on a table of your own (LJTable::open).
  static AsperityModel bind(ModelSource source, const LJTable& table, double gamma_over_p0rho, double p0_over_Estar);

  /// A model of your own (adhroll/model_concept.hpp).
  static AsperityModel custom(std::shared_ptr<const AsperityModelConcept> model);

  explicit AsperityModel(TableAsperity m) : m_(std::move(m)) {}
  explicit AsperityModel(ExactAsperity m) : m_(std::move(m)) {}
  explicit AsperityModel(CustomAsperity m) : m_(std::move(m)) {}
  explicit AsperityModel(LJAsperity m) : m_(std::move(m)) {}

  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;

  /// The source it was bound with: exact for the exact model (and for a model of your own, which answers
  /// itself); table for a table model, and table_or_exact for a table model that evaluates the exact model
  /// (outside the table's domain).
  ModelSource source() const noexcept;
  /// True when states do not come from the table: the exact model, a table model's exact fallback, or a
  /// model of your own.
  bool evaluates_exactly() const noexcept;
  /// The wrapped model: exactly one of these is non-null.
  const TableAsperity* table_model() const noexcept { return std::get_if<TableAsperity>(&m_); }
  const ExactAsperity* exact_model() const noexcept { return std::get_if<ExactAsperity>(&m_); }
  const CustomAsperity* custom_model() const noexcept { return std::get_if<CustomAsperity>(&m_); }
  const LJAsperity* lj_model() const noexcept { return std::get_if<LJAsperity>(&m_); }
  /// lennard_jones for a Lennard-Jones model, else maugis_dugdale (a model of your own included).
  AdhesionLaw law() const noexcept { return lj_model() ? AdhesionLaw::lennard_jones : AdhesionLaw::maugis_dugdale; }
  /// Tabor's mu of the material (tabor_mu; lambda = 1.1570 mu), under either law.
  double mu() const noexcept;
  /// Largest c/rho a state reaches: max_c_over_rho, or a Lennard-Jones table material's own c_max_over_rho().
  double c_max_over_rho() const noexcept;

  const Material& material() const noexcept;
  double lambda() const noexcept;
  /// Jump-in c^r/rho (-gamma/(p0 rho) under Maugis-Dugdale) and jump-out c^l/rho; under Lennard-Jones the
  /// rough bodies' thresholds (LJAsperity: the tail's cut where the curve is single-valued).
  double c_r() const noexcept;
  double c_l() const noexcept;
  double dw() const noexcept;              ///< loss per cycle dw/(E* rho^3)
  double pull_off() const noexcept;        ///< min q/(E* rho^2) over the curve
  AsperityState landing() const noexcept;  ///< the state right after the jump-in at c^r
  /// The state at the jump-out (c^l, q, a), the fold: solved exactly, the reference at the jump (also on a table).
  AsperityState jump_out_state() const noexcept;
  /// The state at the jump-in (c^r, q, a), the landing on the stable branch: solved exactly, as jump_out_state().
  AsperityState jump_in_state() const noexcept;

  /// The state on one branch at c/rho (nothing below the branch's threshold). Throws adhroll::Error naming
  /// c unless it is finite and at most max_c_over_rho.
  AsperityState state(Branch b, double c_over_rho) const;
  AsperityState approach(double c_over_rho) const { return state(Branch::approach, c_over_rho); }
  AsperityState withdrawal(double c_over_rho) const { return state(Branch::withdrawal, c_over_rho); }
  /// n states on one branch, written to q and a (either may be null). Validates every c first and throws
  /// before writing anything if one is bad.
  void evaluate(Branch b, const double* c_over_rho, std::size_t n, double* q, double* a) const;
  /// adhroll::step (adhroll/contact.hpp) on this model.
  AsperityState step(ContactHistory& h, double c_over_rho) const;

  /// f(model) with the wrapped model's own type: one dispatch for a whole computation.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return std::visit(std::forward<F>(f), m_);
  }

 private:
  std::variant<TableAsperity, ExactAsperity, CustomAsperity, LJAsperity> m_;
};

}  // namespace adhroll
