// The rough sphere's bound curves (adhroll/sphere.hpp; docs/model.md §12): what a sphere needs of one material,
// in rho units, built once from the asperity model and then evaluated without it.
//
// Every sphere integral reduces (r dr = R du, u = d the penetration of an asperity) to integrals over u of the
// stable branch f(u) = q(u) and a(u)^2, either plain (the disc, approach and withdrawal) or weighted by the
// trailing crescent's arc, arctan(s/sqrt(c^r - u)) with s = sqrt(c - c^r) (rolling). So the curves hold:
//  * the branch: f, a^2 and their running integrals G(u) = int_{c^l}^u f, H(u) = int_{c^l}^u a^2, in
//    Chebyshev panels (degree kDegree) on octaves of y = u - u_s graded towards each piece's start u_s (the
//    fold c^l, and the contact onset when the fold lies on the no-contact branch), where f and a^2 have their
//    square-root-type singularities: in every octave the singular point sits at t = -3 of the panel's
//    t in [-1, 1], so the series converge at the same rate (5.8 per degree) however close to it;
//  * the crescent: Cq(s) = int_{c^l}^{c^r} f(u) arctan(s/sqrt(c^r - u)) du and Ca(s) alike with a^2, in
//    Chebyshev panels on octaves of s from s_min = 2^-20 sqrt(c^r - c^l) (below, C = s C(s_min)/s_min, the
//    first term of its expansion), with their derivatives in s. Their only singularities lie on the imaginary
//    segment s in [0, i sqrt(c^r - c^l)], again at t = -3 or farther in every octave.
// The crescent's nodes are integrals over u, taken in chi with u = c^r - W sin^2 chi (W = c^r - c^l), which makes
// the fold's square root and the weight's sqrt(c^r - u) smooth, on panels graded towards chi = 0 (the weight's
// scale s/sqrt(W)), the fold, and the contact onset if it lies in the band.
//
// build_sphere_curves(model) is a template over the asperity model (the concept of adhroll/cylinder.hpp:
// withdrawal(c) for c >= c_l(), c_r(), c_l(), dw(), landing(), max_c_over_rho); the library instantiates it for
// TableAsperity and ExactAsperity (src/sphere.cpp). Everything after the build is model-independent.
#pragma once
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/roots.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/sphere.hpp"

namespace adhroll::detail {

/// Degree of every Chebyshev panel. With the singular point at t = -3 a panel's series falls like
/// (3 + sqrt 8)^-n: 6e-13 of the panel's scale at n = 16, and the integrals G, H one order better.
constexpr int kSphereDegree = 16;
/// Coefficients per series (the integrals have one more than the degree).
constexpr int kSphereTerms = kSphereDegree + 2;

/// 2^e for integer e in the normal range, exactly.
inline double sphere_pow2(int e) noexcept {
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + e) << 52;
  double v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

/// For r in [2^-K, 2): the octave k >= 0 with r in [2^-(k+1), 2^-k) (0 for r >= 1/2) and t in [-1, 1] there.
inline int sphere_octave(double r, double& t) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &r, sizeof bits);
  int k = 1022 - static_cast<int>((bits >> 52) & 0x7ff);
  if (k < 0) k = 0;
  t = r * sphere_pow2(k + 2) - 3.0;
  return k;
}

/// Four Chebyshev series interleaved (c[4 j + lane] is the coefficient of T_j in series `lane`), summed at t by
/// Clenshaw's recurrence; the lanes run side by side.
inline void sphere_clenshaw4(const double* c, double t, double out[4]) noexcept {
  double b1[4] = {0, 0, 0, 0}, b2[4] = {0, 0, 0, 0};
  const double t2 = 2.0 * t;
  for (int j = kSphereTerms - 1; j >= 1; --j) {
    for (int l = 0; l < 4; ++l) {
      const double b0 = c[4 * j + l] + t2 * b1[l] - b2[l];
      b2[l] = b1[l];
      b1[l] = b0;
    }
  }
  for (int l = 0; l < 4; ++l) out[l] = c[l] + t * b1[l] - b2[l];
}

/// The Chebyshev nodes of the first kind on [-1, 1], kSphereDegree + 1 of them.
inline const std::vector<double>& sphere_nodes() {
  static const std::vector<double> x = [] {
    std::vector<double> v(kSphereDegree + 1);
    for (int j = 0; j <= kSphereDegree; ++j)
      v[static_cast<std::size_t>(j)] =
          std::cos(boost::math::double_constants::pi * (j + 0.5) / static_cast<double>(kSphereDegree + 1));
    return v;
  }();
  return x;
}

