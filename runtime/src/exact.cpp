// The exact Maugis-Dugdale curve. Every formula cites GM2007 (as corrected in docs/model.md), docs/model.md or Maugis
// (1992).
#include "adhroll/exact.hpp"

#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll {

namespace {

using boost::math::double_constants::half_pi;
using boost::math::double_constants::pi;

// A1(theta) = alpha sqrt(1-alpha^2) + (1 - 2 alpha^2) theta = sin(2t)/2 - t cos(2t), alpha = cos t.
// It is O(t^3) built from O(t) terms, so for small t use its series (docs/model.md §11):
// A1 = integral_0^t 2u sin(2u) du = sum_k (-1)^k 2^(2k+2) t^(2k+3) / ((2k+1)! (2k+3)).
double A1_of(double t) noexcept {
  if (t >= 0.6) return 0.5 * std::sin(2.0 * t) - t * std::cos(2.0 * t);
  const double t2 = t * t;
  double term = 4.0 / 3.0 * t2 * t, sum = term;
  for (int k = 0; k < 30; ++k) {
    term *= -4.0 * t2 * (2 * k + 3) / ((2.0 * k + 2) * (2 * k + 3) * (2 * k + 5));
    sum += term;
    if (std::fabs(term) <= 1e-17 * std::fabs(sum)) break;
  }
  return sum;
}

// A2(theta) = theta sqrt(1-alpha^2) - 1 + alpha = t sin t + cos t - 1 = integral_0^t u cos u du
//           = sum_k (-1)^k t^(2k+2) / ((2k)! (2k+2)).
double A2_of(double t) noexcept {
  if (t >= 0.6) return t * std::sin(t) + std::cos(t) - 1.0;
  const double t2 = t * t;
  double term = 0.5 * t2, sum = term;
  for (int k = 0; k < 30; ++k) {
    term *= -t2 * (2 * k + 2) / ((2.0 * k + 1) * (2 * k + 2) * (2 * k + 4));
    sum += term;
    if (std::fabs(term) <= 1e-17 * std::fabs(sum)) break;
  }
  return sum;
}

// S(t) = sin t - t cos t = integral_0^t u sin u du = sum_k (-1)^(k+1) 2k t^(2k+1) / (2k+1)!, O(t^3): its series
// for small t, where the closed form cancels.
double S_of(double t) noexcept {
  if (t >= 0.6) return std::sin(t) - t * std::cos(t);
  const double t2 = t * t;
  double term = t2 * t / 3.0, sum = term;  // k = 1
  for (int k = 1; k < 30; ++k) {
    // term_(k+1)/term_k = -t^2 (2k + 2) / ((2k + 2)(2k + 3) 2k)
    term *= -t2 / ((2.0 * k + 3) * (2.0 * k));
    sum += term;
    if (std::fabs(term) <= 1e-17 * std::fabs(sum)) break;
  }
  return sum;
}

// The root of a b^2 + c b = 1 that does not cancel: b = 2/(c + sqrt(c^2 + 4a)) (docs/model.md §3).
double stable_root(double a, double c) noexcept { return 2.0 / (c + std::sqrt(c * c + 4.0 * a)); }

double beta0_of(double lambda) noexcept {
  // (2.8) at alpha = 0 in Maugis units: (lambda/2) A1 beta^2 + (4/3) lambda^2 A2 beta = 1,
  // A1(pi/2) = pi/2, A2(pi/2) = pi/2 - 1.
  return stable_root(0.25 * pi * lambda, 4.0 / 3.0 * lambda * lambda * (half_pi - 1.0));
}

double beta_star_of(double lambda) noexcept { return 8.0 * lambda / (3.0 * pi); }

// delta_r - delta_onset, without the cancellation next to lambda_2 where it vanishes. On the no-contact branch
// (GM2007 (2.10)) delta(beta0) - delta_r = beta0 (beta0 - 2 beta*)/2, and with h(b) = a0 b^2 + c0 b - 1 (the (2.8)
// of beta0_of, h(beta0) = 0): beta0 - 2 beta* = -h(2 beta*)/(a0 (beta0 + 2 beta*) + c0), h(2 beta*) = (32/9) lambda^3
// - 1. lambda^3 = hi + lo exactly to ~1e-32 (fused multiply-adds give the products' rounding errors), and 32 hi - 9
// is exact where it cancels (Sterbenz), so the difference keeps its relative precision however close lambda_2 is.
double landing_rise(double lambda, double beta0) noexcept {
  const double l2 = lambda * lambda, e2 = std::fma(lambda, lambda, -l2);
  const double l3 = l2 * lambda, e3 = std::fma(l2, lambda, -l3) + e2 * lambda;
  const double h = ((32.0 * l3 - 9.0) + 32.0 * e3) / 9.0;
  const double a0 = 0.25 * pi * lambda, c0 = 4.0 / 3.0 * lambda * lambda * (half_pi - 1.0);
  return beta0 * h / (2.0 * (a0 * (beta0 + 2.0 * beta_star_of(lambda)) + c0));
}

// The contact branch at theta = pi/2 - e, relative to onset (e = 0, b = beta0), so that what vanishes at onset keeps
// its relative precision (docs/model.md §11): the rise delta - delta_onset (~e^2) and b/L. From (2.8):
// (a - a0) and (c - c0) via A1(pi/2) - A1(pi/2 - e) = pi sin^2 e - A1(e) and A2(pi/2) - A2(pi/2 - e) =
// pi sin^2(e/2) - S(e), then b - beta0 = -((a - a0) beta0^2 + (c - c0) beta0)/(a (b + beta0) + c); corrected (2.9):
// delta - delta_onset = b^2 sin^2 e - (4/3) lambda ((b - beta0) cos e - 2 beta0 sin^2(e/2)).
struct PastOnset {
  double rise, B;
};
PastOnset past_onset(double lambda, double beta0, double e) noexcept {
  const double se = std::sin(e), ce = std::cos(e), sh = std::sin(0.5 * e);
  const double dA1 = pi * se * se - A1_of(e), dA2 = pi * sh * sh - S_of(e);  // both >= 0
  const double da = 0.5 * lambda * dA1, dc = 4.0 / 3.0 * lambda * lambda * dA2;
  const double a = 0.25 * pi * lambda - da, c = 4.0 / 3.0 * lambda * lambda * (half_pi - 1.0) - dc;
  const double B = stable_root(a, c);
  const double dB = (da * beta0 * beta0 + dc * beta0) / (a * (B + beta0) + c);
  return {B * B * se * se - 4.0 / 3.0 * lambda * (dB * ce - 2.0 * beta0 * sh * sh), beta0 + dB};
}

using boost::math::tools::eps_tolerance;

// Root in lambda of g(lambda), bracketed on [1e-2, 1e2] (TOMS 748 to 52 bits).
template <class G>
double lambda_root(G g) {
  const double lo = 1e-2, hi = 1e2;
  return detail::bracketed_root(g, lo, hi, g(lo), g(hi), eps_tolerance<double>(52), detail::RootPick::midpoint);
}

// Root of a smooth function of theta with a sign change on [lo, hi] (TOMS 748 to 53 bits), used for the
// roots of d delta/d theta (fold) and dP/d theta (pull-off).
template <class G>
double theta_root(G g, double lo, double hi) {
  return detail::bracketed_root(g, lo, hi, g(lo), g(hi), eps_tolerance<double>(53), detail::RootPick::midpoint);
}

}  // namespace

