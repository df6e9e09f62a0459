// The rough cylinder's implementation; the API and its conventions are in adhroll/cylinder.hpp, the
// inverse P(c) = P in adhroll/detail/cylinder_inverse.hpp. The library instantiates it for Asperity and
// ExactAsperity (src/cylinder.cpp); include this header only to bind a cylinder to another model.
#pragma once
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_inverse.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll {

namespace detail {

/// Standard normal CDF, Phi(z) = erfc(-z/sqrt 2)/2 (accurate in both tails).
inline double normal_cdf(double z) noexcept {
  return 0.5 * std::erfc(-z * boost::math::double_constants::one_div_root_two);
}

/// c/R from c/rho as the cylinder converts it: c_max/R with (c_max/R)/(rho/R) <= max_c_over_rho exactly.
inline double largest_c_over_R(double max_c_over_rho, double rho_over_R) noexcept {
  double cm = max_c_over_rho * rho_over_R;
  while (cm / rho_over_R > max_c_over_rho) cm = std::nextafter(cm, -std::numeric_limits<double>::infinity());
  return cm;
}

}  // namespace detail

template <class Model>
BasicCylinder<Model>::BasicCylinder(Model model, const Geometry& geometry)
    : model_(std::move(model)), geom_(geometry) {
  using boost::math::double_constants::pi;
  validate(geom_);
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
                 "c^r/R = " + detail::format_double(cr_) + " is not below the largest supported c/R = " +
                     detail::format_double(c_max_) + " (min(" + detail::format_double(Model::max_c_over_rho) +
                     " rho/R, 1 + c^l/R)): nothing could ever interact");

  // GM2007 (2.1): c_i = c - 2R sin^2(i l/(2R)), l/(2R) = pi/N; tabulate up to the first i that cannot
  // interact anywhere in the domain (c_max - s_i < c^l), which also serves as a sentinel. Past i = N/4
  // (s > 1 > c_max - c^l) nothing interacts; +inf there also stops the periodic sin^2 for small N.
  s_.push_back(0.0);
  for (long long i = 1;; ++i) {
    if (4 * i > geom_.N) {
      s_.push_back(std::numeric_limits<double>::infinity());
      break;
    }
    const double t = std::sin(pi * static_cast<double>(i) / static_cast<double>(geom_.N));
    s_.push_back(2.0 * t * t);
    if (!(c_max_ - s_.back() >= cl_)) break;
  }
  i_max_ = static_cast<long long>(s_.size()) - 2;

  landing_ = model_.landing();
  init_fold();
  init_branch_bounds();
}

template <class Model>
void BasicCylinder<Model>::init_fold() {
  // A model that tests its threshold after a unit conversion may reject c_l() by an ulp.
  double x = cl_rho_;
  fold_ = model_.withdrawal(x);
  for (int k = 0; k < 16 && fold_.branch == Branch::none; ++k) {
    x = std::nextafter(x, std::numeric_limits<double>::infinity());
    fold_ = model_.withdrawal(x);
  }
  if (fold_.branch == Branch::none)
    detail::fail(ErrorKind::internal, "cylinder: the model has no state at its own c_l = " + detail::format_double(cl_rho_));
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
long long BasicCylinder<Model>::count_side(double c, double thr) const noexcept {
  // #{i >= 1 : c - s_i >= thr}; s_i increases, so it is a prefix 1..n.
  if (!(c - s_[1] >= thr)) return 0;
  // Closed form, GM2007 (2.11)-(2.12) corrected: n = floor((2R/l) arcsin sqrt((c - thr)/(2R))), 2R/l = N/pi.
  const double x = std::min(0.5 * (c - thr), 1.0);
  double nf = std::floor(static_cast<double>(geom_.N) * boost::math::double_constants::one_div_pi * std::asin(std::sqrt(x)));
  long long n = nf < 1.0 ? 1 : (nf > static_cast<double>(i_max_) ? i_max_ : static_cast<long long>(nf));
  // Guard the floor against rounding by the defining test itself.
  while (n < i_max_ && c - s_[n + 1] >= thr) ++n;
  while (n > 1 && !(c - s_[n] >= thr)) --n;
  return n;
}

template <class Model>
double BasicCylinder<Model>::breakpoint(double thr, long long i) const noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  double b = thr + s_[i];
  while (!(b - s_[i] >= thr)) b = std::nextafter(b, inf);
  for (;;) {
    const double p = std::nextafter(b, -inf);
    if (p - s_[i] >= thr) b = p; else break;
  }
  return b;
}

template <class Model>
AsperityState BasicCylinder<Model>::right_state(double ci) const {
  // The unit conversion may put c_i an ulp below the model's c_r although ci >= c^r/R: clamp.
  const double x = std::max(ci / rho_, cr_rho_);
  AsperityState s = model_.approach(x);
  if (s.branch == Branch::none) {
    if (!(x <= cr_rho_ + 1e-12 * (1.0 + std::fabs(cr_rho_))))
      detail::fail(ErrorKind::internal, "cylinder: the model's approach branch is empty at c/rho = " + detail::format_double(x));
    s = landing_;
    s.c_over_rho = x;
  }
  return s;
}

