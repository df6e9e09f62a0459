#include "second_opinion.hpp"

#include <gsl/gsl_deriv.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_min.h>
#include <gsl/gsl_roots.h>
#include <gsl/gsl_sf_bessel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/material.hpp"

namespace adhroll::gen {

namespace {

constexpr double kPi = 3.14159265358979323846, kHalfPi = 0.5 * kPi;

[[noreturn]] void gsl_failed(double lambda, const std::string& what, int status) {
  detail::fail(ErrorKind::internal, "second opinion at lambda = " + detail::format_double(lambda) + ": " + what + ": " +
                                        gsl_strerror(status));
}

// GSL's default handler aborts the process; every status is checked here instead. Set once (it is global).
void quiet_gsl() {
  static std::once_flag once;
  std::call_once(once, [] { gsl_set_error_handler_off(); });
}

struct State {
  double delta, P, A;
};

// The curve at lambda in Maugis units (docs/model.md §2-§3).
class Curve {
 public:
  explicit Curve(double lambda) : l_(lambda) {
    beta_star_ = 8.0 * l_ / (3.0 * kPi);
    delta_r_ = -2.0 / (kPi * l_);
    beta0_ = root_of(0.5 * l_ * kHalfPi, 4.0 / 3.0 * l_ * l_ * (kHalfPi - 1.0));
  }
  double lambda() const { return l_; }
  double delta_r() const { return delta_r_; }
  double beta_star() const { return beta_star_; }
  double beta0() const { return beta0_; }
  bool fold_on_no_contact() const { return beta_star_ < beta0_; }
  bool lands_on_no_contact() const { return 2.0 * beta_star_ <= beta0_; }

  // GM2007 (2.8), corrected (2.9) for c and q, a = alpha b (alpha = cos theta). A1 = alpha sqrt(1 - alpha^2) +
  // (1 - 2 alpha^2) theta = (sin x - x cos x)/2 with x = 2 theta, which is x^2 j1(x)/2 (GSL's spherical Bessel
  // function, accurate where the printed form cancels); A2 = theta sin theta - (1 - cos theta) with 1 - cos theta =
  // 2 sin^2(theta/2).
  State contact(double t) const {
    const double al = std::cos(t), st = std::sin(t), sh = std::sin(0.5 * t), x = 2.0 * t;
    const double A1 = 0.5 * x * x * gsl_sf_bessel_j1(x), A2 = t * st - 2.0 * sh * sh;
    const double B = root_of(0.5 * l_ * A1, 4.0 / 3.0 * l_ * l_ * A2);
    return {al * al * B * B - 4.0 / 3.0 * l_ * B * st, al * al * al * B * B * B - l_ * B * B * (al * st + t), al * B};
  }
  // GM2007 (2.10).
  State no_contact(double beta) const {
    return {0.5 * beta * beta - beta_star_ * beta + delta_r_, -kHalfPi * l_ * beta * beta, 0.0};
  }

