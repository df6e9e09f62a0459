// The tabulated lambda family of stable-branch curves, in Maugis units, and its interpolation.
// Shared by the generator (which fills and verifies it) and the runtime (which evaluates it), so both
// use the same maps and the same interpolant.
//
// The stable branch of the curve at one lambda (docs/model.md §4) has at most two pieces:
//   - a no-contact piece [delta_l, delta_onset] when the fold is on the no-contact branch
//     (lambda < 0.93795); it has a closed form and is not tabulated;
//   - a contact piece starting at delta_s (= delta_onset, or delta_l when the fold is on the contact
//     branch) and running into the Hertz tail.
// The contact piece is tabulated on a uniform grid in x = (delta - delta_s)^(1/6). This one map makes
// every local behaviour at the piece's start polynomial in x: the fold, P - P_l ~ (delta - delta_l)^(1/2)
// = x^3; contact onset, A ~ (delta - delta_onset)^(1/2) = x^3 (the kink in a); and their confluence at
// lambda = 0.93795, where delta - delta_l ~ alpha^3, i.e. A ~ x^2. The stored values are scaled by the
// Hertz growth, Pt = P/(1+w)^3 and At = A/(1+w) with w = x^3 = sqrt(delta - delta_s), so that they tend
// to constants in the tail. Each node stores (Pt, dPt/dx, At, dAt/dx); derivatives come from the closed
// forms by the chain rule (no finite differences). Interpolation: cubic Hermite in x, and
// kLambdaStencil-point Lagrange in log(lambda) within each lambda piece. The lambda axis is split at the
// landing switch 0.65519 and leaves a gap around the fold switch 0.93795 (there the fold and onset merge
// on a scale no fixed grid resolves: a material in the gap binds its own exact curve); each piece is
// uniform in log(lambda) with its end points as nodes.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace adhroll {
class MaugisCurve;
}

namespace adhroll::detail {

/// Node layout: values of one node next to each other (docs/design.md: no search, contiguous nodes).
enum NodeComponent : std::size_t { kPt = 0, kdPt = 1, kAt = 2, kdAt = 3, kComponents = 4 };

struct LambdaPiece {
  double log_lambda_lo, log_lambda_hi;  ///< ends, both nodes
  std::size_t first;                    ///< index of the first node in the family
  std::size_t count;                    ///< nodes in this piece (>= kLambdaStencil)
};

struct CurveFamily {
  std::vector<double> lambda;            ///< [n_lambda] nodes, piece after piece, increasing in each
  std::vector<LambdaPiece> pieces;       ///< split at lambda_2, with a gap around lambda_1
  double x_step = 0;                     ///< uniform step of x = (delta - delta_s)^(1/6)
  std::size_t n_x = 0;                   ///< nodes per curve, x_j = j * x_step
  std::vector<double> nodes;             ///< [n_lambda][n_x][kComponents], row-major
  double delta_max = 0;                  ///< largest delta - delta_s covered: (x_step (n_x-1))^6
  double fold_band = 1;                  ///< lambda in [l1/band, l1*band] is not tabulated (exact curve)
  double exact_zone_band = 1;            ///< lambda in [l1/band, l1*band] solves exactly for x < zone_x
  double exact_zone_x = 0;

  const double* node(std::size_t i_lambda, std::size_t j) const {
    return nodes.data() + (i_lambda * n_x + j) * kComponents;
  }
};

/// w = x^3 = sqrt(delta - delta_s); the Hertz scalings of P and A.
inline double hertz_scale_P(double w) { const double s = 1.0 + w; return s * s * s; }
inline double hertz_scale_A(double w) { return 1.0 + w; }

/// Cube root of w >= 0 for the hot path: a bit-level first guess (within ~3%) and two Halley steps
/// (cubic convergence: 3e-2 -> 1e-5 -> 1e-15), max relative error 7e-15 (tested); twice as fast as
/// std::cbrt. Tiny and zero w take std::cbrt (the guess needs a normal double).
inline double fast_cbrt(double w) {
  if (!(w > 1e-290)) return std::cbrt(w);
  std::uint64_t b;
  std::memcpy(&b, &w, sizeof b);
  b = b / 3 + 0x2a9f7893782da1ceULL;  // exponent / 3, with the bias restored
  double x;
  std::memcpy(&x, &b, sizeof x);
  for (int k = 0; k < 2; ++k) {
    const double t = x * x * x;
    x *= (t + 2.0 * w) / (2.0 * t + w);
  }
  return x;
}

/// x of a penetration on the contact piece: (delta - delta_s)^(1/6).
inline double x_of(double y) { return fast_cbrt(std::sqrt(y)); }

/// Converts (P, dP/dy, A, dA/dy) at y = delta - delta_s > 0 to a stored node (Pt, dPt/dx, At, dAt/dx).
/// dy/dx = 6 x^5.
inline std::array<double, kComponents> make_node(double x, double P, double dP_dy, double A, double dA_dy) {
  const double w = x * x * x, dw_dx = 3.0 * x * x, dy_dx = 6.0 * x * x * x * x * x;
  const double sP = hertz_scale_P(w), sA = hertz_scale_A(w);
  const double dP_dx = dP_dy * dy_dx, dA_dx = dA_dy * dy_dx;
  return {P / sP, (dP_dx - 3.0 * P * dw_dx / (1.0 + w)) / sP, A / sA, (dA_dx - A * dw_dx / (1.0 + w)) / sA};
}

/// Cubic Hermite on one cell: f0, f1 values; d0, d1 derivatives already multiplied by the cell width.
inline double hermite(double t, double f0, double d0, double f1, double d1) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * f0 + (t3 - 2 * t2 + t) * d0 + (-2 * t3 + 3 * t2) * f1 + (t3 - t2) * d1;
}

