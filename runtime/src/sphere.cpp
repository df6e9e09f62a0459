// The rough sphere (adhroll/sphere.hpp; docs/model.md §12): states in the three motions, their expectations over
// Gaussian heights, the inverse at a load and the warnings, all from the bound curves (detail/sphere_impl.hpp),
// which the two constructors build for the table and the exact model. The reduced DEM contact is in
// src/sphere_contact.cpp.
#include "adhroll/sphere.hpp"

#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/roots.hpp"
#include "adhroll/detail/sphere_impl.hpp"

namespace adhroll {

namespace detail {

SphereSums rolling_sums(const SphereCurves& c, double x) {
  // docs/model.md §12, rolling: the disc d >= c^r (both halves on the stable branch) and the trailing crescent
  // c^l <= d < c^r, |y| <= y_m, weighted on each ring by its arc 2 arcsin(y_m/r) = 2 arctan(s/sqrt(c^r - u)).
  using boost::math::double_constants::pi;
  SphereSums r;
  const double A = x - c.c_r;
  if (!(A >= 0.0)) return r;
  const double s = std::sqrt(A);
  const SphereBranchValues b = c.branch(x);
  double cr[4];
  c.crescent_at(s, cr);
  r.P = 2.0 * pi * (b.G - c.G_r) + 2.0 * cr[0];
  r.S = pi * (2.0 * pi * (b.H - c.H_r) + 2.0 * cr[1]);
  // The crescent's area: 2 int_A^B arcsin sqrt(A/w) dw = 2 [B arcsin sqrt(A/B) + sqrt(A (B - A)) - (pi/2) A]
  // with B = c - c^l, tabulated with the crescent's integrals.
  r.N = 2.0 * pi * A + cr[3];
  r.M = 2.0 * boost::math::double_constants::root_two * s * c.dw;  // M = 2 eta R y_m dw, y_m^2 = 2 R (c - c^r)
  return r;
}

SphereSums approach_sums(const SphereCurves& c, double x) {
  // docs/model.md §12, approach: the disc d >= c^r on the stable branch, 2 pi int_{c^r}^{c} f du.
  using boost::math::double_constants::pi;
  SphereSums r;
  const double A = x - c.c_r;
  if (!(A >= 0.0)) return r;
  const SphereBranchValues b = c.branch(x);
  r.P = 2.0 * pi * (b.G - c.G_r);
  r.S = 2.0 * pi * pi * (b.H - c.H_r);
  r.N = 2.0 * pi * A;
  return r;
}

SphereSums withdrawal_sums(const SphereCurves& c, double x, double x_max) {
  // docs/model.md §12, withdrawal after pressing to x_max: the disc u >= L = max(c^l, c - (c_max - c^r)).
  using boost::math::double_constants::pi;
  SphereSums r;
  if (!(x_max >= c.c_r && x >= c.c_l)) return r;
  const double L = std::max(c.c_l, x - (x_max - c.c_r));
  if (!(x > L)) return r;
  const SphereBranchValues b = c.branch(x);
  double GL = 0, HL = 0;  // G(c^l) = H(c^l) = 0
  if (L > c.c_l) {
    const SphereBranchValues bl = c.branch(L);
    GL = bl.G, HL = bl.H;
  }
  r.P = 2.0 * pi * (b.G - GL);
  r.S = 2.0 * pi * pi * (b.H - HL);
  r.N = 2.0 * pi * (x - L);
  return r;
}

SphereSums single_sums(const SphereCurves& c, MotionKind k, double x, double x_max) {
  switch (k) {
    case MotionKind::rolling: return rolling_sums(c, x);
    case MotionKind::approach: return approach_sums(c, x);
    case MotionKind::withdrawal: return withdrawal_sums(c, x, x_max);
  }
  return SphereSums{};
}

namespace {

/// Sums as a value for Gauss-Kronrod: the four integrands on the same nodes.
SphereSums operator+(SphereSums a, const SphereSums& b) {
  a.P += b.P, a.S += b.S, a.N += b.N, a.M += b.M;
  return a;
}
SphereSums operator*(double w, SphereSums a) {
  a.P *= w, a.S *= w, a.N *= w, a.M *= w;
  return a;
}

/// K15 and G7 on [a, b] of a SphereSums-valued g; err receives |K15 - G7| of the load, L1 its int |P|.
template <class G>
SphereSums kronrod15(const G& g, double a, double b, double& err, double& L1) {
  using Rule = boost::math::quadrature::gauss_kronrod<double, 15>;
  using Gauss = boost::math::quadrature::gauss<double, 7>;
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  const auto& x = Rule::abscissa();
  const auto& wk = Rule::weights();
  const auto& wg = Gauss::weights();
  SphereSums k, gs;
  double l1 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const bool gauss_node = i % 2 == 0;  // the K15 abscissae at even indices are G7's (x[0] = 0)
    const int reps = x[i] == 0.0 ? 1 : 2;
    for (int r = 0; r < reps; ++r) {
      const SphereSums v = g(r == 0 ? m + h * x[i] : m - h * x[i]);
      k = k + (h * wk[i]) * v;
      l1 += h * wk[i] * std::fabs(v.P);
      if (gauss_node) gs = gs + (h * wg[i / 2]) * v;
    }
  }
  err = std::fabs(k.P - gs.P);
  L1 = l1;
  return k;
}

/// A panel is accepted once |K15 - G7| is below this fraction of its own L1 norm: the single-level load near its
/// threshold is a difference of running integrals, G(c) - G(c^r), whose rounding (an ulp of G) is ~1e-11 of the
/// load there, so a finer tolerance would bisect on rounding.
constexpr double kPanelFloor = 1e-10;

/// Adaptive K15 on [a, b] to the absolute tolerance abs_tol on the load (bisecting while |K15 - G7| exceeds it and
/// kPanelFloor of the panel's L1 norm, each half to half of it); adds the error estimate of the load to err.
template <class G>
SphereSums integrate_sums(const G& g, double a, double b, double abs_tol, double& err, int depth = 30) {
  if (!(b > a)) return SphereSums{};
  double e = 0, L1 = 0;
  const SphereSums v = kronrod15(g, a, b, e, L1);
  const double m = 0.5 * (a + b);
  if (e <= abs_tol || e <= kPanelFloor * L1 || depth == 0 || !(m > a && b > m)) {
    err += e;
    return v;
  }
  return integrate_sums(g, a, m, 0.5 * abs_tol, err, depth - 1) +
         integrate_sums(g, m, b, 0.5 * abs_tol, err, depth - 1);
}

constexpr double kHeightTolerance = 1e-11;  // of the L1 norm of the load's integrand over the heights
constexpr double kHeightCut = kSphereHeightCut;

}  // namespace

SphereSums gaussian_sums(const SphereCurves& c, MotionKind k, double x, double x_max, double sig, double& err) {
  // E[F(c + sigma z)] over z ~ N(0, 1) (docs/model.md §12): an asperity raised by sigma z behaves as at the
  // sphere penetration c + sigma z (and c_max + sigma z). Nothing interacts below z0, where the single-level
  // sums start (like sqrt(c - c^r) when rolling, linearly otherwise).
  double thr = c.c_r;
  if (k == MotionKind::withdrawal) {
    if (!(x_max + kHeightCut * sig >= c.c_r)) return SphereSums{};
    thr = std::max(c.c_l, x - (x_max - c.c_r));
  }
  const double z0 = std::max(-kHeightCut, (thr - x) / sig);
  if (!(z0 < kHeightCut)) return SphereSums{};
  const auto g = [&](double z) { return normal_pdf_sphere(z) * single_sums(c, k, x + sig * z, x_max + sig * z); };
  // On the first panel the penetration is taken from the threshold, thr + sigma tau^2, not from z0 + tau^2, which
  // near the cut (z0 ~ 8) would resolve tau^2 only to an ulp of 8.
  const double from = z0 > -kHeightCut ? thr : x + sig * z0;
  const auto h = [&](double tau) {
    const double xz = from + sig * tau * tau;
    return (2.0 * tau * normal_pdf_sphere(z0 + tau * tau)) * single_sums(c, k, xz, x_max + (xz - x));
  };
  // The panels: [z0, z0 + 2] in tau (unless the cut starts it), then z in widths of 2 up to the cut.
  struct Panel {
    double a, b;
    bool tau;
  };
  Panel panels[10];
  int n = 0;
  const double z1 = std::min(z0 + 2.0, kHeightCut);
  panels[n++] = z0 > -kHeightCut ? Panel{0.0, std::sqrt(z1 - z0), true} : Panel{z0, z1, false};
  for (double a = z1; a < kHeightCut && n < 10; a += 2.0) panels[n++] = Panel{a, std::min(a + 2.0, kHeightCut), false};
  // The tolerance is absolute: kHeightTolerance of the load's L1 norm over all panels as K15 first sees it, but
  // never below that of a millionth of 2 pi dw (the hanging crescent's scale). Near the threshold penetrations
  // are resolved only to an ulp of c^r, which makes the integrand noisy where it is tiny; the floor keeps a state
  // whose heights barely reach the threshold (c + 8 sigma ~ c^r) from being refined on that noise.
  double L1 = 0;
  for (int i = 0; i < n; ++i) {
    double e = 0, l = 0;
    if (panels[i].tau)
      kronrod15(h, panels[i].a, panels[i].b, e, l);
    else
      kronrod15(g, panels[i].a, panels[i].b, e, l);
    L1 += l;
  }
  SphereSums v;
  if (!(L1 > 0.0)) return v;
  const double tol = kHeightTolerance * std::max(L1, 1e-6 * boost::math::double_constants::two_pi * c.dw) / n;
  for (int i = 0; i < n; ++i)
    v = v + (panels[i].tau ? integrate_sums(h, panels[i].a, panels[i].b, tol, err)
                           : integrate_sums(g, panels[i].a, panels[i].b, tol, err));
  return v;
}

}  // namespace detail

