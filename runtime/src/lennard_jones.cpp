// The exact Lennard-Jones curve: tracing, turning points, the displacement-controlled paths, the loss and the
// pull-off (adhroll/lennard_jones.hpp; docs/model.md §15).
#include "adhroll/lennard_jones.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/lj_solver.hpp"

namespace adhroll {

namespace lj = detail::lj;
using boost::math::double_constants::pi;

namespace {

/// G with (2/3)(4 G^-2 - G^-8) = tol: the rigid (Derjaguin) far-field force, 2 integral_G^inf P dH, at centre gap
/// G (Newton from the leading term's root; the G^-8 term is ~1e-16 of the other there).
double cut_gap(double tol) {
  double G = std::sqrt(8.0 / (3.0 * tol));
  for (int i = 0; i < 4; ++i) {
    const double f = (2.0 / 3.0) * (4.0 / (G * G) - std::pow(G, -8)) - tol;
    const double df = (2.0 / 3.0) * (-8.0 / (G * G * G) + 8.0 * std::pow(G, -9));
    G -= f / df;
  }
  return G;
}

LJPoint point_of(const lj::State& s) {
  return LJPoint{s.sigma, s.Delta, s.Q, s.A, s.H0, s.ts != 0.0 ? s.dDelta_dsigma() : 0.0};
}

[[noreturn]] void internal(double mu, const std::string& what) {
  detail::fail(ErrorKind::internal, "Lennard-Jones curve at mu = " + detail::format_double(mu) + ": " + what);
}

}  // namespace

struct LennardJonesCurve::Impl {
  Impl(double mu, double delta_max, const LennardJonesNumerics& n);

  double mu, delta_max, delta_cut;
  lj::Solver solver;
  std::vector<lj::State> states;  // traced, sigma rising
  std::vector<LJPoint> points, folds;
  // Monotone pieces between turning points: [sigma_lo, sigma_hi], rising or falling in delta.
  struct Segment {
    std::size_t first, last;  // indices into `states` (the fold states are inserted into it)
    bool rising;
  };
  std::vector<Segment> segments;
  std::vector<std::pair<LJPoint, LJPoint>> jumps;
  std::optional<double> delta_r, delta_l;
  std::optional<LJPoint> jump_in, jump_out;
  double dw = 0;
  LJPoint pull_off;

