// The rough cylinder's implementation; the API and its conventions are in adhroll/cylinder.hpp, the
// inverse P(c) = P in adhroll/detail/cylinder_inverse.hpp. The library instantiates it for TableAsperity and
// ExactAsperity (src/cylinder.cpp); include this header only to bind a cylinder to another model.
#pragma once
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/detail/cylinder_gaussian.hpp"
#include "adhroll/detail/cylinder_inverse.hpp"
#include "adhroll/detail/cylinder_phase.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll {

namespace detail {

/// c/R from c/rho as the cylinder converts it: c_max/R with (c_max/R)/(rho/R) <= max_c_over_rho exactly.
inline double largest_c_over_R(double max_c_over_rho, double rho_over_R) noexcept {
  double cm = max_c_over_rho * rho_over_R;
  while (cm / rho_over_R > max_c_over_rho) cm = std::nextafter(cm, -std::numeric_limits<double>::infinity());
  return cm;
}

}  // namespace detail

template <class Model>
BasicCylinder<Model>::BasicCylinder(Model model, const Geometry& geometry, double phase)
    : model_(std::move(model)), geom_(geometry), phase_(phase) {
  validate(geom_);
  detail::validate_phase(phase_);
  rho_ = geom_.rho_over_R;
  rho2_ = rho_ * rho_;
  pitch_ = boost::math::double_constants::two_pi / static_cast<double>(geom_.N);  // l/R = 2 pi/N
  cr_rho_ = model_.c_r();
  cl_rho_ = model_.c_l();
  cr_ = cr_rho_ * rho_;
  cl_ = cl_rho_ * rho_;
  dw_ = model_.dw() * rho2_ * rho_;
  // The model needs the asperities' adhesive range small against the cylinder (docs/model.md §6,
  // rho << R): a jump-out below -R/2 is outside it, and at |c^l| >> R the breakpoints c^l + 2 sin^2(i pi/N)
  // are not even representable apart (a fuzz finding: gamma/(p0 rho) = 4e45 hung the inverse).
  if (!(cl_ > -0.5))
    detail::fail(ErrorKind::bad_argument,
                 "c^l/R = " + detail::format_double(cl_) + " (gamma/(p0 rho) = " + detail::format_double(-cr_rho_) +
                     ", rho/R = " + detail::format_double(rho_) +
                     ") is outside the model: the jump-out penetration must lie above -R/2, i.e. the adhesive range "
                     "must be small against the cylinder radius");

  // Largest c/R: c/rho <= max_c_over_rho exactly as the model will see it, and (c - c^l)/R <= 1.
  c_max_ = std::min(detail::largest_c_over_R(Model::max_c_over_rho, rho_), 1.0 + cl_);
  if (!(c_max_ > cr_))
    detail::fail(ErrorKind::bad_argument,
                 "c^r/R = " + detail::format_double(cr_) +
                     " is not below the largest supported c/R = " + detail::format_double(c_max_) + " (min(" +
                     detail::format_double(Model::max_c_over_rho) + " rho/R, 1 + c^l/R)): nothing could ever interact");

  tabulate(right_, phase_, 0, cr_);
  tabulate(left_, -phase_, 1, cl_);

  landing_ = model_.landing();
  init_fold();
  init_branch_bounds();
}

template <class Model>
void BasicCylinder<Model>::tabulate(LatticeSide& side, double shift, long long i_min, double thr) {
  // GM2007 (2.1): c_i = c - 2R sin^2(t_i l/(2R)), l/(2R) = pi/N, t_i = i + shift; tabulate up to the first i
  // that cannot interact anywhere in the domain (c_max - s_i < c^l), which also serves as a sentinel. Past
  // t = N/4 (s > 1 > c_max - c^l) nothing interacts; +inf there also stops the periodic sin^2 for small N.
  using boost::math::double_constants::pi;
  side.s.clear();
  side.i_min = i_min;
  side.thr = thr;
  for (long long i = 0;; ++i) {
    const double t_i = static_cast<double>(i) + shift;
    if (4.0 * t_i > static_cast<double>(geom_.N)) {
      side.s.push_back(std::numeric_limits<double>::infinity());
      break;
    }
    const double t = std::sin(pi * t_i / static_cast<double>(geom_.N));
    side.s.push_back(2.0 * t * t);
    if (i >= i_min && !(c_max_ - side.s.back() >= cl_)) break;
  }
  side.i_max = static_cast<long long>(side.s.size()) - 2;
}

