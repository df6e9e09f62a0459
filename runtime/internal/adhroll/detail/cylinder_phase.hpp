// The average over the lattice phase (docs/model.md §8), as the continuum integral over the contact arc.
// Included by detail/cylinder_impl.hpp.
//
// Averaging a lattice sum over phi in [0, 1) turns it into an integral over t, the position in pitches:
//   avg_phi sum_{i >= 0} F(i + phi) = int_0^inf F(t) dt,   avg_phi sum_{i >= 1} F(i - phi) = int_0^inf F(t) dt.
// With s = 2 sin^2(pi t/N) = (c - c_t)/R and v = sqrt(s), dt = (N/pi) dv / sqrt(2 - v^2), so each side gives
//   I(c) = (N/pi) int_0^{sqrt(c - thr)} F(c - v^2) dv / sqrt(2 - v^2)
// (thr = c^r on the approach side, c^l on the leaving side, which counts only for c >= c^r). The counts are
// the arc lengths t_thr = (N/pi) arcsin sqrt((c - thr)/2), and S_n = l^2 (t_r + t_l). The integrand is smooth
// in v except at the contact onset of a lambda < 0.938 curve (a kink: the integral is split there) and, on the
// leaving side, at the fold v = sqrt(c - c^l), where q ~ q(c^l) - k sqrt(c - c^l): there v = v_l - tau^2.
#pragma once
#include <algorithm>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/detail/cylinder_quadrature.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll::detail {

/// Integrals over the contact arc of one cylinder (rho units for q and a^2, asperities for the counts).
template <class Model>
class ArcIntegrals {
 public:
  explicit ArcIntegrals(const BasicCylinder<Model>& cylinder) : cyl_(cylinder) {}

  /// The phase-averaged sum of q over both sides at c (rho units; 0 below c^r, where nothing interacts).
  /// Adds its quadrature error estimate to err.
  double q_sum(double c, double& err) const {
    return arc_sum(
        c, [](const AsperityState& st) { return st.q_over_Estar_rho2; }, err);
  }
  /// The same for a^2 (rho units).
  double a2_sum(double c, double& err) const {
    return arc_sum(
        c, [](const AsperityState& st) { return st.a_over_rho * st.a_over_rho; }, err);
  }
  long long calls() const noexcept { return calls_; }

  /// E[F(c + sigma Z)] for a function F of c that vanishes below c^r (a phase average), heights cut at
  /// |z| <= 8: over z from max(-8, (c^r - c)/sigma), with z = z0 + tau^2 there, where the approach side's arc
  /// rises like sqrt(c - c^r). f may return double or std::complex<double>.
  template <class F>
  auto smoothed(double c, double sigma, double& err, F f) const {
    constexpr double K = kGaussianCut;
    const double z_r = (cyl_.cr_ - c) / sigma;
    using V = decltype(f(c));
    if (z_r >= K) return V(0);
    const auto g = [&](double z) { return f(c + sigma * z) * normal_pdf(z); };
    return z_r > -K ? integrate_sqrt_at_lower(g, z_r, K, err) : integrate(g, -K, K, err);
  }

  /// t(x) = (N/pi) arcsin sqrt(x/2): the arc, in pitches, over which c - c_t <= x.
  double arc_length(double x) const noexcept {
    if (!(x > 0.0)) return 0.0;
    return static_cast<double>(cyl_.geom_.N) * boost::math::double_constants::one_div_pi *
           std::asin(std::sqrt(std::min(0.5 * x, 1.0)));
  }