const char* to_string(ContactKind b) noexcept {
  switch (b) {
    case ContactKind::none: return "none";
    case ContactKind::no_contact: return "no_contact";
    case ContactKind::contact: return "contact";
  }
  return "?";
}

double lambda_fold_switch() {
  return lambda_root([](double l) { return beta0_of(l) - beta_star_of(l); });
}
double lambda_landing_switch() {
  return lambda_root([](double l) { return beta0_of(l) - 2.0 * beta_star_of(l); });
}

MaugisPoint MaugisCurve::no_contact(double beta) const noexcept {
  // GM2007 (2.10) in Maugis units (docs/model.md §2, similarity).
  MaugisPoint p;
  p.param = beta;
  p.delta = 0.5 * beta * beta - beta_star_ * beta + delta_r_;
  p.P = -half_pi * lambda_ * beta * beta;
  p.A = 0.0;
  p.B = beta;
  p.ddelta = beta - beta_star_;
  p.dP = -pi * lambda_ * beta;
  p.dA = 0.0;
  p.kind = ContactKind::no_contact;
  return p;
}

MaugisPoint MaugisCurve::contact(double t) const noexcept {
  const double l = lambda_;
  const double al = std::cos(t), st = std::sin(t);  // alpha = a/b, sqrt(1 - alpha^2)
  // (2.8) in Maugis units: (lambda/2) A1 B^2 + (4/3) lambda^2 A2 B = 1 (Maugis 1992 eq. 6.17).
  const double a = 0.5 * l * A1_of(t), c = 4.0 / 3.0 * l * l * A2_of(t);
  const double B = stable_root(a, c);
  // dA1/dt = 2t sin 2t, dA2/dt = t cos t; implicit differentiation of (2.8) gives dB/dt.
  const double da = l * t * std::sin(2.0 * t), dc = 4.0 / 3.0 * l * l * t * al;
  const double dB = -(da * B * B + dc * B) / (2.0 * a * B + c);
  MaugisPoint p;
  p.param = t;
  p.B = B;
  p.A = al * B;
  p.dA = -st * B + al * dB;
  // corrected (2.9): c = alpha^2 b^2 - 2 p0 b sqrt(1-alpha^2)  ->  delta = A^2 - (4/3) lambda B sin t
  p.delta = p.A * p.A - 4.0 / 3.0 * l * B * st;
  p.ddelta = 2.0 * p.A * p.dA - 4.0 / 3.0 * l * (dB * st + B * al);
  // corrected (2.9): q = (4/3) a^3 - 2 p0 b^2 (alpha sqrt(1-alpha^2) + theta)
  //   ->  P = A^3 - lambda B^2 (alpha sin t + t);  d(alpha sin t + t)/dt = 2 alpha^2
  const double g = al * st + t;
  p.P = p.A * p.A * p.A - l * B * B * g;
  p.dP = 3.0 * p.A * p.A * p.dA - l * (2.0 * B * dB * g + B * B * 2.0 * al * al);
  p.kind = ContactKind::contact;
  return p;
}