/// The interpolating series (plain coefficients, p = sum_j a_j T_j, kSphereTerms of them, the last 0) through
/// values at sphere_nodes().
inline void sphere_fit(const double* values, double* a) {
  const int n = kSphereDegree + 1;
  for (int k = 0; k < kSphereTerms; ++k) a[k] = 0.0;
  for (int k = 0; k < n; ++k) {
    double s = 0;
    for (int j = 0; j < n; ++j)
      s += values[j] * std::cos(boost::math::double_constants::pi * k * (j + 0.5) / static_cast<double>(n));
    a[k] = (k == 0 ? 1.0 : 2.0) * s / static_cast<double>(n);
  }
}

/// The antiderivative in t of a plain series a (kSphereTerms coefficients, the last 0), times `scale`, with the
/// constant that makes it `start` at t = -1: B_k = (a_{k-1} - a_{k+1})/(2k), a_0 counted twice.
inline void sphere_integrate(const double* a, double scale, double start, double* b) {
  for (int k = 1; k < kSphereTerms; ++k) {
    const double prev = k == 1 ? 2.0 * a[0] : a[k - 1];
    const double next = k + 1 < kSphereTerms ? a[k + 1] : 0.0;
    b[k] = scale * (prev - next) / (2.0 * k);
  }
  double at_minus_one = 0;  // T_k(-1) = (-1)^k
  for (int k = 1; k < kSphereTerms; ++k) at_minus_one += (k % 2 ? -b[k] : b[k]);
  b[0] = start - at_minus_one;
}

/// The derivative in t of a plain series a, times `scale` (c'_{k-1} = c'_{k+1} + 2k a_k).
inline void sphere_differentiate(const double* a, double scale, double* d) {
  double next = 0, next2 = 0;  // c'_{k+1}, c'_{k+2}
  for (int k = kSphereTerms - 1; k >= 0; --k) d[k] = 0.0;
  for (int k = kSphereTerms - 1; k >= 1; --k) {
    const double c = next2 + 2.0 * k * a[k];  // c'_{k-1}
    d[k - 1] = c;
    next2 = next;
    next = c;
  }
  d[0] *= 0.5;
  for (int k = 0; k < kSphereTerms; ++k) d[k] *= scale;
}

/// One piece of the stable branch, [u_s, u_s + Y], in octave panels graded towards u_s.
struct SpherePiece {
  double u_s = 0, Y = 0, inv_Y = 0;
  int K = 0;                                   // panels k = 0..K-1 cover y/Y in [2^-(k+1), 2^-k); below 2^-K the tail
  double tail_r = 0;                           // 2^-K
  double f_s = 0, a2_s = 0, G_s = 0, H_s = 0;  // at u_s: the tail is G = G_s + f_s y (f - f_s = O(sqrt y))
  std::vector<double> coef;                    // [K][kSphereTerms][4]: f, a^2, G, H interleaved
};

/// The branch at one penetration, rho units.
struct SphereBranchValues {
  double f = 0, a2 = 0, G = 0, H = 0;
};

/// A load tabulated at increasing x on one side of its minimum, where it is monotone: the bracket of a target
/// for the inverse's Newton steps.
struct SphereLoadTable {
  std::vector<double> x, P;
  /// The index i with the target between P[i] and P[i + 1], or -1 if it lies outside the table.
  int bracket(double target) const noexcept {
    const std::size_t n = P.size();
    if (n < 2) return -1;
    const bool rising = P[n - 1] > P[0];
    const double lo = rising ? P[0] : P[n - 1], hi = rising ? P[n - 1] : P[0];
    if (!(target >= lo && target <= hi)) return -1;
    std::size_t a = 0, b = n - 1;  // P[a], P[b] on either side of the target
    while (b - a > 1) {
      const std::size_t m = (a + b) / 2;
      ((P[m] < target) == rising ? a : b) = m;
    }
    return static_cast<int>(a);
  }
};