  /// Bounds of the averaged load over c in [a, b] (c^r <= a < b), rho units, with the quadrature error
  /// estimate added: each asperity at t is bounded on [a, b] as in the single-level inverse (old ones by their
  /// two end values and the pull-off if they may pass it; ones entering inside by 0, their threshold state and
  /// their value at b).
  void bounds(double a, double b, double& lo, double& hi) const {
    lo = hi = 0;
    double err_lo = 0, err_hi = 0;
    const auto& y = cyl_;
    for (bool approach : {true, false}) {
      const double thr = threshold(approach), q_thr = threshold_force(approach);
      const double va = std::sqrt(std::max(0.0, a - thr)), vb = std::sqrt(std::max(0.0, b - thr));
      const auto w = [](double v) { return 1.0 / std::sqrt(2.0 - v * v); };
      // Asperities interacting over all of [a, b]: v in [0, va].
      const auto old_lo = [&](double v) {
        const double x = a - v * v, z = b - v * v;
        return w(v) * unimodal_min(x, z, force(approach, x), force(approach, z));
      };
      const auto old_hi = [&](double v) {
        return w(v) * std::max(force(approach, a - v * v), force(approach, b - v * v));
      };
      // Asperities entering inside: v in (va, vb].
      const auto new_lo = [&](double v) {
        const double z = b - v * v;
        return w(v) * std::min(0.0, unimodal_min(thr, z, q_thr, force(approach, z)));
      };
      const auto new_hi = [&](double v) { return w(v) * std::max(0.0, std::max(q_thr, force(approach, b - v * v))); };
      const bool fold = !approach;  // on the leaving side the force has a sqrt at the threshold (the fold)
      lo += pieces(old_lo, 0.0, va, fold, err_lo) + pieces(new_lo, va, vb, fold, err_lo);
      hi += pieces(old_hi, 0.0, va, fold, err_hi) + pieces(new_hi, va, vb, fold, err_hi);
    }
    const double scale = static_cast<double>(y.geom_.N) * boost::math::double_constants::one_div_pi;
    lo = lo * scale - err_lo * scale;
    hi = hi * scale + err_hi * scale;
  }

  /// UB(v): for every c <= v the averaged load is at most this (rho units); nondecreasing in v.
  double upper_monotone(double v) const {
    double ub = 0, err = 0;
    for (bool approach : {true, false}) {
      const double thr = threshold(approach), q_thr = std::max(0.0, threshold_force(approach));
      const double vt = std::sqrt(std::max(0.0, v - thr));
      const auto g = [&](double s) { return std::max(q_thr, force(approach, v - s * s)) / std::sqrt(2.0 - s * s); };
      ub += pieces(g, 0.0, vt, !approach, err);
    }
    const double scale = static_cast<double>(cyl_.geom_.N) * boost::math::double_constants::one_div_pi;
    return (ub + err) * scale;
  }

  /// LB(c): for every c' >= c the averaged load is at least this (rho units); nondecreasing in c. The
  /// asperities at c_t >= c0 (where f >= 0 and rises) add, and those that can sit in [thr, c0) at any c' >= c
  /// cover an arc of at most t(max(0, c - c0) + c0 - thr) - t(max(0, c - c0)) (t(x) is concave).
  double lower_monotone(double c) const {
    const auto& y = cyl_;
    double pos = 0, err = 0, band = 0;
    for (bool approach : {true, false}) {
      const double thr = threshold(approach);
      if (!std::isfinite(y.cz_)) {
        band += arc_length(y.c_max_ - thr);
        continue;
      }
      const double hr = std::max(thr, y.cz_);
      const double vh = std::sqrt(std::max(0.0, c - hr));
      const auto g = [&](double s) { return force(approach, c - s * s) / std::sqrt(2.0 - s * s); };
      pos +=
          pieces(g, 0.0, vh, false, err) * static_cast<double>(y.geom_.N) * boost::math::double_constants::one_div_pi;
      if (y.cz_ > thr) {
        const double x0 = std::max(0.0, c - y.cz_);
        band += arc_length(x0 + (y.cz_ - thr)) - arc_length(x0);
      }
    }
    return pos - err * static_cast<double>(y.geom_.N) * boost::math::double_constants::one_div_pi + y.q_po_lb_ * band;
  }

