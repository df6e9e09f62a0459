// The lambda family (detail/family.hpp): the exact octave fits of one curve (the generator's nodes), the
// lambda stencil, and binding a material's cells. Shared by the generator and the runtime.
#include "adhroll/detail/family.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/check.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/material.hpp"

namespace adhroll::detail {

namespace {
using boost::math::double_constants::half_pi;
}

const char* to_string(HotClone k) noexcept {
  switch (k) {
    case HotClone::x86_64_v4: return "x86-64-v4";
    case HotClone::x86_64_v3: return "x86-64-v3";
    case HotClone::baseline: return "baseline";
    case HotClone::portable: return "portable";
  }
  return "?";
}

bool hot_clone_runs_here(HotClone k) noexcept {
  switch (k) {
    case HotClone::portable: return true;
    case HotClone::baseline: return ADHROLL_VECTOR_LANES != 0;
    case HotClone::x86_64_v4:
    case HotClone::x86_64_v3:
#if ADHROLL_X86_CLONES
      __builtin_cpu_init();
      // The features of the x86-64 micro-architecture levels the clones are compiled for (those both GCC and Clang
      // name; a CPU with them has the rest of its level).
      if (!(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi2")))
        return false;
      return k == HotClone::x86_64_v3 || (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                                          __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                                          __builtin_cpu_supports("avx512vl"));
#else
      return false;
#endif
  }
  return false;
}

namespace {

// ADHROLL_HOT_CLONE if it names a clone this CPU runs, else the widest one it runs.
HotClone initial_clone() noexcept {
  constexpr HotClone all[] = {HotClone::x86_64_v4, HotClone::x86_64_v3, HotClone::baseline, HotClone::portable};
  if (const char* v = std::getenv("ADHROLL_HOT_CLONE"))
    for (const HotClone k : all)
      if (std::strcmp(v, to_string(k)) == 0 && hot_clone_runs_here(k)) return k;
  for (const HotClone k : all)
    if (hot_clone_runs_here(k)) return k;
  return HotClone::portable;
}

}  // namespace

HotClone resolve_hot_clone() noexcept {
  const HotClone k = initial_clone();  // threads racing here all store the same value
  active_hot_clone.store(static_cast<int>(k), std::memory_order_relaxed);
  return k;
}

void set_hot_clone(HotClone k) {
  if (!hot_clone_runs_here(k))
    fail(ErrorKind::bad_argument, std::string("hot-path clone ") + to_string(k) + " cannot run on this CPU or build");
  active_hot_clone.store(static_cast<int>(k), std::memory_order_relaxed);
}

const char* hot_path_isa() noexcept {
  switch (hot_clone()) {
    case HotClone::x86_64_v4: return "x86-64-v4 (AVX-512F, FMA)";
    case HotClone::x86_64_v3: return "x86-64-v3 (AVX2, FMA)";
    case HotClone::baseline: return "baseline (SSE2)";
    case HotClone::portable: return "portable (SSE2, no vector extensions)";
  }
  return "?";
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
  const double dP = std::fabs(p.dP / p.ddelta) / std::max(std::fabs(p.P), 1.0),
               dA = std::fabs(p.dA / p.ddelta) / std::max(p.A, 1.0);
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

double CurveFamily::side_lambda(Lambda1Side side, std::size_t j) const {
  const double s = s_of_xi(xi_lo + xi_step * static_cast<double>(j));
  return side == Lambda1Side::above ? lambda_1 * std::exp(s) : lambda_1 * std::exp(-s);
}

namespace {

inline __attribute__((always_inline)) LambdaPos pos_impl(const CurveFamily& f, double lambda) {
  // s from ln(lambda) - ln(lambda_1): its absolute error (~1e-17) is far below the node spacing even at the
  // first node (s = 1e-8).
  const double s = std::fabs(std::log(lambda) - f.log_lambda_1);
  return {s, s > 0 ? xi_of_s(s) : -HUGE_VAL};
}

// --- the lambda stencil: one definition for binding and for every clone of the queries without binding -----

// 1/prod_{j != i} (i - j) of the uniform 8-point stencil, and the node offsets i, in both lane orders.
constexpr double kInvUp[kLambdaStencil] = {-1.0 / 5040, 1.0 / 720, -1.0 / 240, 1.0 / 144,
                                           -1.0 / 144,  1.0 / 240, -1.0 / 720, 1.0 / 5040};
constexpr double kInvDown[kLambdaStencil] = {1.0 / 5040, -1.0 / 720, 1.0 / 240, -1.0 / 144,
                                             1.0 / 144,  -1.0 / 240, 1.0 / 720, -1.0 / 5040};
constexpr double kUp[kLambdaStencil] = {0, 1, 2, 3, 4, 5, 6, 7}, kDown[kLambdaStencil] = {7, 6, 5, 4, 3, 2, 1, 0};

// 8 doubles side by side as a plain array: the lanes of binding and of the portable clone. Its product scans run
// in sequence, lane after lane.
struct PortableLanes {
  double v[kLambdaStencil];
  double& operator[](std::size_t l) noexcept { return v[l]; }
  double operator[](std::size_t l) const noexcept { return v[l]; }
};
ADHROLL_ALWAYS_INLINE PortableLanes operator*(PortableLanes a, const PortableLanes& b) noexcept {
  for (std::size_t l = 0; l < kLambdaStencil; ++l) a.v[l] *= b.v[l];
  return a;
}
ADHROLL_ALWAYS_INLINE PortableLanes operator-(double x, const PortableLanes& b) noexcept {
  PortableLanes r;
  for (std::size_t l = 0; l < kLambdaStencil; ++l) r.v[l] = x - b.v[l];
  return r;
}
template <class V>
ADHROLL_ALWAYS_INLINE V lanes_of(const double (&c)[kLambdaStencil]) noexcept {
  return V{c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]};
}
// The exclusive product scans upwards (lane l: prod_{m < l} d_m) and downwards (prod_{m > l} d_m).
ADHROLL_ALWAYS_INLINE PortableLanes products_before(const PortableLanes& d) noexcept {
  PortableLanes r;
  r.v[0] = 1.0;
  for (std::size_t l = 1; l < kLambdaStencil; ++l) r.v[l] = r.v[l - 1] * d.v[l - 1];
  return r;
}
ADHROLL_ALWAYS_INLINE PortableLanes products_after(const PortableLanes& d) noexcept {
  PortableLanes r;
  r.v[kLambdaStencil - 1] = 1.0;
  for (std::size_t l = kLambdaStencil - 1; l-- > 0;) r.v[l] = r.v[l + 1] * d.v[l + 1];
  return r;
}

#if ADHROLL_VECTOR_LANES
#if !defined(__clang__)
// The vector helpers below are always inlined: no call passes or returns a vector, whatever the clone's ABI. (GCC
// reports this at the end of the file, so the pragma holds to there.)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
// The stencil's 8 nodes side by side in one vector: one lane each, in the positions' order.
typedef double Lanes __attribute__((vector_size(kLambdaStencil * sizeof(double))));
ADHROLL_ALWAYS_INLINE Lanes load_lanes(const double* c) noexcept {
  Lanes v;
  std::memcpy(&v, c, sizeof v);
  return v;
}
constexpr Lanes kOnes = {1, 1, 1, 1, 1, 1, 1, 1};
// The exclusive product scans of uniform_weights, in log2(8) = 3 steps each: upwards over (1, d0, ..., d6), and
// downwards over (d1, ..., d7, 1).
ADHROLL_ALWAYS_INLINE Lanes products_before(Lanes d) noexcept {
  Lanes a = __builtin_shufflevector(d, kOnes, 8, 0, 1, 2, 3, 4, 5, 6);
  a *= __builtin_shufflevector(a, kOnes, 8, 0, 1, 2, 3, 4, 5, 6);
  a *= __builtin_shufflevector(a, kOnes, 8, 8, 0, 1, 2, 3, 4, 5);
  return a * __builtin_shufflevector(a, kOnes, 8, 8, 8, 8, 0, 1, 2, 3);
}
ADHROLL_ALWAYS_INLINE Lanes products_after(Lanes d) noexcept {
  Lanes a = __builtin_shufflevector(d, kOnes, 1, 2, 3, 4, 5, 6, 7, 8);
  a *= __builtin_shufflevector(a, kOnes, 1, 2, 3, 4, 5, 6, 7, 8);
  a *= __builtin_shufflevector(a, kOnes, 2, 3, 4, 5, 6, 7, 8, 8);
  return a * __builtin_shufflevector(a, kOnes, 4, 5, 6, 7, 8, 8, 8, 8);
}

#endif

// The uniform 8-point Lagrange weights at x, lane l holding node i = l (ascending) or i = 7 - l (descending):
// w_i = prod_{j != i} (x - j) / prod_{j != i} (i - j), the numerator as the products of d = x - i over the lanes
// before and after l. V is PortableLanes, or the vector extension's Lanes (with log-step scans) below.
template <class V>
ADHROLL_ALWAYS_INLINE V uniform_weights(double x, bool descending) noexcept {
  const V d = x - lanes_of<V>(descending ? kDown : kUp);
  return products_before(d) * products_after(d) * lanes_of<V>(descending ? kInvDown : kInvUp);
}

// r = (xi - xi_lo)/xi_step, the position of lambda among the side's nodes (-1 at lambda_1 itself).
ADHROLL_ALWAYS_INLINE double node_position(const CurveFamily& f, const LambdaPos& pos) noexcept {
  return pos.s > 0 ? (pos.xi - f.xi_lo) * f.inv_xi_step : -1.0;
}
// The first of the 8 uniform nodes around r >= 3 (the side extends 4 nodes beyond the table's domain, so that
// inside it the stencil is centred: the clamp only guards the array). r >= 3: truncation is floor.
ADHROLL_ALWAYS_INLINE long uniform_first(const LambdaSide& side, double r) noexcept {
  const long k = static_cast<long>(r) - (kLambdaStencil / 2 - 1);
  return std::min(k, static_cast<long>(side.count) - kLambdaStencil);
}

ADHROLL_ALWAYS_INLINE LambdaStencil stencil_impl(const CurveFamily& f, const LambdaPos& pos, Lambda1Side which) {
  const LambdaSide& side = f.side(which);
  const double s = pos.s, r = node_position(f, pos);
  LambdaStencil st;
  if (r < 3.0) {
    // Next to lambda_1: Lagrange in s itself on lambda_1 (s = 0) and the side's first 7 nodes; the curve at
    // fixed y is analytic in s there, on a disc far wider than these nodes (detail/family.hpp).
    std::array<double, kLambdaStencil> sn;
    st.node[0] = 0;
    sn[0] = 0.0;
    for (std::size_t i = 1; i < kLambdaStencil; ++i) {
      st.node[i] = side.first + i - 1;
      sn[i] = std::fabs(std::log(f.lambda[side.first + i - 1]) - f.log_lambda_1);
    }
    for (std::size_t i = 0; i < kLambdaStencil; ++i) {
      double w = 1.0;
      for (std::size_t j = 0; j < kLambdaStencil; ++j)
        if (j != i) w *= (s - sn[j]) / (sn[i] - sn[j]);
      st.weight[i] = w;
    }
    return st;
  }
  const long k = uniform_first(side, r);
  const PortableLanes w = uniform_weights<PortableLanes>(r - static_cast<double>(k), false);
  for (std::size_t i = 0; i < kLambdaStencil; ++i) {
    st.node[i] = side.first + static_cast<std::size_t>(k) + i;
    st.weight[i] = w[i];
  }
  return st;
}

}  // namespace

LambdaPos lambda_pos(const CurveFamily& f, double lambda) { return pos_impl(f, lambda); }

LambdaStencil lambda_stencil(const CurveFamily& f, const LambdaPos& pos, Lambda1Side side) {
  return stencil_impl(f, pos, side);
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
      for (int j = 0; j < kCellCoeffs; ++j)
        m.columns[static_cast<std::size_t>(k * rows + cell * kCellCoeffs + j)] = c[j];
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
inline __attribute__((always_inline)) void bind_octaves_n(const CurveFamily& f, const CellMap& m,
                                                          const LambdaStencil& st, int octave_top, const double* scale,
                                                          const double* start, double* out) {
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
      for (int cell = 0; cell < kCellsPerOctave; ++cell)
        cells[cell * kCellStride + fn] += start[fn] * scale[fn];  // the exact piece start
    }
  }
}

// The table's degree picks the unrolled instance (the loader accepts degrees 4 .. kMaxOctaveDegree).
template <int... N>
inline __attribute__((always_inline)) void bind_dispatch(const CurveFamily& f, const CellMap& m,
                                                         const LambdaStencil& st, int octave_top, const double* scale,
                                                         const double* start, double* out) {
  const bool found =
      ((f.degree + 1 == N ? (bind_octaves_n<N>(f, m, st, octave_top, scale, start, out), true) : false) || ...);
  if (!found) fail(ErrorKind::internal, "octave degree " + std::to_string(f.degree) + " has no binding instance");
}

// One entry point per clone, each compiled for its instruction set (detail/family.hpp).
template <HotClone K>
struct BindEntry;
#define ADHROLL_BIND_ENTRY(K, TARGET)                                                                                  \
  template <>                                                                                                          \
  struct BindEntry<K> {                                                                                                \
    TARGET static void run(const CurveFamily& f, const CellMap& m, const LambdaStencil& st, int octave_top,            \
                           const double* scale, const double* start, double* out) {                                    \
      bind_dispatch<5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21>(f, m, st, octave_top, scale, start, \
                                                                                   out);                               \
    }                                                                                                                  \
  };
ADHROLL_FOR_EACH_CLONE(ADHROLL_BIND_ENTRY)
#undef ADHROLL_BIND_ENTRY

}  // namespace

DoubleArray bind_cells(const CurveFamily& f, const CellMap& m, const LambdaStencil& st, int octave_top,
                       const MaugisPoint& start, double q_scale, double a_scale) {
  DoubleArray out(static_cast<std::size_t>(octave_top - kOctaveLo) * kCellsPerOctave * kCellStride);
  const double pa[kFunctions] = {start.P, start.A}, scale[kFunctions] = {q_scale, a_scale};
  dispatch_hot(
      [&](auto k) { BindEntry<decltype(k)::value>::run(f, m, st, octave_top, scale, pa, out.mutable_data()); });
  return out;
}

namespace {

// M polynomials of degree d at t, c[m * stride + k], as M independent Horner chains (their latencies overlap).
template <int M>
inline __attribute__((always_inline)) void horner(const double* c, std::size_t stride, int d, double t, double* out) {
  double acc[M];
  for (int m = 0; m < M; ++m) acc[m] = c[m * stride + static_cast<std::size_t>(d)];
  for (int k = d - 1; k >= 0; --k)
    for (int m = 0; m < M; ++m) acc[m] = acc[m] * t + c[m * stride + static_cast<std::size_t>(k)];
  for (int m = 0; m < M; ++m) out[m] = acc[m];
}

// t^K for a power of two K, by squaring (a double, or Lanes of them).
template <int K, class T>
inline __attribute__((always_inline)) T power2(T t) {
  if constexpr (K == 1)
    return t;
  else {
    const T h = power2<K / 2>(t);
    return h * h;
  }
}
constexpr int lower_power_of_two(int n) {
  int k = 1;
  while (2 * k < n) k *= 2;
  return k;
}
// The polynomial c[0] + c[1] t + ... + c[N-1] t^(N-1) by Estrin's scheme, p = lo + t^K hi with K the largest
// power of two below N: the same work as Horner's, a dependency chain of log2(N) steps instead of N (for
// one-off evaluations; the bound cells, evaluated in bulk, use Horner).
template <int N>
inline __attribute__((always_inline)) double estrin(const double* c, double t) {
  if constexpr (N == 1)
    return c[0];
  else if constexpr (N == 2)
    return c[0] + c[1] * t;
  else {
    constexpr int K = lower_power_of_two(N);
    return estrin<K>(c, t) + power2<K>(t) * estrin<N - K>(c + K, t);
  }
}

// The fold panels at xi: delta_l, P, A.
inline __attribute__((always_inline)) void fold_at(const FoldPanels& fp, double xi, double* out) {
  const double u = (xi - fp.xi_lo) * fp.inv_width;  // >= 0: xi >= xi_lo here
  const long j = std::min(static_cast<long>(u), static_cast<long>(fp.n_panels()) - 1);
  const double t = 2.0 * (u - static_cast<double>(j)) - 1.0;
  const double* c = fp.coeffs.data() + static_cast<std::size_t>(j) * 3 * (kFoldDegree + 1);
  for (int q = 0; q < 3; ++q) out[q] = estrin<kFoldDegree + 1>(c + q * (kFoldDegree + 1), t);
}

// Contact onset (alpha = 0, theta = pi/2) in corrected (2.9): delta = -(4/3) lambda B, P = -(pi/2) lambda B^2,
// A = 0, with B = beta0, the stable root of (lambda/2)(pi/2) B^2 + (4/3) lambda^2 (pi/2 - 1) B = 1 (GM2007 (2.8)).
// Out of line and not multiversioned: it rounds exactly as MaugisCurve's (exact.cpp).
__attribute__((noinline)) void onset_at(double lambda, double& beta0, double* out) {
  using boost::math::double_constants::pi;
  const double a = 0.25 * pi * lambda, c = 4.0 / 3.0 * lambda * lambda * (half_pi - 1.0);
  beta0 = 2.0 / (c + std::sqrt(c * c + 4.0 * a));
  out[0] = -4.0 / 3.0 * lambda * beta0;
  out[1] = -half_pi * lambda * beta0 * beta0;
  out[2] = 0.0;
}
// The no-contact fold, GM2007 (2.10) at beta* = 8 lambda/(3 pi) (docs/model.md §4); as MaugisCurve rounds it.
__attribute__((noinline)) double no_contact_fold(double lambda, double beta_star) {
  using boost::math::double_constants::pi;
  return 0.5 * beta_star * beta_star - beta_star * beta_star - 2.0 / (pi * lambda);
}

inline __attribute__((always_inline)) CurveStart curve_start_impl(const CurveFamily& f, double lambda,
                                                                  const LambdaPos& pos) {
  using boost::math::double_constants::pi;
  CurveStart r;
  r.beta_star = 8.0 * lambda / (3.0 * pi);
  double beta0, onset[3];
  if (pos.s > 1e-12 && lambda > f.lambda_1) {
    r.no_contact_piece =
        false;  // clearly above lambda_1 (MaugisCurve's beta* < beta0 can only differ within rounding of it)
  } else {
    onset_at(lambda, beta0, onset);
    r.no_contact_piece = r.beta_star < beta0;
  }
  if (r.no_contact_piece) {
    r.delta_l = no_contact_fold(lambda, r.beta_star);
    r.delta_s = onset[0];
    r.P_s = onset[1];
    r.A_s = onset[2];
    return r;
  }
  // The fold on the contact branch, from its panels. Closer to lambda_1 than the panels' start s_lo, the fold
  // leaves onset as its local form says (docs/model.md §4: the fold is at u ~ s past onset, delta_l -
  // delta_onset ~ s^3): P and A linearly, delta cubically in s/s_lo.
  const double s = pos.s, s_lo = f.fold.s_lo;
  double v[3];
  if (s >= s_lo) {
    fold_at(f.fold, pos.xi, v);
  } else {
    onset_at(lambda, beta0, onset);
    double beta0_lo, onset_lo[3];
    onset_at(f.lambda_1 * std::exp(s_lo), beta0_lo, onset_lo);
    fold_at(f.fold, f.fold.xi_lo, v);
    const double x = s / s_lo, pw[3] = {x * x * x, x, x};
    for (int q = 0; q < 3; ++q) v[q] = onset[q] + (v[q] - onset_lo[q]) * pw[q];
  }
  r.delta_l = r.delta_s = v[0];
  r.P_s = v[1];
  r.A_s = v[2];
  return r;
}

inline double larger(double a, double b) noexcept { return a > b ? a : b; }

}  // namespace

CurveStart curve_start(const CurveFamily& f, double lambda, const LambdaPos& pos) {
  return curve_start_impl(f, lambda, pos);
}

namespace {

// ln 2 = kLn2Hi + kLn2Lo (to 1e-26), kLn2Hi with 21 trailing zero bits: k kLn2Hi is exact for |k| < 2^21.
constexpr double kLn2Hi = 0x1.62e42fee00000p-1, kLn2Lo = 0x1.a39ef35793c76p-33;

// The logarithm and exponential of a query without binding, inline. Three libm calls in a chain (ln lambda, its
// exponential, ln s) cost the query about 50 ns: their latency, and the vector registers spilled around each call.
// ln x for a positive normal x: x = 2^e m, m in [1, 2), m = c_j (1 + r) with c_j from m's top 7 bits, |r| < 2^-8;
// ln x = e ln 2 + ln c_j + ln(1 + r), the last by its series to r^6 (truncation |r|^7/7 < 3e-18). Against a long
// double log over 2e7 points: within 1.2e-16 for x in [1/2, 2], 2.1 ulps elsewhere (absolute accuracy is what s and
// xi need; tests/test_table.cpp measures the states).
inline __attribute__((always_inline)) double table_log(const UnboundLayout& u, double x) {
  const std::uint64_t b = bits_of(x);
  const double e = static_cast<double>(static_cast<int>(b >> 52) - 1023);
  const std::size_t j = (b >> 45) & 127;
  const double m = double_of((b & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL);
  const double r = m * u.inv_c[j] - 1.0, r2 = r * r, r4 = r2 * r2;
  const double e_ln2_c = (e * kLn2Hi + u.log_c[j]) + e * kLn2Lo;  // ready before r
  // ln(1 + r) = r + r^2 (-1/2 + r/3) + r^4 ((-1/4 + r/5) - r^2/6), by Estrin's scheme (a short chain).
  return e_ln2_c + ((r + r2 * (-0.5 + r * (1.0 / 3))) + r4 * ((-0.25 + r * 0.2) + r2 * (-1.0 / 6)));
}

// e^x for |x| < 700: x = (k/64) ln 2 + r, |r| <= ln 2/128, e^x = 2^(k>>6) 2^((k&63)/64) e^r, e^r - 1 by its series
// to r^6 (truncation r^7/7! < 2e-20). Within 1.01 ulps (against a long double exp over [-12, 12]).
inline __attribute__((always_inline)) double table_exp(const UnboundLayout& u, double x) {
  constexpr double k_per_x = 0x1.71547652b82fep+6, shift = 0x1.8p52;  // 64/ln 2; 1.5 2^52 rounds to integers
  const double shifted = x * k_per_x + shift, kd = shifted - shift;
  const std::int64_t k = static_cast<std::int64_t>(bits_of(shifted) - bits_of(shift));
  const double r = (x - kd * (kLn2Hi / 64)) - kd * (kLn2Lo / 64), r2 = r * r, r4 = r2 * r2;
  const double expm1_r = (r + r2 * (0.5 + r * (1.0 / 6))) + r4 * ((1.0 / 24 + r * (1.0 / 120)) + r2 * (1.0 / 720));
  const double scale =
      double_of(bits_of(u.exp2_j[static_cast<std::size_t>(k & 63)]) + (static_cast<std::uint64_t>(k >> 6) << 52));
  return scale + scale * expm1_r;
}

// The stencil in the order of UnboundLayout::lanes: 8 adjacent positions from p0. Node n is at position B - n below
// lambda_1 (B = nodes below: the side reversed), B for lambda_1 itself, n above.
ADHROLL_ALWAYS_INLINE std::size_t lane_p0(const CurveFamily& f, const LambdaStencil& st, bool below) {
  if (below) return f.below.count - st.node[kLambdaStencil - 1];  // the stencil's nodes rise in s, their positions fall
  return st.node[0] == 0 ? f.below.count : st.node[0];
}

// The stencil of stencil_impl in the lanes' order (LaneStencil::w[l] for position p0 + l). Its uniform case stays in
// registers: a weight stored as 8 scalars and loaded as one vector would wait for the stores to retire (they cannot
// be forwarded), on the query's critical path.
template <class V>
struct LaneStencil {
  std::size_t p0;
  V w;
};
template <class V>
ADHROLL_ALWAYS_INLINE LaneStencil<V> lane_stencil(const CurveFamily& f, const LambdaPos& pos, Lambda1Side which) {
  const bool below = which == Lambda1Side::below;
  const double r = node_position(f, pos);
  LaneStencil<V> ls;
  if (r < 3.0) {  // next to lambda_1: stencil_impl's stencil in s, reordered
    const LambdaStencil st = stencil_impl(f, pos, which);
    ls.p0 = lane_p0(f, st, below);
    for (std::size_t l = 0; l < kLambdaStencil; ++l) ls.w[l] = st.weight[below ? kLambdaStencil - 1 - l : l];
    return ls;
  }
  // As stencil_impl, on the nodes side.first + k + i: lane l holds node i = l above lambda_1, i = 7 - l below.
  const long k = uniform_first(f.side(which), r);
  ls.w = uniform_weights<V>(r - static_cast<double>(k), below);
  ls.p0 = below ? f.below.count - static_cast<std::size_t>(k) - kLambdaStencil
                : f.above.first + static_cast<std::size_t>(k);
  return ls;
}

// The portable clone's weighted sum of the stencil's 8 nodes' P and A at t: Horner's scheme per node, summed in
// the lanes' order.
template <int N>
ADHROLL_ALWAYS_INLINE void stencil_sum(const double* P, const double* A, std::size_t stride,
                                       const LaneStencil<PortableLanes>& ls, double t, double* out) {
  out[0] = out[1] = 0.0;
  for (std::size_t l = 0; l < kLambdaStencil; ++l) {
    double p = P[(N - 1) * stride + l], a = A[(N - 1) * stride + l];
    for (int k = N - 2; k >= 0; --k) {
      p = p * t + P[k * stride + l];
      a = a * t + A[k * stride + l];
    }
    out[0] += ls.w[l] * p;
    out[1] += ls.w[l] * a;
  }
}

#if ADHROLL_VECTOR_LANES
// The 8 polynomials sum_k c[k stride + l] t^k (l < 8, N terms) side by side, by Estrin's scheme (as estrin above).
template <int N>
ADHROLL_ALWAYS_INLINE Lanes estrin_lanes(const double* c, std::size_t stride, Lanes t) {
  if constexpr (N == 1)
    return load_lanes(c);
  else if constexpr (N == 2)
    return load_lanes(c) + load_lanes(c + stride) * t;
  else {
    constexpr int K = lower_power_of_two(N);
    return estrin_lanes<K>(c, stride, t) + power2<K>(t) * estrin_lanes<N - K>(c + K * stride, stride, t);
  }
}
// sum_l w_l P_l(t) and sum_l w_l A_l(t): the stencil's weighted sum of its nodes' P and A at t.
template <int N>
ADHROLL_ALWAYS_INLINE void stencil_sum(const double* P, const double* A, std::size_t stride,
                                       const LaneStencil<Lanes>& ls, double t, double* out) {
  const Lanes tt = {t, t, t, t, t, t, t, t};
  const Lanes p = estrin_lanes<N>(P, stride, tt) * ls.w, a = estrin_lanes<N>(A, stride, tt) * ls.w;
  // Both sums at once, halving the lanes three times: p's in lanes 0-3, a's in 4-7, then pairs, then one each.
  const Lanes h = __builtin_shufflevector(p, a, 0, 1, 2, 3, 8, 9, 10, 11) +
                  __builtin_shufflevector(p, a, 4, 5, 6, 7, 12, 13, 14, 15);
  const Lanes q = h + __builtin_shufflevector(h, h, 2, 3, 0, 1, 6, 7, 4, 5);
  const Lanes r = q + __builtin_shufflevector(q, q, 1, 0, 3, 2, 5, 4, 7, 6);
  out[0] = r[0];
  out[1] = r[4];
}
#endif

// The lanes of clone K: the vector extension's, but for the portable clone.
#if ADHROLL_VECTOR_LANES
template <HotClone K>
using LanesOf = std::conditional_t<K == HotClone::portable, PortableLanes, Lanes>;
#else
template <HotClone K>
using LanesOf = PortableLanes;
#endif

// The unbound state for octave polynomials of N = degree + 1 terms (unrolled, as binding is).
template <HotClone K, int N>
ADHROLL_ALWAYS_INLINE bool unbound_n(const CurveFamily& f, const UnboundLayout& u, double g, double p, double c,
                                     Branch b, AsperityState& out) {
  // The Maugis scales (docs/model.md §2): lambda^3 = 9 p0^2/(2 pi g) and lambda L = 3 p0/2; D = L^2, F = pi w with
  // w = g p0 (rho units). ln(lambda/lambda_1) from rho = (lambda/lambda_1)^3, lambda and 1/lambda from its
  // exponentials (independent: a short chain), 1/(1.5 p0) off the chain.
  using boost::math::double_constants::pi;
  const double ln_ratio = table_log(u, p * p * u.rho_scale / g) * (1.0 / 3.0);
  const double lambda = f.lambda_1 * table_exp(u, ln_ratio), inv_lambda = u.inv_lambda_1 * table_exp(u, -ln_ratio);
  const double h = 1.5 * p, inv_h = 1.0 / h;
  const double L = h * inv_lambda, inv_L = lambda * inv_h, inv_D = inv_L * inv_L, D = L * L, F = pi * g * p;
  out = AsperityState{c, 0.0, 0.0, 0.0, ContactKind::none};
  if (b == Branch::approach && c < -g) return true;  // c^r = -gammabar
  // s = |ln lambda - ln lambda_1|: its absolute error (~1e-16) moves the fold panels' delta_l by
  // (d delta_l/ds) 1e-16, about an ulp, and the stencil not at all.
  const double s = std::fabs(ln_ratio);
  const LambdaPos pos{s, s > 0 ? table_log(u, s) + s : -HUGE_VAL};
  const CurveStart cs = curve_start_impl(f, lambda, pos);
  if (b == Branch::withdrawal && c < cs.delta_l * D) return true;  // c^l
  // As a bound TableAsperity::state: delta clamped to the fold, the no-contact piece in closed form (GM2007 (2.10)).
  const double delta = larger(c * inv_D, cs.delta_l), y = delta - cs.delta_s;
  if (cs.no_contact_piece && !(y > 0.0)) {
    const double beta = cs.beta_star + std::sqrt(2.0 * (delta - cs.delta_l));
    out = AsperityState{c, -half_pi * lambda * beta * beta * F, 0.0, 0.0, ContactKind::no_contact};
    return true;
  }
  const double yy = larger(y, kYMin);
  const int e = octave_of(yy);
  if (e >= f.octave_hi) return false;  // beyond a table that stops short of max_c_over_rho
  // The stencil's 8 nodes' P and A at y's position in the octave, side by side, then their weighted sum.
  const auto ls = lane_stencil<LanesOf<K>>(f, pos, cs.no_contact_piece ? Lambda1Side::below : Lambda1Side::above);
  const double t = 2.0 * double_of((bits_of(yy) & 0x000FFFFFFFFFFFFFULL) | 0x3FF0000000000000ULL) - 3.0;
  const std::size_t stride = u.n_positions;
  const double* P = u.lanes.data() + static_cast<std::size_t>(e - kOctaveLo) * (kFunctions * N) * stride + ls.p0;
  double pa[kFunctions];
  stencil_sum<N>(P, P + N * stride, stride, ls, t, pa);
  out = AsperityState{c, cs.P_s * F + pa[0] * F, cs.A_s * L + pa[1] * L, 0.0,
                      ContactKind::contact};  // a multiply-add each
  return true;
}

template <HotClone K, int... N>
ADHROLL_ALWAYS_INLINE bool unbound_dispatch(const CurveFamily& f, const UnboundLayout& u, double g, double p, double c,
                                            Branch b, AsperityState& out) {
  bool ok = false;
  const bool found = ((f.degree + 1 == N ? (ok = unbound_n<K, N>(f, u, g, p, c, b, out), true) : false) || ...);
  if (!found) fail(ErrorKind::internal, "octave degree " + std::to_string(f.degree) + " has no query instance");
  return ok;
}

// One entry point per clone, each compiled for its instruction set (detail/family.hpp).
template <HotClone K>
struct UnboundEntry;
#define ADHROLL_UNBOUND_ENTRY(K, TARGET)                                                                          \
  template <>                                                                                                     \
  struct UnboundEntry<K> {                                                                                        \
    TARGET static bool run(const CurveFamily& f, const UnboundLayout& u, double g, double p, double c, Branch b,  \
                           AsperityState& out) {                                                                  \
      return unbound_dispatch<K, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21>(f, u, g, p, c, b, \
                                                                                                out);             \
    }                                                                                                             \
  };
ADHROLL_FOR_EACH_CLONE(ADHROLL_UNBOUND_ENTRY)
#undef ADHROLL_UNBOUND_ENTRY

}  // namespace

bool unbound_state(const CurveFamily& f, const UnboundLayout& u, double g, double p, double c, Branch b,
                   AsperityState& out) {
  return dispatch_hot([&](auto k) { return UnboundEntry<decltype(k)::value>::run(f, u, g, p, c, b, out); });
}

UnboundLayout make_unbound_layout(const CurveFamily& f) {
  UnboundLayout u;
  const std::size_t n = static_cast<std::size_t>(f.degree + 1), nodes = f.n_nodes(), B = f.below.count;
  u.n_positions = nodes;
  u.lanes = DoubleArray(f.coeffs.size());  // every element written below
  for (int e = kOctaveLo; e < f.octave_hi; ++e) {
    double* dst = u.lanes.mutable_data() + static_cast<std::size_t>(e - kOctaveLo) * kFunctions * n * nodes;
    for (std::size_t k = 0; k < kFunctions * n; ++k, dst += nodes)  // written in order, read with a stride
      for (std::size_t position = 0; position < nodes; ++position) {
        const std::size_t node = position < B ? B - position : position == B ? 0 : position;
        dst[position] = f.at(e, node)[k];
      }
  }
  using boost::math::double_constants::pi;
  u.rho_scale = 9.0 / (2.0 * pi * f.lambda_1 * f.lambda_1 * f.lambda_1);
  u.inv_lambda_1 = 1.0 / f.lambda_1;
  // The tables in long double (64-bit mantissa on x86), each entry rounded once.
  for (std::size_t j = 0; j < u.inv_c.size(); ++j) {
    u.inv_c[j] = static_cast<double>(1.0L / (1.0L + (static_cast<long double>(j) + 0.5L) / 128.0L));
    u.log_c[j] = static_cast<double>(-std::log(static_cast<long double>(u.inv_c[j])));
  }
  for (std::size_t j = 0; j < u.exp2_j.size(); ++j)
    u.exp2_j[j] = static_cast<double>(std::exp2(static_cast<long double>(j) / 64.0L));
  return u;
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
      if (!(u > 0))
        fail(ErrorKind::internal, "lambda = " + format_double(c_.lambda()) +
                                      ": the curve's start cannot be followed near y = " + format_double(target));
      if (std::fabs(step) <= 1e-15 * u) break;
    }
    return u;
  }
  /// An upper bound of u at y = target from the local form g(v) ~ 2 a2 v + 3 a3 v^2 (a2 >= 0, a3 > 0).
  double first_guess(double target) const {
    const double v1 = 1e-4, v2 = 2e-4, g1 = g(v1), g2 = g(v2);
    const double a3 = std::max((g2 / v2 - g1 / v1) / (3.0 * (v2 - v1)), 1e-3),
                 a2 = std::max(0.5 * (g1 / v1 - 3.0 * a3 * v1), 0.0);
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