// --- names, geometry and motions --------------------------------------------------------------------------------

const char* to_string(MotionKind k) noexcept {
  switch (k) {
    case MotionKind::rolling: return "rolling";
    case MotionKind::approach: return "approach";
    case MotionKind::withdrawal: return "withdrawal";
  }
  return "?";
}

MotionKind parse_motion(const std::string& name) {
  for (MotionKind k : {MotionKind::rolling, MotionKind::approach, MotionKind::withdrawal})
    if (name == to_string(k)) return k;
  detail::fail(ErrorKind::bad_argument,
               "motion = '" + name + "' is unknown: it must be one of rolling, approach, withdrawal");
}

const char* to_string(SphereWarningKind k) noexcept {
  switch (k) {
    case SphereWarningKind::spots_overlap: return "spots_overlap";
    case SphereWarningKind::large_contact_radius: return "large_contact_radius";
    case SphereWarningKind::long_adhesive_range: return "long_adhesive_range";
    case SphereWarningKind::large_interaction_radius: return "large_interaction_radius";
  }
  return "?";
}

void validate(const SphereGeometry& g) {
  if (!(std::isfinite(g.rho_over_R) && g.rho_over_R > 0.0 && g.rho_over_R < 1.0))
    detail::fail(ErrorKind::bad_argument,
                 "rho/R = " + detail::format_double(g.rho_over_R) + " is outside the valid range (0, 1)");
  if (!(std::isfinite(g.density) && g.density > 0.0))
    detail::fail(ErrorKind::bad_argument, "asperity density eta R^2 = " + detail::format_double(g.density) +
                                              " is outside the valid range (0, inf): it must be finite and > 0");
}