template <class Model>
BasicCylinder<Model> BasicCylinder<Model>::with_phase(double phase) const {
  BasicCylinder<Model> out(*this);
  detail::validate_phase(phase);
  out.phase_ = phase;
  out.tabulate(out.right_, phase, 0, cr_);
  out.tabulate(out.left_, -phase, 1, cl_);
  return out;
}

template <class Model>
void BasicCylinder<Model>::init_fold() {
  // A model that tests its threshold after a unit conversion may reject c_l() by an ulp.
  double x = cl_rho_;
  fold_ = model_.withdrawal(x);
  for (int k = 0; k < 16 && fold_.kind == ContactKind::none; ++k) {
    x = std::nextafter(x, std::numeric_limits<double>::infinity());
    fold_ = model_.withdrawal(x);
  }
  if (fold_.kind == ContactKind::none)
    detail::fail(ErrorKind::internal,
                 "cylinder: the model has no state at its own c_l = " + detail::format_double(cl_rho_));
  fold_.c_over_rho = cl_rho_;
}

template <class Model>
void BasicCylinder<Model>::init_branch_bounds() {
  // The stable branch f(c) = withdrawal(c).q (rho units): unimodal, falling to the pull-off, then rising.
  const double hi_rho = Model::max_c_over_rho;
  const auto f = [this](double c) { return model_.withdrawal(std::max(c, cl_rho_)).q_over_Estar_rho2; };
  // A point where f > 0 (on the rising part), marching up from c^r.
  double step = cr_rho_ - cl_rho_, xpos = std::min(cr_rho_ + step, hi_rho);
  double fpos = f(xpos);
  while (!(fpos > 0.0) && xpos < hi_rho) {
    step *= 2.0;
    xpos = std::min(cr_rho_ + step, hi_rho);
    fpos = f(xpos);
  }
  // The minimum on [c_l, xpos] by Brent's method (Boost), in t = (c - c_l)/width so that its tolerance is
  // relative to the bracket: with 26 bits it stops once its bracket, which keeps the minimizer of a unimodal
  // f, lies within 2 (2^-25 t + 2^-27) <= 7.5e-8 of its best t.
  const double width = xpos - cl_rho_;
  const auto ft = [&](double t) { return f(cl_rho_ + t * width); };
  std::uintmax_t iters = 200;
  const std::pair<double, double> best = boost::math::tools::brent_find_minima(ft, 0.0, 1.0, 26, iters);
  if (iters >= 200)
    detail::fail(ErrorKind::internal, "cylinder: the search for the minimum of the stable branch did not converge");
  const double fmin = std::min({fold_.q_over_Estar_rho2, best.second, fpos});
  if (!(fmin < 0.0))
    detail::fail(ErrorKind::internal, "cylinder: the model's stable branch has no negative minimum (min q = " +
                                          detail::format_double(fmin) + ")");
  // Margins, 1e-6 of the bracket (13 times Brent's tolerance): the true minimum may also sit a rounding-flat
  // distance away (~1e-8 of the scale, where f moves by an ulp) and lie a hair lower.
  const double c_best = cl_rho_ + best.first * width;
  q_po_lb_ = fmin - 1e-6 * std::fabs(fmin);
  po_lo_ = (c_best - 1e-6 * width) * rho_;
  po_hi_ = (c_best + 1e-6 * width) * rho_;
  // The zero of f on the rising part: f >= 0 and increasing above it. Take the bracket's upper end.
  if (fpos > 0.0) {
    const double lo = c_best + 1e-6 * width;  // past the minimizer, where f < 0
    const double flo = f(lo);
    double z = lo;  // f(lo) >= 0 already: lo is past the minimizer, where f rises
    if (flo < 0.0) {
      z = detail::bracketed_root(f, lo, xpos, flo, fpos, detail::RelAbsTolerance{2e-15, 0.0},
                                 detail::RootPick::smaller_residual);
      while (!(f(z) > 0.0)) z = std::nextafter(z, std::numeric_limits<double>::infinity());
    }
    cz_ = z * rho_;
    cz_ += 4.0 * std::numeric_limits<double>::epsilon() * (std::fabs(cz_) + std::fabs(cl_));
  } else {
    cz_ = std::numeric_limits<double>::infinity();
  }
  // Contact onset (a kink of f when the fold lies on the no-contact branch): the lowest c with a > 0, by
  // bisection on the model's own states (the phase and height integrals split there).
  double lo = cl_rho_, hi = xpos;
  if (fold_.a_over_rho > 0.0 || !(model_.withdrawal(hi).a_over_rho > 0.0)) {
    c_on_ = cl_;
  } else {
    for (int k = 0; k < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(hi); ++k) {
      const double m = 0.5 * (lo + hi);
      (model_.withdrawal(m).a_over_rho > 0.0 ? hi : lo) = m;
    }
    c_on_ = hi * rho_;
  }
}

