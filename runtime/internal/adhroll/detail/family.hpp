// The tabulated lambda family of stable-branch curves, in Maugis units, and how a material is bound to it.
// Shared by the generator (which fills and verifies it) and the runtime (which binds and evaluates it), so
// both use the same maps and the same interpolants. tables/README.md describes the design and the
// measurements behind it.
//
// The stable branch at one lambda (docs/model.md §4) has at most two pieces:
//   - a no-contact piece [delta_l, delta_onset] when the fold is on the no-contact branch
//     (lambda < lambda_1 = 0.93795); it has a closed form (GM2007 (2.10)) and is not tabulated;
//   - a contact piece from delta_s (contact onset, or the fold when lambda > lambda_1) into the Hertz tail.
//
// The y axis. The contact piece is stored against y = delta - delta_s in octaves [2^e, 2^(e+1)), one
// polynomial of degree D (12 by default) per octave and function (P = q/F, A = a/L), in t in [-1, 1)
// (y = 2^e (1.5 + t/2)). The octaves are graded geometrically toward the piece start, so that every local
// form there (P - P_s ~ y^(1/2) at the fold and at onset, ~ y^(1/3) where they merge at lambda_1) is
// smooth in every octave: in octave e the singular point y = 0 sits at t = -3, whatever e.
//
// The lambda axis. With s = |ln(lambda/lambda_1)|, the curve at fixed y is analytic in lambda on each side
// of lambda_1, with singularities at a distance ~ max(s, y^(1/3)) from the real axis: as y -> 0 they close
// in on lambda_1 (the fold and onset merge there), and no grid uniform in lambda resolves them. The nodes
// are uniform in xi = ln s + s instead, geometric in s near lambda_1 (spacing proportional to s) and
// uniform in ln(lambda) far from it; node 0 is lambda_1 itself. A material interpolates the octave
// coefficients with an 8-point Lagrange stencil in xi (in s next to lambda_1).
//
// A bound material. Binding turns the family into the material's own cells: 8 per octave (the top 3
// mantissa bits of y), each a degree-5 polynomial in t for q/(E* rho^2) and a/rho (the scales folded in),
// fitted to the interpolated octave polynomial at Chebyshev points. A query computes y, takes the cell from
// y's exponent and top mantissa bits and t from the rest (no root, no division, no search) and evaluates
// two degree-5 polynomials.
//
// Without binding. A state of an arbitrary material evaluates the stencil's octave polynomials directly; the
// piece start comes from closed forms below lambda_1 and from the fold panels above it (FoldPanels).
#pragma once
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/buffer.hpp"

namespace adhroll {
class MaugisCurve;
struct MaugisPoint;
struct AsperityState;
}  // namespace adhroll

/// The hot paths (binding, scalar and batch queries, states without binding) are compiled as four clones, and every
/// call runs the one chosen once per process (hot_clone()):
///   - x86-64-v4 (AVX-512), x86-64-v3 (AVX2, FMA) and the baseline (SSE2): the same code for three instruction
///     sets. v3 and v4 contract multiply-adds into fused ones and give the same bits (every x86-64 CPU since about
///     2013 runs one of them); the baseline multiplies and adds, and may differ from them in the last bits;
///   - portable: the baseline without GCC's vector extensions, the code a compiler without them builds.
/// The CPU picks the widest it runs. ADHROLL_HOT_CLONE=x86-64-v4|x86-64-v3|baseline|portable in the environment
/// picks one instead (read once, at the first hot call; a clone this CPU cannot run is ignored), so that the tests
/// run every clone on any machine (tests/CMakeLists.txt).
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ADHROLL_X86_CLONES 1
#define ADHROLL_TARGET_V4 __attribute__((target("arch=x86-64-v4")))
#define ADHROLL_TARGET_V3 __attribute__((target("arch=x86-64-v3")))
#else
#define ADHROLL_X86_CLONES 0
#endif
/// GCC's vector extensions with __builtin_shufflevector (GCC 12 and later, Clang): the lanes of queries without
/// binding. Without them only the portable clone exists.
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 12)
#define ADHROLL_VECTOR_LANES 1
#else
#define ADHROLL_VECTOR_LANES 0
#endif
#define ADHROLL_ALWAYS_INLINE inline __attribute__((always_inline))

namespace adhroll {
enum class Branch;
}

