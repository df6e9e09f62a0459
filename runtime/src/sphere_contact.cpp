// The rough sphere's reduced contact state for DEM (adhroll/sphere.hpp, SphereContactHistory; docs/model.md §13).
//
// In rho units throughout (levels and penetrations over rho, lengths in the contact plane over sqrt(R rho), so
// that the ring of radius r holds the asperities at u = c - r^2/2). The memory is the union of the discs
// d >= c^r of the past, carried back by rolling: at the distance sigma behind the centre a disc of radius
// sqrt(2 a(sigma)), a(sigma) = a_r + (K - a_r) sigma/X on [0, X] (a_r = c - c^r, the present disc) and K on
// [X, L]. Each disc meets a ring r in an arc about the back (phi measured from -x) with
// cos(alpha) = (r^2 + sigma^2 - 2 a(sigma))/(2 r sigma); the union's arc is the widest, at the sigma that
// minimises that cosine, in closed form on each part. The attached set is the disc d >= c^r and, on each ring
// of the band c^l <= d < c^r, that arc.
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/sphere_impl.hpp"
#include "adhroll/sphere.hpp"

namespace adhroll {

namespace {

using boost::math::double_constants::half_pi;
using boost::math::double_constants::pi;
using detail::SphereCurves;

/// A state in rho units (see the top), with the present disc's level a_r = c - c^r.
struct Hat {
  double K = 0, X = 0, L = 0, c = 0, ar = 0;
};

/// The memory's length is kept below this (rho units): far beyond any disc that can still meet the band, it
/// only bounds the number.
constexpr double kMaxMemoryLength = 1e6;

/// The smallest cosine of the memory's arcs on the ring r^2 = r2 (-inf: the whole ring; >= 1: none).
double memory_cos(const Hat& h, double r2) {
  const double inf = std::numeric_limits<double>::infinity(), r = std::sqrt(r2);
  double g = inf;
  if (h.K > 0.0) {  // level K on [X, L]: the cosine is least at sigma = sqrt(r^2 - 2K), kept in [X, L]
    const double k2 = 2.0 * h.K;
    const double sig = r2 > k2 ? std::min(std::max(std::sqrt(r2 - k2), h.X), h.L) : h.X;
    g = sig > 0.0 ? (r2 + sig * sig - k2) / (2.0 * r * sig) : (r2 <= k2 ? -inf : inf);
  }
  if (h.X > 0.0) {  // the cone on (0, X]: cos = ((r^2 - 2 a_r)/sigma + sigma - beta)/(2r), least at sqrt(r^2 - 2 a_r)
    const double q = r2 - 2.0 * h.ar, beta = 2.0 * (h.K - h.ar) / h.X;
    const double sig = q > 0.0 ? std::min(std::sqrt(q), h.X) : h.X;
    g = std::min(g, (q / sig + sig - beta) / (2.0 * r));
  }
  return g;
}

/// The attached half-angle on the ring r^2 = r2 at u = c - r2/2.
double arc(const Hat& h, double u, double c_r, double r2) {
  if (u >= c_r) return pi;  // the disc d >= c^r
  const double g = memory_cos(h, r2);
  return g <= -1.0 ? pi : (g >= 1.0 ? 0.0 : std::acos(g));
}

/// sum over the rings u in [lo, hi] (r^2 = 2 (c - u)) of g(u, r2, theta, du), split where the arc changes form
/// (the memory's clamps and edges), each piece in chi with u = a + (b - a) sin^2 chi, which makes the square
/// roots at both ends (the fold's and the arc's) smooth.
template <class G>
void rings(const Hat& h, double c_r, double lo, double hi, const G& g) {
  if (!(hi > lo)) return;
  double cut[9] = {lo, hi};
  int n = 2;
  const auto add = [&](double r2) {
    const double u = h.c - 0.5 * r2;
    if (u > lo && u < hi) cut[n++] = u;
  };
  if (h.K > 0.0) {
    const double rk = std::sqrt(2.0 * h.K);
    add(2.0 * h.K + h.X * h.X);
    add(2.0 * h.K + h.L * h.L);
    if (rk > h.X) add((rk - h.X) * (rk - h.X));
    add((rk + h.L) * (rk + h.L));
  }
  if (h.X > 0.0) add(2.0 * h.ar + h.X * h.X);
  // At most 7 cuts: sorted by insertion (std::sort's long-range path makes GCC 12 warn, under ASan, about
  // indices past a 9-element array that it never reaches).
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && cut[j - 1] > cut[j]; --j) std::swap(cut[j - 1], cut[j]);
  using Rule = boost::math::quadrature::gauss<double, 10>;
  const auto& xs = Rule::abscissa();
  const auto& ws = Rule::weights();
  for (int p = 0; p + 1 < n; ++p) {
    const double a = cut[p], b = cut[p + 1];
    if (!(b > a)) continue;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      for (double sign : {1.0, -1.0}) {
        const double chi = 0.25 * pi * (1.0 + sign * xs[i]), sn = std::sin(chi);
        const double u = a + (b - a) * sn * sn, w = 0.25 * pi * ws[i] * (b - a) * std::sin(2.0 * chi);
        const double r2 = 2.0 * (h.c - u);
        g(u, r2, arc(h, u, c_r, r2), w);
      }
    }
  }
}

