#include "adhroll/asperity.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include <boost/math/constants/constants.hpp>

#include "adhroll/detail/buffer.hpp"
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
  const detail::Lambda1Side side =
      curve_.fold_on_no_contact() ? detail::Lambda1Side::below : detail::Lambda1Side::above;
  auto cells = std::make_shared<const detail::DoubleArray>(
      detail::bind_cells(f, m, detail::lambda_stencil(f, curve_.lambda(), side), octave_top,
                         curve_.contact(detail::piece_start(curve_).theta), F_, L_));
  cell_data_ = cells->data();
  n_cells_ = cells->size() / detail::kCellStride;
  max_c_cells_ =
      static_cast<std::uint64_t>(detail::octave_of(std::fmax(y_top, detail::kYMin)) + 1 - detail::kOctaveLo) *
      detail::kCellsPerOctave;
  cells_ = std::move(cells);
}

std::size_t TableAsperity::memory_bytes() const noexcept { return cells_ ? cells_->size() * sizeof(double) : 0; }

AsperityState TableAsperity::landing() const noexcept {
  const MaugisPoint& p = curve_.landing();
  return AsperityState{c_r(), p.P * F_, p.A * L_, p.B * L_, p.kind};
}

AsperityState TableAsperity::jump_out_state() const noexcept {
  const MaugisPoint& p = curve_.fold();
  return AsperityState{c_l_, p.P * F_, p.A * L_, p.B * L_, p.kind};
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

bool TableAsperity::solved_exactly(double c) const noexcept {
  if (!cells_) return true;
  const double y = larger(c * inv_D_, delta_l_) - delta_s_;
  return y > 0.0 && detail::cell_of(larger(y, detail::kYMin)).cell >= n_cells_;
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
template <detail::HotClone K, bool NoContact, Second Out>
ADHROLL_ALWAYS_INLINE void batch_cells(const BatchMaterial& m, const double* c, std::size_t n, double* q, double* a,
                                       double threshold) {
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
      const detail::QA v = detail::eval_cell<K>(k, t[j]);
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

namespace detail {

// The hot paths of TableAsperity for clone K (detail/family.hpp), inlined into each clone's entry points below.
struct TableAsperityKernels {
  // The stable state at c >= the branch's threshold: the contact piece from the cells, the no-contact piece in
  // closed form, the exact model without cells or beyond them.
  template <HotClone K>
  static ADHROLL_ALWAYS_INLINE AsperityState state(const TableAsperity& a, double c) {
    // delta of an interacting c: interaction is decided on c itself, and c/D may land an ulp below delta_l
    // (clamped as the exact model does).
    const double delta = larger(c * a.inv_D_, a.delta_l_);
    const double y = delta - a.delta_s_;
    if (a.no_contact_piece_ && !(y > 0.0)) {
      // No-contact branch, closed form (GM2007 (2.10)): beta = beta* + sqrt(2 (delta - delta_l)), A = 0.
      const double b = a.beta_star_ + std::sqrt(2.0 * (delta - a.delta_l_));
      return AsperityState{c, a.p_no_contact_ * b * b * a.F_, 0.0, 0.0, ContactKind::no_contact};
    }
    // The cell from y's bits (detail/family.hpp); y below 2^-60 (the fold floor) is evaluated at 2^-60.
    const CellPos p = cell_of(larger(y, kYMin));
    if (p.cell >= a.n_cells_) return a.exact_state(c, delta);  // no cells (exact fallback), or beyond the table
    const QA v = eval_cell<K>(a.cell_data_ + p.cell * kCellStride, p.t);
    return AsperityState{c, v.q, v.a, 0.0, ContactKind::contact};
  }

  // The checked scalar query: c validated, no interaction below the threshold (c^r or c^l), else state(c).
  template <HotClone K>
  static ADHROLL_ALWAYS_INLINE AsperityState lookup(const TableAsperity& a, double c, double threshold) {
    if (!c_valid(c)) a.bad_c(c);
    if (c < threshold) return AsperityState{c, 0, 0, 0, ContactKind::none};
    return state<K>(a, c);
  }

  static ADHROLL_ALWAYS_INLINE void check_batch(const TableAsperity& a, const double* c, std::size_t n) {
    if (n > 0 && c == nullptr) fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
    // One vectorizable pass (a count, not a branch); only a failure looks for the first bad value.
    std::size_t bad = 0;
    for (std::size_t i = 0; i < n; ++i) bad += !(c[i] <= TableAsperity::max_c_over_rho) | !(c[i] >= -DBL_MAX);
    if (bad == 0) return;
    for (std::size_t i = 0; i < n; ++i)
      if (!c_valid(c[i])) a.bad_c(c[i]);
  }

  template <HotClone K>
  static ADHROLL_ALWAYS_INLINE void batch(const TableAsperity& t, const double* c, std::size_t n, double* q, double* a,
                                          double threshold) {
    if (q && t.cells_ && t.n_cells_ == t.max_c_cells_) {
      const BatchMaterial m{t.cell_data_, t.inv_D_, t.delta_l_, t.delta_s_, t.beta_star_, t.p_no_contact_, t.F_};
      if (a)
        t.no_contact_piece_ ? batch_cells<K, true, Second::area>(m, c, n, q, a, threshold)
                            : batch_cells<K, false, Second::area>(m, c, n, q, a, threshold);
      else
        t.no_contact_piece_ ? batch_cells<K, true, Second::none>(m, c, n, q, a, threshold)
                            : batch_cells<K, false, Second::none>(m, c, n, q, a, threshold);
      return;
    }
    for (std::size_t i = 0; i < n; ++i) {
      AsperityState s{c[i], 0.0, 0.0, 0.0, ContactKind::none};
      if (c[i] >= threshold) s = state<K>(t, c[i]);
      if (q) q[i] = s.q_over_Estar_rho2;
      if (a) a[i] = s.a_over_rho;
    }
  }

  template <HotClone K>
  static ADHROLL_ALWAYS_INLINE void slope_batch(const TableAsperity& t, const double* c, std::size_t n, double* q,
                                                double* dq_dc) {
    if (t.cells_ && t.n_cells_ == t.max_c_cells_) {
      const BatchMaterial m{t.cell_data_, t.inv_D_, t.delta_l_, t.delta_s_, t.beta_star_, t.p_no_contact_, t.F_};
      t.no_contact_piece_ ? batch_cells<K, true, Second::slope>(m, c, n, q, dq_dc, t.c_l_)
                          : batch_cells<K, false, Second::slope>(m, c, n, q, dq_dc, t.c_l_);
      return;
    }
    // Without cells reaching max_c_over_rho (the exact fallback): the states, and no interpolant to differentiate.
    batch<K>(t, c, n, q, nullptr, t.c_l_);
    for (std::size_t i = 0; i < n; ++i) dq_dc[i] = c[i] >= t.c_l_ ? std::numeric_limits<double>::quiet_NaN() : 0.0;
  }
};

}  // namespace detail

namespace {

// One entry point per clone, each compiled for its instruction set (detail/family.hpp).
template <detail::HotClone K>
struct Entry;
#define ADHROLL_TABLE_ENTRY(K, TARGET)                                                                             \
  template <>                                                                                                      \
  struct Entry<K> {                                                                                                \
    using X = detail::TableAsperityKernels;                                                                        \
    TARGET static AsperityState lookup(const TableAsperity& t, double c, double threshold) {                       \
      return X::lookup<K>(t, c, threshold);                                                                        \
    }                                                                                                              \
    TARGET static void batch(const TableAsperity& t, const double* c, std::size_t n, double* q, double* a,         \
                             double threshold) {                                                                   \
      X::check_batch(t, c, n);                                                                                     \
      X::batch<K>(t, c, n, q, a, threshold);                                                                       \
    }                                                                                                              \
    TARGET static void slope_batch(const TableAsperity& t, const double* c, std::size_t n, double* q, double* d) { \
      X::check_batch(t, c, n);                                                                                     \
      X::slope_batch<K>(t, c, n, q, d);                                                                            \
    }                                                                                                              \
  };
ADHROLL_FOR_EACH_CLONE(ADHROLL_TABLE_ENTRY)
#undef ADHROLL_TABLE_ENTRY

}  // namespace

AsperityState TableAsperity::approach(double c) const {
  return detail::dispatch_hot([&](auto k) { return Entry<decltype(k)::value>::lookup(*this, c, c_r()); });
}

AsperityState TableAsperity::withdrawal(double c) const {
  return detail::dispatch_hot([&](auto k) { return Entry<decltype(k)::value>::lookup(*this, c, c_l_); });
}

void TableAsperity::withdrawal_slope(const double* c, std::size_t n, double* q, double* dq_dc) const {
  detail::dispatch_hot([&](auto k) { Entry<decltype(k)::value>::slope_batch(*this, c, n, q, dq_dc); });
}

void TableAsperity::approach(const double* c, std::size_t n, double* q, double* a) const {
  detail::dispatch_hot([&](auto k) { Entry<decltype(k)::value>::batch(*this, c, n, q, a, c_r()); });
}

void TableAsperity::withdrawal(const double* c, std::size_t n, double* q, double* a) const {
  detail::dispatch_hot([&](auto k) { Entry<decltype(k)::value>::batch(*this, c, n, q, a, c_l_); });
}

}  // namespace adhroll