MaugisCurve::MaugisCurve(double lambda) : lambda_(lambda) {
  if (!(lambda >= ModelDomain::lambda_min && lambda <= ModelDomain::lambda_max))
    detail::fail(ErrorKind::bad_argument, "lambda = " + detail::format_double(lambda) +
                                              " is invalid: it must lie in the model's range [" +
                                              detail::format_double(ModelDomain::lambda_min) + ", " +
                                              detail::format_double(ModelDomain::lambda_max) + "]");
  beta_star_ = beta_star_of(lambda);
  beta0_ = beta0_of(lambda);
  delta_r_ = -2.0 / (pi * lambda);                   // c^r/D = -2/(pi lambda): c^r = -gammabar (docs/model.md §4)
  const double rise = landing_rise(lambda, beta0_);  // delta_r - delta_onset, > 0 iff 2 beta* > beta0
  lands_on_no_contact_ = !(rise > 0.0);
  onset_ = contact(half_pi);
  onset_.B = beta0_;  // the same root, written once
  // Each step reads the points found before it: the landing's search starts at the fold, the loss runs
  // from the fold to the landing.
  fold_ = find_fold();
  landing_ = find_landing(rise);
  pull_off_ = find_pull_off();
  dw_ = find_dw();
}

MaugisPoint MaugisCurve::find_fold() const {
  // Closed form on the no-contact branch, else the root of d delta/d theta on the contact branch.
  if (fold_on_no_contact()) return no_contact(beta_star_);
  // beta* exceeds beta0 by a few ulps (lambda within rounding of the switch): d delta/d theta at onset is
  // rounding noise, and the fold is at onset.
  if (!(onset_.ddelta > 0.0)) return onset_;
  double lo = 0.5;
  while (contact(lo).ddelta >= 0.0 && lo > 1e-12) lo *= 0.5;
  return contact(theta_root([this](double t) { return contact(t).ddelta; }, lo, half_pi));
}

MaugisPoint MaugisCurve::find_landing(double rise) const {
  // The jump-in at delta_r lands on the first stable point with delta = delta_r (docs/model.md §4).
  if (lands_on_no_contact()) return no_contact(2.0 * beta_star_);  // delta(beta) = delta_r at beta = 2 beta*
  if (fold_on_no_contact() && rise < kPastOnset) return landing_past_onset(rise);
  return contact(solve_contact(delta_r_, fold_on_no_contact() ? half_pi : fold_.param));
}