 private:
  double threshold(bool approach) const noexcept { return approach ? cyl_.cr_ : cyl_.cl_; }
  double threshold_force(bool approach) const noexcept {
    return (approach ? cyl_.landing_ : cyl_.fold_).q_over_Estar_rho2;
  }
  /// q (rho units) of an asperity at c_t/R = u on its side's branch.
  double force(bool approach, double u) const {
    ++calls_;
    return (approach ? cyl_.right_state(u) : cyl_.left_state(u)).q_over_Estar_rho2;
  }
  /// f's minimum over c_t in [x, z] from its values there (as LoadInverse::unimodal_min).
  double unimodal_min(double x, double z, double qx, double qz) const noexcept {
    const auto& y = cyl_;
    return z <= y.po_lo_ ? qz : (x >= y.po_hi_ ? qx : std::min(y.q_po_lb_, std::min(qx, qz)));
  }

  /// int_{v0}^{v1} g(v) dv, with v = v1 - tau^2 when the integrand has a fold at v1 (kinks inside, where an
  /// asperity passes its contact onset or a bound switches ends, are left to the adaptive rule).
  template <class G>
  double pieces(G& g, double v0, double v1, bool fold_at_v1, double& err, double tol = kBoundTolerance) const {
    if (!(v1 > v0)) return 0.0;
    return fold_at_v1 ? integrate_sqrt_at_upper(g, v0, v1, err, tol) : integrate(g, v0, v1, err, tol);
  }

  /// Both sides of GM2007 (2.13) averaged over the phase: (N/pi) int X(state(c - v^2)) dv / sqrt(2 - v^2) over
  /// v in [0, sqrt(c - c^r)] (approach side) and [0, sqrt(c - c^l)] (leaving side; c >= c^r). The two
  /// integrands agree on [0, v_r], where both are the stable branch above c^r: that part is integrated once
  /// and counted twice. Each part is split at the contact onset v_on = sqrt(c - c_on) when it lies inside,
  /// and the leaving part ends at the fold, v = v_l - tau^2.
  template <class X>
  double arc_sum(double c, X x, double& err) const {
    const auto& y = cyl_;
    if (c < y.cr_) return 0.0;
    const double vr = std::sqrt(c - y.cr_), vl = std::sqrt(c - y.cl_);
    const auto g = [&](double v) {
      const double u = c - v * v;
      ++calls_;
      return x(u >= y.cr_ ? y.right_state(u) : y.left_state(u)) / std::sqrt(2.0 - v * v);
    };
    const auto v_on = [&](double lo, double hi) {  // the onset's v if c_on lies in (lo, hi) (u), else 0
      return y.c_on_ > lo && y.c_on_ < hi ? std::sqrt(c - y.c_on_) : -1.0;
    };
    double err_common = 0;
    const double k1 = v_on(y.cr_, c);
    const double common = k1 > 0.0 ? integrate(g, 0.0, k1, err_common) + integrate(g, k1, vr, err_common)
                                   : integrate(g, 0.0, vr, err_common);
    const double k2 = v_on(y.cl_, y.cr_);
    const double extra = k2 > 0.0 ? integrate(g, vr, k2, err) + integrate_sqrt_at_upper(g, k2, vl, err)
                                  : integrate_sqrt_at_upper(g, vr, vl, err);
    err += 2.0 * err_common;
    return (2.0 * common + extra) * static_cast<double>(y.geom_.N) * boost::math::double_constants::one_div_pi;
  }

  const BasicCylinder<Model>& cyl_;
  mutable long long calls_ = 0;  // model calls (a cost diagnostic); an ArcIntegrals is used by one thread
};