/// The bound curves of one material (see the top). Immutable after build_sphere_curves().
struct SphereCurves {
  // The model's scalars, rho units.
  double c_r = 0, c_l = 0, dw = 0, max_c = 0;
  double W = 0, sqrt_W = 0;  // c^r - c^l and its root
  double c_on = 0;           // contact onset on the stable branch (c^l when the fold has contact)
  double f_fold = 0, f_landing = 0;
  double G_r = 0, H_r = 0;  // G(c^r), H(c^r): -G_r is the loss per cycle from the branch itself
  int n_pieces = 1;         // 2 when the fold lies on the no-contact branch (piece 1 starts at c_on)
  SpherePiece piece[2];
  // The crescent.
  double s_min = 0, inv_s_min = 0, s_max = 0;
  int J = 0;                          // panels j = 0..J-1 cover s/s_min in [2^j, 2^(j+1))
  double cq_slope = 0, ca_slope = 0;  // C(s) = slope s below s_min
  /// [J][kSphereTerms][4]: Cq, Ca, dCq/ds and the crescent's area Cn interleaved.
  std::vector<double> crescent;
  // For the inverse (docs/model.md §12): the stable branch's minimum and its zero on the rising part, the
  // rolling load's minimum in s = sqrt(c - c^r), and each load tabulated on both sides of its minimum.
  double c_po = 0, c_zero = 0;
  double s_roll = 0;                          // the rolling load's minimiser, s
  SphereLoadTable roll_falling, roll_rising;  // in s
  SphereLoadTable app_falling, app_rising;    // in c
  // Build diagnostics.
  long long model_calls = 0;

  /// The crescent's area in rho units, in closed form (docs/model.md §12).
  double crescent_area(double s) const noexcept {
    const double A = s * s;
    return 2.0 * ((A + W) * std::atan2(s, sqrt_W) + s * sqrt_W - 0.5 * boost::math::double_constants::pi * A);
  }

  /// The rolling load in rho units at s = sqrt(c/rho - c^r) (docs/model.md §12): 2 pi (G(c) - G_r) + 2 Cq(s);
  /// d its derivative in s.
  double rolling_load(double s, double& d) const noexcept {
    const double x = std::min(c_r + s * s, max_c);
    const SphereBranchValues b = branch(x);
    double cr[4];
    crescent_at(s, cr);
    d = 4.0 * boost::math::double_constants::pi * s * b.f + 2.0 * cr[2];
    return 2.0 * boost::math::double_constants::pi * (b.G - G_r) + 2.0 * cr[0];
  }
  /// The approach load in rho units at c/rho = x >= c^r: 2 pi (G(c) - G_r); d its derivative in c.
  double approach_load(double x, double& d) const noexcept {
    const SphereBranchValues b = branch(x);
    d = 2.0 * boost::math::double_constants::pi * b.f;
    return 2.0 * boost::math::double_constants::pi * (b.G - G_r);
  }

  std::size_t bytes() const noexcept {
    std::size_t n = piece[0].coef.size() + piece[1].coef.size() + crescent.size();
    for (const SphereLoadTable* t : {&roll_falling, &roll_rising, &app_falling, &app_rising}) n += 2 * t->x.size();
    return sizeof(*this) + n * sizeof(double);
  }

  /// f, a^2, G and H at c^l <= u <= max_c.
  SphereBranchValues branch(double u) const noexcept {
    const SpherePiece& p = piece[n_pieces == 2 && u >= c_on ? 1 : 0];
    const double y = std::max(u - p.u_s, 0.0), r = y * p.inv_Y;
    SphereBranchValues v;
    if (r < p.tail_r) {
      v.f = p.f_s, v.a2 = p.a2_s, v.G = p.G_s + p.f_s * y, v.H = p.H_s + p.a2_s * y;
      return v;
    }
    double t;
    const int k = sphere_octave(r, t);
    double out[4];
    sphere_clenshaw4(p.coef.data() + static_cast<std::size_t>(k) * 4 * kSphereTerms, t, out);
    v.f = out[0], v.a2 = out[1], v.G = out[2], v.H = out[3];
    return v;
  }

  /// Cq, Ca, dCq/ds and Cn at s >= 0. Cn(s) = 2 [(s^2 + W) arctan(s/sqrt W) + s sqrt W - (pi/2) s^2], the
  /// crescent's area in rho units (docs/model.md §12), is smooth in s like the others.
  void crescent_at(double s, double out[4]) const noexcept {
    const double r = s * inv_s_min;
    if (r < 1.0) {
      out[0] = cq_slope * s, out[1] = ca_slope * s, out[2] = cq_slope, out[3] = crescent_area(s);
      return;
    }
    std::uint64_t bits;
    std::memcpy(&bits, &r, sizeof bits);
    int j = static_cast<int>((bits >> 52) & 0x7ff) - 1023;  // r in [2^j, 2^(j+1))
    if (j >= J) j = J - 1;
    const double t = r * sphere_pow2(-j) * 2.0 - 3.0;
    // The derivative series were stored per unit s.
    sphere_clenshaw4(crescent.data() + static_cast<std::size_t>(j) * 4 * kSphereTerms, t, out);
  }
};