MaugisPoint MaugisCurve::find_pull_off() const {
  // P falls along the no-contact branch (dP/dbeta < 0); on the contact branch P is minimal where
  // dP/dtheta = 0, unless it already rises at onset.
  if (onset_.dP <= 0.0) return onset_;
  double lo = 0.5;
  while (contact(lo).dP >= 0.0 && lo > 1e-12) lo *= 0.5;
  return contact(theta_root([this](double t) { return contact(t).dP; }, lo, half_pi));
}

double MaugisCurve::find_dw() const {
  // Loss dw = -integral P d delta over the stable branch from the fold to the landing (corrected 4.1).
  // On the no-contact branch the integral is closed: -int P d delta = (pi/2) lambda [B^4/4 - beta* B^3/3].
  const auto nc_primitive = [this](double b) {
    return half_pi * lambda_ * (0.25 * b * b * b * b - beta_star_ * b * b * b / 3.0);
  };
  // docs/model.md: dw = (17/12) pi p0bar b*^4 in rho units = (17/24) pi lambda beta*^4 in Maugis units.
  if (lands_on_no_contact()) return 17.0 / 24.0 * pi * lambda_ * std::pow(beta_star_, 4);
  double nc = 0.0, t_top = fold_.param;
  if (fold_on_no_contact()) {
    nc = nc_primitive(beta0_) - nc_primitive(beta_star_);
    t_top = half_pi;
  }
  // Along theta the stable branch runs from t_top down to the landing; d delta = ddelta dtheta.
  const auto f = [this](double t) {
    const MaugisPoint p = contact(t);
    return p.P * p.ddelta;
  };
  // To 1e-13 of dw, not of the contact part alone: just past lambda_2 that part is a sliver next to onset whose
  // relative precision is limited by theta's (ulp(pi/2)/(pi/2 - theta)), and 1e-13 of itself would subdivide it
  // to the depth limit for nothing (the no-contact part nc then holds almost all of dw).
  using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
  double err = 0.0;
  double quad = GK::integrate(f, landing_.param, t_top, 0, 0.0, &err);
  const double tol = 1e-13 * (std::fabs(nc) + std::fabs(quad));
  if (err > 1e-13 * std::fabs(quad) && err > tol)
    quad = GK::integrate(f, landing_.param, t_top, 10, tol / std::fabs(quad), &err);
  return nc + quad;
}

MaugisPoint MaugisCurve::landing_past_onset(double target) const {
  // Next to lambda_2 the landing's contact radius grows like sqrt(lambda - lambda_2), as e = pi/2 - theta does, and
  // a root in theta is as ill-conditioned as the curve is flat there. In v = e^2 the rise delta - delta_onset is
  // linear at onset, so the root moves smoothly through lambda_2 and TOMS 748 finds it to an ulp of v.
  double v = 0.0;
  {
    const auto g = [this, target](double x) { return past_onset(lambda_, beta0_, std::sqrt(x)).rise - target; };
    double hi = 2.0 * target, ghi = g(hi);  // rise ~ 0.67 v at lambda_2
    while (!(ghi > 0.0)) {
      hi *= 4.0;
      if (hi > half_pi * half_pi) detail::fail(ErrorKind::internal, "landing past onset: no bracket");
      ghi = g(hi);
    }
    v = detail::bracketed_root(g, 0.0, hi, -target, ghi, eps_tolerance<double>(53), detail::RootPick::midpoint);
  }
  const double e = std::sqrt(v), se = std::sin(e), ce = std::cos(e);
  MaugisPoint p = contact(half_pi - e);  // its parameter and derivatives
  const PastOnset po = past_onset(lambda_, beta0_, e);
  p.B = po.B;
  p.A = se * po.B;
  p.delta = delta_r_;
  // corrected (2.9): P = A^3 - lambda B^2 (alpha sin t + t), with alpha = sin e and sin t = cos e
  p.P = p.A * p.A * p.A - lambda_ * po.B * po.B * (se * ce + (half_pi - e));
  return p;
}

double MaugisCurve::solve_contact(double delta, double theta_top) const {
  // delta(theta) decreases monotonically on the stable part (0, theta_top]; delta -> inf as theta -> 0.
  const MaugisPoint top = contact(theta_top);
  if (delta <= top.delta) return theta_top;
  // Hertz-tail estimate delta ~ 3/(2 lambda theta^3) (A1 ~ 4/3 theta^3) for the first guess.
  double guess = std::cbrt(1.5 / (lambda_ * std::fmax(delta, 1e-300)));
  guess = std::fmin(guess, 0.5 * theta_top);
  return solve_contact_from(delta, theta_top, top.delta, guess);
}