// --- construction -----------------------------------------------------------------------------------------------

RoughSphere::RoughSphere(std::shared_ptr<const detail::SphereCurves> curves, const SphereGeometry& geometry)
    : curves_(std::move(curves)), geom_(geometry) {
  adhroll::validate(geom_);
  k_ = geom_.rho_over_R;
  sqrt_k_ = std::sqrt(k_);
  scale_P_ = geom_.density * k_ * k_ * k_;  // P/(E* R^2) = ETA (rho/R)^3 P(c/rho), docs/model.md §12
  scale_N_ = geom_.density * k_;
  scale_M_ = scale_P_ * sqrt_k_;
  // c/R with (c/R)/(rho/R) <= max_c_over_rho exactly as the curves will see it.
  c_max_ = curves_->max_c * k_;
  while (c_max_ / k_ > curves_->max_c) c_max_ = std::nextafter(c_max_, -std::numeric_limits<double>::infinity());
}

RoughSphere::RoughSphere(const AsperityModel& model, const SphereGeometry& geometry)
    : RoughSphere(
          (adhroll::validate(geometry), model.visit([](const auto& m) { return detail::build_sphere_curves(m); })),
          geometry) {}

RoughSphere::RoughSphere(const TableAsperity& model, const SphereGeometry& geometry)
    : RoughSphere((adhroll::validate(geometry), detail::build_sphere_curves(model)), geometry) {}

