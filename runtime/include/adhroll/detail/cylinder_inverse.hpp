// The inverse of the rough cylinder's load: every c with P(c) = target, and every jump of P over it
// (BasicCylinder::solve_load, adhroll/cylinder.hpp; docs/model.md §6). Included by detail/cylinder_impl.hpp.
//
// Structure used. Between breakpoints (c^r + 2 sin^2(i pi/N) on the right, i >= 0, and c^l + 2 sin^2(i pi/N)
// on the left, i >= 1, in R units) the set of interacting asperities is fixed and P(c) = sum f(c - s_i),
// where f is the stable branch q(c) (q^r = q^l = f where both act). f is NOT monotone: it falls from the fold
// (or the landing) to the pull-off and rises after it, so P can fall inside a piece (steeply, like -sqrt,
// just after a left asperity enters). f is unimodal and convex (checked in tests over lambda), so P is convex
// on each piece: a piece holds 0, 1 or 2 roots. A piece whose ends straddle the target holds exactly one
// (TOMS 748); a piece whose ends both lie above it is refined by bisection until a point below the target is
// found or per-asperity bounds exclude a root (on [x, y] each term is bounded below by f at one end, or by
// the pull-off if it may pass it).
//
// Scan window (why the scan may stop). With c0 the zero of f on its rising part and q_po <= min f:
//   * Upper bound: for c <= v, P(c) <= UB(v) = sum over asperities interacting at v of
//     max(0, f(threshold), f(v - s_i)) (f is unimodal, so its max on an interval is at an end). UB is
//     nondecreasing; if UB(v) < target no root or gap lies at or below v. Bisection finds v_lo.
//   * Lower bound: for every c' >= c, P(c') >= LB(c) = Pos(c) + q_po (Nb_r(c) + Nb_l(c)), where Pos(c) sums
//     f over asperities with c_i >= c0 (they stay, grow, and new ones add >= 0), and Nb bounds the number of
//     asperities with c_i in [threshold, c0) at any later c': they have 2 sin^2(i pi/N) in a window of width
//     c0 - threshold at indices >= i0(c), and 2 sin^2 is convex in i (arc <= 90 deg), so
//     Nb <= 2 + (c0 - threshold)/(s_{i0+1} - s_{i0}) (one for the window, one for rounding). LB is
//     nondecreasing; once LB(c_hi) > target nothing above c_hi can meet it. Bisection finds c_hi.
//   * Both searches start at c^r and double their step, then bisect until at most one breakpoint is left
//     between the ends (counts are O(1)); a sum never looks far above the answer.
//   * Inside [v_lo, c_hi], branch and bound over breakpoint-aligned intervals [a, e): with the sums at a and
//     e-, each asperity is bounded on the interval (old ones by their two end values and, if they may pass
//     it, the pull-off; ones entering inside by 0, their threshold state and their value at e-); intervals
//     whose bounds exclude the target are dropped, the others split at a breakpoint near the middle (the
//     jump there is checked for a gap) down to single pieces.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll::detail {

/// One solve of P(c) = target on one cylinder. Single use: construct, then run().
template <class Model>
class LoadInverse {
 public:
  LoadInverse(const BasicCylinder<Model>& cylinder, double target) : cyl_(cylinder), target_(target) {
    res_.load_over_EstarR2 = target;
    res_.zero_without_contact = target == 0.0;
  }

  LoadSolutions run() {
    double v_lo;
    if (find_v_lo(v_lo)) branch_and_bound(v_lo, find_c_hi(v_lo));
    std::sort(res_.gaps.begin(), res_.gaps.end(),
              [](const LoadGap& x, const LoadGap& y) { return x.c_over_R < y.c_over_R; });
    std::sort(res_.c_over_R.begin(), res_.c_over_R.end());
    res_.c_over_R.erase(std::unique(res_.c_over_R.begin(), res_.c_over_R.end()), res_.c_over_R.end());
    res_.asperity_evaluations = calls_;
    return std::move(res_);
  }

