// The rough cylinder (docs/model.md §6-§7; GM2007 sections 2-4): N identical asperities of tip
// radius rho around one cross-section of a rigid cylinder of radius R, rolling on an elastic half-space.
//
// Units. The cylinder works in R units: c/R, x/R, a/R, P/(E* R^2), S/R^2, M/(E* R^3), all per row (one
// pitch l of cylinder length). The asperity model works in rho units; the conversions are
//   c_i/rho = (c_i/R) / (rho/R),  q/(E* R^2) = (q/(E* rho^2)) (rho/R)^2,  a/R = (a/rho)(rho/R),
//   dw/(E* R^3) = (dw/(E* rho^3)) (rho/R)^3.
//
// Index order. Asperity i >= 0 is counted from the central one (i = 0, penetration c). Right (x > 0,
// approaching, q^r) and left (x < 0, leaving, q^l) neighbours both run i = 1, 2, ...; profile() lists them
// by increasing x: left i = N^l..1, centre, right i = 1..N^r.
//
// Choices this file makes (docs/model.md §10 lists every such choice):
//  * c < c^r: no asperity ever jumped in during steady rolling, so nothing interacts: P = 0,
//    N^r = N^l = 0, S_r = S_n = 0 and the single-level moment is 0 (the paper's wording would allow
//    N^l > 0 there; that state cannot be reached).
//  * Domain: c/R is finite and c/R <= max_c_over_R() = min(Model::max_c_over_rho rho/R, 1 + c^l/R).
//    The second bound keeps the interacting arc within 90 degrees of the centre (2 sin^2(i pi/N) <= 1):
//    no asperity is counted on both sides, and 2 sin^2(i pi/N) is convex in i there, which the inverse's
//    stop rule uses. It only bites for rho/R >~ 0.09 (c/R = 1 is the cylinder sunk to its axis).
//  * S_n counts every interacting asperity (a > 0 or not), as the paper's formula does.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"

namespace adhroll {

/// The cylinder's roughness geometry. Validated by validate(Geometry) (and by every cylinder constructor).
struct Geometry {
  double rho_over_R = 0;  ///< asperity tip radius over cylinder radius, finite, in (0, 1)
  long long N = 0;        ///< asperities around one cross-section, in [1, max_N]; pitch l/R = 2 pi/N
  static constexpr long long max_N = 10'000'000;
};

/// Throws adhroll::Error (bad_argument) naming the value and the valid range unless 0 < rho/R < 1
/// (finite) and 1 <= N <= Geometry::max_N.
void validate(const Geometry& g);

enum class Side { left, center, right };
const char* to_string(Side s) noexcept;

/// Numbers of interacting neighbours: right (approaching) with c_i >= c^r, left (leaving) with c_i >= c^l.
struct Counts {
  long long N_r = 0;
  long long N_l = 0;
};

/// Everything the cylinder sums at one central penetration, in R units.
struct CylinderState {
  double c_over_R = 0;
  double load_over_EstarR2 = 0;     ///< P/(E* R^2), GM2007 (2.13)
  long long N_r = 0, N_l = 0;       ///< GM2007 (2.11)-(2.12), corrected
  double real_area_over_R2 = 0;     ///< S_r/R^2 = pi (a0^2 + sum a_i^2)
  double nominal_area_over_R2 = 0;  ///< S_n/R^2 = (l/R)^2 (1 + N^r + N^l)
};

/// One interacting asperity of the profile.
struct ProfilePoint {
  long long index = 0;          ///< i >= 0 from the central asperity
  Side side = Side::center;
  double x_over_R = 0;          ///< +i l/R on the right (approaching), -i l/R on the left
  double c_over_R = 0;          ///< c_i/R, GM2007 (2.1)
  double q_over_EstarR2 = 0;    ///< force, > 0 compressive
  double a_over_R = 0;          ///< contact radius
  Branch branch = Branch::none;
};

/// How N1 (asperities whose largest penetration per turn exceeds c^r) follows from Gaussian heights.
enum class GaussianN1 {
  shifted_by_c_r,  ///< N1 = N Phi((c - c^r)/sigma): an asperity raised by t reaches c + t (docs/model.md §7)
  paper            ///< N1 = N Phi(c/sigma): the paper's (4.4), which drops c^r
};

/// Asperity heights Gaussian with r.m.s. sigma (GM2007 (4.4)).
struct GaussianHeights {
  double sigma_over_R = 0;  ///< finite, > 0
  GaussianN1 n1 = GaussianN1::shifted_by_c_r;
};

/// A jump of P(c) over the target: P(c-) and P(c+) lie on opposite sides of it.
struct LoadGap {
  double c_over_R = 0;                 ///< where the jump happens (an asperity enters at c^r or c^l)
  double load_below_over_EstarR2 = 0;  ///< P just below c (the limit from the left)
  double load_above_over_EstarR2 = 0;  ///< P at c (P is continuous from the right)
};

/// Every solution of P(c) = target within the supported domain.
struct LoadSolutions {
  double load_over_EstarR2 = 0;   ///< the target
  std::vector<double> c_over_R;   ///< every root, ascending (empty: the target is never reached)
  std::vector<LoadGap> gaps;      ///< every jump over the target, ascending
  /// The target is 0: besides the roots above, every c < c^r (nothing interacts) also gives P = 0.
  bool zero_without_contact = false;
  long long asperity_evaluations = 0;  ///< model calls spent by the solve (a cost diagnostic)
};

namespace detail {

/// Standard normal CDF, Phi(z) = erfc(-z/sqrt 2)/2 (accurate in both tails).
inline double normal_cdf(double z) noexcept { return 0.5 * std::erfc(-z * 0.70710678118654752440); }

/// Root of g on [a, b], where g(a) = ga and g(b) = gb have opposite signs (toms748), to
/// |b - a| <= 2e-15 max(|a|, |b|) + abs_tol. Non-template so that Boost stays out of public headers.
double solve_bracketed(const std::function<double(double)>& g, double a, double b, double ga, double gb,
                       double abs_tol);

}  // namespace detail

/// A rough cylinder bound once to an asperity model and a geometry. Immutable; every evaluation is const,
/// thread-safe, and the scalar calls (counts, loads, areas, moments) allocate nothing.
///
/// Model must provide, in rho units (rho = 1, E* = 1):
///   AsperityState approach(double c_over_rho) const;    // q^r branch, Branch::none below c_r
///   AsperityState withdrawal(double c_over_rho) const;  // q^l branch, Branch::none below c_l
///   double c_r() const; double c_l() const; double dw() const;
///   AsperityState landing() const;                      // the state right after the jump-in at c_r
///   static constexpr double max_c_over_rho;
/// and is copied in. Nothing else of it is used.
template <class Model>
class BasicCylinder {
 public:
  using model_type = Model;

