// The inverse of the rough cylinder's load: every c with P(c) = target, and every jump of P over it
// (BasicCylinder::solve_load, adhroll/cylinder.hpp; docs/model.md §6). Included by detail/cylinder_impl.hpp.
//
// Structure used. Between breakpoints (c^r + 2 sin^2(i pi/N) on the right, i >= 0, and c^l + 2 sin^2(i pi/N)
// on the left, i >= 1, in R units) the set of interacting asperities is fixed and P(c) = sum f(c - s_i),
// where f is the stable branch q(c) (q^r = q^l = f where both act). f is NOT monotone: it falls from the fold
// (or the landing) to the pull-off and rises after it, so P can fall inside a piece (steeply, like -sqrt,
// just after a left asperity enters). f is unimodal and convex (checked in tests over lambda), so P is convex
// on each piece: a piece holds 0, 1 or 2 roots. A piece whose ends straddle the target holds exactly one
// (Newton steps on the summed slopes when the model has them, the table's withdrawal_slope; else TOMS 748);
// a piece whose ends both lie above it is refined by bisection until a point below the target is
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
//     jump there is checked for a gap) down to single pieces; at a probed breakpoint if the window searches
//     left one inside, whose sum then serves both sides.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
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
  long long n_right(double c) const noexcept { return cyl_.last_right(c); }
  long long n_left(double c) const noexcept { return cyl_.last_left(c); }

  // --- the scan window -------------------------------------------------------------------------------

  /// The full sample at c (the asperities interacting at c, which at a breakpoint include the entering
  /// ones), with UB(c) and LB(c) (see the top) from it. The searches probe breakpoints, so that the window's
  /// ends are the branch and bound's first node, samples included. The last few probes are kept.
  struct Probe {
    Sample s;
    long long nr = 0, nl = 0;
    Tail t;
  };

  const Probe& probe(double c) {
    for (std::size_t k = 0; k < n_probes_; ++k)
      if (probes_[k].s.c == c) return probes_[k];
    Probe& p = probes_[next_probe_];  // a ring: the oldest is overwritten, the others stay where they are
    next_probe_ = (next_probe_ + 1) % kProbes;
    n_probes_ = std::min(n_probes_ + 1, kProbes);
    const auto& y = cyl_;
    std::tie(p.nr, p.nl) = counts(c);
    sample(c, p.nr, p.nl, p.s);
    const double hr = std::max(y.cr_, y.cz_), hl = std::max(y.cl_, y.cz_);
    const long long nhr = 1 + last_above(y.right_, c, hr, p.nr);  // approach side (with the centre) in c_i >= c0
    const long long nhl = last_above(y.left_, c, hl, p.nl);
    const double thr_r = std::max(0.0, y.landing_.q_over_Estar_rho2), thr_l = std::max(0.0, y.fold_.q_over_Estar_rho2);
    const double* q = p.s.q.data();
    double pos = 0, ub = 0;
    for (long long k = 0; k <= p.nr; ++k) ub += std::max(thr_r, q[k]);
    for (long long k = 1; k <= p.nl; ++k) ub += std::max(thr_l, q[p.nr + k]);
    for (long long k = 0; k < nhr; ++k) pos += q[k];  // as for_each_interacting visits them
    for (long long k = 1; k <= nhl; ++k) pos += q[p.nr + k];
    p.t.ub = ub;
    // band()'s i0 is the last index with c_i >= c0: when c0 is above the threshold (the only case in which
    // band() needs it) that is the count just taken with hr = c0 (or hl = c0).
    p.t.lb = pos + y.q_po_lb_ * (band(y.right_, std::max(0LL, nhr - 1)) + band(y.left_, std::max(1LL, nhl)));
    const double g = value_of_lb(p.t.lb);  // > 0 exactly when LB > target
    if (g > 0.0) {
      if (c < lb_above_) lb_above_ = c, g_above_ = g;
    } else if (c > lb_below_) {
      lb_below_ = c, g_below_ = g;
    }
    return p;
  }
  Tail tail(double c) { return probe(c).t; }

  /// A breakpoint in (a, b) near m (the last one at or below m, else the first above a), or b if there is
  /// none inside. The window searches probe breakpoints only.
  double snap(double m, double a, double b) {
    double x = last_at_or_below(m);
    if (!(x > a)) x = next_after(a);
    return x < b ? x : b;
  }

  /// Nb: how many asperities of a side can ever sit in [thr, c0) at c' >= c, from the smallest index i0
  /// they can have; i0 = max(i_min, the last index with c_i >= c0), one below the true i0.
  double band(const typename BasicCylinder<Model>::LatticeSide& side, long long i0) const {
    const auto& y = cyl_;
    if (!(y.cz_ > side.thr)) return 0.0;
    if (!std::isfinite(y.cz_)) return static_cast<double>(side.i_max + 1);
    // Past the table's end (its last entry never interacts) at most the window's two can sit in the band.
    if (static_cast<std::size_t>(i0) + 1 >= side.s.size()) return 2.0;
    const double gap = side.s[static_cast<std::size_t>(i0) + 1] - side.s[static_cast<std::size_t>(i0)];
    return std::min(2.0 + std::floor((y.cz_ - side.thr) / gap), static_cast<double>(side.i_max + 1));
  }

  /// The last index with c - s_i >= h (h >= the side's threshold), from n, the last one with c - s_i >= thr:
  /// a few steps down, as few asperities sit in [thr, h); last_index() when more do.
  long long last_above(const typename BasicCylinder<Model>::LatticeSide& side, double c, double h, long long n) const {
    for (int step = 0; step < 8; ++step, --n)
      if (n < side.i_min || c - side.s[n] >= h) return n < side.i_min ? side.i_min - 1 : n;
    return cyl_.last_index(side, c, h);
  }

  /// (n_right(c), n_left(c)), remembered for the last few c: the window searches ask for the counts at
  /// their bracket's ends again and again.
  std::pair<long long, long long> counts(double c) {
    for (const Counted& k : counted_)
      if (k.c == c) return {k.nr, k.nl};
    Counted& k = counted_[next_counted_++ % kCounted];
    k = Counted{c, n_right(c), n_left(c)};
    return {k.nr, k.nl};
  }
  long long between(double a, double b) {  // breakpoints in (a, b]
    const std::pair<long long, long long> na = counts(a), nb = counts(b);
    return (nb.first - na.first) + (nb.second - na.second);
  }
  static bool narrow(double a, double b) noexcept {
    return b - a <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::fabs(a), std::fabs(b));
  }
  /// The first step of both searches: the cost of a sum grows with c, so never look far above c^r.
  double first_step() const noexcept {
    const std::vector<double>& s = cyl_.right_.s;
    return std::max(s.size() > 1 ? s[1] : inf, cyl_.cr_ - cyl_.cl_);
  }

  /// Shrinks [a, b] around the crossing of an increasing bound g (g(a) on the "a" side, g(b) not) until
  /// it holds at most one breakpoint: false position, Illinois-weighted, kept 1/32 of the width from the ends,
  /// probed at the next breakpoint up.
  /// on_a(g) says which side a value is on.
  template <class G, class OnA>
  void shrink(double& a, double ga, double& b, double gb, G g, OnA on_a) {
    int last = 0;
    while (between(a, b) > 1 && !narrow(a, b)) {
      const double w = b - a;
      double m = gb > ga ? a - ga * w / (gb - ga) : 0.5 * (a + b);
      // The first breakpoint above the interpolated point (the last below it if there is none inside): from
      // below, false position on these bounds tends to fall short of the crossing.
      m = std::min(std::max(m, a + w / 32), b - w / 32);
      const double up = next_after(m);
      m = up < b ? up : snap(m, a, b);
      if (!(m < b)) break;  // no breakpoint inside: at most one between a and b
      const double gm = g(m);
      if (on_a(gm)) {
        a = m, ga = gm;
        if (last < 0) gb *= 0.5;
        last = -1;
      } else {
        b = m, gb = gm;
        if (last > 0) ga *= 0.5;
        last = 1;
      }
    }
  }

  /// A bound's distance to a positive target as the searches interpolate it: sqrt(max(b, 0)) - sqrt(target).
  /// The load grows like (c - c0)^2 (Hertz: each asperity's q like c_i^(3/2), over an arc like c^(1/2)), so
  /// this is nearly linear in c and false position lands in one or two steps; the sign is the bound's.
  double gap(double bound) const { return std::sqrt(std::max(to_R(bound), 0.0)) - std::sqrt(target_); }

  /// v_lo: P < target on [c^r, v_lo] (only possible for a target > 0, as P = 0 below c^r). False when
  /// P <= UB(c_max) < target everywhere: nothing can meet the target.
  bool find_v_lo(double& v_lo) {
    const double cr = cyl_.cr_, c_max = cyl_.c_max_;
    v_lo = cr;
    if (!(target_ > 0.0)) return true;
    const auto g = [this](double c) { return gap(tail(c).ub); };
    double ga = g(cr);
    if (!(ga < 0.0)) return true;
    // Out from c^r: each step extrapolates the two last values (at least doubling, at most 16 times the
    // last step), a quarter beyond the predicted crossing so as to bracket it.
    double a = cr, b = snap(std::min(cr + first_step(), c_max), cr, c_max), gb = g(b);
    while (gb < 0.0) {
      if (b == c_max) return false;
      const double w = b - a, slope = (gb - ga) / w;
      const double step = slope > 0.0 ? 1.25 * (-gb / slope) : 16.0 * w;
      a = b, ga = gb;
      b = snap(std::min(b + std::min(std::max(step, w), 16.0 * w), c_max), a, c_max);
      gb = g(b);
    }
    shrink(a, ga, b, gb, g, [](double x) { return x < 0.0; });
    v_lo = a;
    return true;
  }

  /// c_hi: P > target on [c_hi, c_max].
  double find_c_hi(double v_lo) {
    // LB - target, or (for a positive target) the same gap as find_v_lo's: either way > 0 past c_hi.
    const auto g = [this](double c) { return value_of_lb(tail(c).lb); };
    if (lb_below_ < v_lo && lb_above_ > v_lo) tail(v_lo);
    if (lb_above_ <= v_lo) return v_lo;
    double a = std::max(v_lo, lb_below_), b = lb_above_;
    double ga = a == lb_below_ ? g_below_ : g(a), gb = g_above_;
    if (!std::isfinite(b)) {  // expand upwards from a
      double h = std::max(first_step(), a - cyl_.cr_);
      for (;;) {
        const double c = snap(std::min(a + h, cyl_.c_max_), a, cyl_.c_max_);
        gb = g(c);
        if (gb > 0.0) {
          b = c;
          break;
        }
        if (c == cyl_.c_max_) return cyl_.c_max_;
        a = c, ga = gb;
        h *= 2.0;
      }
    }
    shrink(a, ga, b, gb, g, [](double x) { return !(x > 0.0); });
    return b;
  }

  /// What the c_hi search interpolates: gap(LB) for a positive target, LB - target otherwise.
  double value_of_lb(double lb) const { return target_ > 0.0 ? gap(lb) : to_R(lb) - target_; }

  // --- breakpoints -----------------------------------------------------------------------------------

  double next_after(double c) {  // the first breakpoint > c (inf if none in the table)
    const auto& y = cyl_;
    const auto [nr, nl] = counts(c);
    return std::min(nr + 1 <= y.right_.i_max ? y.breakpoint(nr + 1, true) : inf,
                    nl + 1 <= y.left_.i_max ? y.breakpoint(nl + 1, false) : inf);
  }
  double last_at_or_below(double c) {  // the last breakpoint <= c (c^r if none)
    const auto& y = cyl_;
    const auto [nr, nl] = counts(c);
    double b = y.cr_;
    if (nr >= 0) b = std::max(b, y.breakpoint(nr, true));  // at phase 0 the centre's is c^r itself
    if (nl >= 1) b = std::max(b, y.breakpoint(nl, false));
    return b;
  }
  void counts_before(double e, long long& nr, long long& nl) {  // the piece ending at e
    const auto& y = cyl_;
    std::tie(nr, nl) = counts(e);
    while (nr >= 0 && y.breakpoint(nr, true) == e) --nr;
    while (nl >= 1 && y.breakpoint(nl, false) == e) --nl;
  }

  // --- sums --------------------------------------------------------------------------------------------

  /// A buffer for a sample's forces: a spent one if there is one (a solve allocates a handful, not one per
  /// sample).
  std::vector<double> buffer() {
    if (spare_.empty()) return {};
    std::vector<double> b = std::move(spare_.back());
    spare_.pop_back();
    return b;
  }
  void recycle(Sample& s) { spare_.push_back(std::move(s.q)); }

  void sample(double c, long long nr, long long nl, Sample& out) {
    out.c = c;
    if (out.q.capacity() == 0) out.q = buffer();
    out.q.resize(static_cast<std::size_t>(nr + 1 + nl));
    calls_ += cyl_.qa_array(c, nr, nl, out.q.data(), nullptr);
    double sum = 0;
    for (double q : out.q) sum += q;  // for_each_interacting's order, as load_over_EstarR2 sums
    out.sum = sum;
  }

  /// The sum just above breakpoint m, from the one just below (nr, nl) plus the asperities entering at m.
  void extend(const Sample& below, long long nr, long long nl, long long nr2, long long nl2, Sample& w) {
    w.c = below.c;
    if (w.q.capacity() == 0) w.q = buffer();
    w.q.resize(static_cast<std::size_t>(nr2 + 1 + nl2));
    std::size_t k = 0, j = 0;
    cyl_.for_each_interacting(nr2, nl2, [&](long long i, bool on_approach) {
      const bool old = i <= (on_approach ? nr : nl);
      w.q[j++] = old ? below.q[k++] : cyl_.state_at(below.c, i, on_approach).q_over_Estar_rho2;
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
      const double si = y.side(on_approach).s[i];
      const double ay = n.e.c - si, qy = n.e.q[ke++];
      if (i <= (on_approach ? n.nra : n.nla)) {
        const double qx = n.a.q[ka++];
        lo += unimodal_min(n.a.c - si, ay, qx, qy);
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
  /// Over [v_lo, c_hi): both are probed breakpoints (c^r, c_max at the ends of the domain), so their samples
  /// are the first node's; nothing at or above c_hi meets the target (LB), but the jump at c_hi may.
  void branch_and_bound(double v_lo, double c_hi) {
    Node root;
    const Probe& lo = probe(v_lo);
    root.nra = lo.nr, root.nla = lo.nl;
    root.a = lo.s;
    if (v_lo == cyl_.cr_) jump(cyl_.cr_, 0.0, to_R(root.a.sum));  // the jump at c^r from P = 0
    if (!(c_hi > v_lo)) return;
    const Probe& hi = probe(c_hi);
    counts_before(c_hi, root.nre, root.nle);
    below(hi, root.nre, root.nle, root.e);
    jump(c_hi, to_R(root.e.sum), to_R(hi.s.sum));
    std::vector<Node> stack;
    stack.reserve(16);
    stack.push_back(std::move(root));
    while (!stack.empty()) {
      Node n = std::move(stack.back());
      stack.pop_back();
      if (n.nre == n.nra && n.nle == n.nla) {  // one piece: P is continuous and convex on it
        if (n.e.c > n.a.c) solve_piece(n.a, n.e, n.nra, n.nla);
        recycle(n.a), recycle(n.e);
        continue;
      }
      double lo, hi;
      bounds(n, lo, hi);
      if (to_R(lo) > target_ || to_R(hi) < target_) {
        recycle(n.a), recycle(n.e);
        continue;
      }
      split(std::move(n), stack);
    }
  }

  /// The sample just below the probed breakpoint p.s.c (the piece (nr, nl) ending there): p's, less the
  /// asperities that enter at it (the same values: each asperity's state depends on c alone).
  void below(const Probe& p, long long nr, long long nl, Sample& out) {
    out.c = p.s.c;
    if (out.q.capacity() == 0) out.q = buffer();
    out.q.assign(p.s.q.begin(), p.s.q.begin() + (nr + 1));
    out.q.insert(out.q.end(), p.s.q.begin() + (p.nr + 1), p.s.q.begin() + (p.nr + 1 + nl));
    out.sum = 0;
    for (double q : out.q) out.sum += q;  // for_each_interacting's order, as load_over_EstarR2 sums
  }

  /// The probed breakpoint in (a, e) nearest the middle (the window searches leave several there), or null.
  const Probe* probe_inside(double a, double e) const {
    const Probe* best = nullptr;
    const double mid = 0.5 * (a + e);
    for (std::size_t k = 0; k < n_probes_; ++k) {
      const Probe& p = probes_[k];
      if (p.s.c > a && p.s.c < e && (p.nr > -1 || p.nl > 0) &&
          (!best || std::fabs(p.s.c - mid) < std::fabs(best->s.c - mid)))
        best = &p;
    }
    return best;
  }

  /// Splits a node at a breakpoint near the middle of (a, e), checking the jump there for a gap: at a probed
  /// one if there is one inside (its sample gives both sides without a model call).
  void split(Node n, std::vector<Node>& stack) {
    const Probe* p = probe_inside(n.a.c, n.e.c);
    const double mid = 0.5 * (n.a.c + n.e.c);
    double m = p ? p->s.c : next_after(mid);
    if (!(m < n.e.c)) m = last_at_or_below(mid);
    if (!(m > n.a.c && m < n.e.c))
      fail(ErrorKind::internal,
           "solve_load: no breakpoint inside [" + format_double(n.a.c) + ", " + format_double(n.e.c) + ")");
    long long nrm, nlm;
    counts_before(m, nrm, nlm);
    const auto [nrm2, nlm2] = counts(m);
    Node left, right;
    if (p) {
      below(*p, nrm, nlm, left.e);
      right.a.c = m;
      if (right.a.q.capacity() == 0) right.a.q = buffer();
      right.a.q = p->s.q;
      right.a.sum = p->s.sum;
    } else {
      sample(m, nrm, nlm, left.e);
      extend(left.e, nrm, nlm, nrm2, nlm2, right.a);
    }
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
    cyl_.for_each_interacting(nr, nl, [&](long long i, bool on_approach) {
      const double si = cyl_.side(on_approach).s[i];
      lo += unimodal_min(x.c - si, y.c - si, x.q[k], y.q[k]);
      ++k;
    });
    return lo;
  }

  /// The root of g (P - target on one piece) in [a, b], g(a) = ga and g(b) = gb of opposite signs. With a
  /// model that has slopes (the table), Newton steps on the sum of the tabulated slopes from the secant point,
  /// each kept inside the bracket that the values shrink, until a step is within tol (P is smooth on a
  /// piece: 2-3 sums from a piece's ends); TOMS 748 on what is left of the bracket otherwise, or if a step
  /// leaves it or a slope is not finite (the exact model, states solved exactly).
  template <class G>
  double piece_root(const G& g, double a, double b, double ga, double gb, long long nr, long long nl,
                    RelAbsTolerance tol) {
    if (ga == 0.0) return a;
    if (gb == 0.0) return b;
    double x = a - ga * (b - a) / (gb - ga);  // secant
    for (int step = 0; step < 8 && x > a && x < b; ++step) {
      double q = 0, dq = 0;
      if (!cyl_.sum_q_slope(x, nr, nl, q, dq, &calls_)) break;
      const double gx = to_R(q) - target_;
      if (gx == 0.0) return x;
      ((gx < 0.0) == (ga < 0.0) ? a : b) = x;
      ((gx < 0.0) == (ga < 0.0) ? ga : gb) = gx;
      const double next = x - gx / (dq * cyl_.rho_);  // dP/dc = rho^2 sum dq/dx / rho (x = c_i/rho)
      if (!(next >= a && next <= b)) break;
      if (tol(x, next)) return next;
      x = next;
    }
    return bracketed_root(g, a, b, ga, gb, tol, RootPick::smaller_residual);
  }

  /// Every root in the piece [u, v) (fixed asperities nr, nl; P convex on it: see the top).
  void solve_piece(const Sample& u, const Sample& v, long long nr, long long nl) {
    const double eps = std::numeric_limits<double>::epsilon();
    const double abs_tol = 1e-16 * cyl_.rho_;
    const double v_in = std::nextafter(v.c, -inf);  // v belongs to the next piece
    const auto g = [&](double c) { return to_R(cyl_.sum_q(c, nr, nl, &calls_)) - target_; };
    // Intervals by the indices of their end samples: u (0), v (1) and the midpoints (2, ...).
    std::vector<Sample> mids;  // allocates only when a piece needs bisecting
    const auto at = [&](std::size_t k) -> const Sample& { return k == 0 ? u : (k == 1 ? v : mids[k - 2]); };
    std::vector<std::pair<std::size_t, std::size_t>>& stack = piece_stack_;
    stack.assign(1, {0, 1});
    while (!stack.empty()) {
      const auto [ix, iy] = stack.back();
      stack.pop_back();
      const Sample& x = at(ix);
      const Sample& y = at(iy);
      const double gx = to_R(x.sum) - target_, gy = to_R(y.sum) - target_;
      if ((gx < 0.0) != (gy < 0.0)) {  // convex: exactly one crossing in between
        const double r = piece_root(g, x.c, y.c, gx, gy, nr, nl, RelAbsTolerance{2e-15, abs_tol});
        res_.c_over_R.push_back(std::min(std::max(r, u.c), v_in));
        continue;
      }
      if (gx < 0.0) continue;  // convex and below the target at both ends: below it throughout
      if (to_R(lower(x, y, nr, nl)) > target_) continue;
      if (y.c - x.c <= 4.0 * eps * std::max(std::fabs(x.c), std::fabs(y.c)) + abs_tol) continue;  // a tangency
      Sample m;
      sample(0.5 * (x.c + y.c), nr, nl, m);
      if (to_R(m.sum) - target_ == 0.0) res_.c_over_R.push_back(m.c);
      mids.push_back(std::move(m));  // x and y may move: they are not used below
      const std::size_t im = mids.size() + 1;
      stack.emplace_back(im, iy);
      stack.emplace_back(ix, im);
    }
  }

  struct Counted {
    double c = std::numeric_limits<double>::quiet_NaN();
    long long nr = 0, nl = 0;
  };
  static constexpr int kCounted = 8;
  static constexpr std::size_t kProbes = 6;

  const BasicCylinder<Model>& cyl_;
  const double target_;
  Counted counted_[kCounted];
  std::vector<std::vector<double>> spare_;                        // spent sample buffers
  std::vector<std::pair<std::size_t, std::size_t>> piece_stack_;  // solve_piece's intervals
  std::array<Probe, kProbes> probes_;                             // the last probes
  std::size_t next_probe_ = 0, n_probes_ = 0;
  unsigned next_counted_ = 0;
  long long calls_ = 0;               // model calls so far (LoadSolutions::asperity_evaluations)
  double lb_below_ = -inf;            // the largest c seen with LB(c) <= target
  double lb_above_ = inf;             // the smallest c seen with LB(c) > target
  double g_below_ = 0, g_above_ = 0;  // value_of_lb there
  LoadSolutions res_;
};

}  // namespace adhroll::detail
