// The run-time choice of asperity model (adhroll/model.hpp).
#include "adhroll/model.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "adhroll/detail/check.hpp"

namespace adhroll {

Error with_hint(const Error& e, const std::string& hint) {
  if (e.kind() != ErrorKind::out_of_domain || hint.empty()) return e;
  if (std::string(e.what()).find(detail::kExactCannotServe) != std::string::npos) return e;  // no hint applies
  return Error(e.kind(), std::string(e.what()) + " (" + hint + ")");
}

AsperityModel AsperityModel::bind(ModelSource source, const AsperityTable& table, double g, double p) {
  if (source == ModelSource::exact) return AsperityModel(ExactAsperity(Material(g, p)));
  return AsperityModel(table.asperity(g, p, source));
}

AsperityModel AsperityModel::bind(ModelSource source, double g, double p) {
  if (source == ModelSource::exact) return AsperityModel(ExactAsperity(Material(g, p)));
  return AsperityModel(AsperityTable::embedded().asperity(g, p, source));
}

AsperityModel AsperityModel::bind(ModelSource source, const LJTable& table, double g, double p) {
  const Material m(g, p);  // validates gamma and p0 first
  if (source == ModelSource::exact) return AsperityModel(LJAsperity(ExactLJAsperity(m), source));
  const LJTableDomain& d = table.domain();
  const double mu = tabor_mu(g, p);
  if (source == ModelSource::table_or_exact && !(mu >= d.mu_min && mu <= d.mu_max))
    return AsperityModel(LJAsperity(ExactLJAsperity(m), source));
  return AsperityModel(LJAsperity(table.asperity(g, p), source));  // out_of_domain names mu and the domain
}

AsperityModel AsperityModel::bind(AdhesionLaw law, ModelSource source, double g, double p) {
  if (law == AdhesionLaw::maugis_dugdale) return bind(source, g, p);
  if (source == ModelSource::exact) return AsperityModel(LJAsperity(ExactLJAsperity(Material(g, p)), source));
  std::optional<LJTable> table;
  try {
    table = LJTable::embedded();
  } catch (const Error& e) {
    if (source == ModelSource::table || e.kind() != ErrorKind::bad_table) throw;
    return AsperityModel(LJAsperity(ExactLJAsperity(Material(g, p)), source));
  }
  return bind(source, *table, g, p);
}

CustomAsperity::CustomAsperity(std::shared_ptr<const AsperityModelConcept> model)
    : m_(model ? std::move(model) : throw Error(ErrorKind::bad_argument, "AsperityModel::custom: the model is null")),
      material_(m_->material()) {
  const double cr = m_->c_r(), cl = m_->c_l(), dw = m_->dw();
  if (!(std::isfinite(cr) && std::isfinite(cl) && cl < cr))
    detail::fail(ErrorKind::bad_argument, "AsperityModel::custom: c_l = " + detail::format_double(cl) +
                                              ", c_r = " + detail::format_double(cr) +
                                              " are invalid: they must be finite with c_l < c_r");
  if (!(std::isfinite(dw) && dw > 0.0))
    detail::fail(ErrorKind::bad_argument,
                 "AsperityModel::custom: dw = " + detail::format_double(dw) + " is invalid: it must be finite and > 0");
}

namespace {
void check_c(double c) {
  if (!(std::isfinite(c) && c <= CustomAsperity::max_c_over_rho))
    detail::fail(ErrorKind::bad_argument, "c/rho = " + detail::format_double(c) +
                                              " is outside the supported range (-inf, " +
                                              detail::format_double(CustomAsperity::max_c_over_rho) + "]");
}
}  // namespace

AsperityState CustomAsperity::approach(double c) const {
  check_c(c);
  return m_->approach(c);
}

AsperityState CustomAsperity::withdrawal(double c) const {
  check_c(c);
  return m_->withdrawal(c);
}

AsperityModel AsperityModel::custom(std::shared_ptr<const AsperityModelConcept> model) {
  return AsperityModel(CustomAsperity(std::move(model)));
}

ModelSource AsperityModel::source() const noexcept {
  if (const LJAsperity* l = lj_model()) return l->source();
  if (const TableAsperity* t = table_model())
    return t->uses_exact_fallback() ? ModelSource::table_or_exact : ModelSource::table;
  return ModelSource::exact;
}

bool AsperityModel::evaluates_exactly() const noexcept {
  if (const LJAsperity* l = lj_model()) return l->exact_model() != nullptr;
  return source() != ModelSource::table;
}

double AsperityModel::mu() const noexcept {
  const Material& m = material();
  return tabor_mu(m.gamma_bar(), m.p0_bar());
}

double AsperityModel::c_max_over_rho() const noexcept {
  if (const LJAsperity* l = lj_model()) return l->c_max_over_rho();
  return max_c_over_rho;
}

const Material& AsperityModel::material() const noexcept {
  return visit([](const auto& m) -> const Material& { return m.material(); });
}
double AsperityModel::lambda() const noexcept {
  return visit([](const auto& m) { return m.lambda(); });
}
double AsperityModel::c_r() const noexcept {
  return visit([](const auto& m) { return m.c_r(); });
}
double AsperityModel::c_l() const noexcept {
  return visit([](const auto& m) { return m.c_l(); });
}
double AsperityModel::dw() const noexcept {
  return visit([](const auto& m) { return m.dw(); });
}
double AsperityModel::pull_off() const noexcept {
  return visit([](const auto& m) { return m.pull_off(); });
}
AsperityState AsperityModel::landing() const noexcept {
  return visit([](const auto& m) { return m.landing(); });
}
AsperityState AsperityModel::jump_out_state() const noexcept {
  return visit([](const auto& m) { return m.jump_out_state(); });
}
AsperityState AsperityModel::jump_in_state() const noexcept {
  return visit([](const auto& m) { return m.jump_in_state(); });
}

AsperityState AsperityModel::state(Branch b, double c) const {
  return visit([&](const auto& m) { return b == Branch::approach ? m.approach(c) : m.withdrawal(c); });
}

void AsperityModel::evaluate(Branch b, const double* c, std::size_t n, double* q, double* a) const {
  if (const TableAsperity* t = table_model()) {
    if (b == Branch::approach)
      t->approach(c, n, q, a);
    else
      t->withdrawal(c, n, q, a);
    return;
  }
  // The other models have scalar calls only: validate everything first (their messages), then evaluate.
  if (n > 0 && c == nullptr) detail::fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(c[i]) && c[i] <= max_c_over_rho)) (void)approach(c[i]);  // throws the model's message
  visit([&](const auto& m) {
    for (std::size_t i = 0; i < n; ++i) {
      const AsperityState s = b == Branch::approach ? m.approach(c[i]) : m.withdrawal(c[i]);
      if (q) q[i] = s.q_over_Estar_rho2;
      if (a) a[i] = s.a_over_rho;
    }
  });
}

AsperityState AsperityModel::step(ContactHistory& h, double c) const {
  return visit([&](const auto& m) { return adhroll::step(m, h, c); });
}

}  // namespace adhroll