/// Gauss-Legendre nodes and weights on [a, b] (n = 10), appended.
inline void sphere_gauss(double a, double b, std::vector<double>& x, std::vector<double>& w) {
  using Rule = boost::math::quadrature::gauss<double, 10>;
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  const auto& xs = Rule::abscissa();
  const auto& ws = Rule::weights();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    x.push_back(m + h * xs[i]), w.push_back(h * ws[i]);
    if (xs[i] != 0.0) x.push_back(m - h * xs[i]), w.push_back(h * ws[i]);
  }
}

/// Panels on [a, b] graded geometrically towards both ends (levels halvings each), Gauss-Legendre on each.
inline void sphere_graded(double a, double b, int levels_a, int levels_b, std::vector<double>& x,
                          std::vector<double>& w) {
  const double m = 0.5 * (a + b);
  double lo = a, hi = m;  // towards a: [a + (m-a) 2^-(k+1), a + (m-a) 2^-k]
  for (int k = 0; k < levels_a; ++k) {
    const double e = a + (m - a) * sphere_pow2(-(k + 1));
    sphere_gauss(e, hi, x, w);
    hi = e;
  }
  sphere_gauss(lo, hi, x, w);
  lo = m, hi = b;
  for (int k = 0; k < levels_b; ++k) {
    const double e = b - (b - m) * sphere_pow2(-(k + 1));
    sphere_gauss(lo, e, x, w);
    lo = e;
  }
  sphere_gauss(lo, hi, x, w);
}

/// Builds the curves of one material from its model (see the top).
template <class Model>
class SphereCurveBuilder {
 public:
  explicit SphereCurveBuilder(const Model& model) : m_(model) {}

  std::shared_ptr<const SphereCurves> build() {
    SphereCurves& c = c_;
    c.c_r = m_.c_r();
    c.c_l = m_.c_l();
    c.dw = m_.dw();
    c.max_c = Model::max_c_over_rho;
    c.W = c.c_r - c.c_l;
    c.sqrt_W = std::sqrt(c.W);
    if (!(c.W > 0.0 && c.c_r < c.max_c))
      fail(ErrorKind::bad_argument, "rough sphere: the material's c^r/rho = " + format_double(c.c_r) +
                                        " and c^l/rho = " + format_double(c.c_l) + " leave no hysteresis band below " +
                                        "the largest supported c/rho = " + format_double(c.max_c));
    const AsperityState fold = stable(c.c_l);
    c.f_fold = fold.q_over_Estar_rho2;
    c.f_landing = m_.landing().q_over_Estar_rho2;
    find_onset(fold);
    build_pieces(fold);
    const SphereBranchValues at_r = c.branch(c.c_r);
    c.G_r = at_r.G, c.H_r = at_r.H;
    build_crescent();
    find_minima();
    return std::make_shared<const SphereCurves>(std::move(c_));
  }

 private:
  /// The stable state at u >= c^l (the model's own threshold test may reject c_l() by an ulp).
  AsperityState stable(double u) {
    double x = std::max(u, c_.c_l);
    AsperityState s = m_.withdrawal(x);
    ++c_.model_calls;
    for (int k = 0; k < 16 && s.kind == ContactKind::none; ++k) {
      x = std::nextafter(x, std::numeric_limits<double>::infinity());
      s = m_.withdrawal(x);
      ++c_.model_calls;
    }
    if (s.kind == ContactKind::none)
      fail(ErrorKind::internal, "rough sphere: the model has no stable state at c/rho = " + format_double(u));
    return s;
  }