/// Points of the Lagrange stencil in log(lambda).
constexpr int kLambdaStencil = 6;

/// The lambda-interpolation stencil: kLambdaStencil node indices in one piece and their weights.
struct LambdaStencil {
  std::size_t first = 0, count = 0;
  std::array<double, kLambdaStencil> weight{};
};

/// Index of the piece holding log_lambda, or pieces.size() if outside. At a switch (a shared end),
/// the upper piece is chosen.
inline std::size_t piece_of(const CurveFamily& f, double log_lambda) {
  for (std::size_t p = f.pieces.size(); p-- > 0;)
    if (log_lambda >= f.pieces[p].log_lambda_lo && log_lambda <= f.pieces[p].log_lambda_hi) return p;
  return f.pieces.size();
}

/// Lagrange stencil of kLambdaStencil points in log(lambda) inside piece p, centred on the cell that
/// holds log_lambda and shifted inwards at the piece's ends (uniform nodes, computed index, no search).
inline LambdaStencil lambda_stencil(const CurveFamily& f, std::size_t p, double log_lambda) {
  const LambdaPiece& pc = f.pieces[p];
  const double du = (pc.log_lambda_hi - pc.log_lambda_lo) / static_cast<double>(pc.count - 1);
  const double s = (log_lambda - pc.log_lambda_lo) / du;
  constexpr long half = kLambdaStencil / 2;
  long k = static_cast<long>(std::floor(s)) - (half - 1);
  if (k < 0) k = 0;
  if (k > static_cast<long>(pc.count) - kLambdaStencil) k = static_cast<long>(pc.count) - kLambdaStencil;
  LambdaStencil st;
  st.first = pc.first + static_cast<std::size_t>(k);
  st.count = kLambdaStencil;
  const double r = s - static_cast<double>(k);  // position in node units relative to node k
  for (int i = 0; i < kLambdaStencil; ++i) {
    double w = 1.0;
    for (int j = 0; j < kLambdaStencil; ++j)
      if (j != i) w *= (r - j) / static_cast<double>(i - j);
    st.weight[static_cast<std::size_t>(i)] = w;
  }
  return st;
}

/// Fills `out` ([n_x][kComponents], derivatives pre-multiplied by x_step) with the curve at the
/// stencil's lambda.
inline void interpolate_curve(const CurveFamily& f, const LambdaStencil& st, double* out) {
  const std::size_t n = f.n_x * kComponents;
  for (std::size_t k = 0; k < n; ++k) out[k] = 0.0;
  for (std::size_t i = 0; i < st.count; ++i) {
    const double* src = f.nodes.data() + (st.first + i) * n;
    const double w = st.weight[i];
    for (std::size_t k = 0; k < n; ++k) out[k] += w * src[k];
  }
  for (std::size_t j = 0; j < f.n_x; ++j) {
    out[j * kComponents + kdPt] *= f.x_step;
    out[j * kComponents + kdAt] *= f.x_step;
  }
}

/// P and A at y = delta - delta_s >= 0 on a curve filled by interpolate_curve (or a node row with
/// derivatives pre-multiplied). y must satisfy y <= delta_max.
struct PA { double P, A; };
inline PA eval_curve(const double* curve, std::size_t n_x, double inv_x_step, double y) {
  const double w = std::sqrt(y), x = fast_cbrt(w);
  const double s = x * inv_x_step;
  std::size_t j = static_cast<std::size_t>(s);
  if (j > n_x - 2) j = n_x - 2;
  const double t = s - static_cast<double>(j);
  const double* a = curve + j * kComponents;
  const double* b = a + kComponents;
  return {hermite(t, a[kPt], a[kdPt], b[kPt], b[kdPt]) * hertz_scale_P(w),
          hermite(t, a[kAt], a[kdAt], b[kAt], b[kdAt]) * hertz_scale_A(w)};
}

/// Start of the tabulated contact piece of a curve: delta_s and the contact parameter theta there.
struct PieceStart {
  double delta_s;
  double theta;
};
PieceStart piece_start(const MaugisCurve& c);

/// Exact nodes j in [j0, j1) of curve c on the grid x_j = j * x_step, written to out[(j-j0)*4 ...]
/// (raw d/dx, not multiplied by x_step). Throws adhroll::Error naming lambda and x if the stable
/// branch's parameter is not strictly monotone in c over the nodes.
void exact_nodes(const MaugisCurve& c, double x_step, std::size_t j0, std::size_t j1, double* out);

}  // namespace adhroll::detail
