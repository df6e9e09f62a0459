// The run-time choice of asperity model (adhroll/detail/any_model.hpp).
#include "adhroll/detail/any_model.hpp"

#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"

namespace adhroll::detail {

AnyAsperity AnyAsperity::bind(const AsperityTable* table, double g, double p, Fallback fallback, const char* hint) {
  if (!table) return AnyAsperity(ExactAsperity(Material(g, p)));
  try {
    return AnyAsperity(table->asperity(g, p, fallback));
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::out_of_domain || !hint) throw;
    // AsperityTable's message ends with the C++ way to ask for the fallback; say it the caller's way.
    std::string what = e.what();
    const std::string cxx = "(pass Fallback::exact to use the exact model)";
    const std::string own = std::string("(pass ") + hint + " to use the exact model)";
    const std::size_t at = what.find(cxx);
    if (at == std::string::npos)
      what += " " + own;
    else
      what.replace(at, cxx.size(), own);
    throw Error(e.kind(), what);
  }
}

bool AnyAsperity::evaluates_exactly() const noexcept {
  return is_exact_model() || std::get<TableAsperity>(m_).uses_exact_fallback();
}

const Material& AnyAsperity::material() const noexcept {
  return std::visit([](const auto& m) -> const Material& { return m.material(); }, m_);
}
double AnyAsperity::lambda() const noexcept {
  return std::visit([](const auto& m) { return m.lambda(); }, m_);
}
double AnyAsperity::c_r() const noexcept {
  return std::visit([](const auto& m) { return m.c_r(); }, m_);
}
double AnyAsperity::c_l() const noexcept {
  return std::visit([](const auto& m) { return m.c_l(); }, m_);
}
double AnyAsperity::dw() const noexcept {
  return std::visit([](const auto& m) { return m.dw(); }, m_);
}
double AnyAsperity::pull_off() const noexcept {
  return std::visit([](const auto& m) { return m.pull_off(); }, m_);
}
AsperityState AnyAsperity::landing() const noexcept {
  return std::visit([](const auto& m) { return m.landing(); }, m_);
}

AsperityState AnyAsperity::approach(double c) const {
  return std::visit([c](const auto& m) { return m.approach(c); }, m_);
}
AsperityState AnyAsperity::withdrawal(double c) const {
  return std::visit([c](const auto& m) { return m.withdrawal(c); }, m_);
}

void AnyAsperity::evaluate(Branch d, const double* c, std::size_t n, double* q, double* a) const {
  if (const TableAsperity* t = std::get_if<TableAsperity>(&m_)) {
    if (d == Branch::approach)
      t->approach(c, n, q, a);
    else
      t->withdrawal(c, n, q, a);
    return;
  }
  // The exact model has scalar calls only: validate everything first (its messages), then evaluate.
  const ExactAsperity& e = std::get<ExactAsperity>(m_);
  if (n > 0 && c == nullptr) fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(c[i]) && c[i] <= max_c_over_rho)) (void)e.approach(c[i]);  // throws the model's message
  for (std::size_t i = 0; i < n; ++i) {
    const AsperityState s = d == Branch::approach ? e.approach(c[i]) : e.withdrawal(c[i]);
    if (q) q[i] = s.q_over_Estar_rho2;
    if (a) a[i] = s.a_over_rho;
  }
}

AsperityState AnyAsperity::step(ContactHistory& h, double c) const {
  return std::visit([&](const auto& m) { return adhroll::step(m, h, c); }, m_);
}

namespace {
AnyCylinder::Variant make_cylinder(const AnyAsperity& a, const Geometry& g) {
  if (const TableAsperity* t = std::get_if<TableAsperity>(&a.variant())) return BasicCylinder<TableAsperity>(*t, g);
  return BasicCylinder<ExactAsperity>(std::get<ExactAsperity>(a.variant()), g);
}

void check_sigma(double sigma_over_R) {
  if (!(std::isfinite(sigma_over_R) && sigma_over_R >= 0.0))
    fail(ErrorKind::bad_argument, "sigma/R = " + format_double(sigma_over_R) +
                                      " is invalid: it must be finite and >= 0 (0: single-level heights)");
}

MeanCylinderState as_mean(const CylinderState& s) {
  MeanCylinderState m;
  m.c_over_R = s.c_over_R;
  m.load_over_EstarR2 = s.load_over_EstarR2;
  m.N_r = static_cast<double>(s.N_r);
  m.N_l = static_cast<double>(s.N_l);
  m.real_area_over_R2 = s.real_area_over_R2;
  m.nominal_area_over_R2 = s.nominal_area_over_R2;
  return m;
}
}  // namespace