template <class Model>
void BasicCylinder<Model>::check_c(double c) const {
  if (!std::isfinite(c) || c > c_max_)
    detail::fail(ErrorKind::bad_argument,
                 "c/R = " + detail::format_double(c) + " is outside the supported range (-inf, " +
                     detail::format_double(c_max_) + "] (c/rho <= " + detail::format_double(Model::max_c_over_rho) +
                     " and (c - c^l)/R <= 1)");
}

template <class Model>
long long BasicCylinder<Model>::last_index(const LatticeSide& side, double c, double thr) const noexcept {
  // The s_i increase, so the interacting indices are a prefix i_min..n.
  const std::vector<double>& s = side.s;
  if (!(c - s[side.i_min] >= thr)) return side.i_min - 1;
  // Closed form, GM2007 (2.11)-(2.12) corrected: t = (2R/l) arcsin sqrt((c - thr)/(2R)), 2R/l = N/pi, and the
  // last t_i = i +- phi below it.
  // (The guess only has to be close: the guards below make the count exact. Below x = 1e-2 two terms of
  // arcsin y = y + y^3/6 + ... leave < 1e-8 relative, and skip the libm call.)
  const double x = std::min(0.5 * (c - thr), 1.0), y = std::sqrt(x);
  const double arc = x < 1e-2 ? y * (1.0 + x / 6.0) : std::asin(y);
  const double shift = side.i_min == 0 ? -phase_ : phase_;
  const double nf = std::floor(static_cast<double>(geom_.N) * boost::math::double_constants::one_div_pi * arc + shift);
  const double lo = static_cast<double>(side.i_min), hi = static_cast<double>(side.i_max);
  long long n = nf < lo ? side.i_min : (nf > hi ? side.i_max : static_cast<long long>(nf));
  // Guard the floor against rounding by the defining test itself.
  while (n < side.i_max && c - s[n + 1] >= thr) ++n;
  while (n > side.i_min && !(c - s[n] >= thr)) --n;
  return n;
}

template <class Model>
double BasicCylinder<Model>::breakpoint(long long i, bool on_approach) const noexcept {
  const LatticeSide& sd = side(on_approach);
  const double inf = std::numeric_limits<double>::infinity(), thr = sd.thr, si = sd.s[i];
  double b = thr + si;
  while (!(b - si >= thr)) b = std::nextafter(b, inf);
  for (;;) {
    const double p = std::nextafter(b, -inf);
    if (p - si >= thr)
      b = p;
    else
      break;
  }
  return b;
}

template <class Model>
template <Branch B>
AsperityState BasicCylinder<Model>::branch_state(double x, bool* from_model) const {
  constexpr bool approach = B == Branch::approach;
  AsperityState s = approach ? model_.approach(x) : model_.withdrawal(x);
  if (from_model) *from_model = s.kind != ContactKind::none;
  if (s.kind == ContactKind::none) {
    // The unit conversion, or the model's own threshold test, may reject its threshold by an ulp; the state
    // there is the landing (approach) or the fold (withdrawal).
    const double thr = approach ? cr_rho_ : cl_rho_;
    if (!(x <= thr + 1e-12 * (1.0 + std::fabs(thr)))) empty_branch(x, B);
    s = approach ? landing_ : fold_;
    s.c_over_rho = x;
  }
  return s;
}

template <class Model>
void BasicCylinder<Model>::empty_branch(double x, Branch b) const {
  detail::fail(ErrorKind::internal, std::string("cylinder: the model's ") + to_string(b) +
                                        " branch is empty at c/rho = " + detail::format_double(x));
}

template <class Model>
AsperityState BasicCylinder<Model>::right_state(double ci, bool* from_model) const {
  return branch_state<Branch::approach>(std::max(ci / rho_, cr_rho_), from_model);
}

template <class Model>
AsperityState BasicCylinder<Model>::left_state(double ci) const {
  return branch_state<Branch::withdrawal>(std::max(ci / rho_, cl_rho_));
}