 private:
  // The positive root of a b^2 + c b = 1.
  static double root_of(double a, double c) { return 2.0 / (c + std::sqrt(c * c + 4.0 * a)); }
  double l_, beta_star_, delta_r_, beta0_;
};

// A GSL function from a C++ callable.
template <class F>
gsl_function gsl_of(const F& f) {
  gsl_function g;
  g.function = [](double x, void* p) { return (*static_cast<const F*>(p))(x); };
  g.params = const_cast<F*>(&f);  // GSL passes it back untouched
  return g;
}

// The root of f on [lo, hi] (a sign change) by GSL's Brent solver, to 1e-15 relative in x.
template <class F>
double brent_root(double lambda, F f, double lo, double hi) {
  const gsl_function g = gsl_of(f);
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> s(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                   gsl_root_fsolver_free);
  int status = gsl_root_fsolver_set(s.get(), const_cast<gsl_function*>(&g), lo, hi);
  if (status)
    gsl_failed(lambda, "brent root on [" + detail::format_double(lo) + ", " + detail::format_double(hi) + "]", status);
  for (int it = 0; it < 200; ++it) {
    if ((status = gsl_root_fsolver_iterate(s.get()))) gsl_failed(lambda, "brent root", status);
    const double a = gsl_root_fsolver_x_lower(s.get()), b = gsl_root_fsolver_x_upper(s.get());
    if (gsl_root_test_interval(a, b, 0.0, 1e-15) == GSL_SUCCESS) break;
  }
  return gsl_root_fsolver_root(s.get());
}

// The minimum of f on [lo, hi] around x (f(x) below both ends) by GSL's Brent minimiser: {x_min, f(x_min)}.
template <class F>
std::pair<double, double> brent_min(double lambda, F f, double lo, double x, double hi) {
  const gsl_function g = gsl_of(f);
  std::unique_ptr<gsl_min_fminimizer, void (*)(gsl_min_fminimizer*)> s(
      gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent), gsl_min_fminimizer_free);
  int status = gsl_min_fminimizer_set(s.get(), const_cast<gsl_function*>(&g), x, lo, hi);
  if (status) gsl_failed(lambda, "brent minimum", status);
  for (int it = 0; it < 200; ++it) {
    if ((status = gsl_min_fminimizer_iterate(s.get()))) gsl_failed(lambda, "brent minimum", status);
    const double a = gsl_min_fminimizer_x_lower(s.get()), b = gsl_min_fminimizer_x_upper(s.get());
    if (gsl_min_test_interval(a, b, 0.0, 1e-12) == GSL_SUCCESS) break;
  }
  return {gsl_min_fminimizer_x_minimum(s.get()), gsl_min_fminimizer_f_minimum(s.get())};
}

// The largest theta in (0, start] where f(theta) < 0 (f > 0 towards onset), halving from start.
template <class F>
double below(double lambda, F f, double start) {
  double t = start;
  while (!(f(t) < 0.0)) {
    t *= 0.5;
    if (t < 1e-12)
      detail::fail(ErrorKind::internal, "second opinion at lambda = " + detail::format_double(lambda) +
                                            ": no bracket below theta = " + detail::format_double(start));
  }
  return t;
}

// theta of the fold on the contact branch: the root of d delta/d theta (GSL's central difference), which is < 0
// on the stable part (small theta) and > 0 between the fold and onset. Bracketed by stepping e = pi/2 - theta down
// from 0.3 until the slope turns positive; if it never does above e = 1e-7 (lambda within ~5e-8 of lambda_1, where
// the difference's rounding hides the slope's sign), the fold is taken at onset, which moves c^l by ~1e-14 relative.
double theta_fold(const Curve& c) {
  const auto slope = [&c](double t) {
    auto d = [&c](double x) { return c.contact(x).delta; };
    const gsl_function g = gsl_of(d);
    double v = 0, err = 0;
    // A step that keeps theta + 4h below pi/2 (the formulas hold on (0, pi/2]); its truncation is O(h^4).
    gsl_deriv_central(&g, t, std::min(1e-3 * t, 0.2 * (kHalfPi - t)), &v, &err);
    return v;
  };
  double lo = below(c.lambda(), slope, kHalfPi - 0.3);
  for (double e = 0.3; e >= 1e-7; e *= 0.5) {
    const double t = kHalfPi - e;
    if (slope(t) > 0.0) return brent_root(c.lambda(), slope, lo, t);
    lo = t;
  }
  return kHalfPi;
}

// The stable contact state at delta (the contact branch's stable part, theta in (0, top]).
double theta_at(const Curve& c, double delta, double top) {
  const auto f = [&](double t) { return delta - c.contact(t).delta; };  // < 0 at small theta, >= 0 at top
  return brent_root(c.lambda(), f, below(c.lambda(), f, top), top);
}

}  // namespace