AnyCylinder::AnyCylinder(const AnyAsperity& a, const Geometry& g) : c_(make_cylinder(a, g)) {}

const Geometry& AnyCylinder::geometry() const noexcept {
  return std::visit([](const auto& c) -> const Geometry& { return c.geometry(); }, c_);
}
double AnyCylinder::c_r_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.c_r_over_R(); }, c_);
}
double AnyCylinder::c_l_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.c_l_over_R(); }, c_);
}
double AnyCylinder::max_c_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.max_c_over_R(); }, c_);
}
double AnyCylinder::dw_over_EstarR3() const noexcept {
  return std::visit([](const auto& c) { return c.dw_over_EstarR3(); }, c_);
}

CylinderState AnyCylinder::state(double c_over_R) const {
  return std::visit([c_over_R](const auto& c) { return c.state(c_over_R); }, c_);
}
double AnyCylinder::load_over_EstarR2(double c_over_R) const {
  return std::visit([c_over_R](const auto& c) { return c.load_over_EstarR2(c_over_R); }, c_);
}
double AnyCylinder::moment_over_EstarR3(double c_over_R, double sigma_over_R) const {
  check_sigma(sigma_over_R);
  return std::visit(
      [&](const auto& c) {
        return sigma_over_R == 0.0 ? c.moment_over_EstarR3(c_over_R)
                                   : c.moment_over_EstarR3(c_over_R, GaussianHeights{sigma_over_R});
      },
      c_);
}
LoadSolutions AnyCylinder::solve_load(double P) const {
  return std::visit([P](const auto& c) { return c.solve_load(P); }, c_);
}

void AnyCylinder::check(const Averaging& m) const {
  check_sigma(m.sigma_over_R);
  if (m.phase_average && geometry().phase != 0.0)
    fail(ErrorKind::bad_argument,
         "the phase average is refused on a cylinder at lattice phase = " + format_double(geometry().phase) +
             ": it averages over every phase (make the cylinder at phase 0)");
}

MeanCylinderState AnyCylinder::mean_state(double c_over_R, const Averaging& m) const {
  check(m);
  if (m.single()) return as_mean(state(c_over_R));
  return std::visit(
      [&](const auto& c) {
        const GaussianHeights h{m.sigma_over_R};
        if (!m.phase_average) return c.state(c_over_R, h);
        return m.sigma_over_R == 0.0 ? c.phase_average(c_over_R) : c.phase_average(c_over_R, h);
      },
      c_);
}

double AnyCylinder::load_over_EstarR2(double c_over_R, const Averaging& m) const {
  check(m);
  if (m.single()) return load_over_EstarR2(c_over_R);
  return std::visit(
      [&](const auto& c) {
        const GaussianHeights h{m.sigma_over_R};
        if (!m.phase_average) return c.load_over_EstarR2(c_over_R, h);
        return m.sigma_over_R == 0.0 ? c.phase_average_load_over_EstarR2(c_over_R)
                                     : c.phase_average(c_over_R, h).load_over_EstarR2;
      },
      c_);
}

LoadSolutions AnyCylinder::solve_load(double P, const Averaging& m) const {
  check(m);
  return std::visit(
      [&](const auto& c) {
        const GaussianHeights h{m.sigma_over_R};
        if (m.phase_average)
          return m.sigma_over_R == 0.0 ? c.solve_load_phase_average(P) : c.solve_load_phase_average(P, h);
        return m.sigma_over_R == 0.0 ? c.solve_load(P) : c.solve_load(P, h);
      },
      c_);
}

PhaseRange AnyCylinder::phase_range(double P) const {
  return std::visit([P](const auto& c) { return c.phase_range(P); }, c_);
}

std::vector<Warning> AnyCylinder::warnings(double c_over_R, double sigma_over_R) const {
  check_sigma(sigma_over_R);
  return std::visit(
      [&](const auto& c) {
        return sigma_over_R == 0.0 ? c.warnings(c_over_R) : c.warnings(c_over_R, GaussianHeights{sigma_over_R});
      },
      c_);
}

std::vector<Warning> AnyCylinder::scene_warnings() const {
  return std::visit([](const auto& c) { return c.scene_warnings(); }, c_);
}

}  // namespace adhroll::detail
