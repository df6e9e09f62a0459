// SI units over the rho-unit asperity and the R-unit cylinder (adhroll/si.hpp).
#include "adhroll/si.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/check.hpp"

namespace adhroll::si {
namespace {

using boost::math::double_constants::pi;

using detail::format_double;

/// The shortest decimal that reads back as v (SI inputs are shown as the user typed them), and its unit.
std::string with_unit(double v, const char* unit) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr) + " " + unit;
}

void require_positive_si(const char* where, const char* name, double v, const char* unit) {
  if (!(std::isfinite(v) && v > 0.0))
    detail::fail(ErrorKind::bad_argument, std::string(where) + ": " + name + " = " + with_unit(v, unit) +
                                              " is invalid: it must be finite and > 0");
}

/// The largest x with x / scale <= limit, so that the dimensionless check passes for every x <= it.
double largest_scaled(double limit, double scale) {
  double x = limit * scale;
  while (x / scale > limit) x = std::nextafter(x, -std::numeric_limits<double>::infinity());
  return x;
}

/// A product of SI inputs that must stay a normal, finite double (e.g. E* rho^3 for energies).
double checked_scale(const std::string& where, const char* name, double v) {
  if (!(std::isfinite(v) && v >= std::numeric_limits<double>::min()))
    detail::fail(ErrorKind::bad_argument, where + ": " + name + " = " + format_double(v) +
                                              " is not a normal double: the inputs' magnitudes are out of range");
  return v;
}

std::string sphere_args(double rho, double E, double w, double p0) {
  return "si::Sphere(radius = " + with_unit(rho, "m") + ", elastic_modulus = " + with_unit(E, "Pa") +
         ", work_of_adhesion = " + with_unit(w, "J/m^2") + ", cohesive_stress = " + with_unit(p0, "Pa") + ")";
}