RoughSphere::RoughSphere(const ExactAsperity& model, const SphereGeometry& geometry)
    : RoughSphere((adhroll::validate(geometry), detail::build_sphere_curves(model)), geometry) {}

RoughSphere RoughSphere::with_geometry(const SphereGeometry& geometry) const { return RoughSphere(curves_, geometry); }

double RoughSphere::c_r_over_R() const noexcept { return curves_->c_r * k_; }
double RoughSphere::c_l_over_R() const noexcept { return curves_->c_l * k_; }
double RoughSphere::max_c_over_R() const noexcept { return c_max_; }
double RoughSphere::dw_over_EstarR3() const noexcept { return curves_->dw * k_ * k_ * k_; }
std::size_t RoughSphere::memory_bytes() const noexcept { return curves_->bytes(); }

// --- checks ---------------------------------------------------------------------------------------------------

void RoughSphere::check_c(double c) const {
  if (!std::isfinite(c) || c > c_max_)
    detail::fail(ErrorKind::bad_argument,
                 "c/R = " + detail::format_double(c) + " is outside the supported range (-inf, " +
                     detail::format_double(c_max_) + "] (c/rho <= " + detail::format_double(curves_->max_c) + ")");
}

void RoughSphere::validate(const Motion& m, double c) const {
  const int kind = static_cast<int>(m.kind);
  if (!(kind >= 0 && kind <= 2))
    detail::fail(ErrorKind::bad_argument,
                 "motion = " + std::to_string(kind) + " is unknown: it must be one of rolling, approach, withdrawal");
  if (m.kind != MotionKind::withdrawal) {
    if (m.c_max_over_R)
      detail::fail(ErrorKind::bad_argument, "c_max/R = " + detail::format_double(*m.c_max_over_R) +
                                                " is given with the motion " + to_string(m.kind) +
                                                ": it applies only to withdrawal");
    return;
  }
  if (!m.c_max_over_R)
    detail::fail(ErrorKind::bad_argument,
                 "motion withdrawal needs c_max/R, the penetration the sphere was pressed to (c <= c_max <= " +
                     detail::format_double(c_max_) + ")");
  const double cm = *m.c_max_over_R;
  if (!std::isfinite(cm) || cm > c_max_)
    detail::fail(ErrorKind::bad_argument,
                 "c_max/R = " + detail::format_double(cm) + " is outside the supported range (-inf, " +
                     detail::format_double(c_max_) + "] (c/rho <= " + detail::format_double(curves_->max_c) + ")");
  if (!(cm >= c))
    detail::fail(ErrorKind::bad_argument, "c_max/R = " + detail::format_double(cm) +
                                              " is below c/R = " + detail::format_double(c) +
                                              ": a withdrawal after pressing to c_max needs c <= c_max");
}

void RoughSphere::check_heights(double c, const Motion& m, const SphereHeights& h) const {
  detail::require_positive("sigma/R", h.sigma_over_R);
  const double hi = c_max_ - detail::kSphereHeightCut * h.sigma_over_R;
  const double top = m.kind == MotionKind::withdrawal && m.c_max_over_R ? *m.c_max_over_R : c;
  if (!(top <= hi))
    detail::fail(ErrorKind::bad_argument,
                 std::string(m.kind == MotionKind::withdrawal ? "c_max/R = " : "c/R = ") + detail::format_double(top) +
                     " is outside the supported range with Gaussian heights (-inf, " + detail::format_double(hi) +
                     "]: it plus 8 sigma/R (sigma/R = " + detail::format_double(h.sigma_over_R) +
                     ") must not exceed the largest supported c/R = " + detail::format_double(c_max_));
}