template <class Model>
AsperityState BasicCylinder<Model>::state_at(double c, long long i, bool on_approach) const {
  return on_approach ? right_state(c - right_.s[i]) : left_state(c - left_.s[i]);  // c_i from GM2007 (2.1)
}

template <class Model>
template <class F>
void BasicCylinder<Model>::for_each_interacting(long long nr, long long nl, F&& f) {
  for (long long i = 0; i <= nr; ++i) f(i, true);
  for (long long i = 1; i <= nl; ++i) f(i, false);
}

namespace detail {
/// Asperities gathered per model call (stack buffers); a leaving asperity i < kChunk can reuse its twin.
constexpr long long kChunk = 256;
}  // namespace detail

template <class Model>
template <typename BasicCylinder<Model>::Second S, bool Kinds, Branch Side>
void BasicCylinder<Model>::evaluate(const double* x, long long n, double* q, double* s, ContactKind* kind,
                                    bool* from_model) const {
  if constexpr (batched<S, Kinds>()) {
    if (n <= 0) return;
    if constexpr (S == Second::slope)
      model_.withdrawal_slope(x, static_cast<std::size_t>(n), q, s);
    else
      model_.withdrawal(x, static_cast<std::size_t>(n), q, S == Second::contact_radius ? s : nullptr);
  } else {
    static_assert(S != Second::slope, "slopes come from the model's batch call withdrawal_slope");
    for (long long k = 0; k < n; ++k) {
      const AsperityState st = branch_state<Side>(x[k], &from_model[k]);
      q[k] = st.q_over_Estar_rho2;
      if constexpr (S == Second::contact_radius) s[k] = st.a_over_rho;
      if constexpr (Kinds) kind[k] = st.kind;
    }
  }
}

template <class Model>
template <typename BasicCylinder<Model>::Second S, bool Kinds, class Sink>
long long BasicCylinder<Model>::gather(double c, long long nr, long long nl, Sink&& sink) const {
  if constexpr (batched<S, Kinds>())
    if (nr < detail::kChunk && nl < detail::kChunk) return gather_once<S>(c, nr, nl, sink);
  return gather_sides<S, Kinds>(c, nr, nl, sink);
}

template <class Model>
template <typename BasicCylinder<Model>::Second S, class Sink>
long long BasicCylinder<Model>::gather_once(double c, long long nr, long long nl, Sink&& sink) const {
  // x holds the approach side, then the leaving asperities without a twin. x = (c - s_i)/rho falls with i,
  // so the twins a leaving asperity can reuse (x >= c^r/rho before the clamp) are a prefix i <= k_twin.
  constexpr long long kBuf = 2 * detail::kChunk;
  constexpr bool kSecond = S != Second::none;
  double x[kBuf], q[kBuf], s[kSecond ? kBuf : 1];
  for (long long k = 0; k <= nr; ++k) x[k] = (c - right_.s[k]) / rho_;
  long long k_twin = nr;
  while (k_twin >= 0 && !(x[k_twin] >= cr_rho_)) --k_twin;
  for (long long k = 0; k <= nr; ++k) x[k] = std::max(x[k], cr_rho_);
  const long long l0 = phase_ == 0.0 ? std::min(std::max(k_twin, 0LL), nl) + 1 : 1;  // first own leaving index
  const long long nown = std::max(nl + 1 - l0, 0LL);
  for (long long j = 0; j < nown; ++j) x[nr + 1 + j] = std::max((c - left_.s[l0 + j]) / rho_, cl_rho_);
  evaluate<S, false, Branch::withdrawal>(x, nr + 1 + nown, q, s, nullptr, nullptr);
  // Three runs in the summation order: the approach side, the leaving twins (their approach states), the
  // leaving asperities without a twin.
  const double* const so = kSecond ? s : nullptr;
  sink(Gathered{0, nr + 1, q, so, nullptr});
  if (l0 > 1) sink(Gathered{nr + 1, l0 - 1, q + 1, kSecond ? s + 1 : nullptr, nullptr});
  if (nown > 0) sink(Gathered{nr + l0, nown, q + nr + 1, kSecond ? s + nr + 1 : nullptr, nullptr});
  return nr + 1 + nown;
}