double MaugisCurve::solve_contact_from(double delta, double theta_hi, double delta_hi, double guess) const {
  // Bracket [lo, theta_hi] with delta(lo) > delta >= delta(theta_hi), lo shrinking from the guess.
  double lo = guess;
  MaugisPoint plo = contact(lo);
  while (plo.delta <= delta) {
    lo *= 0.25;
    plo = contact(lo);
    if (lo < 1e-100)
      detail::fail(ErrorKind::internal, "contact solve: no bracket for delta = " + detail::format_double(delta));
  }
  return detail::bracketed_newton(
      [this, delta](double t) {
        const MaugisPoint p = contact(t);
        return std::pair<double, double>(p.delta - delta, p.ddelta);
      },
      lo, theta_hi, plo.delta - delta, delta_hi - delta, lo);
}

MaugisPoint MaugisCurve::stable_below(double delta, const MaugisPoint& below) const {
  // delta above below.delta on the stable contact branch: theta lies under below.param.
  if (!(below.kind == ContactKind::contact && delta > below.delta)) return stable(delta);
  return contact(solve_contact_from(delta, below.param, below.delta, 0.97 * below.param));
}

MaugisPoint MaugisCurve::stable(double delta) const {
  if (!(std::isfinite(delta) && delta >= delta_l()))
    detail::fail(ErrorKind::bad_argument, "c/D = " + detail::format_double(delta) +
                                              " is below the jump-out c^l/D = " + detail::format_double(delta_l()) +
                                              " (or not finite): there is no stable state");
  if (fold_on_no_contact()) {
    if (delta <= onset_.delta) {
      // Stable root of delta(beta): beta = beta* + sqrt(2 (delta - delta_l)), no cancellation.
      return no_contact(beta_star_ + std::sqrt(2.0 * (delta - fold_.delta)));
    }
    return contact(solve_contact(delta, half_pi));
  }
  return contact(solve_contact(delta, fold_.param));
}

void MaugisCurve::check_single_fold(int samples) const {
  // d delta/ds along s: beta up the no-contact branch, then -d delta/d theta as theta falls to 0.
  int changes = 0;
  double prev = -1.0;  // at s = 0 (beta = 0) d delta/ds = -beta* < 0
  auto visit = [&](double slope) {
    if ((slope > 0.0) != (prev > 0.0) && slope != 0.0) ++changes;
    if (slope != 0.0) prev = slope;
  };
  for (int i = 1; i <= samples; ++i) visit(no_contact(beta0_ * i / samples).ddelta);
  // theta log-spaced from pi/2 down to 1e-6 (deep in the Hertz tail).
  for (int i = 1; i <= samples; ++i) {
    const double t = half_pi * std::pow(1e-6 / half_pi, static_cast<double>(i) / samples);
    visit(-contact(t).ddelta);
  }
  if (changes != 1)
    detail::fail(ErrorKind::internal, "lambda = " + detail::format_double(lambda_) + ": the curve has " +
                                          std::to_string(changes) + " folds, expected exactly one");
}

// ---------------------------------------------------------------------------------------------------
ExactAsperity::ExactAsperity(const Material& m) : material_(m), curve_(m.lambda()) {}

AsperityState ExactAsperity::to_rho_units(const MaugisPoint& p) const noexcept {
  const MaugisScales& s = material_.scales();
  return AsperityState{p.delta * s.D_over_rho, p.P * s.F_over_Estar_rho2, p.A * s.L_over_rho, p.B * s.L_over_rho,
                       p.kind};
}

double ExactAsperity::c_r() const noexcept { return -material_.gamma_bar(); }
double ExactAsperity::c_l() const noexcept { return curve_.delta_l() * material_.scales().D_over_rho; }
double ExactAsperity::c_contact() const noexcept { return curve_.delta_contact() * material_.scales().D_over_rho; }
double ExactAsperity::dw() const noexcept { return curve_.dw() * material_.scales().energy_over_Estar_rho3(); }
double ExactAsperity::pull_off() const noexcept { return curve_.pull_off() * material_.scales().F_over_Estar_rho2; }
AsperityState ExactAsperity::landing() const noexcept {
  AsperityState s = to_rho_units(curve_.landing());
  s.c_over_rho = c_r();
  return s;
}
AsperityState ExactAsperity::jump_out_state() const noexcept {
  AsperityState s = to_rho_units(curve_.fold());
  s.c_over_rho = c_l();
  return s;
}