 private:
  static constexpr double inf = std::numeric_limits<double>::infinity();

  // The sum at one c over a fixed set of asperities (right i = 0..nr, then left i = 1..nl), rho units.
  struct Sample {
    double c = 0;
    double sum = 0;         // in for_each_interacting's order, so that it equals load_over_EstarR2's sum
    std::vector<double> q;  // per asperity
  };
  struct Tail {
    double ub = 0;  // UB(c), rho units
    double lb = 0;  // LB(c), rho units
  };
  // An interval [a, e) between breakpoints: the sums at a (asperities of a's piece) and at e- (those of the
  // piece before e).
  struct Node {
    Sample a, e;
    long long nra = 0, nla = 0, nre = 0, nle = 0;
  };

  double to_R(double sum_rho) const noexcept { return sum_rho * cyl_.rho2_; }
  long long n_right(double c) const noexcept { return cyl_.count_side(c, cyl_.cr_); }
  long long n_left(double c) const noexcept { return cyl_.count_side(c, cyl_.cl_); }

  // --- the scan window -------------------------------------------------------------------------------

  /// UB(c) and LB(c) (see the top), c >= c^r; remembers the tightest bracket of c_hi (LB(c) > target) seen.
  Tail tail(double c) {
    Tail t;
    const auto& y = cyl_;
    const long long nr = n_right(c), nl = n_left(c);
    const double hr = std::max(y.cr_, y.cz_), hl = std::max(y.cl_, y.cz_);
    const long long nhr = c >= hr ? 1 + y.count_side(c, hr) : 0;  // right asperities (with the centre) in c_i >= c0
    const long long nhl = y.count_side(c, hl);
    const double thr_r = std::max(0.0, y.landing_.q_over_Estar_rho2), thr_l = std::max(0.0, y.fold_.q_over_Estar_rho2);
    double pos = 0, ub = 0;
    y.for_each_interacting(nhr - 1, nhl, [&](long long i, bool on_approach) {
      const double q = y.state_at(c, i, on_approach).q_over_Estar_rho2;
      pos += q;
      ub += std::max(on_approach ? thr_r : thr_l, q);
    });
    calls_ += nhr + nhl;
    ub += thr_r * static_cast<double>(nr + 1 - nhr) + thr_l * static_cast<double>(nl - nhl);
    t.ub = ub;
    t.lb = pos + y.q_po_lb_ * (band(c, y.cr_, 0) + band(c, y.cl_, 1));
    if (to_R(t.lb) > target_) lb_above_ = std::min(lb_above_, c); else lb_below_ = std::max(lb_below_, c);
    return t;
  }

  /// Nb: how many asperities can ever sit in [thr, c0) at c' >= c, from the smallest index i0 they can have.
  double band(double c, double thr, long long i_min) const {
    const auto& y = cyl_;
    if (!(y.cz_ > thr)) return 0.0;
    if (!std::isfinite(y.cz_)) return static_cast<double>(y.i_max_ + 1);
    const long long i0 = std::max(i_min, c < y.cz_ ? 0LL : y.count_side(c, y.cz_));  // one below the true i0
    // Past the table's end (its last entry never interacts) at most the window's two can sit in the band.
    if (static_cast<std::size_t>(i0) + 1 >= y.s_.size()) return 2.0;
    const double gap = y.s_[static_cast<std::size_t>(i0) + 1] - y.s_[static_cast<std::size_t>(i0)];
    return std::min(2.0 + std::floor((y.cz_ - thr) / gap), static_cast<double>(y.i_max_ + 1));
  }