// --- states ---------------------------------------------------------------------------------------------------

namespace {

SphereState to_state(double c, const detail::SphereSums& s, double scale_P, double scale_N, double scale_M,
                     double sqrt_k) {
  SphereState r;
  r.c_over_R = c;
  r.load_over_EstarR2 = scale_P * s.P;
  r.real_area_over_R2 = scale_P * s.S;
  r.N = scale_N * s.N;
  r.moment_over_EstarR3 = scale_M * s.M;
  if (r.load_over_EstarR2 > 0.0) r.mu_r = sqrt_k * s.M / s.P;  // M/(P R) = (rho/R)^(1/2) M/P in rho units
  return r;
}

}  // namespace

SphereState RoughSphere::state(double c, const Motion& m) const {
  check_c(c);
  validate(m, c);
  const double x_max = m.c_max_over_R ? *m.c_max_over_R / k_ : 0.0;
  return to_state(c, detail::single_sums(*curves_, m.kind, c / k_, x_max), scale_P_, scale_N_, scale_M_, sqrt_k_);
}

SphereState RoughSphere::state(double c, const Motion& m, const SphereHeights& h) const {
  check_c(c);
  validate(m, c);
  check_heights(c, m, h);
  const double x_max = m.c_max_over_R ? *m.c_max_over_R / k_ : 0.0;
  double err = 0;
  const detail::SphereSums s = detail::gaussian_sums(*curves_, m.kind, c / k_, x_max, h.sigma_over_R / k_, err);
  SphereState r = to_state(c, s, scale_P_, scale_N_, scale_M_, sqrt_k_);
  r.load_error_over_EstarR2 = scale_P_ * err;
  return r;
}

// --- warnings -------------------------------------------------------------------------------------------------