  /// Validates the geometry, tabulates 2 sin^2(i pi/N) for every i that can interact in the domain, and
  /// finds (with the model's own calls) the fold force, the zero and the minimum of the stable branch
  /// that the inverse's bounds use.
  BasicCylinder(Model model, const Geometry& geometry);

  const Model& model() const noexcept { return model_; }
  const Geometry& geometry() const noexcept { return geom_; }
  double pitch_over_R() const noexcept { return pitch_; }  ///< l/R = 2 pi/N
  double c_r_over_R() const noexcept { return cr_; }       ///< jump-in c^r/R
  double c_l_over_R() const noexcept { return cl_; }       ///< jump-out c^l/R
  double max_c_over_R() const noexcept { return c_max_; }  ///< largest supported c/R (see the top)
  double dw_over_EstarR3() const noexcept { return dw_; }  ///< loss per asperity cycle, R units

  /// N^r, N^l at central penetration c/R. O(1): the closed form N = floor((N/pi) arcsin sqrt((c - c*)/(2R)))
  /// (GM2007 (2.11)-(2.12) with its l/(2R) corrected to 2R/l = N/pi), guarded by checking c_i directly.
  Counts counts(double c_over_R) const;
  /// P/(E* R^2) = q0 + sum_{i<=N^r} q^r(c_i) + sum_{i<=N^l} q^l(c_i) (GM2007 (2.13)); only the forces.
  double load_over_EstarR2(double c_over_R) const;
  /// S_r/R^2 = pi (a0^2 + sum a_i^2) (GM2007 section 3); only the contact radii.
  double real_area_over_R2(double c_over_R) const;
  /// S_n/R^2 = (l/R)^2 (1 + N^r + N^l) (GM2007 section 3), 0 when nothing interacts. O(1).
  double nominal_area_over_R2(double c_over_R) const;
  /// Load, counts and both areas from one pass over the asperities.
  CylinderState state(double c_over_R) const;
  /// Every interacting asperity by increasing x (allocates the returned vector).
  std::vector<ProfilePoint> profile(double c_over_R) const;

  /// Single-level roughness: M/(E* R^3) = N1 dw/(2 pi) with N1 = N if c >= c^r, else 0 (GM2007 (4.2)-(4.3)).
  double moment_over_EstarR3(double c_over_R) const;
  /// Gaussian heights: N1 = N Phi((c - c^r)/sigma) by default, or the paper's N Phi(c/sigma) (GM2007 (4.4)).
  double moment_over_EstarR3(double c_over_R, const GaussianHeights& heights) const;