  /// Contact onset: the lowest c with a > 0, by bisection on the model's own states (f and a^2 have their
  /// onset singularity there, so a piece starts at it).
  void find_onset(const AsperityState& fold) {
    SphereCurves& c = c_;
    c.n_pieces = 1;
    c.c_on = c.c_l;
    if (fold.a_over_rho > 0.0) return;
    double lo = c.c_l, hi = c.c_l + c.W;
    while (!(stable(hi).a_over_rho > 0.0)) {
      lo = hi;
      hi = std::min(c.c_l + 2.0 * (hi - c.c_l), c.max_c);
      if (hi == lo)
        fail(ErrorKind::internal,
             "rough sphere: the stable branch never reaches contact below c/rho = " + format_double(c.max_c));
    }
    for (int k = 0; k < 200 && hi - lo > 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(hi); ++k) {
      const double mid = 0.5 * (lo + hi);
      (stable(mid).a_over_rho > 0.0 ? hi : lo) = mid;
    }
    c.c_on = hi;
    c.n_pieces = 2;
  }

  void build_pieces(const AsperityState& fold) {
    SphereCurves& c = c_;
    const double a_fold = fold.a_over_rho;
    if (c.n_pieces == 1) {
      build_piece(c.piece[0], c.c_l, c.max_c, fold.q_over_Estar_rho2, a_fold * a_fold, 0.0, 0.0);
      return;
    }
    build_piece(c.piece[0], c.c_l, c.c_on, fold.q_over_Estar_rho2, 0.0, 0.0, 0.0);
    const SphereBranchValues end0 = end_of(c.piece[0]);
    const AsperityState on = stable(c.c_on);
    build_piece(c.piece[1], c.c_on, c.max_c, on.q_over_Estar_rho2, on.a_over_rho * on.a_over_rho, end0.G, end0.H);
  }

  static SphereBranchValues end_of(const SpherePiece& p) {
    double out[4];
    sphere_clenshaw4(p.coef.data(), 1.0, out);
    return SphereBranchValues{out[0], out[1], out[2], out[3]};
  }

  /// Octave panels from the top down to 256 ulps of u_s (the tail below: G = G_s + f_s y, off by O(y^1.5)).
  void build_piece(SpherePiece& p, double u_s, double u_e, double f_s, double a2_s, double G_s, double H_s) {
    p.u_s = u_s, p.Y = u_e - u_s, p.inv_Y = 1.0 / p.Y;
    p.f_s = f_s, p.a2_s = a2_s, p.G_s = G_s, p.H_s = H_s;
    const double y_floor = 256.0 * (std::nextafter(std::fabs(u_s), 1.0e300) - std::fabs(u_s));
    p.K = std::clamp(static_cast<int>(std::ceil(std::log2(p.Y / std::max(y_floor, 1e-300)))), 1, 400);
    p.tail_r = sphere_pow2(-p.K);
    p.coef.assign(static_cast<std::size_t>(p.K) * 4 * kSphereTerms, 0.0);
    const std::vector<double>& t = sphere_nodes();
    double G = G_s + f_s * p.Y * p.tail_r, H = H_s + a2_s * p.Y * p.tail_r;
    for (int k = p.K - 1; k >= 0; --k) {                          // bottom up, carrying the running integrals
      const double y_lo = p.Y * sphere_pow2(-(k + 1)), h = y_lo;  // [y_lo, 2 y_lo]
      double fv[kSphereDegree + 1], av[kSphereDegree + 1];
      for (int j = 0; j <= kSphereDegree; ++j) {
        const double u = u_s + y_lo + 0.5 * (t[static_cast<std::size_t>(j)] + 1.0) * h;
        const AsperityState st = stable(std::min(u, u_e));
        fv[j] = st.q_over_Estar_rho2, av[j] = st.a_over_rho * st.a_over_rho;
      }
      double fa[kSphereTerms], aa[kSphereTerms], Ga[kSphereTerms], Ha[kSphereTerms];
      sphere_fit(fv, fa);
      sphere_fit(av, aa);
      sphere_integrate(fa, 0.5 * h, G, Ga);  // dy = (h/2) dt
      sphere_integrate(aa, 0.5 * h, H, Ha);
      double* out = p.coef.data() + static_cast<std::size_t>(k) * 4 * kSphereTerms;
      for (int j = 0; j < kSphereTerms; ++j)
        out[4 * j] = fa[j], out[4 * j + 1] = aa[j], out[4 * j + 2] = Ga[j], out[4 * j + 3] = Ha[j];
      double e[4];
      sphere_clenshaw4(out, 1.0, e);
      G = e[2], H = e[3];
    }
  }