void ExactAsperity::check_c(double c) const {
  if (!std::isfinite(c) || c > max_c_over_rho)
    detail::fail(ErrorKind::bad_argument, "c/rho = " + detail::format_double(c) +
                                              " is outside the supported range (-inf, " +
                                              detail::format_double(max_c_over_rho) + "]");
}

AsperityState ExactAsperity::stable_state(double c) const {
  // Interaction is decided on c itself (c >= c^l, c^r); the product may land an ulp below delta_l.
  // c * (1/D), as in the table runtime (asperity.hpp), so that both see the same delta: next to the
  // fold the state is sensitive to the last ulp of delta (a - a_l ~ sqrt(delta - delta_l)).
  const double delta = std::fmax(c * (1.0 / material_.scales().D_over_rho), curve_.delta_l());
  AsperityState s = to_rho_units(curve_.stable(delta));
  s.c_over_rho = c;
  return s;
}

AsperityState ExactAsperity::approach(double c) const {
  check_c(c);
  if (c < c_r()) return AsperityState{c, 0, 0, 0, ContactKind::none};
  return stable_state(c);
}

AsperityState ExactAsperity::withdrawal(double c) const {
  check_c(c);
  if (c < c_l()) return AsperityState{c, 0, 0, 0, ContactKind::none};
  return stable_state(c);
}

double ExactAsperity::pressure(const AsperityState& s, double r) const {
  detail::require_finite("r/rho", r);
  r = std::fabs(r);
  const double p0 = material_.p0_bar();
  const double a = s.a_over_rho, b = s.b_over_rho;
  if (s.kind == ContactKind::none || r >= b) return 0.0;
  if (s.kind == ContactKind::no_contact || r >= a) return -p0;  // GM2007 (2.3): -p0 in the adhesive zone
  // docs/model.md §3: p = (2/pi) sqrt(a^2 - r^2) - (2 p0/pi) arctan sqrt((b^2 - a^2)/(a^2 - r^2))
  const double ar = (a - r) * (a + r);
  return 2.0 / pi * std::sqrt(ar) - 2.0 * p0 / pi * std::atan(std::sqrt((b - a) * (b + a) / ar));
}

// ---------------------------------------------------------------------------------------------------
// The curve by its contact radius.

MaugisPoint MaugisCurve::contact_at_radius(double A) const {
  if (!(std::isfinite(A) && A >= 0.0))
    detail::fail(ErrorKind::bad_argument,
                 "a/L = " + detail::format_double(A) + " is invalid: the contact radius must be finite and >= 0");
  if (A == 0.0) return onset_;
  // dA/dtheta = -sin(t) B + cos(t) dB/dt < 0 (dB/dt < 0 from (2.8)): one root on (0, pi/2). The Hertz tail,
  // delta ~ A^2 ~ 3/(2 lambda theta^3), gives the first guess; the bracket's low end shrinks from it.
  double lo = std::fmin(std::cbrt(1.5 / (lambda_ * A * A)), 0.5 * half_pi);
  MaugisPoint plo = contact(lo);
  while (plo.A <= A) {
    lo *= 0.25;
    if (lo < 1e-100)
      detail::fail(ErrorKind::bad_argument, "a/L = " + detail::format_double(A) + " is too large to solve for");
    plo = contact(lo);
  }
  const double theta = detail::bracketed_newton(
      [this, A](double t) {
        const MaugisPoint p = contact(t);
        return std::pair<double, double>(p.A - A, p.dA);
      },
      lo, half_pi, plo.A - A, -A, lo);
  return contact(theta);
}

AsperityState ExactAsperity::at_contact_radius(double a) const {
  if (!(std::isfinite(a) && a >= 0.0))
    detail::fail(ErrorKind::bad_argument,
                 "a/rho = " + detail::format_double(a) + " is invalid: the contact radius must be finite and >= 0");
  // a/L = (a/rho) / (L/rho) (docs/model.md §2).
  return to_rho_units(curve_.contact_at_radius(a / material_.scales().L_over_rho));
}

}  // namespace adhroll