  /// Every c in the domain with P(c) = target, every jump of P over the target, or nothing.
  ///
  /// Structure used. Between breakpoints (c^r + 2 sin^2(i pi/N) on the right, i >= 0, and
  /// c^l + 2 sin^2(i pi/N) on the left, i >= 1, in R units) the set of interacting asperities is fixed and
  /// P(c) = sum f(c - s_i), where f is the stable branch q(c) (q^r = q^l = f where both act). f is NOT
  /// monotone: it falls from the fold (or the landing) to the pull-off and rises after it, so P can fall
  /// inside a piece (steeply, like -sqrt, just after a left asperity enters). f is unimodal and convex
  /// (checked in tests over lambda), so P is convex on each piece: a piece holds 0, 1 or 2 roots. A piece
  /// whose ends straddle the target holds exactly one (toms748); a piece whose ends both lie above it is
  /// refined by bisection until a point below the target is found or per-asperity bounds exclude a root
  /// (on [x, y] each term is bounded below by f at one end, or by the pull-off if it may pass it).
  ///
  /// Scan window (why the scan may stop). With c0 the zero of f on its rising part and q_po <= min f:
  ///   * Upper bound: for c <= v, P(c) <= UB(v) = sum over asperities interacting at v of
  ///     max(0, f(threshold), f(v - s_i)) (f is unimodal, so its max on an interval is at an end). UB is
  ///     nondecreasing; if UB(v) < target no root or gap lies at or below v. Bisection finds v_lo.
  ///   * Lower bound: for every c' >= c, P(c') >= LB(c) = Pos(c) + q_po (Nb_r(c) + Nb_l(c)), where Pos(c)
  ///     sums f over asperities with c_i >= c0 (they stay, grow, and new ones add >= 0), and Nb bounds the
  ///     number of asperities with c_i in [threshold, c0) at any later c': they have 2 sin^2(i pi/N) in a
  ///     window of width c0 - threshold at indices >= i0(c), and 2 sin^2 is convex in i (arc <= 90 deg),
  ///     so Nb <= 2 + (c0 - threshold)/(s_{i0+1} - s_{i0}) (one for the window, one for rounding). LB is
  ///     nondecreasing; once LB(c_hi) > target nothing above c_hi can meet it. Bisection finds c_hi.
  ///   * Both searches start at c^r and double their step, then bisect until at most one breakpoint is left
  ///     between the ends (counts are O(1)); a sum never looks far above the answer.
  ///   * Inside [v_lo, c_hi], branch and bound over breakpoint-aligned intervals [a, e): with the sums at a
  ///     and e-, each asperity is bounded on the interval (old ones by their two end values and, if they may
  ///     pass it, the pull-off; ones entering inside by 0, their threshold state and their value at e-);
  ///     intervals whose bounds exclude the target are dropped, the others split at a breakpoint near the
  ///     middle (the jump there is checked for a gap) down to single pieces.
  /// Cost: ~16 sums at Fig. 4 (1.2e3 asperity states), 20-55 sums for N from 5e3 to 1e6.
  /// Roots are converged to about 2e-15 relative in c. Throws adhroll::Error if the target is not finite.
  LoadSolutions solve_load(double load_over_EstarR2) const;

 private:
  // A sample of the sum at one c with a fixed set of asperities: right i = 0..nr then left i = 1..nl.
  struct Sample {
    double c = 0;
    double sum = 0;            // sum of q, rho units, in the same order as sum_q()
    std::vector<double> q;     // per asperity, rho units
  };
  struct Tail {
    double ub = 0;   // UB(c), rho units
    double lb = 0;   // LB(c), rho units
  };

  void check_c(double c_over_R) const;
  long long count_side(double c, double thr) const noexcept;
  AsperityState right_state(double ci_over_R) const;
  AsperityState left_state(double ci_over_R) const;
  template <bool Areas>
  void sum_fixed(double c, long long nr, long long nl, double& q, double& a2) const;
  double sum_q(double c, long long nr, long long nl) const {
    double q = 0, a2 = 0;
    sum_fixed<false>(c, nr, nl, q, a2);
    return q;
  }
  double breakpoint(double thr, long long i) const noexcept;
  void sample(double c, long long nr, long long nl, Sample& out, long long& calls) const;
  Tail tail(double c, long long& calls) const;
  void solve_piece(const Sample& u, const Sample& v, long long nr, long long nl, double target,
                   std::vector<double>& roots, long long& calls) const;