template <class Model>
AsperityState BasicCylinder<Model>::left_state(double ci) const {
  const double x = std::max(ci / rho_, cl_rho_);
  AsperityState s = model_.withdrawal(x);
  if (s.branch == Branch::none) {
    // The model's own threshold test can reject c_l() by an ulp; the state there is the fold.
    if (!(x <= cl_rho_ + 1e-12 * (1.0 + std::fabs(cl_rho_))))
      detail::fail(ErrorKind::internal, "cylinder: the model's withdrawal branch is empty at c/rho = " + detail::format_double(x));
    s = fold_;
    s.c_over_rho = x;
  }
  return s;
}

template <class Model>
AsperityState BasicCylinder<Model>::state_at(double c, long long i, bool on_approach) const {
  return on_approach ? right_state(c - s_[i]) : left_state(c - s_[i]);  // c_i from GM2007 (2.1)
}

template <class Model>
template <class F>
void BasicCylinder<Model>::for_each_interacting(long long nr, long long nl, F&& f) {
  for (long long i = 0; i <= nr; ++i) f(i, true);
  for (long long i = 1; i <= nl; ++i) f(i, false);
}

template <class Model>
template <bool Areas>
void BasicCylinder<Model>::sum_fixed(double c, long long nr, long long nl, double& q, double& a2) const {
  // GM2007 (2.13): centre and right on q^r, left on q^l; c_i from GM2007 (2.1).
  for_each_interacting(nr, nl, [&](long long i, bool on_approach) {
    const AsperityState st = state_at(c, i, on_approach);
    q += st.q_over_Estar_rho2;
    if (Areas) a2 += st.a_over_rho * st.a_over_rho;
  });
}

template <class Model>
double BasicCylinder<Model>::sum_q(double c, long long nr, long long nl) const {
  double q = 0, a2 = 0;
  sum_fixed<false>(c, nr, nl, q, a2);
  return q;
}

template <class Model>
Counts BasicCylinder<Model>::counts(double c) const {
  check_c(c);
  if (c < cr_) return Counts{};
  return Counts{count_side(c, cr_), count_side(c, cl_)};
}

template <class Model>
double BasicCylinder<Model>::load_over_EstarR2(double c) const {
  check_c(c);
  if (c < cr_) return 0.0;
  return sum_q(c, count_side(c, cr_), count_side(c, cl_)) * rho2_;
}

template <class Model>
double BasicCylinder<Model>::real_area_over_R2(double c) const {
  check_c(c);
  if (c < cr_) return 0.0;
  double q = 0, a2 = 0;
  sum_fixed<true>(c, count_side(c, cr_), count_side(c, cl_), q, a2);
  return boost::math::double_constants::pi * a2 * rho2_;  // S_r = pi sum a_i^2 (GM2007 section 3)
}

template <class Model>
double BasicCylinder<Model>::nominal_area_over_R2(double c) const {
  const Counts n = counts(c);
  if (c < cr_) return 0.0;
  return pitch_ * pitch_ * static_cast<double>(1 + n.N_r + n.N_l);
}

template <class Model>
CylinderState BasicCylinder<Model>::state(double c) const {
  check_c(c);
  CylinderState r;
  r.c_over_R = c;
  if (c < cr_) return r;
  r.N_r = count_side(c, cr_);
  r.N_l = count_side(c, cl_);
  double q = 0, a2 = 0;
  sum_fixed<true>(c, r.N_r, r.N_l, q, a2);
  r.load_over_EstarR2 = q * rho2_;
  r.real_area_over_R2 = boost::math::double_constants::pi * a2 * rho2_;
  r.nominal_area_over_R2 = pitch_ * pitch_ * static_cast<double>(1 + r.N_r + r.N_l);
  return r;
}

template <class Model>
std::vector<ProfilePoint> BasicCylinder<Model>::profile(double c) const {
  check_c(c);
  std::vector<ProfilePoint> out;
  if (c < cr_) return out;
  const long long nr = count_side(c, cr_), nl = count_side(c, cl_);
  out.resize(static_cast<std::size_t>(1 + nr + nl));
  // By increasing x: left i = N^l..1 at slots 0..N^l-1, the centre at N^l, right i = 1..N^r after it.
  for_each_interacting(nr, nl, [&](long long i, bool on_approach) {
    const AsperityState st = state_at(c, i, on_approach);
    const Side side = i == 0 ? Side::center : (on_approach ? Side::right : Side::left);
    const double sign = on_approach ? 1.0 : -1.0;
    out[static_cast<std::size_t>(on_approach ? nl + i : nl - i)] =
        ProfilePoint{i, side, sign * static_cast<double>(i) * pitch_, c - s_[i], st.q_over_Estar_rho2 * rho2_,
                     st.a_over_rho * rho_, st.branch};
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
LoadSolutions BasicCylinder<Model>::solve_load(double target) const {
  detail::require_finite("P/(E* R^2)", target);
  return detail::LoadInverse<Model>(*this, target).run();
}

}  // namespace adhroll