namespace {

std::string short_number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace

std::vector<SphereWarning> RoughSphere::warnings_for(double a_rho, double radius) const {
  std::vector<SphereWarning> w;
  const double a = a_rho * k_, half_spacing = 0.5 / std::sqrt(geom_.density);  // 1/(2 sqrt(eta)) in R units
  if (a > half_spacing)
    w.push_back(SphereWarning{SphereWarningKind::spots_overlap, a, half_spacing,
                              "contact spots wider than half the mean spacing: a/R = " + short_number(a) +
                                  " > 1/(2 sqrt(eta) R) = " + short_number(half_spacing) +
                                  " (neighbouring asperities interact; the model assumes they do not)"});
  if (a_rho > SphereWarningLimits::max_a_over_rho)
    w.push_back(SphereWarning{SphereWarningKind::large_contact_radius, a_rho, SphereWarningLimits::max_a_over_rho,
                              "contact radius large against the tip radius: a/rho = " + short_number(a_rho) + " > " +
                                  short_number(SphereWarningLimits::max_a_over_rho) +
                                  " (Hertz's small-slope assumption fails)"});
  const double range = std::fabs(c_l_over_R());
  if (range > SphereWarningLimits::max_jump_out_over_R)
    w.push_back(SphereWarning{SphereWarningKind::long_adhesive_range, range, SphereWarningLimits::max_jump_out_over_R,
                              "adhesive range not small against the sphere: |c^l|/R = " + short_number(range) + " > " +
                                  short_number(SphereWarningLimits::max_jump_out_over_R) +
                                  " (tips hang on far from the surface; the model treats the adhesion as local "
                                  "to the tips)"});
  if (radius > SphereWarningLimits::max_interaction_radius_over_R)
    w.push_back(SphereWarning{
        SphereWarningKind::large_interaction_radius, radius, SphereWarningLimits::max_interaction_radius_over_R,
        "interacting region not small against the sphere: r/R = " + short_number(radius) + " > " +
            short_number(SphereWarningLimits::max_interaction_radius_over_R) +
            " (the paraboloid c - r^2/(2R) departs from the sphere and the asperity forces tilt)"});
  return w;
}

namespace {

/// The outermost interacting asperity's r/R at c/rho = x (R units from rho units by k): r^2 = 2 R (c - u_min).
double interaction_radius(const detail::SphereCurves& c, MotionKind k, double x, double x_max, double kk) {
  double lo = c.c_r;  // the lowest u that interacts
  if (k == MotionKind::rolling) {
    if (x < c.c_r) return 0.0;
    lo = c.c_l;
  } else if (k == MotionKind::withdrawal) {
    if (x_max < c.c_r || x < c.c_l) return 0.0;
    lo = std::max(c.c_l, x - (x_max - c.c_r));
  }
  return x >= lo ? std::sqrt(2.0 * (x - lo) * kk) : 0.0;
}

/// Whether the deepest asperity (u = c) is on the stable branch.
bool centre_attached(const detail::SphereCurves& c, MotionKind k, double x, double x_max) {
  if (k == MotionKind::withdrawal) return x_max >= c.c_r && x >= c.c_l;
  return x >= c.c_r;
}

}  // namespace

std::vector<SphereWarning> RoughSphere::warnings(double c, const Motion& m) const {
  check_c(c);
  validate(m, c);
  const double x = c / k_, x_max = m.c_max_over_R ? *m.c_max_over_R / k_ : 0.0;
  const double a = centre_attached(*curves_, m.kind, x, x_max) ? std::sqrt(std::max(curves_->branch(x).a2, 0.0)) : 0.0;
  return warnings_for(a, interaction_radius(*curves_, m.kind, x, x_max, k_));
}

std::vector<SphereWarning> RoughSphere::warnings(double c, const Motion& m, const SphereHeights& h) const {
  check_c(c);
  validate(m, c);
  check_heights(c, m, h);
  const double x = c / k_, x_max = m.c_max_over_R ? *m.c_max_over_R / k_ : 0.0, sig = h.sigma_over_R / k_;
  // The deepest asperity's E[a^2] over its height, and the interaction radius of those raised by 3 sigma.
  double a2 = 0;
  for (int i = -80; i <= 80; ++i) {  // the midpoint rule at 0.1 sigma: a^2 is a bounded, piecewise smooth weight
    const double z = 0.1 * i, xz = x + sig * z, xmz = x_max + sig * z;
    if (xz <= curves_->max_c && centre_attached(*curves_, m.kind, xz, xmz))
      a2 += 0.1 * detail::normal_pdf_sphere(z) * std::max(curves_->branch(xz).a2, 0.0);
  }
  const double x3 = std::min(x + 3.0 * sig, curves_->max_c), xm3 = x_max + 3.0 * sig;
  return warnings_for(std::sqrt(a2), interaction_radius(*curves_, m.kind, x3, xm3, k_));
}

std::vector<SphereWarning> RoughSphere::scene_warnings() const { return warnings_for(0.0, 0.0); }

// --- the inverse ----------------------------------------------------------------------------------------------

namespace {

/// Every root of P(c) = target (rho units for c and the load) for one single-level motion: the load is 0 at the
/// threshold, falls to a minimum and rises (docs/model.md §12), so each side of the minimum holds at most one
/// root, bracketed by the ends' values and found by Newton's method kept in the bracket.
class SphereInverse {
 public:
  SphereInverse(const detail::SphereCurves& c, MotionKind k, double x_max, double target)
      : c_(c), k_(k), x_max_(x_max), T_(target) {}

  std::vector<double> run() {
    switch (k_) {
      case MotionKind::rolling: return rolling();
      case MotionKind::approach: {
        const auto fdf = [&](double x) {
          ++evals_;
          double d;
          const double P = c_.approach_load(x, d);
          return std::pair<double, double>(P - T_, d);
        };
        return sides(fdf, c_.c_r, c_.c_zero, c_.max_c, &c_.app_falling, &c_.app_rising);
      }
      case MotionKind::withdrawal: {
        if (!(x_max_ >= c_.c_r)) return {};
        const auto fdf = [&](double x) { return withdrawal_load(x); };
        return sides(fdf, c_.c_l, withdrawal_minimum(), x_max_, nullptr, nullptr);
      }
    }
    return {};
  }
  long long evaluations() const noexcept { return evals_; }