  Model model_;
  Geometry geom_;
  double rho_, rho2_;           // rho/R and (rho/R)^2
  double pitch_;                // l/R
  double cr_rho_, cl_rho_;      // thresholds, rho units
  double cr_, cl_;              // thresholds, R units
  double c_max_;                // R units
  double dw_;                   // R units
  AsperityState landing_, fold_;  // states at the thresholds, rho units
  double cz_;                   // R units: f >= 0 and increasing for c_i >= cz_ (+inf if never)
  double po_lo_, po_hi_;        // R units: the minimum of f lies in [po_lo_, po_hi_]
  double q_po_lb_;              // rho units: a lower bound of f on the stable branch (< 0)
  std::vector<double> s_;       // s_[i] = 2 sin^2(i pi/N), i = 0..i_max_+1 (the last one never interacts)
  long long i_max_;
};

using ExactCylinder = BasicCylinder<ExactAsperity>;

// ---------------------------------------------------------------------------------------------------
// Implementation.

template <class Model>
BasicCylinder<Model>::BasicCylinder(Model model, const Geometry& geometry)
    : model_(std::move(model)), geom_(geometry) {
  validate(geom_);
  constexpr double pi = 3.141592653589793238462643383279502884;
  rho_ = geom_.rho_over_R;
  rho2_ = rho_ * rho_;
  pitch_ = 2.0 * pi / static_cast<double>(geom_.N);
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
  double cm = Model::max_c_over_rho * rho_;
  while (cm / rho_ > Model::max_c_over_rho) cm = std::nextafter(cm, -std::numeric_limits<double>::infinity());
  c_max_ = std::min(cm, 1.0 + cl_);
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
  // The fold state. A model that tests its threshold after a unit conversion may reject c_l() by an ulp.
  double x = cl_rho_;
  fold_ = model_.withdrawal(x);
  for (int k = 0; k < 16 && fold_.branch == Branch::none; ++k) {
    x = std::nextafter(x, std::numeric_limits<double>::infinity());
    fold_ = model_.withdrawal(x);
  }
  if (fold_.branch == Branch::none)
    detail::fail(ErrorKind::internal, "cylinder: the model has no state at its own c_l = " + detail::format_double(cl_rho_));
  fold_.c_over_rho = cl_rho_;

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
  // Golden section for the minimum on [c_l, xpos] (unimodal: the bracket keeps the minimizer).
  const double g = 0.6180339887498948482;
  double a = cl_rho_, b = xpos, x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2), fmin = std::min({fold_.q_over_Estar_rho2, f1, f2, fpos});
  const double width = xpos - cl_rho_;
  while (b - a > 1e-10 * width) {
    if (f1 <= f2) {
      b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = f(x1); fmin = std::min(fmin, f1);
    } else {
      a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = f(x2); fmin = std::min(fmin, f2);
    }
  }
  if (!(fmin < 0.0))
    detail::fail(ErrorKind::internal, "cylinder: the model's stable branch has no negative minimum (min q = " +
                                          detail::format_double(fmin) + ")");
  // Margins: the true minimum may sit a rounding-flat distance away and lie a hair lower.
  q_po_lb_ = fmin - 1e-6 * std::fabs(fmin);
  po_lo_ = (a - 1e-6 * width) * rho_;
  po_hi_ = (b + 1e-6 * width) * rho_;
  // The zero of f on the rising part: f >= 0 and increasing above it. Take the bracket's upper end.
  if (fpos > 0.0) {
    const double lo = b + 1e-6 * width;  // past the minimizer, where f < 0
    const double flo = f(lo);
    double z = lo;  // f(lo) >= 0 already: lo is past the minimizer, where f rises
    if (flo < 0.0) {
      z = detail::solve_bracketed(f, lo, xpos, flo, fpos, 0.0);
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
  constexpr double inv_pi = 0.318309886183790671537767526745028724;
  // Closed form, GM2007 (2.11)-(2.12) corrected: n = floor((2R/l) arcsin sqrt((c - thr)/(2R))), 2R/l = N/pi.
  const double x = std::min(0.5 * (c - thr), 1.0);
  double nf = std::floor(static_cast<double>(geom_.N) * inv_pi * std::asin(std::sqrt(x)));
  long long n = nf < 1.0 ? 1 : (nf > static_cast<double>(i_max_) ? i_max_ : static_cast<long long>(nf));
  // Guard the floor against rounding by the defining test itself.
  while (n < i_max_ && c - s_[n + 1] >= thr) ++n;
  while (n > 1 && !(c - s_[n] >= thr)) --n;
  return n;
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
template <bool Areas>
void BasicCylinder<Model>::sum_fixed(double c, long long nr, long long nl, double& q, double& a2) const {
  // GM2007 (2.13): centre and right on q^r, left on q^l; c_i from GM2007 (2.1).
  for (long long i = 0; i <= nr; ++i) {
    const AsperityState st = right_state(c - s_[i]);
    q += st.q_over_Estar_rho2;
    if (Areas) a2 += st.a_over_rho * st.a_over_rho;
  }
  for (long long i = 1; i <= nl; ++i) {
    const AsperityState st = left_state(c - s_[i]);
    q += st.q_over_Estar_rho2;
    if (Areas) a2 += st.a_over_rho * st.a_over_rho;
  }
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
  constexpr double pi = 3.141592653589793238462643383279502884;
  check_c(c);
  if (c < cr_) return 0.0;
  const long long nr = count_side(c, cr_), nl = count_side(c, cl_);
  double a2 = 0;
  for (long long i = 0; i <= nr; ++i) {
    const double a = right_state(c - s_[i]).a_over_rho;
    a2 += a * a;
  }
  for (long long i = 1; i <= nl; ++i) {
    const double a = left_state(c - s_[i]).a_over_rho;
    a2 += a * a;
  }
  return pi * a2 * rho2_;
}

template <class Model>
double BasicCylinder<Model>::nominal_area_over_R2(double c) const {
  const Counts n = counts(c);
  if (c < cr_) return 0.0;
  return pitch_ * pitch_ * static_cast<double>(1 + n.N_r + n.N_l);
}

template <class Model>
CylinderState BasicCylinder<Model>::state(double c) const {
  constexpr double pi = 3.141592653589793238462643383279502884;
  check_c(c);
  CylinderState r;
  r.c_over_R = c;
  if (c < cr_) return r;
  r.N_r = count_side(c, cr_);
  r.N_l = count_side(c, cl_);
  double q = 0, a2 = 0;
  sum_fixed<true>(c, r.N_r, r.N_l, q, a2);
  r.load_over_EstarR2 = q * rho2_;
  r.real_area_over_R2 = pi * a2 * rho2_;
  r.nominal_area_over_R2 = pitch_ * pitch_ * static_cast<double>(1 + r.N_r + r.N_l);
  return r;
}

template <class Model>
std::vector<ProfilePoint> BasicCylinder<Model>::profile(double c) const {
  check_c(c);
  std::vector<ProfilePoint> out;
  if (c < cr_) return out;
  const long long nr = count_side(c, cr_), nl = count_side(c, cl_);
  out.reserve(static_cast<std::size_t>(1 + nr + nl));
  const auto push = [&](long long i, Side side, const AsperityState& st) {
    const double sign = side == Side::left ? -1.0 : 1.0;
    out.push_back(ProfilePoint{i, side, sign * static_cast<double>(i) * pitch_, c - s_[i],
                               st.q_over_Estar_rho2 * rho2_, st.a_over_rho * rho_, st.branch});
  };
  for (long long i = nl; i >= 1; --i) push(i, Side::left, left_state(c - s_[i]));
  push(0, Side::center, right_state(c));
  for (long long i = 1; i <= nr; ++i) push(i, Side::right, right_state(c - s_[i]));
  return out;
}

template <class Model>
double BasicCylinder<Model>::moment_over_EstarR3(double c) const {
  constexpr double two_pi = 6.283185307179586476925286766559005768;
  check_c(c);
  // GM2007 (4.2)-(4.3): N1 = N for c >= c^r (the same test that makes the central asperity interact).
  return c >= cr_ ? static_cast<double>(geom_.N) * dw_ / two_pi : 0.0;
}

template <class Model>
double BasicCylinder<Model>::moment_over_EstarR3(double c, const GaussianHeights& h) const {
  constexpr double two_pi = 6.283185307179586476925286766559005768;
  check_c(c);
  detail::require_positive("sigma/R", h.sigma_over_R);
  // GM2007 (4.4) with Gauss' law; docs/model.md §7 restores the c^r shift (the default).
  const double z = (h.n1 == GaussianN1::paper ? c : c - cr_) / h.sigma_over_R;
  return static_cast<double>(geom_.N) * detail::normal_cdf(z) * dw_ / two_pi;
}

// --- the inverse --------------------------------------------------------------------------------------

template <class Model>
double BasicCylinder<Model>::breakpoint(double thr, long long i) const noexcept {
  // The smallest double b with b - s_i >= thr: asperity i interacts from b on, exactly as count_side says.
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
void BasicCylinder<Model>::sample(double c, long long nr, long long nl, Sample& out, long long& calls) const {
  out.c = c;
  out.q.resize(static_cast<std::size_t>(nr + 1 + nl));
  double sum = 0;  // the order of sum_fixed, so that the sample's sum equals load_over_EstarR2's
  std::size_t k = 0;
  for (long long i = 0; i <= nr; ++i, ++k) sum += (out.q[k] = right_state(c - s_[i]).q_over_Estar_rho2);
  for (long long i = 1; i <= nl; ++i, ++k) sum += (out.q[k] = left_state(c - s_[i]).q_over_Estar_rho2);
  out.sum = sum;
  calls += nr + 1 + nl;
}

template <class Model>
typename BasicCylinder<Model>::Tail BasicCylinder<Model>::tail(double c, long long& calls) const {
  // UB(c) and LB(c) of solve_load's comment, rho units. c >= c^r.
  Tail t;
  const long long nr = count_side(c, cr_), nl = count_side(c, cl_);
  const double hr = std::max(cr_, cz_), hl = std::max(cl_, cz_);
  const long long nhr = c >= hr ? 1 + count_side(c, hr) : 0;  // right asperities (with the centre) in c_i >= c0
  const long long nhl = count_side(c, hl);
  const double thr_r = std::max(0.0, landing_.q_over_Estar_rho2), thr_l = std::max(0.0, fold_.q_over_Estar_rho2);
  double pos = 0, ub = 0;
  for (long long i = 0; i < nhr; ++i) {
    const double q = right_state(c - s_[i]).q_over_Estar_rho2;
    pos += q;
    ub += std::max(thr_r, q);
  }
  for (long long i = 1; i <= nhl; ++i) {
    const double q = left_state(c - s_[i]).q_over_Estar_rho2;
    pos += q;
    ub += std::max(thr_l, q);
  }
  calls += nhr + nhl;
  ub += thr_r * static_cast<double>(nr + 1 - nhr) + thr_l * static_cast<double>(nl - nhl);
  t.ub = ub;
  // Nb: asperities that can ever sit in [threshold, c0) at c' >= c, from the smallest index i0 they can have.
  double nb = 0;
  const auto band = [&](double thr, long long i_min) {
    if (!(cz_ > thr)) return 0.0;
    if (!std::isfinite(cz_)) return static_cast<double>(i_max_ + 1);
    const long long i0 = std::max(i_min, c < cz_ ? 0LL : count_side(c, cz_));  // one below the true i0
    // Past the table's end (its last entry never interacts) at most the window's two can sit in the band.
    if (static_cast<std::size_t>(i0) + 1 >= s_.size()) return 2.0;
    const double gap = s_[static_cast<std::size_t>(i0) + 1] - s_[static_cast<std::size_t>(i0)];
    return std::min(2.0 + std::floor((cz_ - thr) / gap), static_cast<double>(i_max_ + 1));
  };
  nb = band(cr_, 0) + band(cl_, 1);
  t.lb = pos + q_po_lb_ * nb;
  return t;
}

template <class Model>
void BasicCylinder<Model>::solve_piece(const Sample& u, const Sample& v, long long nr, long long nl, double target,
                                       std::vector<double>& roots, long long& calls) const {
  // P is convex on the piece [u, v) (fixed asperities, convex f): see solve_load.
  const double eps = std::numeric_limits<double>::epsilon();
  const double abs_tol = 1e-16 * rho_;
  const double v_in = std::nextafter(v.c, -std::numeric_limits<double>::infinity());  // v belongs to the next piece
  const auto g = [&](double c) {
    ++calls;
    calls += nr + nl;
    return sum_q(c, nr, nl) * rho2_ - target;
  };
  const auto root = [&](double a, double b, double ga, double gb) {
    double r = detail::solve_bracketed(g, a, b, ga, gb, abs_tol);
    roots.push_back(std::min(std::max(r, u.c), v_in));
  };
  // Per-asperity lower bound of the sum on [x, y] (rho units): f unimodal with its minimum in [po_lo_, po_hi_].
  const auto lower = [&](const Sample& x, const Sample& y) {
    double lo = 0;
    std::size_t k = 0;
    const auto term = [&](long long i) {
      const double ax = x.c - s_[i], ay = y.c - s_[i];
      lo += ay <= po_lo_ ? y.q[k] : (ax >= po_hi_ ? x.q[k] : std::min(q_po_lb_, std::min(x.q[k], y.q[k])));
      ++k;
    };
    for (long long i = 0; i <= nr; ++i) term(i);
    for (long long i = 1; i <= nl; ++i) term(i);
    return lo;
  };
  std::vector<std::pair<Sample, Sample>> stack;
  stack.emplace_back(u, v);
  while (!stack.empty()) {
    std::pair<Sample, Sample> it = std::move(stack.back());
    stack.pop_back();
    const Sample& x = it.first;
    const Sample& y = it.second;
    const double gx = x.sum * rho2_ - target, gy = y.sum * rho2_ - target;
    if ((gx < 0.0) != (gy < 0.0)) {  // convex: exactly one crossing in between
      root(x.c, y.c, gx, gy);
      continue;
    }
    if (gx < 0.0) continue;  // convex and below the target at both ends: below it throughout
    if (lower(x, y) * rho2_ > target) continue;
    if (y.c - x.c <= 4.0 * eps * std::max(std::fabs(x.c), std::fabs(y.c)) + abs_tol) continue;  // a tangency
    Sample m;
    sample(0.5 * (x.c + y.c), nr, nl, m, calls);
    if (m.sum * rho2_ - target == 0.0) roots.push_back(m.c);
    stack.emplace_back(m, y);
    stack.emplace_back(x, std::move(m));
  }
}

template <class Model>
LoadSolutions BasicCylinder<Model>::solve_load(double target) const {
  detail::require_finite("P/(E* R^2)", target);
  LoadSolutions res;
  res.load_over_EstarR2 = target;
  res.zero_without_contact = target == 0.0;
  long long calls = 0;
  const auto between = [this](double a, double b) {  // breakpoints in (a, b]
    return (count_side(b, cr_) - count_side(a, cr_)) + (count_side(b, cl_) - count_side(a, cl_));
  };
  const auto narrow = [](double a, double b) {
    return b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b));
  };
  // Tail bounds are monotone in c; remember the tightest bracket of c_hi (LB(c) > target) seen.
  double lb_below = -std::numeric_limits<double>::infinity();  // largest c seen with LB <= target
  double lb_above = std::numeric_limits<double>::infinity();   // smallest c seen with LB > target
  const auto eval = [&](double c) {
    const Tail t = tail(c, calls);
    if (t.lb * rho2_ > target) lb_above = std::min(lb_above, c); else lb_below = std::max(lb_below, c);
    return t;
  };
  // Searches start at c^r and double their step: the cost of a sum grows with c, so never look far above.
  const double h0 = std::max(s_[1], cr_ - cl_);
  // v_lo: P < target on [c^r, v_lo] (only possible for target > 0, as P = 0 below c^r).
  double v_lo = cr_;
  if (target > 0.0 && eval(cr_).ub * rho2_ < target) {
    double a = cr_, b = cr_, h = h0;
    for (;;) {
      b = std::min(cr_ + h, c_max_);
      if (eval(b).ub * rho2_ >= target) break;
      if (b == c_max_) {  // P <= UB(c_max) < target everywhere
        res.asperity_evaluations = calls;
        return res;
      }
      a = b;
      h *= 2.0;
    }
    while (between(a, b) > 1 && !narrow(a, b)) {
      const double m = 0.5 * (a + b);
      (eval(m).ub * rho2_ < target ? a : b) = m;
    }
    v_lo = a;
  }
  // c_hi: P > target on [c_hi, c_max].
  double c_hi = c_max_;
  if (lb_below < v_lo && lb_above > v_lo) eval(v_lo);
  if (lb_above <= v_lo) {
    c_hi = v_lo;
  } else {
    double a = std::max(v_lo, lb_below), b = lb_above;
    if (!std::isfinite(b)) {  // expand upwards from a
      double h = std::max(h0, a - cr_);
      for (;;) {
        const double c = std::min(a + h, c_max_);
        if (eval(c).lb * rho2_ > target) { b = c; break; }
        if (c == c_max_) break;
        a = c;
        h *= 2.0;
      }
    }
    if (std::isfinite(b)) {
      while (between(a, b) > 1 && !narrow(a, b)) {
        const double m = 0.5 * (a + b);
        (eval(m).lb * rho2_ > target ? b : a) = m;
      }
      c_hi = b;
    }
  }

  // Branch and bound over [u0, E): u0 starts the piece holding v_lo, E is the first breakpoint above c_hi
  // (or c_max). A node spans breakpoints [a, e) and carries the sums at a (asperities of a's piece) and at
  // e- (those of the piece before e); its per-asperity bounds decide whether the target can be met inside.
  const double inf = std::numeric_limits<double>::infinity();
  const auto next_after = [&](double c) {  // the first breakpoint > c (inf if none in the table)
    const long long nr = count_side(c, cr_), nl = count_side(c, cl_);
    return std::min(nr + 1 <= i_max_ ? breakpoint(cr_, nr + 1) : inf, nl + 1 <= i_max_ ? breakpoint(cl_, nl + 1) : inf);
  };
  const auto last_at_or_below = [&](double c) {  // the last breakpoint <= c (c^r if none)
    const long long nr = count_side(c, cr_), nl = count_side(c, cl_);
    double b = cr_;
    if (nr >= 1) b = std::max(b, breakpoint(cr_, nr));
    if (nl >= 1) b = std::max(b, breakpoint(cl_, nl));
    return b;
  };
  const auto counts_before = [&](double e, long long& nr, long long& nl) {  // the piece ending at e
    nr = count_side(e, cr_);
    nl = count_side(e, cl_);
    while (nr >= 1 && breakpoint(cr_, nr) == e) --nr;
    while (nl >= 1 && breakpoint(cl_, nl) == e) --nl;
  };
  struct Node {
    Sample a, e;
    long long nra, nla, nre, nle;
  };
  // Lower and upper bounds of P on [a, e) (rho units). Asperities of a's piece range over [a - s_i, e - s_i];
  // later ones are inactive (0) or range over [threshold, e - s_i]. f is unimodal: its max on a range is at an
  // end, its min too unless the range may hold the pull-off.
  const auto bounds = [&](const Node& n, double& lo, double& hi) {
    lo = hi = 0;
    const auto umin = [&](double ax, double ay, double qx, double qy) {
      return ay <= po_lo_ ? qy : (ax >= po_hi_ ? qx : std::min(q_po_lb_, std::min(qx, qy)));
    };
    std::size_t ka = 0, ke = 0;
    const auto side = [&](long long i0, long long na, long long ne, double thr, double qthr) {
      for (long long i = i0; i <= ne; ++i, ++ke) {
        const double ay = n.e.c - s_[i], qy = n.e.q[ke];
        if (i <= na) {
          const double qx = n.a.q[ka++];
          lo += umin(n.a.c - s_[i], ay, qx, qy);
          hi += std::max(qx, qy);
        } else {
          lo += std::min(0.0, umin(thr, ay, qthr, qy));
          hi += std::max(0.0, std::max(qthr, qy));
        }
      }
    };
    side(0, n.nra, n.nre, cr_, landing_.q_over_Estar_rho2);
    side(1, n.nla, n.nle, cl_, fold_.q_over_Estar_rho2);
  };
  // The sum just above breakpoint m, from the one just below plus the asperities entering at m.
  const auto extend = [&](const Sample& below, long long nr, long long nl, long long nr2, long long nl2, Sample& w) {
    w.c = below.c;
    w.q.clear();
    w.q.reserve(static_cast<std::size_t>(nr2 + 1 + nl2));
    w.q.assign(below.q.begin(), below.q.begin() + (nr + 1));
    for (long long i = nr + 1; i <= nr2; ++i) w.q.push_back(right_state(below.c - s_[i]).q_over_Estar_rho2);
    w.q.insert(w.q.end(), below.q.begin() + (nr + 1), below.q.end());
    for (long long i = nl + 1; i <= nl2; ++i) w.q.push_back(left_state(below.c - s_[i]).q_over_Estar_rho2);
    calls += (nr2 - nr) + (nl2 - nl);
    w.sum = 0;
    for (double q : w.q) w.sum += q;  // the order of sum_fixed, so w.sum equals load_over_EstarR2 at m
  };
  const auto jump = [&](double m, double below, double above) {
    if (above == target) res.c_over_R.push_back(m);
    if ((below < target && target < above) || (above < target && target < below))
      res.gaps.push_back(LoadGap{m, below, above});
  };

  Node root;
  root.nra = count_side(v_lo, cr_);
  root.nla = count_side(v_lo, cl_);
  const double u0 = last_at_or_below(v_lo);
  sample(u0, root.nra, root.nla, root.a, calls);
  if (u0 == cr_) jump(cr_, 0.0, root.a.sum * rho2_);  // the jump at c^r from P = 0
  const double e0 = std::min(next_after(c_hi), c_max_);
  counts_before(e0, root.nre, root.nle);
  sample(e0, root.nre, root.nle, root.e, calls);
  std::vector<Node> stack;
  stack.push_back(std::move(root));
  while (!stack.empty()) {
    Node n = std::move(stack.back());
    stack.pop_back();
    if (n.nre == n.nra && n.nle == n.nla) {  // one piece: P is continuous and convex on it
      if (n.e.c > n.a.c) solve_piece(n.a, n.e, n.nra, n.nla, target, res.c_over_R, calls);
      continue;
    }
    double lo, hi;
    bounds(n, lo, hi);
    if (lo * rho2_ > target || hi * rho2_ < target) continue;
    // Split at a breakpoint near the middle of (a, e).
    const double mid = 0.5 * (n.a.c + n.e.c);
    double m = next_after(mid);
    if (!(m < n.e.c)) m = last_at_or_below(mid);
    if (!(m > n.a.c && m < n.e.c))
      detail::fail(ErrorKind::internal, "solve_load: no breakpoint inside [" + detail::format_double(n.a.c) + ", " +
                                            detail::format_double(n.e.c) + ")");
    long long nrm, nlm;
    counts_before(m, nrm, nlm);
    const long long nrm2 = count_side(m, cr_), nlm2 = count_side(m, cl_);
    Node left, right;
    sample(m, nrm, nlm, left.e, calls);
    extend(left.e, nrm, nlm, nrm2, nlm2, right.a);
    jump(m, left.e.sum * rho2_, right.a.sum * rho2_);
    left.a = std::move(n.a);
    left.nra = n.nra; left.nla = n.nla; left.nre = nrm; left.nle = nlm;
    right.e = std::move(n.e);
    right.nra = nrm2; right.nla = nlm2; right.nre = n.nre; right.nle = n.nle;
    stack.push_back(std::move(right));
    stack.push_back(std::move(left));
  }
  std::sort(res.gaps.begin(), res.gaps.end(),
            [](const LoadGap& x, const LoadGap& y) { return x.c_over_R < y.c_over_R; });
  std::sort(res.c_over_R.begin(), res.c_over_R.end());
  res.c_over_R.erase(std::unique(res.c_over_R.begin(), res.c_over_R.end()), res.c_over_R.end());
  res.asperity_evaluations = calls;
  return res;
}

}  // namespace adhroll