template <class Model>
template <typename BasicCylinder<Model>::Second S, bool Kinds, class Sink>
long long BasicCylinder<Model>::gather_sides(double c, long long nr, long long nl, Sink&& sink) const {
  constexpr long long K = detail::kChunk;
  constexpr bool kSecond = S != Second::none, kBatch = batched<S, Kinds>();
  double x[K], xu[K], q[K], s[K], tq[K], ts[K];
  ContactKind kd[K], tk[K];
  bool from_model[K], reuse[K];
  double* const so = kSecond ? s : nullptr;
  ContactKind* const ko = Kinds ? kd : nullptr;
  const bool shared = phase_ == 0.0;  // both sides at the same offsets
  long long calls = 0;
  for (long long i0 = 0; i0 <= nr; i0 += K) {  // the approach side
    const long long n = std::min(K, nr + 1 - i0);
    for (long long k = 0; k < n; ++k) {
      xu[k] = (c - right_.s[i0 + k]) / rho_;
      x[k] = std::max(xu[k], cr_rho_);
    }
    evaluate<S, Kinds, Branch::approach>(x, n, q, s, kd, from_model);
    calls += n;
    for (long long k = 0; k < n && i0 + k < K; ++k) {
      const long long i = i0 + k;
      // The leaving twin sees x = max(c_i/rho, c^l/rho): the same x exactly when c_i/rho >= c^r/rho. The batch
      // call never falls back to a threshold state; a scalar call that did is not reused.
      reuse[i] = shared && (kBatch || from_model[k]) && xu[k] >= cr_rho_;
      tq[i] = q[k];
      if constexpr (kSecond) ts[i] = s[k];
      if constexpr (Kinds) tk[i] = kd[k];
    }
    sink(Gathered{i0, n, q, so, ko});
  }
  double ql[K], sl[K];
  ContactKind kl[K];
  for (long long i0 = 1; i0 <= nl; i0 += K) {  // the leaving side: the asperities without a twin, then all
    const long long n = std::min(K, nl + 1 - i0);
    const auto twin = [&](long long i) { return i <= nr && i < K && reuse[i]; };
    long long m = 0;
    for (long long k = 0; k < n; ++k)
      if (!twin(i0 + k)) x[m++] = std::max((c - left_.s[i0 + k]) / rho_, cl_rho_);
    evaluate<S, Kinds, Branch::withdrawal>(x, m, q, s, kd, from_model);
    calls += m;
    for (long long k = 0, j = 0; k < n; ++k) {
      const long long i = i0 + k;
      const bool t = twin(i);
      ql[k] = t ? tq[i] : q[j];
      if constexpr (kSecond) sl[k] = t ? ts[i] : s[j];
      if constexpr (Kinds) kl[k] = t ? tk[i] : kd[j];
      if (!t) ++j;
    }
    sink(Gathered{nr + i0, n, ql, kSecond ? sl : nullptr, Kinds ? kl : nullptr});
  }
  return calls;
}

template <class Model>
long long BasicCylinder<Model>::qa_array(double c, long long nr, long long nl, double* q, double* a) const {
  if (!a)
    return gather<Second::none, false>(c, nr, nl, [&](const Gathered& g) { std::copy(g.q, g.q + g.n, q + g.first); });
  return gather<Second::contact_radius, false>(c, nr, nl, [&](const Gathered& g) {
    std::copy(g.q, g.q + g.n, q + g.first);
    std::copy(g.second, g.second + g.n, a + g.first);
  });
}

template <class Model>
bool BasicCylinder<Model>::sum_q_slope(double c, long long nr, long long nl, double& q, double& dq,
                                       long long* calls) const {
  if constexpr (detail::has_batch_slope<Model>::value) {
    if (nr < detail::kChunk && nl < detail::kChunk) {
      double sq = 0, sd = 0;  // the summation order, as sum_q sums
      const long long n = gather<Second::slope, false>(c, nr, nl, [&](const Gathered& g) {
        for (long long k = 0; k < g.n; ++k) {
          sq += g.q[k];
          sd += g.second[k];
        }
      });
      if (calls) *calls += n;
      q = sq;
      dq = sd;
      return true;
    }
  }
  (void)c, (void)nr, (void)nl, (void)q, (void)dq, (void)calls;
  return false;
}

template <class Model>
template <bool Areas>
long long BasicCylinder<Model>::sum_fixed(double c, long long nr, long long nl, double& q, double& a2) const {
  // GM2007 (2.13): centre and right on q^r, left on q^l; c_i from GM2007 (2.1).
  double sq = q, sa = a2;  // local accumulators, in the summation order
  const long long calls = gather < Areas ? Second::contact_radius : Second::none,
                  false > (c, nr, nl, [&](const Gathered&g) {
                    for (long long k = 0; k < g.n; ++k) {
                      sq += g.q[k];
                      if constexpr (Areas) sa += g.second[k] * g.second[k];
                    }
                  });
  q = sq;
  a2 = sa;
  return calls;
}