  /// Cq(s), Ca(s) on the crescent's nodes by one shared quadrature in chi (see the top).
  void build_crescent() {
    SphereCurves& c = c_;
    const double pi = boost::math::double_constants::pi;
    c.s_max = std::sqrt(c.max_c - c.c_r);
    c.s_min = sphere_pow2(static_cast<int>(std::floor(std::log2(c.sqrt_W))) - 20);
    c.inv_s_min = 1.0 / c.s_min;
    c.J = std::max(1, static_cast<int>(std::ceil(std::log2(c.s_max * c.inv_s_min))));
    // chi in [0, pi/2]: u = c^r - W sin^2 chi; graded towards chi = 0 down to s_min/(4 sqrt W) and towards the
    // fold; split at the onset if it lies in the band, graded towards it from the contact side.
    std::vector<double> x, w;
    const int levels0 = 24;
    const bool onset_in_band = c.n_pieces == 2 && c.c_on > c.c_l && c.c_on < c.c_r;
    if (onset_in_band) {
      const double chi_on = std::asin(std::sqrt((c.c_r - c.c_on) / c.W));
      sphere_graded(0.0, chi_on, levels0, 30, x, w);
      sphere_graded(chi_on, 0.5 * pi, 4, 24, x, w);
    } else {
      sphere_graded(0.0, 0.5 * pi, levels0, 24, x, w);
    }
    const std::size_t n = x.size();
    std::vector<double> Fq(n), Fa(n), v(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double sc = std::sin(x[i]);
      const double u = c.c_r - c.W * sc * sc;  // du = W sin 2chi dchi
      const SphereBranchValues b = c.branch(std::max(u, c.c_l));
      const double jac = c.W * std::sin(2.0 * x[i]) * w[i];
      Fq[i] = jac * b.f, Fa[i] = jac * b.a2, v[i] = c.sqrt_W * sc;  // v = sqrt(c^r - u)
    }
    const auto C = [&](double s, double& cq, double& ca) {
      double sq = 0, sa = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double at = std::atan2(s, v[i]);
        sq += Fq[i] * at, sa += Fa[i] * at;
      }
      cq = sq, ca = sa;
    };
    double cq0, ca0;
    C(c.s_min, cq0, ca0);
    c.cq_slope = cq0 * c.inv_s_min, c.ca_slope = ca0 * c.inv_s_min;
    c.crescent.assign(static_cast<std::size_t>(c.J) * 4 * kSphereTerms, 0.0);
    const std::vector<double>& t = sphere_nodes();
    for (int j = 0; j < c.J; ++j) {
      const double s_lo = c.s_min * sphere_pow2(j), h = s_lo;  // [s_lo, 2 s_lo]
      double qv[kSphereDegree + 1], av[kSphereDegree + 1];
      for (int i = 0; i <= kSphereDegree; ++i) C(s_lo + 0.5 * (t[static_cast<std::size_t>(i)] + 1.0) * h, qv[i], av[i]);
      double nv[kSphereDegree + 1];
      for (int i = 0; i <= kSphereDegree; ++i)
        nv[i] = c.crescent_area(s_lo + 0.5 * (t[static_cast<std::size_t>(i)] + 1.0) * h);
      double qa[kSphereTerms], aa[kSphereTerms], dq[kSphereTerms], na[kSphereTerms];
      sphere_fit(qv, qa);
      sphere_fit(av, aa);
      sphere_fit(nv, na);
      sphere_differentiate(qa, 2.0 / h, dq);  // dt/ds = 2/h
      double* out = c.crescent.data() + static_cast<std::size_t>(j) * 4 * kSphereTerms;
      for (int i = 0; i < kSphereTerms; ++i)
        out[4 * i] = qa[i], out[4 * i + 1] = aa[i], out[4 * i + 2] = dq[i], out[4 * i + 3] = na[i];
    }
  }

  /// The stable branch's minimum c_po and its zero c_zero above it (f is unimodal: docs/model.md §6), and the
  /// rolling load's minimiser (docs/model.md §12).
  void find_minima() {
    SphereCurves& c = c_;
    if (!(c.f_fold < 0.0 && c.f_landing < 0.0))
      fail(ErrorKind::internal, "rough sphere: the fold force " + format_double(c.f_fold) + " and the landing force " +
                                    format_double(c.f_landing) + " must both be negative (docs/model.md §12)");
    const auto f = [&](double u) { return c.branch(std::min(std::max(u, c.c_l), c.max_c)).f; };
    double hi = c.c_r + c.W;
    while (!(f(hi) > 0.0) && hi < c.max_c) hi = std::min(c.c_l + 2.0 * (hi - c.c_l), c.max_c);
    if (!(f(hi) > 0.0))
      fail(ErrorKind::internal, "rough sphere: the stable branch stays negative up to c/rho = " + format_double(hi));
    std::uintmax_t iters = 200;
    const auto best = boost::math::tools::brent_find_minima(f, c.c_l, hi, 40, iters);
    c.c_po = best.first;
    c.c_zero = bracketed_root(f, c.c_po, hi, f(c.c_po), f(hi), RelAbsTolerance{1e-15, 0.0}, RootPick::smaller_residual);
    // dP/ds of the rolling load is negative while f <= 0, then increasing (the load is convex in c above c_po):
    // one zero above sqrt(c_zero - c^r).
    const auto dP = [&](double s) {
      double d;
      c.rolling_load(s, d);
      return d;
    };
    const double s_lo = std::sqrt(std::max(c.c_zero - c.c_r, 0.0)), d_hi = dP(c.s_max);
    c.s_roll = d_hi > 0.0 ? bracketed_root(dP, s_lo, c.s_max, dP(s_lo), d_hi, RelAbsTolerance{1e-15, 0.0},
                                           RootPick::smaller_residual)
                          : c.s_max;
    const auto roll = [&](double s) {
      double d;
      return c.rolling_load(s, d);
    };
    const auto app = [&](double x) {
      double d;
      return c.approach_load(x, d);
    };
    tabulate(roll, 0.0, c.s_roll, c.roll_falling);
    tabulate(roll, c.s_roll, c.s_max, c.roll_rising);
    tabulate(app, c.c_r, c.c_zero, c.app_falling);
    tabulate(app, c.c_zero, c.max_c, c.app_rising);
  }

  /// P at nodes on [a, b] graded geometrically towards both ends (4 per octave, 32 octaves each): near the
  /// minimum the load is quadratic, near the threshold linear, far out a power law, so that Newton's method
  /// from the secant of a bracket converges in a few steps.
  template <class F>
  static void tabulate(const F& P, double a, double b, SphereLoadTable& t) {
    t.x.clear(), t.P.clear();
    if (!(b > a)) return;
    std::vector<double> x;
    const double m = 0.5 * (a + b), h = m - a;
    for (int k = 128; k >= 0; --k) x.push_back(a + h * std::exp2(-k / 4.0));
    for (int k = 1; k <= 128; ++k) x.push_back(b - h * std::exp2(-k / 4.0));
    x.front() = a, x.push_back(b);
    for (double xi : x) t.x.push_back(xi), t.P.push_back(P(xi));
  }

  const Model& m_;
  SphereCurves c_;
};