SecondOpinion second_opinion(double lambda) {
  quiet_gsl();
  const Curve c(lambda);
  SecondOpinion o{};
  // The fold: closed form on the no-contact branch (d delta/d beta = 0 at beta*), else GSL's root.
  double top = kHalfPi;  // the stable contact part: theta in (0, top]
  if (c.fold_on_no_contact()) {
    const State f = c.no_contact(c.beta_star());
    o.delta_l = f.delta, o.P_fold = f.P, o.A_fold = 0.0;
  } else {
    top = theta_fold(c);
    const State f = c.contact(top);
    o.delta_l = f.delta, o.P_fold = f.P, o.A_fold = f.A;
  }
  // The landing at delta_r.
  const State onset = c.contact(kHalfPi);
  if (c.lands_on_no_contact()) {
    const State s = c.no_contact(2.0 * c.beta_star());
    o.P_landing = s.P, o.A_landing = 0.0;
  } else {
    const State s = c.contact(theta_at(c, c.delta_r(), top));
    o.P_landing = s.P, o.A_landing = s.A;
  }
  // The loss: P along y = delta - delta_l from the fold to delta_r (QAGP, split where the no-contact piece meets
  // onset). In y, not delta: at small lambda the loop is ~lambda^3 of delta_r wide, and delta's own rounding would
  // blur it. With the fold on the no-contact branch delta_r - delta_l = beta*^2/2 exactly (GM2007 (2.10)).
  const double width = c.fold_on_no_contact() ? 0.5 * c.beta_star() * c.beta_star() : c.delta_r() - o.delta_l;
  const double y_onset =
      c.fold_on_no_contact() ? 0.5 * (c.beta0() - c.beta_star()) * (c.beta0() - c.beta_star()) : -1.0;
  const auto P_at = [&](double y) {
    if (c.fold_on_no_contact() && y <= y_onset) return c.no_contact(c.beta_star() + std::sqrt(2.0 * y)).P;
    return c.contact(theta_at(c, o.delta_l + y, top)).P;
  };
  std::vector<double> pts = {0.0, width};
  if (y_onset > 0.0 && y_onset < width) pts.insert(pts.begin() + 1, y_onset);
  const gsl_function g = gsl_of(P_at);
  std::unique_ptr<gsl_integration_workspace, void (*)(gsl_integration_workspace*)> w(
      gsl_integration_workspace_alloc(400), gsl_integration_workspace_free);
  double integral = 0, err = 0;
  const int status = gsl_integration_qagp(const_cast<gsl_function*>(&g), pts.data(), pts.size(), 0.0, 1e-11, 400,
                                          w.get(), &integral, &err);
  if (status) gsl_failed(lambda, "QAGP of the loss", status);
  o.dw = -integral;
  // The pull-off: P falls along the no-contact branch to onset; on the contact branch its minimum by GSL's
  // minimiser, bracketed on two log grids, in theta towards the Hertz tail and in pi/2 - theta towards onset
  // (where the DMT-like minimum lies), or onset itself where P only rises from there.
  const auto P_theta = [&c](double t) { return c.contact(t).P; };
  std::vector<double> grid;
  for (int i = 0; i <= 300; ++i) grid.push_back(1e-6 * std::pow(0.5 * kHalfPi / 1e-6, i / 300.0));
  for (int i = 299; i >= 0; --i) grid.push_back(kHalfPi - 1e-10 * std::pow(0.5 * kHalfPi / 1e-10, i / 300.0));
  std::vector<double> P(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) P[i] = P_theta(grid[i]);
  const std::size_t best = static_cast<std::size_t>(std::min_element(P.begin(), P.end()) - P.begin());
  o.pull_off = onset.P;
  if (best > 0 && best + 1 < grid.size() && P[best] < onset.P) {
    // The nearest grid points strictly above the smallest bracket it (GSL's minimiser requires it).
    std::size_t lo = best - 1, hi = best + 1;
    while (lo > 0 && !(P[lo] > P[best])) --lo;
    while (hi + 1 < grid.size() && !(P[hi] > P[best])) ++hi;
    o.pull_off = brent_min(lambda, P_theta, grid[lo], grid[best], grid[hi]).second;
  }
  return o;
}

SecondOpinionReport check_grid_second_opinion(const GridScalars& g, int threads) {
  quiet_gsl();
  const std::size_t n = g.lambda.size();
  std::vector<std::array<double, 3>> rel(n);
  parallel_for(n, threads, [&](std::size_t k) {
    const Material m(g.gamma_bar[k / g.p0_bar.size()], g.p0_bar[k % g.p0_bar.size()]);
    const MaugisScales& s = m.scales();
    const SecondOpinion o = second_opinion(g.lambda[k]);
    const double e_cl = std::fabs(g.c_l[k] / s.D_over_rho - o.delta_l) / std::fabs(o.delta_l);
    // dw to 1e-9 relative and 1e-14 absolute (F D): 1e-9 (|dw| + 1e-5).
    const double e_dw = std::fabs(g.dw[k] / s.energy_over_Estar_rho3() - o.dw) / (std::fabs(o.dw) + 1e-5);
    const double e_po = std::fabs(g.pull_off[k] / s.F_over_Estar_rho2 - o.pull_off) / std::fabs(o.pull_off);
    rel[k] = {e_cl, e_dw, e_po};
    if (!(e_cl <= 1e-11 && e_dw <= 1e-9 && e_po <= 1e-11))
      detail::fail(ErrorKind::internal, "lambda = " + detail::format_double(g.lambda[k]) +
                                            ": the exact model and GSL's second opinion differ: c^l by " +
                                            detail::format_double(e_cl) + ", dw by " + detail::format_double(e_dw) +
                                            ", the pull-off by " + detail::format_double(e_po) + " (relative)");
  });
  SecondOpinionReport r;
  for (const auto& e : rel) {
    r.c_l = std::max(r.c_l, e[0]);
    r.dw = std::max(r.dw, e[1]);
    r.pull_off = std::max(r.pull_off, e[2]);
    ++r.checks;
  }
  return r;
}

}  // namespace adhroll::gen