 private:
  /// Rolling, in s = sqrt(c - c^r): P(s) = 2 pi (G(c^r + s^2) - G_r) + 2 Cq(s) is smooth in s.
  std::vector<double> rolling() {
    const auto fdf = [&](double s) {
      ++evals_;
      double d;
      const double P = c_.rolling_load(s, d);
      return std::pair<double, double>(P - T_, d);
    };
    std::vector<double> x;
    for (double s : sides(fdf, 0.0, c_.s_roll, c_.s_max, &c_.roll_falling, &c_.roll_rising))
      x.push_back(std::min(c_.c_r + s * s, c_.max_c));
    return x;
  }

  /// The withdrawal load, P = 2 pi (G(c) - G(L)), and dP/dc = 2 pi (f(c) - f(L) dL/dc), minus the target.
  std::pair<double, double> withdrawal_load(double x) {
    using boost::math::double_constants::pi;
    ++evals_;
    const detail::SphereBranchValues b = c_.branch(x);
    const double L = std::max(c_.c_l, x - (x_max_ - c_.c_r));
    double GL = 0, fL = 0;  // G(c^l) = 0, and L = c^l does not move with c
    if (L > c_.c_l) {
      const detail::SphereBranchValues bl = c_.branch(L);
      GL = bl.G, fL = bl.f;
    }
    return {2.0 * pi * (b.G - GL) - T_, 2.0 * pi * (b.f - fL)};
  }

  /// The minimum of the withdrawal load on [c^l, c_max]: below c1 = c^l + (c_max - c^r) it is f's zero; above,
  /// dP/dc = 2 pi (f(c) - f(c - D)) increases (f is convex), so its zero is bracketed.
  double withdrawal_minimum() {
    const double D = x_max_ - c_.c_r, c1 = c_.c_l + D;
    if (c_.c_zero <= c1) return c_.c_zero;
    const auto h = [&](double x) {
      ++evals_;
      return c_.branch(x).f - c_.branch(std::max(c_.c_l, x - D)).f;
    };
    const double h1 = h(c1), h2 = h(x_max_);
    if (!(h2 > 0.0)) return x_max_;
    if (!(h1 < 0.0)) return c1;
    return detail::bracketed_root(h, c1, x_max_, h1, h2, detail::RelAbsTolerance{4e-16, 0.0},
                                  detail::RootPick::smaller_residual);
  }

  /// The roots of g = P - target on [lo, mid] (P falls from 0) and [mid, hi] (P rises), fdf(x) = {g, g'}; the
  /// tables (if given) narrow each bracket to one of their cells first.
  template <class FdF>
  std::vector<double> sides(const FdF& fdf, double lo, double mid, double hi, const detail::SphereLoadTable* falling,
                            const detail::SphereLoadTable* rising) {
    std::vector<double> roots;
    const double g_mid = fdf(mid).first;
    if (g_mid > 0.0) return roots;  // the target lies below the minimum
    if (g_mid == 0.0) return {mid};
    if (T_ < 0.0) roots.push_back(solve(fdf, lo, mid, -T_, g_mid, falling));  // g(lo) = 0 - target > 0
    const double g_hi = fdf(hi).first;
    if (g_hi >= 0.0) roots.push_back(solve(fdf, mid, hi, g_mid, g_hi, rising));
    return roots;
  }

  template <class FdF>
  double solve(const FdF& fdf, double a, double b, double ga, double gb, const detail::SphereLoadTable* t) {
    const int i = t ? t->bracket(T_) : -1;
    if (i >= 0) {
      const std::size_t j = static_cast<std::size_t>(i);
      a = t->x[j], b = t->x[j + 1], ga = t->P[j] - T_, gb = t->P[j + 1] - T_;
    }
    return newton(fdf, a, b, ga, gb);
  }

