// The run-time choice of asperity model (adhroll/model.hpp).
#include "adhroll/model.hpp"

#include <cmath>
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

ModelSource AsperityModel::source() const noexcept {
  if (const TableAsperity* t = table_model())
    return t->uses_exact_fallback() ? ModelSource::table_or_exact : ModelSource::table;
  return ModelSource::exact;
}

bool AsperityModel::evaluates_exactly() const noexcept { return source() != ModelSource::table; }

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
  // The exact model has scalar calls only: validate everything first (its messages), then evaluate.
  const ExactAsperity& e = *exact_model();
  if (n > 0 && c == nullptr) detail::fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(c[i]) && c[i] <= max_c_over_rho)) (void)e.approach(c[i]);  // throws the model's message
  for (std::size_t i = 0; i < n; ++i) {
    const AsperityState s = b == Branch::approach ? e.approach(c[i]) : e.withdrawal(c[i]);
    if (q) q[i] = s.q_over_Estar_rho2;
    if (a) a[i] = s.a_over_rho;
  }
}

AsperityState AsperityModel::step(ContactHistory& h, double c) const {
  return visit([&](const auto& m) { return adhroll::step(m, h, c); });
}

}  // namespace adhroll