template <class Model>
double BasicCylinder<Model>::sum_q(double c, long long nr, long long nl, long long* calls) const {
  double q = 0, a2 = 0;
  const long long n = sum_fixed<false>(c, nr, nl, q, a2);
  if (calls) *calls += n;
  return q;
}

template <class Model>
Counts BasicCylinder<Model>::counts(double c) const {
  check_c(c);
  if (c < cr_) return Counts{};
  return Counts{last_right(c) + (phase_ == 0.0 ? 0 : 1), last_left(c)};
}

template <class Model>
double BasicCylinder<Model>::load_over_EstarR2(double c) const {
  check_c(c);
  if (c < cr_) return 0.0;
  return sum_q(c, last_right(c), last_left(c)) * rho2_;
}

template <class Model>
double BasicCylinder<Model>::real_area_over_R2(double c) const {
  check_c(c);
  if (c < cr_) return 0.0;
  double q = 0, a2 = 0;
  sum_fixed<true>(c, last_right(c), last_left(c), q, a2);
  return boost::math::double_constants::pi * a2 * rho2_;  // S_r = pi sum a_i^2 (GM2007 section 3)
}

template <class Model>
double BasicCylinder<Model>::nominal_area_over_R2(double c) const {
  check_c(c);
  if (c < cr_) return 0.0;
  return pitch_ * pitch_ * static_cast<double>(1 + last_right(c) + last_left(c));  // every interacting one
}

template <class Model>
CylinderState BasicCylinder<Model>::state(double c) const {
  check_c(c);
  CylinderState r;
  r.c_over_R = c;
  if (c < cr_) return r;
  const long long nr = last_right(c), nl = last_left(c);
  r.N_r = nr + (phase_ == 0.0 ? 0 : 1);  // at phase 0 the centre is not counted on the right
  r.N_l = nl;
  double q = 0, a2 = 0;
  sum_fixed<true>(c, nr, nl, q, a2);
  r.load_over_EstarR2 = q * rho2_;
  r.real_area_over_R2 = boost::math::double_constants::pi * a2 * rho2_;
  r.nominal_area_over_R2 = pitch_ * pitch_ * static_cast<double>(1 + nr + nl);
  return r;
}

template <class Model>
std::vector<ProfilePoint> BasicCylinder<Model>::profile(double c) const {
  check_c(c);
  std::vector<ProfilePoint> out;
  if (c < cr_) return out;
  const long long nr = last_right(c), nl = last_left(c);
  out.resize(static_cast<std::size_t>(1 + nr + nl));
  // By increasing x: left i = N^l..1 at slots 0..N^l-1, then the approach side i = 0..: t_i = i + phi pitches
  // from the bottom on the right, -(i - phi) on the left.
  const double phi = phase_;
  gather<Second::contact_radius, true>(c, nr, nl, [&](const Gathered& g) {
    for (long long k = 0; k < g.n; ++k) {
      const long long slot = g.first + k;
      const bool on_approach = slot <= nr;
      const long long i = on_approach ? slot : slot - nr;
      const Side where = i == 0 && phi == 0.0 ? Side::center : (on_approach ? Side::right : Side::left);
      const double x =
          on_approach ? (static_cast<double>(i) + phi) * pitch_ : -((static_cast<double>(i) - phi) * pitch_);
      out[static_cast<std::size_t>(on_approach ? nl + i : nl - i)] =
          ProfilePoint{i, where, x, c - side(on_approach).s[i], g.q[k] * rho2_, g.second[k] * rho_, g.kind[k]};
    }
  });
  return out;
}

template <class Model>
double BasicCylinder<Model>::moment_over_EstarR3(double c) const {
  check_c(c);
  // GM2007 (4.2)-(4.3): N1 = N for c >= c^r (the same test that makes the central asperity interact).
  return c >= cr_ ? static_cast<double>(geom_.N) * dw_ / boost::math::double_constants::two_pi : 0.0;
}

template <class Model>
double BasicCylinder<Model>::moment_over_EstarR3(double c, const GaussianHeights& h) const {
  check_c(c);
  detail::require_positive("sigma/R", h.sigma_over_R);
  // GM2007 (4.4) with Gauss' law; docs/model.md §7 restores the c^r shift (the default).
  const double z = (h.n1 == GaussianN1::paper ? c : c - cr_) / h.sigma_over_R;
  return static_cast<double>(geom_.N) * detail::normal_cdf(z) * dw_ / boost::math::double_constants::two_pi;
}