/// Every c with phase-averaged P(c) = target (docs/model.md §8). The average is continuous above c^r and jumps
/// at c^r from 0 (the leaving side hangs on there). A scan window from monotone bounds (as in LoadInverse),
/// then branch and bound: an interval is dropped once the per-asperity bounds of the averaged load exclude
/// the target, else split in two, down to 1e-8 of |c| (roots closer than that are not told apart); a leaf
/// with a sign change holds a root (TOMS 748).
template <class Model>
class PhaseAverageInverse {
 public:
  PhaseAverageInverse(const BasicCylinder<Model>& cylinder, double target)
      : cyl_(cylinder), arc_(cylinder), target_(target) {
    res_.load_over_EstarR2 = target;
    res_.zero_without_contact = target == 0.0;
  }

  LoadSolutions run() {
    const double cr = cyl_.cr_;
    const double at_cr = g(cr);  // the jump at c^r from P = 0
    if (at_cr == 0.0) res_.c_over_R.push_back(cr);
    if ((target_ > 0.0 && at_cr > 0.0) || (target_ < 0.0 && at_cr < 0.0)) {
      // 0 - target and P(c^r) - target have opposite signs: the jump passes over the target.
      res_.gaps.push_back(LoadGap{cr, 0.0, at_cr + target_});
    }
    double v_lo, c_hi;
    if (window(v_lo, c_hi)) search(v_lo, at_cr_if(v_lo, at_cr), c_hi);
    merge_tangencies();
    std::sort(res_.c_over_R.begin(), res_.c_over_R.end());
    res_.c_over_R.erase(std::unique(res_.c_over_R.begin(), res_.c_over_R.end()), res_.c_over_R.end());
    res_.asperity_evaluations = arc_.calls();
    return std::move(res_);
  }

 private:
  double g(double c) {  // P(c) - target, R units
    double err = 0;
    const double P = arc_.q_sum(c, err) * cyl_.rho2_;
    err_ = std::max(err_, err * cyl_.rho2_);
    return P - target_;
  }
  double at_cr_if(double c, double at_cr) { return c == cyl_.cr_ ? at_cr : g(c); }

  /// [v_lo, c_hi] outside which the averaged load cannot meet the target. False: nothing can.
  bool window(double& v_lo, double& c_hi) {
    const double cr = cyl_.cr_, c_max = cyl_.c_max_, rho2 = cyl_.rho2_;
    const double h0 = std::max(cyl_.pitch_ * cyl_.pitch_, cr - cyl_.cl_);
    v_lo = cr;
    if (target_ > 0.0 && arc_.upper_monotone(cr) * rho2 < target_) {
      double a = cr, b = cr, h = h0;
      for (;;) {
        b = std::min(cr + h, c_max);
        if (arc_.upper_monotone(b) * rho2 >= target_) break;
        if (b == c_max) return false;
        a = b;
        h *= 2.0;
      }
      while (b - a > 1e-3 * (b - cr)) {
        const double m = 0.5 * (a + b);
        (arc_.upper_monotone(m) * rho2 < target_ ? a : b) = m;
      }
      v_lo = a;
    }
    c_hi = c_max;
    double a = v_lo, h = std::max(h0, v_lo - cr);
    for (;;) {
      const double c = std::min(a + h, c_max);
      if (arc_.lower_monotone(c) * rho2 > target_) {
        double lo = a, hi = c;
        while (hi - lo > 1e-3 * (hi - cr)) {
          const double m = 0.5 * (lo + hi);
          (arc_.lower_monotone(m) * rho2 > target_ ? hi : lo) = m;
        }
        c_hi = hi;
        break;
      }
      if (c == c_max) break;
      a = c;
      h *= 2.0;
    }
    return true;
  }

  struct Interval {
    double a, ga, b, gb;
  };