namespace adhroll::detail {

enum class HotClone { x86_64_v4, x86_64_v3, baseline, portable };

/// "x86-64-v4", "x86-64-v3", "baseline" or "portable" (the values of ADHROLL_HOT_CLONE).
const char* to_string(HotClone k) noexcept;
/// True when this CPU and this build can run clone k.
bool hot_clone_runs_here(HotClone k) noexcept;
/// The active clone, -1 until the first hot call resolves it (constant-initialised, so that reading it needs no
/// guard: one load on the hot path).
inline std::atomic<int> active_hot_clone{-1};
/// Resolves the active clone (ADHROLL_HOT_CLONE, else the CPU's choice) and stores it.
HotClone resolve_hot_clone() noexcept;
/// The clone the hot paths run.
inline HotClone hot_clone() noexcept {
  const int k = active_hot_clone.load(std::memory_order_relaxed);
  return __builtin_expect(k >= 0, 1) ? static_cast<HotClone>(k) : resolve_hot_clone();
}
/// Runs the hot paths on clone k from now on (for tests comparing the clones; not while other threads query).
/// Throws adhroll::Error(bad_argument) if this CPU or build cannot run it.
void set_hot_clone(HotClone k);
/// What hot_clone() runs, for the benchmarks' context: "x86-64-v4 (AVX-512F, FMA)", "x86-64-v3 (AVX2, FMA)",
/// "baseline (SSE2)" or "portable (SSE2, no vector extensions)".
const char* hot_path_isa() noexcept;

template <HotClone K>
using CloneTag = std::integral_constant<HotClone, K>;

/// M(clone, target attribute) for every clone this build compiles: a translation unit defines its entry points
/// once, as a macro, and instantiates it for each clone with this.
#if ADHROLL_X86_CLONES
#define ADHROLL_X86_CLONE_ENTRIES(M)                           \
  M(::adhroll::detail::HotClone::x86_64_v4, ADHROLL_TARGET_V4) \
  M(::adhroll::detail::HotClone::x86_64_v3, ADHROLL_TARGET_V3)
#else
#define ADHROLL_X86_CLONE_ENTRIES(M)
#endif
#if ADHROLL_VECTOR_LANES
#define ADHROLL_BASELINE_CLONE_ENTRY(M) M(::adhroll::detail::HotClone::baseline, )
#else
#define ADHROLL_BASELINE_CLONE_ENTRY(M)
#endif
#define ADHROLL_FOR_EACH_CLONE(M) \
  ADHROLL_X86_CLONE_ENTRIES(M) ADHROLL_BASELINE_CLONE_ENTRY(M) M(::adhroll::detail::HotClone::portable, )

/// f(CloneTag<k>{}) for the active clone k: each caller's clone entry points are picked by one switch.
/// The clones are tested widest first: the CPU's own choice, on every x86-64 CPU since about 2013, costs one
/// load and one predicted branch.
template <class F>
decltype(auto) dispatch_hot(F&& f) {
  const HotClone k = hot_clone();
#if ADHROLL_X86_CLONES
  if (__builtin_expect(k == HotClone::x86_64_v4, 1)) return f(CloneTag<HotClone::x86_64_v4>{});
  if (k == HotClone::x86_64_v3) return f(CloneTag<HotClone::x86_64_v3>{});
#endif
#if ADHROLL_VECTOR_LANES
  if (k == HotClone::baseline) return f(CloneTag<HotClone::baseline>{});
#endif
  return f(CloneTag<HotClone::portable>{});
}

// --- the y axis -----------------------------------------------------------------------------------------

/// Lowest stored octave: [2^-60, 2^-59). Smaller y (including 0) are evaluated at y = 2^-60: y below
/// about ulp(delta_s) carries no information (docs/model.md §11, the fold floor).
constexpr int kOctaveLo = -60;
constexpr double kYMin = 0x1p-60;
constexpr int kFunctions = 2;  ///< P and A, in this order
constexpr int kMaxOctaveDegree = 20;

inline std::uint64_t bits_of(double x) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
inline double double_of(std::uint64_t b) noexcept {
  double x;
  std::memcpy(&x, &b, sizeof x);
  return x;
}
/// Octave e of y >= kYMin (y = 2^e * 1.m).
inline int octave_of(double y) noexcept { return static_cast<int>(bits_of(y) >> 52) - 1023; }
/// y at position t in [-1, 1] of octave e.
inline double y_at(int e, double t) noexcept { return std::ldexp(1.5 + 0.5 * t, e); }

/// The fold floor of a state p (Maugis units) on a piece starting at delta_s: the normalized change of P and
/// A over 8 ulps of delta_s, |d/d delta| * 8 ulp(delta_s). Next to the piece start (the fold, onset, or both
/// at lambda_1) the curve's slope in delta diverges, and the rounded position of delta_s itself limits any
/// method, the exact solve included, to about this; it is ~1e-8 at y = ulp for a square-root start.
double fold_floor(const MaugisPoint& p, double delta_s);

/// Monomial coefficients (ascending) of the polynomial through (t_k, f_k), k < n (distinct t_k, n <= 21),
/// by Newton divided differences.
void interpolate_monomial(int n, const double* t, const double* f, double* mono);

/// n Chebyshev points of the first kind on [-1, 1], descending.
inline double chebyshev_point(int n, int k) noexcept {
  return std::cos(boost::math::double_constants::pi * (k + 0.5) / n);
}

// --- a bound material's cells ---------------------------------------------------------------------------

constexpr int kCellBits = 3;  ///< 8 cells per octave
constexpr int kCellsPerOctave = 1 << kCellBits;
constexpr int kCellDegree = 5;
constexpr int kCellCoeffs = kCellDegree + 1;
constexpr int kCellStride = kFunctions * kCellCoeffs;  ///< (q_k, a_k) interleaved, ascending powers k of t

/// Cell index (relative to the cell of kYMin) and t in [-1, 1) of y >= kYMin, from its bits: the cell is the
/// exponent and the top kCellBits mantissa bits, t the remaining mantissa bits.
struct CellPos {
  std::uint64_t cell;
  double t;
};
inline CellPos cell_of(double y) noexcept {
  const std::uint64_t b = bits_of(y);
  constexpr std::uint64_t base = static_cast<std::uint64_t>(kOctaveLo + 1023) << kCellBits;
  const double v = double_of(((b << (12 + kCellBits)) >> 12) | 0x3FF0000000000000ULL);  // 1.(low bits) in [1, 2)
  return {(b >> (52 - kCellBits)) - base, 2.0 * v - 3.0};
}

/// q and a of one cell at t: the two degree-5 polynomials side by side, by Horner's scheme on interleaved
/// coefficients. GCC and Clang contract each step into a fused multiply-add where the clone has them (x86-64-v3
/// and v4, which give the same bits); the baseline and portable clones multiply and add. Every clone but the
/// portable one steps both polynomials at once, as one 2-lane vector (GCC's vector extensions).
struct QA {
  double q, a;
};
ADHROLL_ALWAYS_INLINE QA eval_cell_portable(const double* c, double t) noexcept {
  double q = c[2 * kCellDegree], a = c[2 * kCellDegree + 1];
  for (int j = kCellDegree - 1; j >= 0; --j) {
    q = q * t + c[2 * j];
    a = a * t + c[2 * j + 1];
  }
  return {q, a};
}
#if defined(__GNUC__)
typedef double Pair __attribute__((vector_size(16)));
ADHROLL_ALWAYS_INLINE QA eval_cell_pair(const double* c, double t) noexcept {
  Pair s, k;
  std::memcpy(&s, c + 2 * kCellDegree, sizeof s);
  const Pair tt = {t, t};
  for (int j = kCellDegree - 1; j >= 0; --j) {
    std::memcpy(&k, c + 2 * j, sizeof k);
    s = s * tt + k;
  }
  return {s[0], s[1]};
}
#endif
template <HotClone K>
ADHROLL_ALWAYS_INLINE QA eval_cell(const double* c, double t) noexcept {
#if defined(__GNUC__)
  if constexpr (K != HotClone::portable) return eval_cell_pair(c, t);
#endif
  return eval_cell_portable(c, t);
}
/// q and a at y >= kYMin on a bound material's cells (y within them: the caller checks).
template <HotClone K>
ADHROLL_ALWAYS_INLINE QA eval_cells(const double* cells, double y) noexcept {
  const CellPos p = cell_of(y);
  return eval_cell<K>(cells + p.cell * kCellStride, p.t);
}

// --- the lambda axis ------------------------------------------------------------------------------------

constexpr int kLambdaStencil = 8;

/// xi = ln s + s of s = |ln(lambda/lambda_1)| > 0, and its inverse (Newton; for the generator and the loader).
inline double xi_of_s(double s) noexcept { return std::log(s) + s; }
double s_of_xi(double xi);

/// The side of lambda_1 a lambda lies on: below it the fold is on the no-contact branch, above it on the contact
/// branch (MaugisCurve::fold_on_no_contact decides, so that the side always matches the piece start).
enum class Lambda1Side { below, above };

/// One side of lambda_1: nodes first .. first+count-1 of the family, at xi = xi_lo + j*xi_step, on the side
/// where lambda < lambda_1 (below) or > lambda_1 (above).
struct LambdaSide {
  std::size_t first = 0, count = 0;
};

/// The fold above lambda_1 (the contact piece's start there): delta_l, P and A as polynomials of degree d in
/// xi, one per panel [xi_lo + j*width, xi_lo + (j+1)*width), in t in [-1, 1). For queries without binding
/// (AsperityTable::approach/withdrawal of a material), which need the fold's position to an ulp or two: the slope
/// of the curve in delta diverges there (below lambda_1 the start, contact onset, has a closed form).
constexpr int kFoldDegree = 8;  ///< of the fold panels (the format's: the loader checks it)
struct FoldPanels {
  double xi_lo = 0, width = 0;
  double s_lo = 0, inv_width = 0;  ///< s at xi_lo, 1/width
  DoubleArray coeffs;              ///< [n_panels][3][kFoldDegree + 1]: delta_l, P, A; monomial in t
  std::size_t n_panels() const noexcept { return coeffs.size() / (3 * static_cast<std::size_t>(kFoldDegree + 1)); }
};

/// What queries without binding read besides the family, derived from it when the first such query comes
/// (make_unbound_layout; a table builds it once, detail/table_data.hpp): the octave coefficients again, ordered so
/// that a stencil's 8 nodes are 8 adjacent doubles for every coefficient, and the tables of the queries' inline
/// logarithm and exponential (detail/family.cpp).
struct UnboundLayout {
  /// [n_octaves][kFunctions][degree + 1][n_nodes]: coefficient k of function fn in octave e at node position j, the
  /// positions ordered by lambda: the below side reversed (s falling), lambda_1, the above side (s rising).
  DoubleArray lanes;
  std::size_t n_positions = 0;
  double rho_scale = 0;             ///< 9/(2 pi lambda_1^3): (lambda/lambda_1)^3 = rho_scale p0bar^2/gammabar
  double inv_lambda_1 = 0;          ///< 1/lambda_1
  std::array<double, 128> inv_c{};  ///< ln: 1/c_j, c_j = 1 + (j + 1/2)/128 rounded
  std::array<double, 128> log_c{};  ///< ln: -ln(inv_c_j)
  std::array<double, 64> exp2_j{};  ///< exp: 2^(j/64)
};

struct CurveFamily {
  double lambda_1 = 0;      ///< node 0, the fold switch
  double log_lambda_1 = 0;  ///< ln(lambda_1)
  double xi_lo = 0, xi_step = 0, inv_xi_step = 0;
  LambdaSide below, above;
  std::vector<double> lambda;  ///< [n_nodes]: lambda_1, then below (s rising), then above (s rising)
  int degree = 12;             ///< polynomial degree per octave
  int octave_hi = 0;           ///< octaves kOctaveLo .. octave_hi - 1
  /// [n_octaves][n_nodes][kFunctions][degree + 1]: monomial coefficients in t of P - P_s and A - A_s (the
  /// curve relative to its start, which binding adds back exactly), Maugis units.
  DoubleArray coeffs;

