// The lambda family (detail/family.hpp): the exact octave fits of one curve (the generator's nodes), the
// lambda stencil, and binding a material's cells. Shared by the generator and the runtime.
#include "adhroll/detail/family.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/exact.hpp"

namespace adhroll::detail {

namespace {
constexpr double half_pi = 1.570796326794896619231321691639751442;
}

const char* hot_path_isa() noexcept {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(ADHROLL_NO_MULTIVERSIONING)
  __builtin_cpu_init();
  // The features of the x86-64 micro-architecture levels that the clones are compiled for.
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") &&
      __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx2") &&
      __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
    return "x86-64-v4 (AVX-512F, FMA)";
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2"))
    return "x86-64-v3 (AVX2, FMA)";
#endif
  return "baseline (SSE2)";
}

void interpolate_monomial(int n, const double* t, const double* f, double* mono) {
  // Newton form: divided differences in place, then expanded into monomials from the innermost term.
  double dd[kMaxOctaveDegree + 1] = {};
  for (int k = 0; k < n; ++k) dd[k] = f[k];
  for (int j = 1; j < n; ++j)
    for (int k = n - 1; k >= j; --k) dd[k] = (dd[k] - dd[k - 1]) / (t[k] - t[k - j]);
  for (int k = 0; k < n; ++k) mono[k] = 0.0;
  mono[0] = dd[n - 1];
  for (int j = n - 2; j >= 0; --j) {  // p <- p (t - t_j) + dd_j
    for (int k = n - 1 - j; k >= 1; --k) mono[k] = mono[k - 1] - t[j] * mono[k];
    mono[0] = dd[j] - t[j] * mono[0];
  }
}

double fold_floor(const MaugisPoint& p, double delta_s) {
  const double ulps = 8.0 * (std::nextafter(std::fabs(delta_s), HUGE_VAL) - std::fabs(delta_s));
  const double dP = std::fabs(p.dP / p.ddelta) / std::max(std::fabs(p.P), 1.0), dA = std::fabs(p.dA / p.ddelta) / std::max(p.A, 1.0);
  return ulps * std::max(dP, dA);
}

double s_of_xi(double xi) {
  // ln s + s = xi is increasing and concave in ln s; Newton in ln s from the larger of its two asymptotes.
  double ls = xi > 1.0 ? std::log(xi) : xi;
  for (int k = 0; k < 100; ++k) {
    const double s = std::exp(ls), f = ls + s - xi, step = f / (1.0 + s);
    ls -= step;
    if (std::fabs(step) <= 1e-16 * (1.0 + std::fabs(ls))) break;
  }
  return std::exp(ls);
}

double CurveFamily::side_lambda(bool above_side, std::size_t j) const {
  const double s = s_of_xi(xi_lo + xi_step * static_cast<double>(j));
  return above_side ? lambda_1 * std::exp(s) : lambda_1 * std::exp(-s);
}

LambdaStencil lambda_stencil(const CurveFamily& f, double lambda, bool fold_on_no_contact) {
  const LambdaSide& side = fold_on_no_contact ? f.below : f.above;
  const double s = std::fabs(std::log(lambda / f.lambda_1));
  LambdaStencil st;
  const double r = s > 0 ? (xi_of_s(s) - f.xi_lo) / f.xi_step : -1.0;
  if (r < 3.0) {
    // Next to lambda_1: Lagrange in s itself on lambda_1 (s = 0) and the side's first 7 nodes; the curve at
    // fixed y is analytic in s there, on a disc far wider than these nodes (detail/family.hpp).
    std::array<double, kLambdaStencil> sn;
    st.node[0] = 0;
    sn[0] = 0.0;
    for (int i = 1; i < kLambdaStencil; ++i) {
      st.node[static_cast<std::size_t>(i)] = side.first + static_cast<std::size_t>(i - 1);
      sn[static_cast<std::size_t>(i)] = std::fabs(std::log(f.lambda[side.first + static_cast<std::size_t>(i - 1)] / f.lambda_1));
    }
    for (std::size_t i = 0; i < kLambdaStencil; ++i) {
      double w = 1.0;
      for (std::size_t j = 0; j < kLambdaStencil; ++j)
        if (j != i) w *= (s - sn[j]) / (sn[i] - sn[j]);
      st.weight[i] = w;
    }
    return st;
  }
  // Lagrange in xi on 8 uniform nodes around r (the side extends 4 nodes beyond the table's domain, so that
  // inside it the stencil is centred: the clamp only guards the array).
  long k = static_cast<long>(std::floor(r)) - (kLambdaStencil / 2 - 1);
  k = std::max(0L, std::min(k, static_cast<long>(side.count) - kLambdaStencil));
  const double x = r - static_cast<double>(k);
  for (int i = 0; i < kLambdaStencil; ++i) {
    double w = 1.0;
    for (int j = 0; j < kLambdaStencil; ++j)
      if (j != i) w *= (x - j) / static_cast<double>(i - j);
    st.node[static_cast<std::size_t>(i)] = side.first + static_cast<std::size_t>(k + i);
    st.weight[static_cast<std::size_t>(i)] = w;
  }
  return st;
}

CellMap make_cell_map(int degree) {
  // Cell m of the octave spans octave t in [-1 + m/4, -1 + (m+1)/4): octave t = -1 + (2m + 1 + t')/8 with the
  // cell's own t' in [-1, 1). Its degree-5 polynomial interpolates the octave polynomial at 6 Chebyshev
  // points of t'; column k holds the cell coefficients of the octave's t^k.
  CellMap m;
  m.degree = degree;
  const int n = degree + 1, rows = kCellsPerOctave * kCellCoeffs;
  m.columns.assign(static_cast<std::size_t>(n * rows), 0.0);
  double tc[kCellCoeffs], f[kCellCoeffs], c[kCellCoeffs];
  for (int j = 0; j < kCellCoeffs; ++j) tc[j] = chebyshev_point(kCellCoeffs, j);
  for (int cell = 0; cell < kCellsPerOctave; ++cell)
    for (int k = 0; k < n; ++k) {
      for (int j = 0; j < kCellCoeffs; ++j) f[j] = std::pow(-1.0 + (2.0 * cell + 1.0 + tc[j]) / 8.0, k);
      interpolate_monomial(kCellCoeffs, tc, f, c);
      for (int j = 0; j < kCellCoeffs; ++j) m.columns[static_cast<std::size_t>(k * rows + cell * kCellCoeffs + j)] = c[j];
    }
  return m;
}

namespace {

constexpr int kRows = kCellsPerOctave * kCellCoeffs;  // cell coefficients of one function per octave

// r = M v for one function of one octave: rows of M vectorized, the N = degree + 1 terms unrolled, so that
// every row accumulates in a register (GCC keeps an array accumulated over an outer loop in memory).
template <int N>
inline __attribute__((always_inline)) void convert(const double* columns, const double* v, double* r) {
  for (int q = 0; q < kRows; ++q) {
    double acc = 0.0;
#pragma GCC unroll 32
    for (int k = 0; k < N; ++k) acc += columns[k * kRows + q] * v[k];
    r[q] = acc;
  }
}

// Binding, one octave at a time: the stencil's weighted sum of the octave polynomials (v), then each
// function into its 8 cells. Multiversioned: the loops vectorize for AVX2/AVX-512 (the multiply-adds
// contract into fused ones there, the same in both clones).
template <int N>
inline __attribute__((always_inline)) void bind_octaves_n(const CurveFamily& f, const CellMap& m, const LambdaStencil& st,
                                                         int octave_top, const double* scale, const double* start, double* out) {
  constexpr int stride = kFunctions * N;
  double v[stride], r[kRows];
  for (int e = kOctaveLo; e < octave_top; ++e) {
    const double* src[kLambdaStencil];
    for (int i = 0; i < kLambdaStencil; ++i) src[i] = f.at(e, st.node[static_cast<std::size_t>(i)]);
    for (int k = 0; k < stride; ++k) {
      double acc = 0.0;
#pragma GCC unroll 8
      for (int i = 0; i < kLambdaStencil; ++i) acc += st.weight[static_cast<std::size_t>(i)] * src[i][k];
      v[k] = acc * scale[k / N];
    }
    double* cells = out + static_cast<std::size_t>(e - kOctaveLo) * kCellsPerOctave * kCellStride;
    for (int fn = 0; fn < kFunctions; ++fn) {
      convert<N>(m.columns.data(), v + fn * N, r);
      for (int cell = 0; cell < kCellsPerOctave; ++cell)
        for (int j = 0; j < kCellCoeffs; ++j) cells[cell * kCellStride + 2 * j + fn] = r[cell * kCellCoeffs + j];
      for (int cell = 0; cell < kCellsPerOctave; ++cell) cells[cell * kCellStride + fn] += start[fn] * scale[fn];  // the exact piece start
    }
  }
}

template <int... N>
ADHROLL_HOT_CLONES void bind_octaves(const CurveFamily& f, const CellMap& m, const LambdaStencil& st, int octave_top,
                                     const double* scale, const double* start, double* out) {
  // The table's degree picks the unrolled instance (the loader accepts degrees 4 .. kMaxOctaveDegree).
  const bool found = ((f.degree + 1 == N ? (bind_octaves_n<N>(f, m, st, octave_top, scale, start, out), true) : false) || ...);
  if (!found) fail(ErrorKind::internal, "octave degree " + std::to_string(f.degree) + " has no binding instance");
}

}  // namespace

std::vector<double> bind_cells(const CurveFamily& f, const CellMap& m, const LambdaStencil& st, int octave_top,
                               const MaugisPoint& start, double q_scale, double a_scale) {
  std::vector<double> out(static_cast<std::size_t>(octave_top - kOctaveLo) * kCellsPerOctave * kCellStride);
  const double pa[kFunctions] = {start.P, start.A}, scale[kFunctions] = {q_scale, a_scale};
  bind_octaves<5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21>(f, m, st, octave_top, scale, pa, out.data());
  return out;
}

PieceStart piece_start(const MaugisCurve& c) {
  if (c.fold_on_no_contact()) return {c.delta_onset(), half_pi};
  return {c.delta_l(), c.fold().param};
}

namespace {

/// The contact piece followed in its parameter u = theta_s - theta >= 0 (theta falls along the stable
/// branch): y(u) = delta(theta_s - u) - delta_s = integral_0^u g, g(v) = -d delta/d theta at theta_s - v,
/// summed by Gauss-Legendre, so that y keeps its relative precision where delta - delta_s would lose it.
class ParametricStart {
 public:
  ParametricStart(const MaugisCurve& c, double theta_s) : c_(c), theta_s_(theta_s) {}
  double g(double v) const { return -c_.contact(theta_s_ - v).ddelta; }
  double y(double u) const {
    // 8-point Gauss-Legendre on [0, u]; g is a smooth (polynomial-like) function of v there.
    static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
    static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
    double s = 0.0;
    for (int i = 0; i < 4; ++i) s += w[i] * (g(0.5 * u * (1.0 - x[i])) + g(0.5 * u * (1.0 + x[i])));
    return 0.5 * u * s;
  }
  /// u with y(u) = target, by Newton from an upper bound u_hi (y is convex near the start: Newton from above
  /// descends monotonically).
  double solve(double target, double u_hi) const {
    double u = u_hi;
    for (int k = 0; k < 60; ++k) {
      const double step = (y(u) - target) / g(u);
      u -= step;
      if (!(u > 0)) fail(ErrorKind::internal, "lambda = " + format_double(c_.lambda()) + ": the curve's start cannot be followed near y = " + format_double(target));
      if (std::fabs(step) <= 1e-15 * u) break;
    }
    return u;
  }
  /// An upper bound of u at y = target from the local form g(v) ~ 2 a2 v + 3 a3 v^2 (a2 >= 0, a3 > 0).
  double first_guess(double target) const {
    const double v1 = 1e-4, v2 = 2e-4, g1 = g(v1), g2 = g(v2);
    const double a3 = std::max((g2 / v2 - g1 / v1) / (3.0 * (v2 - v1)), 1e-3), a2 = std::max(0.5 * (g1 / v1 - 3.0 * a3 * v1), 0.0);
    const double u_sqrt = a2 > 0 ? std::sqrt(target / a2) : HUGE_VAL;
    return 2.0 * std::min(u_sqrt, std::cbrt(target / a3));
  }
  MaugisPoint at(double u) const { return c_.contact(theta_s_ - u); }