  void search(double a, double ga, double b) {
    if (!(b > a)) return;
    std::vector<Interval> stack{Interval{a, ga, b, g(b)}};
    if (stack.back().gb == 0.0) res_.c_over_R.push_back(b);
    while (!stack.empty()) {
      const Interval n = stack.back();
      stack.pop_back();
      const bool change = (n.ga < 0.0) != (n.gb < 0.0);
      const bool leaf = n.b - n.a <= 1e-8 * (std::fabs(n.a) + std::fabs(n.b)) + 1e-10 * (cyl_.cr_ - cyl_.cl_);
      if (change && leaf) {
        res_.c_over_R.push_back(bracketed_root([this](double c) { return g(c); }, n.a, n.b, n.ga, n.gb,
                                               RelAbsTolerance{2e-15, 1e-16 * cyl_.rho_}, RootPick::smaller_residual));
        continue;
      }
      double lo, hi;
      arc_.bounds(n.a, n.b, lo, hi);
      if (lo * cyl_.rho2_ > target_ || hi * cyl_.rho2_ < target_) continue;
      if (leaf) {  // not excluded, no sign change: a tangency, if the residual is within the integrals' error
        const double r = std::fabs(n.ga) <= std::fabs(n.gb) ? n.a : n.b;
        if (std::min(std::fabs(n.ga), std::fabs(n.gb)) <= 4.0 * err_) tangencies_.push_back(r);
        continue;
      }
      const double m = 0.5 * (n.a + n.b), gm = g(m);
      if (gm == 0.0) res_.c_over_R.push_back(m);
      stack.push_back(Interval{m, gm, n.b, n.gb});
      stack.push_back(Interval{n.a, n.ga, m, gm});
    }
  }

  /// A tangency leaf next to a root found by a sign change is that root's neighbour (|P - target| is small
  /// there too): keep only tangencies farther than a leaf width from every root.
  void merge_tangencies() {
    for (double t : tangencies_) {
      const double w = 2e-8 * std::fabs(t) + 2e-10 * (cyl_.cr_ - cyl_.cl_);
      bool near = false;
      for (double r : res_.c_over_R) near = near || std::fabs(r - t) <= w;
      for (double r : kept_) near = near || std::fabs(r - t) <= w;
      if (!near) kept_.push_back(t);
    }
    res_.c_over_R.insert(res_.c_over_R.end(), kept_.begin(), kept_.end());
  }

  const BasicCylinder<Model>& cyl_;
  ArcIntegrals<Model> arc_;
  const double target_;
  double err_ = 0;                         // the largest quadrature error estimate of P seen, R units
  std::vector<double> tangencies_, kept_;  // leaves that touch the target without crossing it
  LoadSolutions res_;
};

/// The bobbing range (docs/model.md §8): the lowest and the highest root of P(c, phi) = target over the
/// lattice phase phi. A root moves smoothly with phi along a piece on which the same asperities interact,
/// and a piece ends where an asperity enters or leaves at its threshold (P jumps over the target) or where
/// two roots merge; an extreme is either inside a piece or the limit at one of its ends. So: solve at kGrid
/// phases; take the grid's extreme root and its piece, named by its number of interacting asperities (at
/// one phase the counts rise with c, so that number tells its roots' pieces apart, and it does not change
/// when phi wraps from 1 to 0); where the piece does not reach a neighbouring grid phase, bisect for its end
/// down to adjacent doubles in phi (the end's value is then the root at the last phase on the piece); then
/// Brent's method on the piece between those bounds. Every root met on the way counts, so the range
/// reported is attained: a root at the phase reported.
template <class Model>
class PhaseRangeSearch {
 public:
  static constexpr int kGrid = 32;

  PhaseRangeSearch(const BasicCylinder<Model>& cylinder, double target) : cyl_(cylinder) {
    best_.load_over_EstarR2 = target;
  }

  PhaseRange run() {
    std::vector<Roots> grid;
    for (int j = 0; j < kGrid; ++j) grid.push_back(at(static_cast<double>(j) / kGrid));
    if (!best_.reached) return best_;
    // The grid's extremes, before any refinement moves best_ (its phases j/kGrid are exact).
    const int jmin = static_cast<int>(best_.phase_at_min * kGrid);
    const int jmax = static_cast<int>(best_.phase_at_max * kGrid);
    refine(grid, jmin, true);
    refine(grid, jmax, false);
    return best_;
  }