/// The load and the moment of a state at its penetration h.c, rho units without the geometry's factors.
void contact_sums(const SphereCurves& cv, const Hat& h, double& P, double& M) {
  P = M = 0;
  const double x = h.c;
  if (x >= cv.c_r) P = 2.0 * pi * (cv.branch(x).G - cv.G_r);  // the disc d >= c^r, both halves
  const double lo = cv.c_l, hi = std::min(x, cv.c_r);
  if (!(hi > lo) || !(h.K > 0.0 || h.ar > 0.0)) return;
  const bool flat = h.X == 0.0 || h.K == h.ar;
  if (flat && h.L == 0.0) {  // a disc at the centre: its full rings u >= c - K
    const double u0 = std::max(lo, x - h.K);
    if (hi > u0) P += 2.0 * pi * (cv.branch(hi).G - (u0 > lo ? cv.branch(u0).G : 0.0));
    return;
  }
  if (flat && h.K == h.ar && h.L * h.L >= 2.0 * cv.W) {  // the steady crescent (docs/model.md §12)
    const double s = std::sqrt(h.ar);
    double cr[4];
    cv.crescent_at(s, cr);
    P += 2.0 * cr[0];
    M = 2.0 * boost::math::double_constants::root_two * s * cv.dw;
    return;
  }
  rings(h, cv.c_r, lo, hi, [&](double u, double r2, double theta, double w) {
    const double f = cv.branch(u).f;
    P += w * 2.0 * theta * f;                            // the arc 2 theta of the ring
    M -= w * 2.0 * f * std::sqrt(r2) * std::sin(theta);  // int of x = -r cos phi over the arc
  });
}

/// The asperities that jump out in a step from the state h (at h.c) to n (at n.c < h.c, a pull of D) after
/// rolling ds: on the old rings u in [c^l, c^l + D] those that the pull leaves outside the jump-out circle, and
/// on the ring r_l there the change rolling makes, whose motion moves an asperity at phi by r_l ds cos(phi)
/// outwards: of int_{-theta}^{theta} max(0, D + r_l ds cos phi) dphi it adds all but the pull's 2 theta D. Rho
/// units of area.
double jump_outs(const SphereCurves& cv, const Hat& h, const Hat& n, double ds) {
  double lost = 0;
  const double D = std::max(h.c - n.c, 0.0);
  if (D > 0.0) {
    const double hi = std::min(h.c, cv.c_l + D);
    rings(h, cv.c_r, cv.c_l, hi, [&](double, double, double theta, double w) { lost += w * 2.0 * theta; });
  }
  if (ds > 0.0 && n.c >= cv.c_l) {
    const double rl2 = 2.0 * (n.c - cv.c_l), v = std::sqrt(rl2) * ds;  // outward motion at phi = 0
    const double theta = arc(h, std::min(cv.c_l + D, cv.c_r), cv.c_r, rl2);
    const double phi = std::min(theta, D >= v ? pi : std::acos(-D / v));  // where D + v cos(phi) > 0
    lost += 2.0 * (D * phi + v * std::sin(phi)) - 2.0 * theta * D;
  }
  return std::max(lost, 0.0);
}