 private:
  const MaugisCurve& c_;
  double theta_s_;
};

constexpr int kParametricBelow = -10;  // octaves below 2^-10 follow the parameter (fit_curve)

}  // namespace

void fit_curve(const MaugisCurve& c, int degree, int octave_hi, double* out, std::size_t out_stride) {
  const PieceStart ps = piece_start(c);
  const MaugisPoint start = c.contact(ps.theta);
  const ParametricStart par(c, ps.theta);
  const int n = degree + 1;
  double t[kMaxOctaveDegree + 1], P[kMaxOctaveDegree + 1], A[kMaxOctaveDegree + 1];
  double u_prev = 0.0, y_prev = 0.0, theta_prev = ps.theta;
  MaugisPoint prev{};
  bool have_prev = false;
  for (int e = kOctaveLo; e < octave_hi; ++e) {
    for (int k = 0; k < n; ++k) {  // ascending t (and y): Chebyshev points are descending
      const double tk = chebyshev_point(n, n - 1 - k), yk = y_at(e, tk);
      MaugisPoint p;
      if (e < kParametricBelow) {
        const double u = par.solve(yk, u_prev > 0 ? u_prev * std::sqrt(yk / y_prev) : par.first_guess(yk));
        p = par.at(u);
        t[k] = tk;
        u_prev = u;
        y_prev = yk;
      } else {
        const double delta = ps.delta_s + yk;
        p = have_prev ? c.stable_below(delta, prev) : c.stable(delta);
        t[k] = 2.0 * std::ldexp(delta - ps.delta_s, -e) - 3.0;  // where the runtime will look this state up
      }
      // The stable branch is monotone in c: its parameter falls at every node.
      if (!(p.param < theta_prev))
        fail(ErrorKind::internal, "lambda = " + format_double(c.lambda()) + ", y = c/D - c_s/D = " + format_double(yk) +
                                      ": the stable branch is not monotone in c");
      theta_prev = p.param;
      prev = p;
      have_prev = true;
      P[k] = p.P - start.P;  // relative to the piece start, which binding adds back exactly
      A[k] = p.A - start.A;
    }
    double* o = out + static_cast<std::size_t>(e - kOctaveLo) * out_stride;
    interpolate_monomial(n, t, P, o);
    interpolate_monomial(n, t, A, o + n);
  }
}

}  // namespace adhroll::detail