 private:
  /// Every root at one phase, each with the number of asperities interacting there (its piece's name).
  struct Roots {
    std::vector<double> c;
    std::vector<long long> n;
  };

  /// The lattice phase of u (any real): u - floor(u) in [0, 1).
  static double wrap(double u) {
    const double f = u - std::floor(u);
    return f < 1.0 ? f : 0.0;  // u just below an integer rounds up to it
  }

  /// Solves at phase u and keeps every root's counts; every root updates the range.
  Roots at(double u) {
    const double phi = wrap(u);
    const BasicCylinder<Model> cyl = cyl_.with_phase(phi);
    const LoadSolutions s = cyl.solve_load(best_.load_over_EstarR2);
    ++best_.solves;
    Roots r;
    for (double c : s.c_over_R) {
      const Counts k = cyl.counts(c);
      r.c.push_back(c);
      r.n.push_back(k.N_r + k.N_l + (phi == 0.0 ? 1 : 0));  // at phase 0 the centre is in neither count
      if (!best_.reached || c < best_.c_min_over_R) best_.c_min_over_R = c, best_.phase_at_min = phi;
      if (!best_.reached || c > best_.c_max_over_R) best_.c_max_over_R = c, best_.phase_at_max = phi;
      best_.reached = true;
    }
    return r;
  }

  /// The lowest (or highest) root on piece n (n < 0: any); NaN if there is none.
  static double extreme(const Roots& r, bool lowest, long long n) {
    double e = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < r.c.size(); ++k)
      if ((n < 0 || r.n[k] == n) && (std::isnan(e) || (lowest ? r.c[k] < e : r.c[k] > e))) e = r.c[k];
    return e;
  }

  /// The extreme at grid phase j, on its piece: the piece's ends within the two neighbouring grid cells, then
  /// Brent's method between them, to 1.5e-8 in phi: at an inner extreme dc/dphi = 0, so c is then off by about
  /// c'' 1e-16 / 2, far below its rounding.
  void refine(const std::vector<Roots>& grid, int j, bool lowest) {
    const long long n = piece(grid[j], lowest);
    double ends[2];
    for (int side = 0; side < 2; ++side) {
      const int d = side == 0 ? -1 : 1;
      const double u = static_cast<double>(j + d) / kGrid;  // the neighbour, in [-1/kGrid, 1]
      const bool reaches = !std::isnan(extreme(grid[static_cast<std::size_t>((j + d + kGrid) % kGrid)], lowest, n));
      ends[side] = reaches ? u : piece_end(static_cast<double>(j) / kGrid, u, n);
    }
    if (!(ends[0] < ends[1])) return;
    const auto f = [&](double u) {
      const double c = extreme(at(u), lowest, n);
      return std::isnan(c) ? 1e300 : (lowest ? c : -c);  // off the piece: worse than any root
    };
    std::uintmax_t iters = 60;
    boost::math::tools::brent_find_minima(f, ends[0], ends[1], 27, iters);
  }

  /// The piece of the grid phase's extreme root.
  static long long piece(const Roots& r, bool lowest) {
    const double e = extreme(r, lowest, -1);
    for (std::size_t k = 0; k < r.c.size(); ++k)
      if (r.c[k] == e) return r.n[k];
    return -1;
  }

  /// The last phase on piece n, between u_in (on it) and u_out (not): bisection until no double phase lies
  /// between them (at most 64 halvings of a grid cell, below an ulp of every phase >= 2^-16).
  double piece_end(double u_in, double u_out, long long n) {
    for (int k = 0; k < 64; ++k) {
      const double m = 0.5 * (u_in + u_out);
      if (wrap(m) == wrap(u_in) || wrap(m) == wrap(u_out)) break;
      (std::isnan(extreme(at(m), true, n)) ? u_out : u_in) = m;
    }
    return u_in;
  }

  const BasicCylinder<Model>& cyl_;
  PhaseRange best_;
};

}  // namespace adhroll::detail