/// The memory after a step to c (rho units) with the rolled distance ds (docs/model.md §13).
Hat advance(const SphereCurves& cv, const Hat& old, double x, double ds) {
  Hat s = old;
  s.c = x;
  s.ar = x - cv.c_r;
  const double a_prev = old.ar, al = x - cv.c_l;
  if (al < 0.0) return Hat{0.0, 0.0, 0.0, x, s.ar};  // below the jump-out penetration nothing stays attached
  if (ds > 0.0) {
    // The anchor disc can meet the jump-out circle only while it lies within `reach` of the centre.
    const double reach = std::sqrt(2.0 * std::max(s.K, 0.0)) + std::sqrt(2.0 * al);
    const bool level = s.ar == a_prev, reverses = (a_prev - s.K) * (s.ar - a_prev) < 0.0 && a_prev > 0.0;
    if (s.X == 0.0) {  // the disc at the centre, and the last step's disc, move back as the anchor
      s.K = std::max(s.K, a_prev);
      s.X = ds;
    } else if (s.K == a_prev || reverses || (level && s.X > reach)) {
      s.K = a_prev;  // no trend, a reversal, or a level front and an anchor out of reach: a new anchor
      s.X = ds;
    } else {
      s.X += ds;          // the trend goes on: the anchor recedes
      if (s.X > reach) {  // keep the cone's slope near the centre and drop its far end
        s.K = s.ar + (s.K - s.ar) * reach / s.X;
        s.X = reach;
      }
    }
    s.L = std::max(s.L + ds, s.X);
  } else {
    if (s.X > 0.0 && a_prev > 0.0) {  // at rest: the last step's disc stays at the centre
      s.K = a_prev;
      s.X = 0.0;
    }
    if (s.X == 0.0) {
      s.K = std::max(s.K, s.ar);  // the disc d >= c^r is attached
    } else if (s.ar > 0.0) {
      s.K = s.ar;
      s.X = 0.0;
    }
  }
  if (s.X == 0.0) s.K = std::min(s.K, al);  // outside the jump-out circle everything has jumped out
  if (!(s.K > 0.0)) s.K = 0.0;
  if (s.K == 0.0 && !(s.ar > 0.0)) s.X = s.L = 0.0;
  s.L = std::min(s.L, kMaxMemoryLength);
  return s;
}

void check_history(const SphereContactHistory& h) {
  const std::pair<const char*, double> fields[] = {{"memory_over_R", h.memory_over_R},
                                                   {"memory_offset_over_R", h.memory_offset_over_R},
                                                   {"band_length_over_R", h.band_length_over_R}};
  for (const auto& [name, v] : fields)
    if (!(std::isfinite(v) && v >= 0.0))
      detail::fail(ErrorKind::bad_argument,
                   std::string("sphere contact history: ") + name + " = " + detail::format_double(v) +
                       " is invalid: it must be finite and >= 0 (all zero means never touched)");
  if (!std::isfinite(h.c_over_R))
    detail::fail(ErrorKind::bad_argument, "sphere contact history: c_over_R = " + detail::format_double(h.c_over_R) +
                                              " is invalid: it must be finite");
}

}  // namespace

SphereContactStep RoughSphere::step(SphereContactHistory& h, double c, double rolled) const {
  check_c(c);
  if (!(std::isfinite(rolled) && rolled >= 0.0))
    detail::fail(ErrorKind::bad_argument, "rolled distance/R = " + detail::format_double(rolled) +
                                              " is invalid: it must be finite and >= 0 (the magnitude of the step)");
  check_history(h);
  const SphereCurves& cv = *curves_;
  const double x = c / k_, ds = rolled / sqrt_k_;
  const bool touched = h.memory_over_R > 0.0 || h.memory_offset_over_R > 0.0 || h.band_length_over_R > 0.0;
  Hat old{h.memory_over_R / k_, h.memory_offset_over_R / sqrt_k_, h.band_length_over_R / sqrt_k_, h.c_over_R / k_, 0.0};
  if (!touched) old.c = x;  // never touched: no disc of the past
  old.ar = touched ? old.c - cv.c_r : 0.0;
  const Hat s = advance(cv, old, x, ds);
  const double lost = touched ? jump_outs(cv, old, s, ds) : 0.0;
  h.memory_over_R = s.K * k_;
  h.memory_offset_over_R = s.X * sqrt_k_;
  h.band_length_over_R = s.L * sqrt_k_;
  h.c_over_R = c;
  SphereContactStep r = contact_load(h);
  r.dissipated_over_EstarR3 = lost * scale_N_ * dw_over_EstarR3();  // each jump-out loses dw
  return r;
}

SphereContactStep RoughSphere::contact_load(const SphereContactHistory& h) const {
  check_history(h);
  check_c(h.c_over_R);
  const double x = h.c_over_R / k_;
  const Hat s{h.memory_over_R / k_, h.memory_offset_over_R / sqrt_k_, h.band_length_over_R / sqrt_k_, x,
              x - curves_->c_r};
  double P = 0, M = 0;
  if (s.K > 0.0 || s.X > 0.0 || s.L > 0.0) contact_sums(*curves_, s, P, M);
  SphereContactStep r;
  r.load_over_EstarR2 = scale_P_ * P;
  r.moment_over_EstarR3 = scale_M_ * M;
  return r;
}

}  // namespace adhroll