template <class Model>
std::shared_ptr<const SphereCurves> build_sphere_curves(const Model& model) {
  return SphereCurveBuilder<Model>(model).build();
}

// --- the single-level integrals and their expectations over heights (src/sphere.cpp) ---------------------------

/// The sphere's integrals at one penetration in rho units, without the geometry's factors (docs/model.md §12):
/// P/(E* R^2) = ETA (rho/R)^3 P, S_r/R^2 = ETA (rho/R)^3 S, N = ETA (rho/R) N, M/(E* R^3) = ETA (rho/R)^(7/2) M.
struct SphereSums {
  double P = 0, S = 0, N = 0, M = 0;
};

/// Heights are cut at |z| <= 8 standard deviations: 2 Phi(-8) = 1.2e-15 of the mass is left out.
constexpr double kSphereHeightCut = 8.0;

/// The single-level sums at c/rho = x in each motion (x_max = c_max/rho for withdrawal).
SphereSums rolling_sums(const SphereCurves& c, double x);
SphereSums approach_sums(const SphereCurves& c, double x);
SphereSums withdrawal_sums(const SphereCurves& c, double x, double x_max);
SphereSums single_sums(const SphereCurves& c, MotionKind k, double x, double x_max);
/// Their expectations over Gaussian heights of r.m.s. sigma/rho = sig; adds the load's error estimate to err.
SphereSums gaussian_sums(const SphereCurves& c, MotionKind k, double x, double x_max, double sig, double& err);

/// The standard normal density.
inline double normal_pdf_sphere(double z) noexcept {
  return boost::math::double_constants::one_div_root_two_pi * std::exp(-0.5 * z * z);
}

}  // namespace adhroll::detail