  /// Newton's method from the secant of [a, b] (g(a) = ga and g(b) = gb of opposite signs), kept inside the
  /// bracket that the values shrink (a step that leaves it is replaced by the bracket's secant, then its
  /// midpoint); stops once a Newton step is within 4 ulps of x, or the bracket is that narrow.
  template <class FdF>
  static double newton(const FdF& fdf, double a, double b, double ga, double gb) {
    const double eps = std::numeric_limits<double>::epsilon();
    if (ga == 0.0) return a;
    if (gb == 0.0) return b;
    double x = a - ga * (b - a) / (gb - ga);
    for (int it = 0; it < 200; ++it) {
      const auto [g, d] = fdf(x);
      if (g == 0.0) return x;
      ((g < 0.0) == (ga < 0.0) ? a : b) = x;
      ((g < 0.0) == (ga < 0.0) ? ga : gb) = g;
      double next = x - g / d;
      if (std::fabs(next - x) <= 4.0 * eps * std::fabs(x)) return next;  // converged (next may round onto an end)
      if (!(next > a && next < b)) next = a - ga * (b - a) / (gb - ga);
      if (!(next > a && next < b) || it % 8 == 7) next = 0.5 * (a + b);  // also every 8th step: a slow secant
      if (b - a <= 4.0 * eps * std::max(std::fabs(a), std::fabs(b))) return next;
      x = next;
    }
    return x;
  }

  const detail::SphereCurves& c_;
  MotionKind k_;
  double x_max_, T_;
  long long evals_ = 0;
};

}  // namespace

LoadSolutions RoughSphere::solve_load(double target, const Motion& m) const {
  detail::require_finite("P/(E* R^2)", target);
  validate(m, m.c_max_over_R ? *m.c_max_over_R : -std::numeric_limits<double>::infinity());
  LoadSolutions res;
  res.load_over_EstarR2 = target;
  res.zero_without_contact = target == 0.0;
  SphereInverse inv(*curves_, m.kind, m.c_max_over_R ? *m.c_max_over_R / k_ : 0.0, target / scale_P_);
  for (double x : inv.run()) res.c_over_R.push_back(std::min(x * k_, c_max_));
  res.asperity_evaluations = inv.evaluations();
  return res;
}

LoadSolutions RoughSphere::solve_load(double target, const Motion& m, const SphereHeights& h) const {
  detail::require_finite("P/(E* R^2)", target);
  const double top = m.c_max_over_R ? *m.c_max_over_R : -std::numeric_limits<double>::infinity();
  validate(m, top);
  check_heights(top, m, h);
  const detail::SphereCurves& c = *curves_;
  const double sig = h.sigma_over_R / k_, x_max = m.c_max_over_R ? *m.c_max_over_R / k_ : 0.0;
  LoadSolutions res;
  res.load_over_EstarR2 = target;
  res.zero_without_contact = target == 0.0;
  // Below lo nothing reaches its threshold within 8 sigma; the load over the heights falls and then rises on
  // [lo, hi] (docs/model.md §12): the minimum by Brent's method, then one bracketed root on each side.
  const double cut = detail::kSphereHeightCut * sig;
  double lo = c.c_r - cut, hi = c.max_c - cut;
  if (m.kind == MotionKind::withdrawal) {
    lo = c.c_l - cut, hi = x_max;
    if (!(x_max + cut >= c.c_r) || !(hi > lo)) return res;
  }
  const double T = target / scale_P_;
  long long evals = 0;
  const auto g = [&](double x) {
    ++evals;
    double err = 0;
    return detail::gaussian_sums(c, m.kind, x, x_max, sig, err).P - T;
  };
  std::uintmax_t iters = 200;
  const auto best = boost::math::tools::brent_find_minima(g, lo, hi, 48, iters);
  const double x_min = best.first, g_min = best.second, g_lo = -T, g_hi = g(hi);
  const detail::RelAbsTolerance tol{4e-15, 1e-16 * std::fabs(c.c_r)};
  if (g_min <= 0.0) {
    if (g_lo > 0.0)
      res.c_over_R.push_back(
          k_ * detail::bracketed_root(g, lo, x_min, g_lo, g_min, tol, detail::RootPick::smaller_residual));
    if (g_hi >= 0.0 && g_min < 0.0)
      res.c_over_R.push_back(
          k_ * detail::bracketed_root(g, x_min, hi, g_min, g_hi, tol, detail::RootPick::smaller_residual));
    else if (g_min == 0.0)
      res.c_over_R.push_back(k_ * x_min);
  }
  res.asperity_evaluations = evals;
  return res;
}

}  // namespace adhroll