template <class Model>
CylinderState BasicCylinder<Model>::phase_average(double c) const {
  check_c(c);
  CylinderState r;
  r.c_over_R = c;
  if (c < cr_) return r;
  const detail::ArcIntegrals<Model> arc(*this);
  double err = 0, err_a = 0;
  r.load_over_EstarR2 = arc.q_sum(c, err) * rho2_;
  r.load_error_over_EstarR2 = err * rho2_;
  r.real_area_over_R2 = boost::math::double_constants::pi * arc.a2_sum(c, err_a) * rho2_;
  r.N_r = arc.arc_length(c - cr_);
  r.N_l = arc.arc_length(c - cl_);
  r.nominal_area_over_R2 = pitch_ * pitch_ * (r.N_r + r.N_l);
  return r;
}

template <class Model>
double BasicCylinder<Model>::phase_average_load_over_EstarR2(double c) const {
  check_c(c);
  double err = 0;
  return detail::ArcIntegrals<Model>(*this).q_sum(c, err) * rho2_;
}

template <class Model>
LoadSolutions BasicCylinder<Model>::solve_load_phase_average(double target) const {
  detail::require_finite("P/(E* R^2)", target);
  return detail::PhaseAverageInverse<Model>(*this, target).run();
}

template <class Model>
PhaseRange BasicCylinder<Model>::phase_range(double target) const {
  detail::require_finite("P/(E* R^2)", target);
  return detail::PhaseRangeSearch<Model>(*this, target).run();
}

template <class Model>
double BasicCylinder<Model>::gaussian_lo(double sigma) const noexcept {
  return cr_ - detail::kGaussianCut * sigma;
}

template <class Model>
double BasicCylinder<Model>::gaussian_hi(double sigma) const noexcept {
  return c_max_ - detail::kGaussianCut * sigma;
}

template <class Model>
void BasicCylinder<Model>::check_gaussian(double c, const GaussianHeights& h) const {
  detail::require_positive("sigma/R", h.sigma_over_R);
  const double hi = gaussian_hi(h.sigma_over_R);
  if (!std::isfinite(c) || c > hi)
    detail::fail(ErrorKind::bad_argument,
                 "c/R = " + detail::format_double(c) + " is outside the supported range with Gaussian heights (-inf, " +
                     detail::format_double(hi) +
                     "]: c/R + 8 sigma/R (sigma/R = " + detail::format_double(h.sigma_over_R) +
                     ") must not exceed the largest supported c/R = " + detail::format_double(c_max_));
}

template <class Model>
CylinderState BasicCylinder<Model>::state(double c, const GaussianHeights& h) const {
  check_gaussian(c, h);
  const typename detail::GaussianSums<Model>::Sums s = detail::GaussianSums<Model>(*this, h.sigma_over_R).at(c);
  CylinderState r;
  r.c_over_R = c;
  r.load_over_EstarR2 = s.q * rho2_;
  r.N_r = s.n_r;
  r.N_l = s.n_l;
  r.real_area_over_R2 = boost::math::double_constants::pi * s.a2 * rho2_;
  r.nominal_area_over_R2 = pitch_ * pitch_ * s.n_all;
  r.load_error_over_EstarR2 = s.err * rho2_;
  return r;
}

template <class Model>
double BasicCylinder<Model>::load_over_EstarR2(double c, const GaussianHeights& h) const {
  check_gaussian(c, h);
  return detail::GaussianSums<Model>(*this, h.sigma_over_R).at(c).q * rho2_;
}

template <class Model>
LoadSolutions BasicCylinder<Model>::solve_load(double target, const GaussianHeights& h) const {
  detail::require_finite("P/(E* R^2)", target);
  detail::require_positive("sigma/R", h.sigma_over_R);
  const LoadSolutions single = solve_load(target);
  const detail::GaussianSums<Model> sums(*this, h.sigma_over_R);
  LoadSolutions res = detail::smoothed_solutions([&](double c) { return sums.at(c).q * rho2_ - target; }, target,
                                                 single, h.sigma_over_R, gaussian_lo(h.sigma_over_R),
                                                 gaussian_hi(h.sigma_over_R), 1e-16 * rho_);
  res.asperity_evaluations = single.asperity_evaluations + sums.calls();
  return res;
}

