#include "adhroll/asperity.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/family.hpp"

namespace adhroll {

namespace {
using boost::math::double_constants::half_pi;
}

TableAsperity::TableAsperity(const Material& m) : material_(m), curve_(m.lambda()) {
  const MaugisScales& s = m.scales();
  D_ = s.D_over_rho;
  inv_D_ = 1.0 / s.D_over_rho;
  F_ = s.F_over_Estar_rho2;
  L_ = s.L_over_rho;
  delta_s_ = detail::piece_start(curve_).delta_s;
  delta_l_ = curve_.delta_l();
  c_l_ = delta_l_ * D_;
  beta_star_ = curve_.beta_star();
  p_no_contact_ = -half_pi * curve_.lambda();
  no_contact_piece_ = curve_.fold_on_no_contact();
}

void TableAsperity::bind(const detail::CurveFamily& f, const detail::CellMap& m) {
  // The cells reach y = c/D - delta_s at c = max_c_over_rho (the top octave holding it), or the family's
  // last octave if that is lower: beyond it, state() solves the exact model.
  const double y_top = max_c_over_rho * inv_D_ - delta_s_;
  const int octave_top = std::min(detail::octave_of(std::fmax(y_top, detail::kYMin)) + 1, f.octave_hi);
  auto cells = std::make_shared<const std::vector<double>>(
      detail::bind_cells(f, m, detail::lambda_stencil(f, curve_.lambda(), curve_.fold_on_no_contact()), octave_top,
                         curve_.contact(detail::piece_start(curve_).theta), F_, L_));
  cell_data_ = cells->data();
  n_cells_ = cells->size() / detail::kCellStride;
  max_c_cells_ =
      static_cast<std::uint64_t>(detail::octave_of(std::fmax(y_top, detail::kYMin)) + 1 - detail::kOctaveLo) *
      detail::kCellsPerOctave;
  cells_ = std::move(cells);
}

AsperityState TableAsperity::landing() const noexcept {
  const MaugisPoint& p = curve_.landing();
  return AsperityState{c_r(), p.P * F_, p.A * L_, p.B * L_, p.kind};
}

void TableAsperity::bad_c(double c) const {
  detail::fail(ErrorKind::bad_argument, "c/rho = " + detail::format_double(c) +
                                            " is outside the supported range (-inf, " +
                                            detail::format_double(max_c_over_rho) + "]");
}

namespace {
/// The larger of two numbers that are not NaN: one maxsd (std::fmax is a libm call, for NaN's sake).
inline double larger(double a, double b) noexcept { return a > b ? a : b; }
/// Finite and <= max (NaN fails both comparisons).
inline bool c_valid(double c) noexcept { return c <= TableAsperity::max_c_over_rho && c >= -DBL_MAX; }
}  // namespace

AsperityState TableAsperity::exact_state(double c, double delta) const {
  const MaugisPoint p = curve_.stable(delta);
  return AsperityState{c, p.P * F_, p.A * L_, 0.0, p.kind};
}

// Inlined into the multiversioned callers below.
inline __attribute__((always_inline)) AsperityState TableAsperity::state(double c) const {
  // delta of an interacting c: interaction is decided on c itself, and c/D may land an ulp below delta_l
  // (clamped as the exact model does).
  const double delta = larger(c * inv_D_, delta_l_);
  const double y = delta - delta_s_;
  if (no_contact_piece_ && !(y > 0.0)) {
    // No-contact branch, closed form (GM2007 (2.10)): beta = beta* + sqrt(2 (delta - delta_l)), A = 0.
    const double b = beta_star_ + std::sqrt(2.0 * (delta - delta_l_));
    return AsperityState{c, p_no_contact_ * b * b * F_, 0.0, 0.0, ContactKind::no_contact};
  }
  // The cell from y's bits (detail/family.hpp); y below 2^-60 (the fold floor) is evaluated at 2^-60.
  const detail::CellPos p = detail::cell_of(larger(y, detail::kYMin));
  if (p.cell >= n_cells_) return exact_state(c, delta);  // no cells (exact fallback), or beyond the table's c_max
  const detail::QA v = detail::eval_cell(cell_data_ + p.cell * detail::kCellStride, p.t);
  return AsperityState{c, v.q, v.a, 0.0, ContactKind::contact};
}

bool TableAsperity::solved_exactly(double c) const noexcept {
  if (!cells_) return true;
  const double y = larger(c * inv_D_, delta_l_) - delta_s_;
  return y > 0.0 && detail::cell_of(larger(y, detail::kYMin)).cell >= n_cells_;
}

ADHROLL_HOT_CLONES AsperityState TableAsperity::lookup(double c, double threshold) const {
  if (!c_valid(c)) bad_c(c);
  if (c < threshold) return AsperityState{c, 0, 0, 0, ContactKind::none};
  return state(c);
}

// Not multiversioned themselves: Clang clones only functions not used before their definition (the
// header's q_r ... use these).
AsperityState TableAsperity::approach(double c) const { return lookup(c, c_r()); }
AsperityState TableAsperity::withdrawal(double c) const { return lookup(c, c_l_); }

ADHROLL_HOT_CLONES void TableAsperity::check_batch(const double* c, std::size_t n) const {
  if (n > 0 && c == nullptr) detail::fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
  // One vectorizable pass (a count, not a branch); only a failure looks for the first bad value.
  std::size_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) bad += !(c[i] <= max_c_over_rho) | !(c[i] >= -DBL_MAX);
  if (bad == 0) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!c_valid(c[i])) bad_c(c[i]);
}