  std::size_t n_nodes() const noexcept { return lambda.size(); }
  int n_octaves() const noexcept { return octave_hi - kOctaveLo; }
  std::size_t node_stride() const noexcept { return static_cast<std::size_t>(kFunctions * (degree + 1)); }
  const double* at(int octave, std::size_t node) const noexcept {
    return coeffs.data() + (static_cast<std::size_t>(octave - kOctaveLo) * n_nodes() + node) * node_stride();
  }
  double* at(int octave, std::size_t node) noexcept {
    return coeffs.mutable_data() + (static_cast<std::size_t>(octave - kOctaveLo) * n_nodes() + node) * node_stride();
  }
  FoldPanels fold;

  const LambdaSide& side(Lambda1Side s) const noexcept { return s == Lambda1Side::below ? below : above; }
  /// lambda of node j of a side (the generator's nodes; the loader checks the stored ones against it).
  double side_lambda(Lambda1Side s, std::size_t j) const;
};

/// The interpolation stencil of one lambda: node indices and weights.
struct LambdaStencil {
  std::array<std::size_t, kLambdaStencil> node;  // filled by lambda_stencil (no zeroing on the hot path)
  std::array<double, kLambdaStencil> weight;
};

/// Where lambda sits on the family's axis: s = |ln(lambda/lambda_1)| and xi = ln s + s (-inf at lambda_1).
struct LambdaPos {
  double s, xi;
};
LambdaPos lambda_pos(const CurveFamily& f, double lambda);

/// The stencil of lambda on one side of lambda_1. Lagrange in xi, shifted inwards at the side's far end; next to
/// lambda_1 (s below the side's 4th node) Lagrange in s on lambda_1 and the side's first 7 nodes.
LambdaStencil lambda_stencil(const CurveFamily& f, const LambdaPos& pos, Lambda1Side side);
inline LambdaStencil lambda_stencil(const CurveFamily& f, double lambda, Lambda1Side side) {
  return lambda_stencil(f, lambda_pos(f, lambda), side);
}

/// The conversion of one octave polynomial (degree d) into its 8 cells: for each function, out = M v with
/// M [kCellsPerOctave * kCellCoeffs][d + 1] stored column by column (t^k of the octave polynomial).
struct CellMap {
  int degree = -1;
  std::vector<double> columns;  ///< [d + 1][kCellsPerOctave * kCellCoeffs]
};
CellMap make_cell_map(int degree);

/// A bound material's cells for octaves kOctaveLo .. octave_top - 1: [n_octaves * 8][kCellStride]: the
/// interpolated curve relative to its start plus the material's exact start (P, A of `start`), q scaled by
/// q_scale and a by a_scale.
DoubleArray bind_cells(const CurveFamily& f, const CellMap& m, const LambdaStencil& st, int octave_top,
                       const MaugisPoint& start, double q_scale, double a_scale);

/// An upper bound of y = delta - delta_s over materials with c/D <= c_over_D_max and lambda in
/// [lambda_min, lambda_max]: delta_s >= delta_l >= delta_r - beta*^2/2 = -2/(pi lambda) - (8 lambda/(3 pi))^2/2.
inline double y_max_bound(double c_over_D_max, double lambda_min, double lambda_max) noexcept {
  using boost::math::double_constants::pi;
  const double b = 8.0 * lambda_max / (3.0 * pi);
  return c_over_D_max + 2.0 / (pi * lambda_min) + 0.5 * b * b + 1.0;
}

// --- queries without binding -------------------------------------------------------------------------

/// What a query needs of a material's curve, in Maugis units: the piece start (delta_s, P_s, A_s), the fold
/// delta_l, and the no-contact piece's closed form below lambda_1 (GM2007 (2.10); docs/model.md §3-§4).
struct CurveStart {
  bool no_contact_piece;  ///< the fold is on the no-contact branch (beta* < beta0), as MaugisCurve decides
  double delta_s, P_s, A_s, delta_l, beta_star;
};
CurveStart curve_start(const CurveFamily& f, double lambda, const LambdaPos& pos);

/// The state of a material (gammabar, p0bar inside the table's domain, c valid) on branch b without binding: as a
/// bound TableAsperity computes it, with the piece start from curve_start and the stencil's octave polynomials
/// evaluated directly (from u, the family's make_unbound_layout). Returns false if y lies beyond the family's last
/// octave (the caller solves exactly).
bool unbound_state(const CurveFamily& f, const UnboundLayout& u, double g, double p, double c, Branch b,
                   AsperityState& out);
/// The layout unbound_state reads, from the family.
UnboundLayout make_unbound_layout(const CurveFamily& f);

// --- the exact curve (the generator's nodes and the tests' reference) -----------------------------------

/// Start of the tabulated contact piece of a curve: delta_s and the contact parameter theta there.
struct PieceStart {
  double delta_s;
  double theta;
};
PieceStart piece_start(const MaugisCurve& c);

/// The octave coefficients of one curve (Maugis units, relative to its start), written to out + (e - kOctaveLo) *
/// out_stride for e in [kOctaveLo, octave_hi), each kFunctions * (degree + 1) doubles. Exact values at Chebyshev points
/// of every octave, interpolated at the positions y = (delta_s + y_k) - delta_s that the runtime will compute for them;
/// below 2^-10, where that subtraction starts to lose y's digits, the curve is followed in its parameter instead (y
/// from a quadrature of d delta/d theta). Throws adhroll::Error naming lambda if the stable branch is not monotone.
void fit_curve(const MaugisCurve& c, int degree, int octave_hi, double* out, std::size_t out_stride);

}  // namespace adhroll::detail