template <class Model>
CylinderState BasicCylinder<Model>::phase_average(double c, const GaussianHeights& h) const {
  check_gaussian(c, h);
  using QA = std::complex<double>;
  const detail::ArcIntegrals<Model> arc(*this);
  double err = 0, err_a = 0, err_n = 0;
  const QA v =
      arc.smoothed(c, h.sigma_over_R, err, [&](double y) { return QA(arc.q_sum(y, err_a), arc.a2_sum(y, err_a)); });
  const QA n = arc.smoothed(c, h.sigma_over_R, err_n,
                            [&](double y) { return QA(arc.arc_length(y - cr_), arc.arc_length(y - cl_)); });
  CylinderState r;
  r.c_over_R = c;
  r.load_over_EstarR2 = v.real() * rho2_;
  r.real_area_over_R2 = boost::math::double_constants::pi * v.imag() * rho2_;
  r.N_r = n.real();
  r.N_l = n.imag();
  r.nominal_area_over_R2 = pitch_ * pitch_ * (r.N_r + r.N_l);
  r.load_error_over_EstarR2 = err * rho2_;
  return r;
}

template <class Model>
LoadSolutions BasicCylinder<Model>::solve_load_phase_average(double target, const GaussianHeights& h) const {
  detail::require_finite("P/(E* R^2)", target);
  detail::require_positive("sigma/R", h.sigma_over_R);
  const LoadSolutions avg = solve_load_phase_average(target);
  const detail::ArcIntegrals<Model> arc(*this);
  const auto g = [&](double c) {
    double err = 0, e = 0;
    return arc.smoothed(c, h.sigma_over_R, err, [&](double y) { return arc.q_sum(y, e); }) * rho2_ - target;
  };
  LoadSolutions res = detail::smoothed_solutions(g, target, avg, h.sigma_over_R, gaussian_lo(h.sigma_over_R),
                                                 gaussian_hi(h.sigma_over_R), 1e-16 * rho_);
  res.asperity_evaluations = avg.asperity_evaluations + arc.calls();
  return res;
}

template <class Model>
LoadSolutions BasicCylinder<Model>::solve_load(double target) const {
  detail::require_finite("P/(E* R^2)", target);
  return detail::LoadInverse<Model>(*this, target).run();
}

namespace detail {

/// A number for a message: 4 significant digits.
inline std::string short_number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

}  // namespace detail

template <class Model>
std::vector<Warning> BasicCylinder<Model>::warnings_for(double a) const {
  using detail::short_number;
  std::vector<Warning> w;
  const double half_pitch = 0.5 * pitch_;
  if (a > half_pitch)
    w.push_back(Warning{WarningKind::spots_overlap, a, half_pitch,
                        "contact spots wider than half the pitch: a/R = " + short_number(a) +
                            " > l/(2R) = " + short_number(half_pitch) +
                            " (neighbouring asperities interact; the model assumes they do not)"});
  const double a_rho = a / rho_;
  if (a_rho > WarningLimits::max_a_over_rho)
    w.push_back(Warning{WarningKind::large_contact_radius, a_rho, WarningLimits::max_a_over_rho,
                        "contact radius large against the tip radius: a/rho = " + short_number(a_rho) + " > " +
                            short_number(WarningLimits::max_a_over_rho) + " (Hertz's small-slope assumption fails)"});
  const double range = std::fabs(cl_);
  if (range > WarningLimits::max_jump_out_over_R)
    w.push_back(
        Warning{WarningKind::long_adhesive_range, range, WarningLimits::max_jump_out_over_R,
                "adhesive range not small against the cylinder: |c^l|/R = " + short_number(range) + " > " +
                    short_number(WarningLimits::max_jump_out_over_R) +
                    " (tips hang on far from the surface; the model treats the adhesion as local to the tips)"});
  return w;
}

template <class Model>
std::vector<Warning> BasicCylinder<Model>::warnings(double c) const {
  check_c(c);
  return warnings_for(c >= cr_ ? right_state(c).a_over_rho * rho_ : 0.0);
}

template <class Model>
std::vector<Warning> BasicCylinder<Model>::warnings(double c, const GaussianHeights& h) const {
  check_gaussian(c, h);
  return warnings_for(std::sqrt(detail::GaussianSums<Model>(*this, h.sigma_over_R).bottom_a2(c)) * rho_);
}

}  // namespace adhroll