namespace {
// The batch loop for a material whose cells reach max_c_over_rho: every c is looked up, without branches
// (c below the threshold is looked up at y = 0 and replaced by 0). NoContact: lambda < lambda_1, with the
// closed-form no-contact piece for y <= 0. The same arithmetic as TableAsperity::state, so the same bits.
// Second: what goes into the second array beside q (nothing, the contact radius a, or the slope dq/dc).
struct BatchMaterial {
  const double* cells;
  double inv_D, delta_l, delta_s, beta_star, p_no_contact, F;
};
enum class Second { none, area, slope };
template <bool NoContact, Second Out>
inline __attribute__((always_inline)) void batch_cells(const BatchMaterial& m, const double* c, std::size_t n,
                                                       double* q, double* a, double threshold) {
  // Blocks of 64: the cells and positions of a block first (a loop that vectorizes), then the cells'
  // polynomials (indexed loads: one state at a time).
  constexpr std::size_t kBlock = 64;
  std::uint64_t cell[kBlock];
  double t[kBlock], dt_dc[kBlock];
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock) {
    const std::size_t nb = std::min(kBlock, n - i0);
    for (std::size_t j = 0; j < nb; ++j) {
      const double y = larger(c[i0 + j] * m.inv_D, m.delta_l) - m.delta_s;
      const double yc = larger(y, detail::kYMin);
      const detail::CellPos p = detail::cell_of(yc);
      cell[j] = p.cell * detail::kCellStride;
      t[j] = p.t;
      if (Out == Second::slope) {
        // On cell j of octave e, y = 2^e (1 + (j + (t + 1)/2) 2^-kCellBits): dt/dy = 2^(kCellBits + 1 - e),
        // from y's exponent bits; dy/dc = 1/D where neither clamp acts.
        const std::uint64_t two_pow = (2 * 1023 + detail::kCellBits + 1 - (detail::bits_of(yc) >> 52)) << 52;
        const bool moves = c[i0 + j] * m.inv_D > m.delta_l && y > detail::kYMin;
        dt_dc[j] = moves ? detail::double_of(two_pow) * m.inv_D : 0.0;
      }
    }
    for (std::size_t j = 0; j < nb; ++j) {
      const std::size_t i = i0 + j;
      const double* k = m.cells + cell[j];
      const detail::QA v = detail::eval_cell(k, t[j]);
      double qi = v.q, ai = v.a;
      if (Out == Second::slope) {  // dq/dt by Horner beside eval_cell's q (ascending q_k at k[2 k])
        double s = k[2 * detail::kCellDegree], d = 0.0;
        for (int r = detail::kCellDegree - 1; r >= 0; --r) {
          d = d * t[j] + s;
          s = s * t[j] + k[2 * r];
        }
        ai = d * dt_dc[j];
      }
      if (NoContact) {
        const double delta = larger(c[i] * m.inv_D, m.delta_l);
        if (!(delta - m.delta_s > 0.0)) {
          const double r = std::sqrt(2.0 * (delta - m.delta_l));
          const double b = m.beta_star + r;
          qi = m.p_no_contact * b * b * m.F;
          // GM2007 (2.10): q = p b^2 F, b = beta* + r, r = sqrt(2 (delta - delta_l)): dq/d delta = 2 p b F/r.
          ai = Out == Second::slope ? (c[i] * m.inv_D > m.delta_l ? 2.0 * m.p_no_contact * b * m.F / r * m.inv_D : 0.0)
                                    : 0.0;
        }
      }
      const bool on = c[i] >= threshold;
      q[i] = on ? qi : 0.0;
      if (Out != Second::none) a[i] = on ? ai : 0.0;
    }
  }
}
}  // namespace