  long long between(double a, double b) const noexcept {  // breakpoints in (a, b]
    return (n_right(b) - n_right(a)) + (n_left(b) - n_left(a));
  }
  static bool narrow(double a, double b) noexcept {
    return b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b));
  }
  /// The first step of both searches: the cost of a sum grows with c, so never look far above c^r.
  double first_step() const noexcept { return std::max(cyl_.s_[1], cyl_.cr_ - cyl_.cl_); }

  /// v_lo: P < target on [c^r, v_lo] (only possible for a target > 0, as P = 0 below c^r). False when
  /// P <= UB(c_max) < target everywhere: nothing can meet the target.
  bool find_v_lo(double& v_lo) {
    const double cr = cyl_.cr_, c_max = cyl_.c_max_;
    v_lo = cr;
    if (!(target_ > 0.0 && to_R(tail(cr).ub) < target_)) return true;
    double a = cr, b = cr, h = first_step();
    for (;;) {
      b = std::min(cr + h, c_max);
      if (to_R(tail(b).ub) >= target_) break;
      if (b == c_max) return false;
      a = b;
      h *= 2.0;
    }
    while (between(a, b) > 1 && !narrow(a, b)) {
      const double m = 0.5 * (a + b);
      (to_R(tail(m).ub) < target_ ? a : b) = m;
    }
    v_lo = a;
    return true;
  }

  /// c_hi: P > target on [c_hi, c_max].
  double find_c_hi(double v_lo) {
    if (lb_below_ < v_lo && lb_above_ > v_lo) tail(v_lo);
    if (lb_above_ <= v_lo) return v_lo;
    double a = std::max(v_lo, lb_below_), b = lb_above_;
    if (!std::isfinite(b)) {  // expand upwards from a
      double h = std::max(first_step(), a - cyl_.cr_);
      for (;;) {
        const double c = std::min(a + h, cyl_.c_max_);
        if (to_R(tail(c).lb) > target_) {
          b = c;
          break;
        }
        if (c == cyl_.c_max_) return cyl_.c_max_;
        a = c;
        h *= 2.0;
      }
    }
    while (between(a, b) > 1 && !narrow(a, b)) {
      const double m = 0.5 * (a + b);
      (to_R(tail(m).lb) > target_ ? b : a) = m;
    }
    return b;
  }

  // --- breakpoints -----------------------------------------------------------------------------------

  double next_after(double c) const {  // the first breakpoint > c (inf if none in the table)
    const auto& y = cyl_;
    const long long nr = n_right(c), nl = n_left(c);
    return std::min(nr + 1 <= y.i_max_ ? y.breakpoint(y.cr_, nr + 1) : inf,
                    nl + 1 <= y.i_max_ ? y.breakpoint(y.cl_, nl + 1) : inf);
  }
  double last_at_or_below(double c) const {  // the last breakpoint <= c (c^r if none)
    const auto& y = cyl_;
    const long long nr = n_right(c), nl = n_left(c);
    double b = y.cr_;
    if (nr >= 1) b = std::max(b, y.breakpoint(y.cr_, nr));
    if (nl >= 1) b = std::max(b, y.breakpoint(y.cl_, nl));
    return b;
  }
  void counts_before(double e, long long& nr, long long& nl) const {  // the piece ending at e
    const auto& y = cyl_;
    nr = n_right(e);
    nl = n_left(e);
    while (nr >= 1 && y.breakpoint(y.cr_, nr) == e) --nr;
    while (nl >= 1 && y.breakpoint(y.cl_, nl) == e) --nl;
  }

  // --- sums --------------------------------------------------------------------------------------------

  void sample(double c, long long nr, long long nl, Sample& out) {
    out.c = c;
    out.q.resize(static_cast<std::size_t>(nr + 1 + nl));
    double sum = 0;
    std::size_t k = 0;
    cyl_.for_each_interacting(nr, nl, [&](long long i, bool on_approach) {
      sum += (out.q[k++] = cyl_.state_at(c, i, on_approach).q_over_Estar_rho2);
    });
    out.sum = sum;
    calls_ += nr + 1 + nl;
  }

  /// The sum just above breakpoint m, from the one just below (nr, nl) plus the asperities entering at m.
  void extend(const Sample& below, long long nr, long long nl, long long nr2, long long nl2, Sample& w) {
    w.c = below.c;
    w.q.clear();
    w.q.reserve(static_cast<std::size_t>(nr2 + 1 + nl2));
    std::size_t k = 0;
    cyl_.for_each_interacting(nr2, nl2, [&](long long i, bool on_approach) {
      const bool old = i <= (on_approach ? nr : nl);
      w.q.push_back(old ? below.q[k++] : cyl_.state_at(below.c, i, on_approach).q_over_Estar_rho2);
    });
    calls_ += (nr2 - nr) + (nl2 - nl);
    w.sum = 0;
    for (double q : w.q) w.sum += q;
  }

  /// f's minimum over c_i in [ax, ay], from its values qx, qy there: f is unimodal, its minimum in
  /// [po_lo_, po_hi_] and >= q_po_lb_.
  double unimodal_min(double ax, double ay, double qx, double qy) const noexcept {
    const auto& y = cyl_;
    return ay <= y.po_lo_ ? qy : (ax >= y.po_hi_ ? qx : std::min(y.q_po_lb_, std::min(qx, qy)));
  }

  /// Lower and upper bounds of P on [a, e) (rho units). Asperities of a's piece range over
  /// [a - s_i, e - s_i]; later ones are inactive (0) or range over [threshold, e - s_i]. f is unimodal: its
  /// max on a range is at an end, its min too unless the range may hold the pull-off.
  void bounds(const Node& n, double& lo, double& hi) const {
    const auto& y = cyl_;
    lo = hi = 0;
    std::size_t ka = 0, ke = 0;
    y.for_each_interacting(n.nre, n.nle, [&](long long i, bool on_approach) {
      const double ay = n.e.c - y.s_[i], qy = n.e.q[ke++];
      if (i <= (on_approach ? n.nra : n.nla)) {
        const double qx = n.a.q[ka++];
        lo += unimodal_min(n.a.c - y.s_[i], ay, qx, qy);
        hi += std::max(qx, qy);
      } else {
        const double thr = on_approach ? y.cr_ : y.cl_;
        const double qthr = (on_approach ? y.landing_ : y.fold_).q_over_Estar_rho2;
        lo += std::min(0.0, unimodal_min(thr, ay, qthr, qy));
        hi += std::max(0.0, std::max(qthr, qy));
      }
    });
  }

  void jump(double m, double below, double above) {
    if (above == target_) res_.c_over_R.push_back(m);
    if ((below < target_ && target_ < above) || (above < target_ && target_ < below))
      res_.gaps.push_back(LoadGap{m, below, above});
  }

  // --- branch and bound ----------------------------------------------------------------------------------

  /// Over [u0, E): u0 starts the piece holding v_lo, E is the first breakpoint above c_hi (or c_max).
  void branch_and_bound(double v_lo, double c_hi) {
    Node root;
    root.nra = n_right(v_lo);
    root.nla = n_left(v_lo);
    const double u0 = last_at_or_below(v_lo);
    sample(u0, root.nra, root.nla, root.a);
    if (u0 == cyl_.cr_) jump(cyl_.cr_, 0.0, to_R(root.a.sum));  // the jump at c^r from P = 0
    const double e0 = std::min(next_after(c_hi), cyl_.c_max_);
    counts_before(e0, root.nre, root.nle);
    sample(e0, root.nre, root.nle, root.e);
    std::vector<Node> stack;
    stack.push_back(std::move(root));
    while (!stack.empty()) {
      Node n = std::move(stack.back());
      stack.pop_back();
      if (n.nre == n.nra && n.nle == n.nla) {  // one piece: P is continuous and convex on it
        if (n.e.c > n.a.c) solve_piece(n.a, n.e, n.nra, n.nla);
        continue;
      }
      double lo, hi;
      bounds(n, lo, hi);
      if (to_R(lo) > target_ || to_R(hi) < target_) continue;
      split(std::move(n), stack);
    }
  }

  /// Splits a node at a breakpoint near the middle of (a, e), checking the jump there for a gap.
  void split(Node n, std::vector<Node>& stack) {
    const double mid = 0.5 * (n.a.c + n.e.c);
    double m = next_after(mid);
    if (!(m < n.e.c)) m = last_at_or_below(mid);
    if (!(m > n.a.c && m < n.e.c))
      fail(ErrorKind::internal, "solve_load: no breakpoint inside [" + format_double(n.a.c) + ", " +
                                    format_double(n.e.c) + ")");
    long long nrm, nlm;
    counts_before(m, nrm, nlm);
    const long long nrm2 = n_right(m), nlm2 = n_left(m);
    Node left, right;
    sample(m, nrm, nlm, left.e);
    extend(left.e, nrm, nlm, nrm2, nlm2, right.a);
    jump(m, to_R(left.e.sum), to_R(right.a.sum));
    left.a = std::move(n.a);
    left.nra = n.nra;
    left.nla = n.nla;
    left.nre = nrm;
    left.nle = nlm;
    right.e = std::move(n.e);
    right.nra = nrm2;
    right.nla = nlm2;
    right.nre = n.nre;
    right.nle = n.nle;
    stack.push_back(std::move(right));
    stack.push_back(std::move(left));
  }

  // --- one piece -------------------------------------------------------------------------------------------

  /// Per-asperity lower bound of the sum on [x, y] (rho units).
  double lower(const Sample& x, const Sample& y, long long nr, long long nl) const {
    double lo = 0;
    std::size_t k = 0;
    cyl_.for_each_interacting(nr, nl, [&](long long i, bool) {
      lo += unimodal_min(x.c - cyl_.s_[i], y.c - cyl_.s_[i], x.q[k], y.q[k]);
      ++k;
    });
    return lo;
  }

  /// Every root in the piece [u, v) (fixed asperities nr, nl; P convex on it: see the top).
  void solve_piece(const Sample& u, const Sample& v, long long nr, long long nl) {
    const double eps = std::numeric_limits<double>::epsilon();
    const double abs_tol = 1e-16 * cyl_.rho_;
    const double v_in = std::nextafter(v.c, -inf);  // v belongs to the next piece
    const auto g = [&](double c) {
      ++calls_;
      calls_ += nr + nl;
      return to_R(cyl_.sum_q(c, nr, nl)) - target_;
    };
    std::vector<std::pair<Sample, Sample>> stack;
    stack.emplace_back(u, v);
    while (!stack.empty()) {
      std::pair<Sample, Sample> it = std::move(stack.back());
      stack.pop_back();
      const Sample& x = it.first;
      const Sample& y = it.second;
      const double gx = to_R(x.sum) - target_, gy = to_R(y.sum) - target_;
      if ((gx < 0.0) != (gy < 0.0)) {  // convex: exactly one crossing in between
        const double r = bracketed_root(g, x.c, y.c, gx, gy, RelAbsTolerance{2e-15, abs_tol}, RootPick::smaller_residual);
        res_.c_over_R.push_back(std::min(std::max(r, u.c), v_in));
        continue;
      }
      if (gx < 0.0) continue;  // convex and below the target at both ends: below it throughout
      if (to_R(lower(x, y, nr, nl)) > target_) continue;
      if (y.c - x.c <= 4.0 * eps * std::max(std::fabs(x.c), std::fabs(y.c)) + abs_tol) continue;  // a tangency
      Sample m;
      sample(0.5 * (x.c + y.c), nr, nl, m);
      if (to_R(m.sum) - target_ == 0.0) res_.c_over_R.push_back(m.c);
      stack.emplace_back(m, y);
      stack.emplace_back(x, std::move(m));
    }
  }

  const BasicCylinder<Model>& cyl_;
  const double target_;
  long long calls_ = 0;                   // model calls so far (LoadSolutions::asperity_evaluations)
  double lb_below_ = -inf;                // the largest c seen with LB(c) <= target
  double lb_above_ = inf;                 // the smallest c seen with LB(c) > target
  LoadSolutions res_;
};

}  // namespace adhroll::detail
