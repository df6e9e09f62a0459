// The public rough cylinder (adhroll/cylinder.hpp): every call validates its Evaluation, picks the engine's
// bound model once, and decides here, in one place, which of the engine's sums answers it.
#include "adhroll/cylinder.hpp"

#include <string>
#include <variant>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"

namespace adhroll {
namespace {

Cylinder::Engine make_engine(const AsperityModel& m, const Geometry& g) {
  if (const TableAsperity* t = m.table_model()) return Cylinder::Engine{m, TableCylinder(*t, g)};
  if (const ExactAsperity* e = m.exact_model()) return Cylinder::Engine{m, ExactCylinder(*e, g)};
  if (const LJAsperity* l = m.lj_model()) return Cylinder::Engine{m, BasicCylinder<LJAsperity>(*l, g)};
  return Cylinder::Engine{m, BasicCylinder<CustomAsperity>(*m.custom_model(), g)};
}

GaussianHeights heights_of(const Evaluation& e) { return GaussianHeights{e.sigma_over_R, e.n1}; }

/// f(engine) on the engine at the evaluation's lattice phase (a copy with its lattice re-tabulated when the
/// phase is not 0).
template <class Engine, class F>
decltype(auto) at_phase(const Engine& cyl, const Evaluation& e, F&& f) {
  if (e.phase == 0.0) return f(cyl);
  return f(cyl.with_phase(e.phase));
}

/// GM2007 (4.2)-(4.4): single level, or N1 over Gaussian heights; the same at every phase.
template <class Engine>
double moment_of(const Engine& cyl, double c, const Evaluation& e) {
  return e.gaussian_moment() ? cyl.moment_over_EstarR3(c, heights_of(e)) : cyl.moment_over_EstarR3(c);
}

template <class Engine>
CylinderState state_of(const Engine& cyl, double c, const Evaluation& e) {
  CylinderState s;
  if (e.phase_average)
    s = e.heights == Heights::gaussian ? cyl.phase_average(c, heights_of(e)) : cyl.phase_average(c);
  else
    s = at_phase(cyl, e, [&](const Engine& y) {
      return e.heights == Heights::gaussian ? y.state(c, heights_of(e)) : y.state(c);
    });
  s.moment_over_EstarR3 = moment_of(cyl, c, e);
  return s;
}

template <class Engine>
double load_of(const Engine& cyl, double c, const Evaluation& e) {
  if (e.phase_average)
    return e.heights == Heights::gaussian ? cyl.phase_average(c, heights_of(e)).load_over_EstarR2
                                          : cyl.phase_average_load_over_EstarR2(c);
  return at_phase(cyl, e, [&](const Engine& y) {
    return e.heights == Heights::gaussian ? y.load_over_EstarR2(c, heights_of(e)) : y.load_over_EstarR2(c);
  });
}

template <class Engine>
LoadSolutions roots_of(const Engine& cyl, double P, const Evaluation& e) {
  if (e.phase_average)
    return e.heights == Heights::gaussian ? cyl.solve_load_phase_average(P, heights_of(e))
                                          : cyl.solve_load_phase_average(P);
  return at_phase(cyl, e, [&](const Engine& y) {
    return e.heights == Heights::gaussian ? y.solve_load(P, heights_of(e)) : y.solve_load(P);
  });
}

}  // namespace

Cylinder::Cylinder(const AsperityModel& model, const Geometry& geometry)
    : engine_(std::make_shared<const Engine>(make_engine(model, geometry))) {}

const AsperityModel& Cylinder::model() const noexcept { return engine_->model; }

// The scalars are the same on both engines; read them from whichever is bound.
const Geometry& Cylinder::geometry() const noexcept {
  return std::visit([](const auto& c) -> const Geometry& { return c.geometry(); }, engine_->cylinder);
}
double Cylinder::pitch_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.pitch_over_R(); }, engine_->cylinder);
}
double Cylinder::c_r_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.c_r_over_R(); }, engine_->cylinder);
}
double Cylinder::c_l_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.c_l_over_R(); }, engine_->cylinder);
}
double Cylinder::max_c_over_R() const noexcept {
  return std::visit([](const auto& c) { return c.max_c_over_R(); }, engine_->cylinder);
}
double Cylinder::dw_over_EstarR3() const noexcept {
  return std::visit([](const auto& c) { return c.dw_over_EstarR3(); }, engine_->cylinder);
}

CylinderState Cylinder::state(double c, const Evaluation& e) const {
  validate(e);
  return std::visit([&](const auto& y) { return state_of(y, c, e); }, engine_->cylinder);
}

double Cylinder::load_over_EstarR2(double c, const Evaluation& e) const {
  validate(e);
  return std::visit([&](const auto& y) { return load_of(y, c, e); }, engine_->cylinder);
}

double Cylinder::moment_over_EstarR3(double c, const Evaluation& e) const {
  validate(e);
  return std::visit([&](const auto& y) { return moment_of(y, c, e); }, engine_->cylinder);
}

LoadSolutions Cylinder::solve_load(double P, const Evaluation& e) const {
  validate(e);
  return std::visit([&](const auto& y) { return roots_of(y, P, e); }, engine_->cylinder);
}

std::vector<ProfilePoint> Cylinder::profile(double c, const Evaluation& e) const {
  validate(e);
  if (!e.single_level())
    detail::fail(ErrorKind::bad_argument,
                 "a profile lists single-level asperities at one lattice phase: it is not defined with Gaussian "
                 "heights or the phase average");
  return std::visit([&](const auto& y) { return at_phase(y, e, [&](const auto& z) { return z.profile(c); }); },
                    engine_->cylinder);
}

namespace {
/// The Maugis-Dugdale law where its loss is the step's own (WarningLimits::min_maugis_dugdale_lambda); the
/// Lennard-Jones law is single-valued there: no loop, no loss, no moment.
void add_step_law_warning(const AsperityModel& m, std::vector<Warning>& out) {
  if (m.custom_model() || m.lj_model()) return;
  const double lam = m.lambda(), limit = WarningLimits::min_maugis_dugdale_lambda;
  if (!(lam < limit)) return;
  out.push_back(Warning{WarningKind::step_law_loss, lam, limit,
                        "lambda = " + detail::format_double(lam) + " < " + detail::format_double(limit) +
                            ": the Maugis-Dugdale loss per cycle (dw = " + detail::format_double(m.dw()) +
                            " E* rho^3) is the step law's own; the self-consistent Lennard-Jones law (mu = " +
                            detail::format_double(m.mu()) +
                            ", below its critical 0.697) has no loop here: dw = 0 and no rolling moment (law lj)"});
}
}  // namespace

std::vector<Warning> Cylinder::warnings(double c, const Evaluation& e) const {
  validate(e);
  std::vector<Warning> w = std::visit(
      [&](const auto& y) { return e.heights == Heights::gaussian ? y.warnings(c, heights_of(e)) : y.warnings(c); },
      engine_->cylinder);
  add_step_law_warning(engine_->model, w);
  return w;
}

std::vector<Warning> Cylinder::scene_warnings() const {
  std::vector<Warning> w = std::visit([](const auto& y) { return y.scene_warnings(); }, engine_->cylinder);
  add_step_law_warning(engine_->model, w);
  return w;
}

PhaseRange Cylinder::phase_range(double P) const {
  return std::visit([&](const auto& y) { return y.phase_range(P); }, engine_->cylinder);
}

}  // namespace adhroll