ADHROLL_HOT_CLONES void TableAsperity::batch(const double* c, std::size_t n, double* q, double* a,
                                             double threshold) const {
  if (q && cells_ && n_cells_ == max_c_cells_) {
    const BatchMaterial m{cell_data_, inv_D_, delta_l_, delta_s_, beta_star_, p_no_contact_, F_};
    if (a)
      no_contact_piece_ ? batch_cells<true, Second::area>(m, c, n, q, a, threshold)
                        : batch_cells<false, Second::area>(m, c, n, q, a, threshold);
    else
      no_contact_piece_ ? batch_cells<true, Second::none>(m, c, n, q, a, threshold)
                        : batch_cells<false, Second::none>(m, c, n, q, a, threshold);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    AsperityState s{c[i], 0.0, 0.0, 0.0, ContactKind::none};
    if (c[i] >= threshold) s = state(c[i]);
    if (q) q[i] = s.q_over_Estar_rho2;
    if (a) a[i] = s.a_over_rho;
  }
}

ADHROLL_HOT_CLONES void TableAsperity::slope_batch(const double* c, std::size_t n, double* q, double* dq_dc) const {
  if (cells_ && n_cells_ == max_c_cells_) {
    const BatchMaterial m{cell_data_, inv_D_, delta_l_, delta_s_, beta_star_, p_no_contact_, F_};
    no_contact_piece_ ? batch_cells<true, Second::slope>(m, c, n, q, dq_dc, c_l_)
                      : batch_cells<false, Second::slope>(m, c, n, q, dq_dc, c_l_);
    return;
  }
  // Without cells reaching max_c_over_rho (the exact fallback): the states, and no interpolant to differentiate.
  batch(c, n, q, nullptr, c_l_);
  for (std::size_t i = 0; i < n; ++i) dq_dc[i] = c[i] >= c_l_ ? std::numeric_limits<double>::quiet_NaN() : 0.0;
}

void TableAsperity::withdrawal_slope(const double* c, std::size_t n, double* q, double* dq_dc) const {
  check_batch(c, n);
  slope_batch(c, n, q, dq_dc);
}

void TableAsperity::approach(const double* c, std::size_t n, double* q, double* a) const {
  check_batch(c, n);
  batch(c, n, q, a, c_r());
}

void TableAsperity::withdrawal(const double* c, std::size_t n, double* q, double* a) const {
  check_batch(c, n);
  batch(c, n, q, a, c_l_);
}

}  // namespace adhroll