AsperityModel bind_sphere(const AsperityTable* table, double rho, double E, double w, double p0, ModelSource source,
                          AdhesionLaw law = AdhesionLaw::maugis_dugdale) {
  const char* where = "si::Sphere";
  require_positive_si(where, "radius", rho, "m");
  require_positive_si(where, "elastic_modulus", E, "Pa");
  require_positive_si(where, "work_of_adhesion", w, "J/m^2");
  require_positive_si(where, "cohesive_stress", p0, "Pa");
  const std::string args = sphere_args(rho, E, w, p0);
  checked_scale(args, "E* rho^3 (the energy scale, J)", E * rho * rho * rho);
  // docs/model.md §2: gamma/(p0 rho) = h0/rho with h0 = w/p0, and p0/E*.
  const double gamma_bar = w / (p0 * rho), p0_bar = p0 / E;
  try {
    if (law == AdhesionLaw::lennard_jones) return AsperityModel::bind(law, source, gamma_bar, p0_bar);
    return table ? AsperityModel::bind(source, *table, gamma_bar, p0_bar)
                 : AsperityModel::bind(source, gamma_bar, p0_bar);
  } catch (const Error& e) {
    throw Error(e.kind(), args + ": " + with_hint(e, "use the table_or_exact or the exact source").what());
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Sphere

Sphere::Sphere(double radius, double E, double w, double p0, ModelSource source)
    : model_(std::make_shared<const AsperityModel>(bind_sphere(nullptr, radius, E, w, p0, source))),
      rho_(radius),
      Estar_(E),
      w_(w),
      p0_(p0) {}

Sphere::Sphere(const AsperityTable& table, double radius, double E, double w, double p0, ModelSource source)
    : model_(std::make_shared<const AsperityModel>(bind_sphere(&table, radius, E, w, p0, source))),
      rho_(radius),
      Estar_(E),
      w_(w),
      p0_(p0) {}

Sphere::Sphere(AdhesionLaw law, double radius, double E, double w, double p0, ModelSource source)
    : model_(std::make_shared<const AsperityModel>(bind_sphere(nullptr, radius, E, w, p0, source, law))),
      rho_(radius),
      Estar_(E),
      w_(w),
      p0_(p0) {}

AdhesionLaw Sphere::law() const noexcept { return model_->law(); }

double Sphere::gamma_over_p0rho() const noexcept { return model_->material().gamma_bar(); }
double Sphere::p0_over_Estar() const noexcept { return model_->material().p0_bar(); }
double Sphere::lambda() const noexcept { return model_->lambda(); }
bool Sphere::evaluates_exactly() const noexcept { return model_->evaluates_exactly(); }

double Sphere::jump_in_penetration() const noexcept { return model_->c_r() * rho_; }
double Sphere::jump_out_penetration() const noexcept { return model_->c_l() * rho_; }
double Sphere::pull_off_force() const noexcept { return model_->pull_off() * force_scale(); }
double Sphere::loss_per_cycle() const noexcept { return model_->dw() * Estar_ * rho_ * rho_ * rho_; }
double Sphere::max_penetration() const noexcept { return largest_scaled(AsperityModel::max_c_over_rho, rho_); }

namespace {
void check_penetration(double pen, double max_pen) {
  if (!(std::isfinite(pen) && pen <= max_pen))
    detail::fail(ErrorKind::bad_argument, "penetration = " + with_unit(pen, "m") +
                                              " is outside the supported range (-inf, " + with_unit(max_pen, "m") +
                                              "] (c/rho <= 10)");
}
}  // namespace

SphereState Sphere::state(double pen, Branch d) const {
  check_penetration(pen, max_penetration());
  const AsperityState s = model_->state(d, pen / rho_);
  return SphereState{pen, s.q_over_Estar_rho2 * force_scale(), s.a_over_rho * rho_};
}
double Sphere::force(double pen, Branch d) const { return state(pen, d).force; }
double Sphere::contact_radius(double pen, Branch d) const { return state(pen, d).contact_radius; }

void Sphere::evaluate(Branch d, const double* pen, std::size_t n, double* force, double* radius) const {
  if (n > 0 && pen == nullptr)
    detail::fail(ErrorKind::bad_argument, "si::Sphere batch call: penetration is null with n > 0");
  const double max_pen = max_penetration();
  for (std::size_t i = 0; i < n; ++i) check_penetration(pen[i], max_pen);
  // Chunks on the stack: rho units in, SI out, no allocation.
  constexpr std::size_t chunk = 256;
  double c[chunk], q[chunk], a[chunk];
  const double fs = force_scale();
  for (std::size_t i0 = 0; i0 < n; i0 += chunk) {
    const std::size_t m = std::min(chunk, n - i0);
    for (std::size_t k = 0; k < m; ++k) c[k] = pen[i0 + k] / rho_;
    model_->evaluate(d, c, m, force ? q : nullptr, radius ? a : nullptr);
    for (std::size_t k = 0; k < m; ++k) {
      if (force) force[i0 + k] = q[k] * fs;
      if (radius) radius[i0 + k] = a[k] * rho_;
    }
  }
}

SphereState Sphere::step(ContactHistory& h, double pen) const {
  check_penetration(pen, max_penetration());
  const AsperityState s = model_->step(h, pen / rho_);
  return SphereState{pen, s.q_over_Estar_rho2 * force_scale(), s.a_over_rho * rho_};
}

// ---------------------------------------------------------------------------------------------------
// Cylinder

namespace {
adhroll::Cylinder bind_cylinder(const Sphere& s, double R, long long N, double phase) {
  require_positive_si("si::Cylinder", "radius", R, "m");
  const std::string args = "si::Cylinder(radius = " + with_unit(R, "m") + ", N = " + std::to_string(N) +
                           (phase != 0.0 ? ", phase = " + format_double(phase) : std::string()) +
                           ", asperity radius = " + with_unit(s.radius(), "m") + ")";
  checked_scale(args, "E* R^3 (the moment scale, N m)", s.elastic_modulus() * R * R * R);
  try {
    validate(adhroll::Evaluation{Heights::single, 0.0, GaussianN1::shifted_by_c_r, phase, false});
    return adhroll::Cylinder(s.model(), Geometry{s.radius() / R, N});
  } catch (const Error& e) {
    throw Error(e.kind(), args + ": " + e.what());
  }
}

void check_cylinder_penetration(double pen, double max_pen) {
  if (!std::isfinite(pen) || pen > max_pen)
    detail::fail(ErrorKind::bad_argument, "si::Cylinder: penetration = " + with_unit(pen, "m") +
                                              " is outside the supported range (-inf, " + with_unit(max_pen, "m") +
                                              "]");
}

/// Runs f, an R-unit call at penetration pen with heights sigma, with its errors prefixed by the SI values.
template <class F>
auto in_si(double pen, double sigma, F&& f) {
  try {
    return f();
  } catch (const Error& e) {
    throw Error(e.kind(), "si::Cylinder: penetration = " + with_unit(pen, "m") + ", sigma = " + with_unit(sigma, "m") +
                              ": " + e.what());
  }
}
}  // namespace

Cylinder::Cylinder(const Sphere& asperity, double radius, long long N, double phase)
    : sphere_(asperity),
      cyl_(bind_cylinder(asperity, radius, N, phase)),
      R_(radius),
      Estar_(asperity.elastic_modulus()),
      phase_(phase) {}

long long Cylinder::asperities_per_ring() const noexcept { return cyl_.geometry().N; }
double Cylinder::ring_length() const noexcept { return 2.0 * pi * R_ / static_cast<double>(asperities_per_ring()); }
double Cylinder::max_penetration() const noexcept { return largest_scaled(cyl_.max_c_over_R(), R_); }

adhroll::Evaluation Cylinder::in_R_units(double pen, const Evaluation& e) const {
  check_cylinder_penetration(pen, max_penetration());
  if (!(std::isfinite(e.sigma) && e.sigma >= 0.0))
    detail::fail(ErrorKind::bad_argument, "si::Cylinder: sigma = " + with_unit(e.sigma, "m") +
                                              " is invalid: it must be finite and >= 0 (0: single-level heights)");
  return adhroll::Evaluation{e.heights, e.sigma / R_, e.n1, phase_, e.phase_average};
}

/// An R-unit state in SI units.
CylinderState Cylinder::scaled(const adhroll::CylinderState& s) const {
  const double l = ring_length(), R2 = R_ * R_;
  CylinderState out;
  out.penetration = s.c_over_R * R_;
  out.load_per_ring = s.load_over_EstarR2 * Estar_ * R2;
  out.load_per_length = out.load_per_ring / l;
  out.moment_per_ring = s.moment_over_EstarR3 * Estar_ * R2 * R_;
  out.moment_per_length = out.moment_per_ring / l;
  out.N_r = s.N_r;
  out.N_l = s.N_l;
  out.real_area_per_ring = s.real_area_over_R2 * R2;
  out.nominal_area_per_ring = s.nominal_area_over_R2 * R2;
  return out;
}

CylinderState Cylinder::state(double pen, const Evaluation& e) const {
  const adhroll::Evaluation r = in_R_units(pen, e);
  return scaled(in_si(pen, e.sigma, [&] { return cyl_.state(pen / R_, r); }));
}

double Cylinder::load_per_length(double pen, const Evaluation& e) const {
  const adhroll::Evaluation r = in_R_units(pen, e);
  return in_si(pen, e.sigma, [&] { return cyl_.load_over_EstarR2(pen / R_, r); }) * Estar_ * R_ * R_ / ring_length();
}

double Cylinder::moment_per_length(double pen, const Evaluation& e) const {
  const adhroll::Evaluation r = in_R_units(pen, e);
  return in_si(pen, e.sigma, [&] { return cyl_.moment_over_EstarR3(pen / R_, r); }) * Estar_ * R_ * R_ * R_ /
         ring_length();
}

std::vector<Warning> Cylinder::warnings(double pen, const Evaluation& e) const {
  const adhroll::Evaluation r = in_R_units(pen, e);
  return in_si(pen, e.sigma, [&] { return cyl_.warnings(pen / R_, r); });
}

PhaseRange Cylinder::phase_range(double W) const {
  if (!std::isfinite(W))
    detail::fail(ErrorKind::bad_argument,
                 "si::Cylinder: load_per_length = " + with_unit(W, "N/m") + " is invalid: it must be finite");
  const double l = ring_length(), scale = Estar_ * R_ * R_;
  const adhroll::PhaseRange r = cyl_.phase_range(W * l / scale);  // P/(E* R^2) per ring
  PhaseRange out;
  out.load_per_length = W;
  out.reached = r.reached;
  if (!r.reached) return out;
  out.penetration_min = r.c_min_over_R * R_;
  out.penetration_max = r.c_max_over_R * R_;
  out.phase_at_min = r.phase_at_min;
  out.phase_at_max = r.phase_at_max;
  return out;
}

CylinderState Cylinder::at_load(double W, const Evaluation& e) const {
  if (!(std::isfinite(W) && W > 0.0))
    detail::fail(ErrorKind::bad_argument, "si::Cylinder: load_per_length = " + with_unit(W, "N/m") +
                                              " is invalid: it must be finite and > 0 (a cylinder lowered under a "
                                              "zero or tensile load never reaches contact)");
  const adhroll::Evaluation r = in_R_units(0.0, e);
  const double l = ring_length(), scale = Estar_ * R_ * R_;
  const double P = W * l / scale;  // P/(E* R^2) per ring
  const LoadSolutions sol = cyl_.solve_load(P, r);
  const std::string load = "load_per_length = " + with_unit(W, "N/m") + " (P/(E* R^2) = " + format_double(P) + ")";
  const auto jumps = [&] {
    std::string s;
    for (const LoadGap& g : sol.gaps)
      s += (s.empty() ? "" : "; ") + std::string("P/l jumps from ") +
           with_unit(g.load_below_over_EstarR2 * scale / l, "N/m") + " to " +
           with_unit(g.load_above_over_EstarR2 * scale / l, "N/m") + " at c = " + with_unit(g.c_over_R * R_, "m");
    return s;
  };
  if (sol.c_over_R.empty())
    detail::fail(
        ErrorKind::bad_argument,
        "si::Cylinder: " + load + " is never reached up to the largest supported penetration " +
            with_unit(max_penetration(), "m") +
            (sol.gaps.empty() ? std::string(": P(c) stays below it") : ": it falls in a jump of P(c): " + jumps()));
  const double c = sol.c_over_R.front();
  if (!sol.gaps.empty() && sol.gaps.front().c_over_R < c)
    detail::fail(ErrorKind::bad_argument,
                 "si::Cylinder: " + load +
                     " is first met where P(c) jumps over it, so no equilibrium is reached when "
                     "the cylinder is lowered under it (" +
                     jumps() + "; the smallest equilibrium above is c = " + with_unit(c * R_, "m") + ")");
  return scaled(cyl_.state(c, r));
}

double Cylinder::rolling_resistance(double W, const Evaluation& e) const {
  const CylinderState s = at_load(W, e);
  return s.moment_per_ring /
         (s.load_per_ring * R_);  // mu_r = M/(P R): docs/model.md §7's moment per unit load and radius
}

// ---------------------------------------------------------------------------------------------------
// Maugis' parameter, and the sphere's curve by its contact radius

// --- RoughSphere ----------------------------------------------------------------------------------------------

namespace {
adhroll::RoughSphere bind_rough_sphere(const Sphere& s, double R, double eta) {
  const char* where = "si::RoughSphere";
  require_positive_si(where, "radius", R, "m");
  require_positive_si(where, "asperity_density", eta, "1/m^2");
  const std::string args = "si::RoughSphere(radius = " + with_unit(R, "m") +
                           ", asperity_density = " + with_unit(eta, "1/m^2") +
                           ", tip radius = " + with_unit(s.radius(), "m") + ")";
  checked_scale(args, "E* R^3 (the moment scale, N m)", s.elastic_modulus() * R * R * R);
  try {
    return adhroll::RoughSphere(s.model(), SphereGeometry{s.radius() / R, eta * R * R});  // ETA = eta R^2
  } catch (const Error& e) {
    throw Error(e.kind(), args + ": " + e.what());
  }
}
}  // namespace

RoughSphere::RoughSphere(const Sphere& asperity, double radius, double asperity_density)
    : sphere_(asperity),
      sp_(bind_rough_sphere(asperity, radius, asperity_density)),
      R_(radius),
      eta_(asperity_density),
      Estar_(asperity.elastic_modulus()) {}

double RoughSphere::max_penetration() const noexcept { return largest_scaled(sp_.max_c_over_R(), R_); }

adhroll::Evaluation RoughSphere::in_R_units(double pen, double sigma) const {
  if (!std::isfinite(pen) || pen > max_penetration())
    detail::fail(ErrorKind::bad_argument, "si::RoughSphere: penetration = " + with_unit(pen, "m") +
                                              " is outside the supported range (-inf, " +
                                              with_unit(max_penetration(), "m") + "]");
  if (!(std::isfinite(sigma) && sigma >= 0.0))
    detail::fail(ErrorKind::bad_argument, "si::RoughSphere: sigma = " + with_unit(sigma, "m") +
                                              " is invalid: it must be finite and >= 0 (0: single-level heights)");
  adhroll::Evaluation e;
  if (sigma > 0.0) e.heights = Heights::gaussian, e.sigma_over_R = sigma / R_;
  return e;
}

RoughSphereState RoughSphere::scaled(const adhroll::SphereState& s) const {
  const double F = Estar_ * R_ * R_;
  RoughSphereState r;
  r.penetration = s.c_over_R * R_;
  r.force = s.load_over_EstarR2 * F;
  r.moment = s.moment_over_EstarR3 * F * R_;
  r.real_area = s.real_area_over_R2 * R_ * R_;
  r.N = s.N;
  r.mu_r = s.mu_r;  // M/(P R) is dimensionless
  return r;
}

RoughSphereState RoughSphere::state(double pen, double sigma) const {
  const adhroll::Evaluation e = in_R_units(pen, sigma);
  try {
    return scaled(sp_.state(pen / R_, Motion::rolling(), e));
  } catch (const Error& x) {
    throw Error(x.kind(), "si::RoughSphere: penetration = " + with_unit(pen, "m") +
                              ", sigma = " + with_unit(sigma, "m") + ": " + x.what());
  }
}

RoughSphereState RoughSphere::at_load(double force, double sigma) const {
  if (!(std::isfinite(force) && force > 0.0))
    detail::fail(ErrorKind::bad_argument, "si::RoughSphere: force = " + with_unit(force, "N") +
                                              " is invalid: it must be finite and > 0 (compressive)");
  const adhroll::Evaluation e = in_R_units(0.0, sigma);
  const double P = force / (Estar_ * R_ * R_);  // P/(E* R^2)
  LoadSolutions sol;
  try {
    sol = sp_.solve_load(P, Motion::rolling(), e);
  } catch (const Error& x) {
    throw Error(x.kind(), "si::RoughSphere: force = " + with_unit(force, "N") + ", sigma = " + with_unit(sigma, "m") +
                              ": " + x.what());
  }
  if (sol.c_over_R.empty())
    detail::fail(ErrorKind::bad_argument,
                 "si::RoughSphere: force = " + with_unit(force, "N") + " (P/(E* R^2) = " + format_double(P) +
                     ") is not reached up to the largest supported penetration " + with_unit(max_penetration(), "m"));
  return scaled(sp_.state(sol.c_over_R.back(), Motion::rolling(), e));  // the rising side's root
}

double RoughSphere::rolling_resistance(double force, double sigma) const {
  const RoughSphereState s = at_load(force, sigma);
  return s.mu_r.value_or(0.0);  // P > 0 at a compressive load's root: mu_r is defined
}

std::vector<SphereWarning> RoughSphere::warnings(double pen, double sigma) const {
  const adhroll::Evaluation e = in_R_units(pen, sigma);
  return sp_.warnings(pen / R_, Motion::rolling(), e);
}

double maugis_parameter(double radius, double E, double w, double p0) {
  const char* where = "si::maugis_parameter";
  require_positive_si(where, "radius", radius, "m");
  require_positive_si(where, "elastic_modulus", E, "Pa");
  require_positive_si(where, "work_of_adhesion", w, "J/m^2");
  require_positive_si(where, "cohesive_stress", p0, "Pa");
  // The sphere's gamma/(p0 rho) and p0/E* (docs/model.md §2), so that lambda is the one the sphere binds.
  return maugis_lambda(w / (p0 * radius), p0 / E);
}

double cohesive_stress(double lambda, double radius, double E, double w) {
  const char* where = "si::cohesive_stress";
  if (!(std::isfinite(lambda) && lambda > 0.0))
    detail::fail(ErrorKind::bad_argument, std::string(where) + ": maugis_parameter = " + format_double(lambda) +
                                              " is invalid: it must be finite and > 0");
  require_positive_si(where, "radius", radius, "m");
  require_positive_si(where, "elastic_modulus", E, "Pa");
  require_positive_si(where, "work_of_adhesion", w, "J/m^2");
  // docs/model.md §2: lambda = 2 p0 (9 rho/(16 pi w E*^2))^(1/3), solved for p0; E*^(2/3) taken apart so that
  // E*^2 cannot overflow.
  const double p0 = 0.5 * lambda * std::cbrt(16.0 * pi * w / (9.0 * radius)) * std::cbrt(E) * std::cbrt(E);
  return checked_scale(std::string(where) + "(maugis_parameter = " + format_double(lambda) +
                           ", radius = " + with_unit(radius, "m") + ", elastic_modulus = " + with_unit(E, "Pa") +
                           ", work_of_adhesion = " + with_unit(w, "J/m^2") + ")",
                       "cohesive_stress", p0);
}

namespace {
void check_contact_radius(double a) {
  if (!(std::isfinite(a) && a >= 0.0))
    detail::fail(ErrorKind::bad_argument,
                 "si::Sphere: contact_radius = " + with_unit(a, "m") + " is invalid: it must be finite and >= 0");
}
}  // namespace

void Sphere::at_contact_radius(const double* a, std::size_t n, double* pen, double* force) const {
  if (n > 0 && a == nullptr)
    detail::fail(ErrorKind::bad_argument, "si::Sphere batch call: contact_radius is null with n > 0");
  for (std::size_t i = 0; i < n; ++i) check_contact_radius(a[i]);
  if (n == 0) return;
  // The parametric curve is the exact model's; a table-bound sphere binds it once per call.
  const ExactAsperity* bound = model_->exact_model();
  const ExactAsperity own = bound ? *bound : ExactAsperity(model_->material());
  const double fs = force_scale();
  for (std::size_t i = 0; i < n; ++i) {
    const AsperityState s = own.at_contact_radius(a[i] / rho_);
    if (pen) pen[i] = s.c_over_rho * rho_;
    if (force) force[i] = s.q_over_Estar_rho2 * fs;
  }
}

SphereState Sphere::at_contact_radius(double a) const {
  SphereState s;
  s.contact_radius = a;
  at_contact_radius(&a, 1, &s.penetration, &s.force);
  return s;
}

}  // namespace adhroll::si