  void trace();
  lj::State refine(const lj::State& a, const lj::State& b, bool fold) const;
  void find_turning_points();
  lj::State solve_on(std::size_t seg, double delta) const;
  lj::State solve_at(double sigma) const;
  /// The state at sigma reached from `from` (on the same side of sigma = 0).
  lj::State walk(const lj::State& from, double sigma) const;
  const lj::State& nearest(double sigma) const;
  double energy(const lj::State& s) const;
  void paths();
  void find_pull_off();
};

LennardJonesCurve::Impl::Impl(double mu_, double delta_max_, const LennardJonesNumerics& n)
    : mu(mu_),
      delta_max(delta_max_),
      delta_cut(lj_delta_cut()),
      solver(mu_, lj::Numerics{n.panel_order, n.edge_cell, n.grading, n.reach, n.max_step, 8.0}) {
  trace();
  find_turning_points();
  paths();
  find_pull_off();
  for (const lj::State& s : states) points.push_back(point_of(s));
}

void LennardJonesCurve::Impl::trace() {
  // From beyond the cut (twice its centre gap) to delta_max, by pseudo-arc-length steps in the (asinh delta,
  // asinh sigma) plane. At sigma = 0 the parameter's form switches: the step that would cross it lands on it.
  const double G = 2.0 * (1.0 - delta_cut);
  lj::State s = solver.start(G);
  if (!solver.solve_sigma(s, s.sigma)) internal(mu, "the far-field start does not converge");
  states.push_back(s);
  const double lt = solver.edge_cell();
  double h = 0.05;
  for (int n = 0; n < 20000; ++n) {
    if (s.Delta >= delta_max && s.ts > 0 && s.tD > 0) return;
    if (s.sigma >= 0 && s.mesh.kind == 0 && s.ts > 0) {
      // On the centre design the mesh stands still: let the edge move by at most one finest panel per step.
      const double r = std::sqrt(s.sigma), next = s.sigma + 2.0 * r * lt + lt * lt;
      h = std::min(h, (lj::Solver::hat(next) - lj::Solver::hat(s.sigma)) / s.ts);
    }
    lj::State next;
    int iterations = 0;
    const bool crosses = s.sigma < 0 && lj::Solver::unhat(lj::Solver::hat(s.sigma) + h * s.ts) >= 0;
    bool ok;
    if (crosses) {
      next = solver.predict_sigma(s, 0.0);
      ok = solver.solve_sigma(next, 0.0);
      // Into the contact parameter: first steps of about a finest panel (the edge starts at the centre).
      if (ok) h = 0.5 * lt * lt / std::max(std::fabs(next.ts), 1e-300);
    } else {
      ok = solver.step(s, h, next, iterations);
    }
    // A step that lands behind its start, turns sigma's direction, or needs many Newton iterations may have jumped
    // to another part of the curve (sigma rises along it): retry shorter; only a step too short to be wrong is a
    // turning point of sigma itself.
    const bool behind = ok && !(next.sigma > s.sigma && next.ts > 0);
    if (!ok || behind || (!crosses && iterations > 6)) {
      h *= 0.5;
      if (h < 1e-10)
        internal(mu, behind ? "the curve parameter turns back at c/eps = " + detail::format_double(next.Delta) +
                                  " (the parametrisation of docs/model.md §15 does not hold)"
                            : "the continuation stalls at c/eps = " + detail::format_double(s.Delta));
      continue;
    }
    if (!crosses) {
      if (iterations <= 4)
        h = std::min(1.5 * h, solver.numerics().max_step);
      else if (iterations >= 7)
        h *= 0.6;
    }
    s = std::move(next);
    states.push_back(s);
  }
  internal(mu, "the continuation does not reach c/eps = " + detail::format_double(delta_max));
}

lj::State LennardJonesCurve::Impl::solve_at(double sigma) const { return walk(nearest(sigma), sigma); }

lj::State LennardJonesCurve::Impl::walk(const lj::State& from, double sigma) const {
  // Newton at sigma from the prediction along from's tangent; where that fails (far from every traced state, e.g.
  // next to sigma = 0 at large mu, where one trace step spans the features), natural continuation in sigma from
  // `from`, halving the step after a failure and doubling it after a success.
  lj::State at = from;
  double step = sigma - at.sigma;
  for (int failures = 0; at.sigma != sigma;) {
    const double target = std::fabs(step) >= std::fabs(sigma - at.sigma) ? sigma : at.sigma + step;
    lj::State s = solver.predict_sigma(at, target);
    if (solver.solve_sigma(s, target)) {
      at = std::move(s);
      step *= 2.0;
    } else if (++failures > 40) {
      internal(mu, "no state at sigma = " + detail::format_double(sigma));
    } else {
      step *= 0.5;
    }
  }
  return at;
}

const lj::State& LennardJonesCurve::Impl::nearest(double sigma) const {
  // The traced state nearest in sigma on the same side of 0 (the parameter's form differs across it).
  const lj::State* best = nullptr;
  for (const lj::State& s : states)
    if ((s.sigma < 0) == (sigma < 0) || s.sigma == 0.0)
      if (!best || std::fabs(s.sigma - sigma) < std::fabs(best->sigma - sigma)) best = &s;
  return best ? *best : states.front();
}

lj::State LennardJonesCurve::Impl::refine(const lj::State& a0, const lj::State& b0, bool fold) const {
  // A root in sigma of d delta/d sigma (fold) or dQ/d sigma (a local minimum of Q) between two traced states,
  // by the Illinois variant of regula falsi on states solved at fixed sigma.
  auto f = [fold](const lj::State& s) { return fold ? s.dDelta_dsigma() : s.dQ_dsigma(); };
  lj::State a = a0, b = b0;
  double fa = f(a), fb = f(b);
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    double sm = (a.sigma * fb - b.sigma * fa) / (fb - fa);
    if (!(sm > std::min(a.sigma, b.sigma) && sm < std::max(a.sigma, b.sigma))) sm = 0.5 * (a.sigma + b.sigma);
    lj::State m = solver.predict_sigma(std::fabs(sm - a.sigma) < std::fabs(sm - b.sigma) ? a : b, sm);
    if (!solver.solve_sigma(m, sm)) internal(mu, "a turning point does not converge");
    const double fm = f(m);
    if ((fm > 0) == (fa > 0)) {
      a = std::move(m);
      fa = fm;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = std::move(m);
      fb = fm;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    if (std::fabs(b.sigma - a.sigma) <= 1e-14 * std::max(1.0, std::fabs(a.sigma))) break;
  }
  return std::fabs(fa) < std::fabs(fb) ? a : b;
}

void LennardJonesCurve::Impl::find_turning_points() {
  // Sign changes of d delta/d sigma between neighbouring traced states, each refined and inserted in order; the
  // segments run between them. The trace lands on sigma = 0, where the parameter's form (not the curve) changes:
  // the state there has the slope of the form below, so it pairs with its neighbours on both sides (sigma rises
  // along the curve in both forms, so the sign of d delta/d sigma is the direction of delta in both).
  std::vector<lj::State> out = {states.front()};
  std::vector<bool> fold = {false};
  for (std::size_t i = 1; i < states.size(); ++i) {
    const lj::State &a = states[i - 1], &b = states[i];
    const bool same_side = (a.sigma < 0) == (b.sigma < 0) || a.sigma == 0.0 || b.sigma == 0.0;
    if (same_side && (a.dDelta_dsigma() > 0) != (b.dDelta_dsigma() > 0)) {
      lj::State f = refine(a, b, true);
      folds.push_back(point_of(f));
      out.push_back(std::move(f));
      fold.push_back(true);
    }
    out.push_back(b);
    fold.push_back(false);
  }
  states = std::move(out);
  std::size_t first = 0;
  for (std::size_t i = 1; i < states.size(); ++i)
    if (fold[i] || i + 1 == states.size()) {
      segments.push_back({first, i, states[first].Delta < states[i].Delta});
      first = i;
    }
}

lj::State LennardJonesCurve::Impl::solve_on(std::size_t seg, double delta) const {
  // The state of segment seg at delta: bracketed by two traced states, solved at fixed delta from the one
  // interpolated; if that leaves the bracket (next to a turning point), by regula falsi in sigma.
  const Segment& g = segments[seg];
  std::size_t i = g.first;
  while (i + 1 < g.last && (g.rising ? states[i + 1].Delta < delta : states[i + 1].Delta > delta)) ++i;
  const lj::State &a = states[i], &b = states[i + 1];
  const double lo = a.sigma, hi = b.sigma;
  const double t = (delta - a.Delta) / (b.Delta - a.Delta);
  const double guess = lo + std::clamp(t, 0.0, 1.0) * (hi - lo);
  lj::State s = solver.predict_sigma(std::fabs(guess - lo) < std::fabs(guess - hi) ? a : b, guess);
  if (solver.solve_delta(s, delta) && s.sigma >= lo && s.sigma <= hi) return s;
  lj::State x = a, y = b;
  double fx = x.Delta - delta, fy = y.Delta - delta;
  int side = 0;
  for (int it = 0; it < 200; ++it) {
    double sm = (x.sigma * fy - y.sigma * fx) / (fy - fx);
    if (!(sm > std::min(x.sigma, y.sigma) && sm < std::max(x.sigma, y.sigma))) sm = 0.5 * (x.sigma + y.sigma);
    lj::State m = solver.predict_sigma(std::fabs(sm - x.sigma) < std::fabs(sm - y.sigma) ? x : y, sm);
    if (!solver.solve_sigma(m, sm)) internal(mu, "no state at c/eps = " + detail::format_double(delta));
    const double fm = m.Delta - delta;
    if (fm == 0.0) return m;
    if ((fm > 0) == (fx > 0)) {
      x = std::move(m);
      fx = fm;
      if (side == -1) fy *= 0.5;
      side = -1;
    } else {
      y = std::move(m);
      fy = fm;
      if (side == 1) fx *= 0.5;
      side = 1;
    }
    if (std::fabs(y.sigma - x.sigma) <= 1e-15 * std::max(1.0, std::fabs(x.sigma))) break;
  }
  return std::fabs(fx) < std::fabs(fy) ? x : y;
}

double LennardJonesCurve::Impl::energy(const lj::State& s) const {
  // Total potential energy at fixed c, in pi w rho eps (docs/model.md §15): the elastic energy (1/2) integral p u
  // dA and the interaction energy integral Phi(h) dA, Phi(H) = integral_H^inf P = H^-8/3 - (4/3) H^-2:
  //   E = integral P u x dx + 2 integral Phi(H) x dx,   u = H - (1 - Delta + x^2/2),
  // plus the analytic tail beyond x_out (H = x^2/2 + const there): 2 integral_Hout^inf Phi dH = 2 (Hout^-7/21 -
  // (4/3) Hout^-1); the tail's elastic part is O(x_out^-8).
  const lj::Design& d = *s.mesh.d;
  const double L = s.mesh.L(s.sigma);
  double e = 0.0, q = 0.0;
  for (int j = 0; j < d.size(); ++j) {
    const double H = s.H[static_cast<std::size_t>(j)], x = L * d.xi[j];
    const double P = lj::pressure(H), u = H - (1.0 - s.Delta + 0.5 * x * x);
    const double phi = std::pow(H, -8) / 3.0 - 4.0 / 3.0 / (H * H);
    e += d.w[j] * x * (P * u + 2.0 * phi);
    q += d.w[j] * x * P;
  }
  e *= L;
  const double xo = L * d.xi_out(), Hout = 1.0 - s.Delta + 0.5 * xo * xo + 2.0 * solver.m() * L * q / xo;
  return e + 2.0 * (std::pow(Hout, -7) / 21.0 - 4.0 / 3.0 / Hout);
}

void LennardJonesCurve::Impl::paths() {
  // The approach walks the segments forward: at the end of a rising segment that is a turning point it jumps, at
  // fixed delta, to the first later rising segment that reaches that delta. The withdrawal walks backward from the
  // last segment likewise. Each jump releases the potential-energy difference of its two states; their sum is the
  // loss per cycle.
  std::vector<std::pair<LJPoint, LJPoint>> in, out;
  dw = 0.0;
  const std::size_t n = segments.size();
  for (std::size_t j = 0; j < n; ++j) {
    if (!segments[j].rising || j + 1 == n) continue;
    const lj::State& f = states[segments[j].last];
    std::size_t k = j + 1;
    while (k < n && !(segments[k].rising && states[segments[k].last].Delta > f.Delta)) ++k;
    if (k == n) internal(mu, "an approach jump has nowhere to land");
    const lj::State land = solve_on(k, f.Delta);
    in.emplace_back(point_of(f), point_of(land));
    dw += energy(f) - energy(land);
    j = k - 1;  // continue on segment k (the loop's ++j)
  }
  for (std::size_t j = n; j-- > 0;) {
    if (!segments[j].rising || j == 0) continue;
    const lj::State& f = states[segments[j].first];
    std::size_t k = j;
    while (k-- > 0)
      if (segments[k].rising && states[segments[k].first].Delta < f.Delta) break;
    if (k == static_cast<std::size_t>(-1)) internal(mu, "a withdrawal jump has nowhere to land");
    const lj::State land = solve_on(k, f.Delta);
    out.emplace_back(point_of(f), point_of(land));
    dw += energy(f) - energy(land);
    j = k + 1;
  }
  if (!in.empty()) {
    delta_r = in.front().first.delta;
    jump_in = in.front().second;
  }
  if (!out.empty()) {
    delta_l = out.back().first.delta;
    jump_out = out.back().first;
  }
  jumps = std::move(in);
  jumps.insert(jumps.end(), out.begin(), out.end());
}

void LennardJonesCurve::Impl::find_pull_off() {
  // The least P over the curve: the smallest local minimum (dQ/d sigma from - to +, refined) or an end.
  lj::State best = states.front();
  for (std::size_t i = 1; i < states.size(); ++i) {
    const lj::State &a = states[i - 1], &b = states[i];
    const bool same_side = (a.sigma < 0) == (b.sigma < 0) || a.sigma == 0.0 || b.sigma == 0.0;
    if (same_side && a.dQ_dsigma() < 0 && b.dQ_dsigma() > 0) {
      const lj::State m = refine(a, b, false);
      if (m.Q < best.Q) best = m;
    }
    if (b.Q < best.Q) best = b;
  }
  pull_off = point_of(best);
}

// ---------------------------------------------------------------------------------------------------------

LennardJonesCurve::LennardJonesCurve(double mu, double delta_max, const LennardJonesNumerics& n) {
  detail::require_in("mu", mu, mu_min, mu_max);
  detail::require_in("c_max/eps", delta_max, 1.0, delta_limit);
  if (!(n.panel_order == 8 || n.panel_order == 12 || n.panel_order == 16 || n.panel_order == 20))
    detail::fail(ErrorKind::bad_argument,
                 "panel_order = " + std::to_string(n.panel_order) + " is invalid: it must be 8, 12, 16 or 20");
  detail::require_in("edge_cell", n.edge_cell, 1e-6, 1.0);
  detail::require_in("grading", n.grading, 1.2, 2.0);
  detail::require_in("reach", n.reach, 20.0, 1e4);
  detail::require_in("max_step", n.max_step, 1e-6, 1.0);
  impl_ = std::make_shared<const Impl>(mu, delta_max, n);
}

double LennardJonesCurve::mu() const noexcept { return impl_->mu; }
double LennardJonesCurve::delta_max() const noexcept { return impl_->delta_max; }
double LennardJonesCurve::delta_cut() const noexcept { return impl_->delta_cut; }
const std::vector<LJPoint>& LennardJonesCurve::points() const noexcept { return impl_->points; }
const std::vector<LJPoint>& LennardJonesCurve::turning_points() const noexcept { return impl_->folds; }
bool LennardJonesCurve::single_valued() const noexcept { return impl_->folds.empty(); }
std::optional<double> LennardJonesCurve::delta_r() const noexcept { return impl_->delta_r; }
std::optional<double> LennardJonesCurve::delta_l() const noexcept { return impl_->delta_l; }
std::optional<LJPoint> LennardJonesCurve::jump_in_state() const noexcept { return impl_->jump_in; }
std::optional<LJPoint> LennardJonesCurve::jump_out_state() const noexcept { return impl_->jump_out; }
const std::vector<std::pair<LJPoint, LJPoint>>& LennardJonesCurve::jumps() const noexcept { return impl_->jumps; }
double LennardJonesCurve::dw() const noexcept { return impl_->dw; }
double LennardJonesCurve::pull_off() const noexcept { return impl_->pull_off.P; }
const LJPoint& LennardJonesCurve::pull_off_point() const noexcept { return impl_->pull_off; }

namespace {
void check_delta(double delta, double delta_max) {
  if (!(std::isfinite(delta) && delta <= delta_max))
    detail::fail(ErrorKind::bad_argument, "c/eps = " + detail::format_double(delta) +
                                              " is outside the traced range (-inf, " +
                                              detail::format_double(delta_max) + "]");
}
}  // namespace

LJPoint LennardJonesCurve::approach(double delta) const {
  check_delta(delta, impl_->delta_max);
  if (delta < impl_->delta_cut) return LJPoint{0, delta, 0, 0, 0, 0};
  // The first rising segment that reaches past delta (docs/model.md §15): at a turning point's own delta the
  // approach has already jumped, so c_r itself gives the landing state, as the Maugis-Dugdale paths do.
  const auto& g = impl_->segments;
  for (std::size_t j = 0; j < g.size(); ++j)
    if (g[j].rising && impl_->states[g[j].last].Delta > delta) return point_of(impl_->solve_on(j, delta));
  return point_of(impl_->solve_on(g.size() - 1, delta));
}

LJPoint LennardJonesCurve::withdrawal(double delta) const {
  check_delta(delta, impl_->delta_max);
  if (delta < impl_->delta_cut) return LJPoint{0, delta, 0, 0, 0, 0};
  // The last rising segment that reaches down to delta (s_l(c) = sup{s : c(s) <= c}).
  const auto& g = impl_->segments;
  for (std::size_t j = g.size(); j-- > 0;)
    if (g[j].rising && impl_->states[g[j].first].Delta <= delta) return point_of(impl_->solve_on(j, delta));
  return point_of(impl_->solve_on(0, delta));
}

LJPoint LennardJonesCurve::at_parameter(double sigma) const {
  const double lo = impl_->states.front().sigma, hi = impl_->states.back().sigma;
  detail::require_in("sigma", sigma, lo, hi);
  return point_of(impl_->solve_at(sigma));
}

std::vector<LJPoint> LennardJonesCurve::at_parameters(const std::vector<double>& sigma) const {
  // In order, each solve predicted from the previous sample (or the nearest traced state, when that is nearer or
  // on the other side of sigma = 0) and solved by chord iterations on a kept factorisation.
  std::vector<LJPoint> out;
  const double lo = impl_->states.front().sigma, hi = impl_->states.back().sigma;
  const lj::Solver& solver = impl_->solver;
  lj::Solver::Factor factor;
  lj::State prev;
  bool have = false;
  for (const double s : sigma) {
    detail::require_in("sigma", s, lo, hi);
    const lj::State& traced = impl_->nearest(s);
    const bool use_prev = have && ((prev.sigma < 0) == (s < 0) || prev.sigma == 0.0) &&
                          std::fabs(prev.sigma - s) < std::fabs(traced.sigma - s);
    lj::State st = solver.predict_sigma(use_prev ? prev : traced, s);
    if (!solver.solve_sigma_chord(st, s, factor)) st = impl_->walk(use_prev ? prev : traced, s);
    out.push_back(point_of(st));
    prev = std::move(st);
    have = true;
  }
  return out;
}

std::vector<LJPoint> LennardJonesCurve::at_centre_gaps(const std::vector<double>& gaps) const {
  // Past sigma = 0 the centre gap falls along the curve: each state is predicted at the sigma interpolated between
  // the traced states that bracket its gap (or from the previous sample), then solved at fixed gap (sigma free),
  // again on the mesh for the sigma found if that differs.
  std::vector<LJPoint> out;
  const auto& st = impl_->states;
  const lj::Solver& solver = impl_->solver;
  lj::Solver::Factor factor;
  lj::State prev;
  bool have = false;
  for (const double g : gaps) {
    detail::require_in("centre gap h(0)/eps", g, st.back().H0, lj::kEdgeGap);
    std::size_t i = 0;
    while (i + 1 < st.size() && !(st[i + 1].sigma >= 0 && st[i + 1].H0 <= g)) ++i;
    const lj::State &a = st[i], &b = st[std::min(i + 1, st.size() - 1)];
    const double f = b.H0 != a.H0 ? (g - a.H0) / (b.H0 - a.H0) : 0.0;
    const double guess = std::max(0.0, a.sigma + std::clamp(f, 0.0, 1.0) * (b.sigma - a.sigma));
    const lj::State& from = have && std::fabs(prev.sigma - guess) < std::fabs(a.sigma - guess) ? prev : a;
    lj::State s = solver.predict_sigma(from, guess);
    bool ok = solver.solve_gap_chord(s, g, factor);
    if (ok && solver.mesh_for(s.sigma).d != s.mesh.d) {
      lj::State r = solver.predict_sigma(s, s.sigma);
      ok = solver.solve_gap_chord(r, g, factor);
      s = std::move(r);
    }
    if (!ok) internal(impl_->mu, "no state at the centre gap " + detail::format_double(g));
    out.push_back(point_of(s));
    prev = std::move(s);
    have = true;
  }
  return out;
}

double LennardJonesCurve::energy_at(double sigma) const {
  const double lo = impl_->states.front().sigma, hi = impl_->states.back().sigma;
  detail::require_in("sigma", sigma, lo, hi);
  return impl_->energy(impl_->solve_at(sigma));
}

double LennardJonesCurve::parameter_at_centre_gap(double H0) const {
  detail::require_in("centre gap h(0)/eps", H0, 1e-3, lj::kEdgeGap);
  // H0 falls along the curve past sigma = 0 (where it is kEdgeGap): bracket between traced states, then regula
  // falsi (Illinois) on states solved at fixed sigma.
  const auto& st = impl_->states;
  std::size_t i = 0;
  while (i < st.size() && !(st[i].sigma >= 0 && st[i].H0 <= H0)) ++i;
  if (i == st.size() || i == 0)
    detail::fail(ErrorKind::bad_argument, "centre gap h(0)/eps = " + detail::format_double(H0) +
                                              " is not reached on the traced curve (down to " +
                                              detail::format_double(st.back().H0) + ")");
  if (st[i].H0 == H0) return st[i].sigma;
  lj::State a = st[i - 1], b = st[i];
  double fa = a.H0 - H0, fb = b.H0 - H0;
  int side = 0;
  for (int it = 0; it < 100 && std::fabs(b.sigma - a.sigma) > 1e-15 * std::max(1.0, b.sigma); ++it) {
    double sm = (a.sigma * fb - b.sigma * fa) / (fb - fa);
    if (!(sm > a.sigma && sm < b.sigma)) sm = 0.5 * (a.sigma + b.sigma);
    lj::State m = impl_->solver.predict_sigma(std::fabs(sm - a.sigma) < std::fabs(sm - b.sigma) ? a : b, sm);
    if (!impl_->solver.solve_sigma(m, sm)) internal(impl_->mu, "no state at sigma = " + detail::format_double(sm));
    const double fm = m.H0 - H0;
    if (fm == 0.0) return sm;
    if ((fm > 0) == (fa > 0)) {
      a = std::move(m);
      fa = fm;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = std::move(m);
      fb = fm;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  return std::fabs(fa) < std::fabs(fb) ? a.sigma : b.sigma;
}

// ---------------------------------------------------------------------------------------------------------

double tabor_mu(double g, double p) noexcept {
  // mu^3 = rho w^2/(E*^2 eps^3) = (w/(E* rho))^2 (rho/eps)^3 = (g p)^2 (9 sqrt3/(16 g))^3.
  const double k = 9.0 * std::sqrt(3.0) / 16.0;
  return std::cbrt(p * p * k * k * k / g);
}

double lj_range_over_rho(double g) noexcept { return 16.0 * g / (9.0 * std::sqrt(3.0)); }

double lj_delta_cut() noexcept {
  static const double cut = 1.0 - cut_gap(LennardJonesCurve::tail_tolerance);
  return cut;
}

namespace {
double curve_mu(const Material& m) {
  const double mu = tabor_mu(m.gamma_bar(), m.p0_bar());
  if (!(mu >= LennardJonesCurve::mu_min && mu <= LennardJonesCurve::mu_max))
    detail::fail(ErrorKind::bad_argument,
                 "gamma/(p0 rho) = " + detail::format_double(m.gamma_bar()) + ", p0/E* = " +
                     detail::format_double(m.p0_bar()) + " give Tabor's mu = " + detail::format_double(mu) +
                     ", outside the Lennard-Jones model's range [" + detail::format_double(LennardJonesCurve::mu_min) +
                     ", " + detail::format_double(LennardJonesCurve::mu_max) + "]");
  return mu;
}
double checked_c_max(double c) {
  detail::require_in("c_max/rho", c, 1e-12, ExactLJAsperity::max_c_over_rho);
  return c;
}
}  // namespace

ExactLJAsperity::ExactLJAsperity(const Material& m, double c_max, const LennardJonesNumerics& n)
    : material_(m),
      c_max_(checked_c_max(c_max)),
      eps_(lj_range_over_rho(m.gamma_bar())),
      curve_(curve_mu(m), std::clamp(c_max_ / eps_, 1.0, LennardJonesCurve::delta_limit), n) {
  if (c_max_ / eps_ > LennardJonesCurve::delta_limit)
    detail::fail(ErrorKind::bad_argument, "c_max/rho = " + detail::format_double(c_max_) + " is " +
                                              detail::format_double(c_max_ / eps_) +
                                              " eps for this material, beyond the model's " +
                                              detail::format_double(LennardJonesCurve::delta_limit) + " eps");
}

AsperityState ExactLJAsperity::to_rho_units(const LJPoint& p) const noexcept {
  // c = Delta eps, q = P pi w rho (w/(E* rho) = gammabar p0bar), a = A sqrt(rho eps).
  const double F = pi * material_.work_over_Estar_rho();
  const ContactKind b = p.P == 0.0 && p.A == 0.0 && p.H0 == 0.0 ? ContactKind::none
                        : p.A > 0.0                             ? ContactKind::contact
                                                                : ContactKind::no_contact;
  return AsperityState{p.delta * eps_, p.P * F, p.A * std::sqrt(eps_), 0.0, b};
}

std::optional<double> ExactLJAsperity::c_r() const noexcept {
  if (auto d = curve_.delta_r()) return *d * eps_;
  return std::nullopt;
}
std::optional<double> ExactLJAsperity::c_l() const noexcept {
  if (auto d = curve_.delta_l()) return *d * eps_;
  return std::nullopt;
}
double ExactLJAsperity::c_cut() const noexcept { return curve_.delta_cut() * eps_; }
double ExactLJAsperity::dw() const noexcept { return curve_.dw() * pi * material_.work_over_Estar_rho() * eps_; }
double ExactLJAsperity::pull_off() const noexcept { return curve_.pull_off() * pi * material_.work_over_Estar_rho(); }
std::optional<AsperityState> ExactLJAsperity::jump_in_state() const noexcept {
  if (auto p = curve_.jump_in_state()) return to_rho_units(*p);
  return std::nullopt;
}
std::optional<AsperityState> ExactLJAsperity::jump_out_state() const noexcept {
  if (auto p = curve_.jump_out_state()) return to_rho_units(*p);
  return std::nullopt;
}

void ExactLJAsperity::check_c(double c) const {
  if (!(std::isfinite(c) && c <= c_max_))
    detail::fail(ErrorKind::bad_argument, "c/rho = " + detail::format_double(c) +
                                              " is outside the supported range (-inf, " +
                                              detail::format_double(c_max_) + "]");
}

AsperityState ExactLJAsperity::approach(double c) const {
  check_c(c);
  AsperityState s = to_rho_units(curve_.approach(std::min(c / eps_, curve_.delta_max())));
  s.c_over_rho = c;
  return s;
}

AsperityState ExactLJAsperity::withdrawal(double c) const {
  check_c(c);
  AsperityState s = to_rho_units(curve_.withdrawal(std::min(c / eps_, curve_.delta_max())));
  s.c_over_rho = c;
  return s;
}

}  // namespace adhroll
