// LJTable (open, embedded, bind) and LJTableAsperity: a material's Lennard-Jones curve from the table, its paths
// tabulated in c as cells, and the queries (adhroll/lj_table.hpp; tables/README.md).
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cfloat>
#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/family.hpp"
#include "adhroll/lj_table.hpp"
#include "lj_table_data.hpp"

extern "C" {
extern const unsigned char adhroll_lj_table_begin[];
extern const unsigned char adhroll_lj_table_end[];
}

namespace adhroll {

namespace lj = detail::lj;
using boost::math::double_constants::pi;

namespace {

/// delta -> kappa on one path piece, for many rising targets: the piece's panels bracketed once.
class Inverter {
 public:
  Inverter(const lj::Curve& c, const lj::PathPiece& p) : c_(c), p_(p) {
    for (double k = std::floor(p.lo.kappa) + 1.0; k < p.hi.kappa; k += 1.0) {
      double v[lj::kTableFunctions];
      c.eval(std::nextafter(k, 0.0), v);  // the panel's own end
      ends_.push_back({k, v[0]});
    }
  }
  double operator()(double delta) const {
    // The panel holding delta (delta rises with kappa on the piece), then bracketed Newton in it.
    auto it = std::lower_bound(ends_.begin(), ends_.end(), delta,
                               [](const std::pair<double, double>& e, double d) { return e.second < d; });
    const double lo = it == ends_.begin() ? p_.lo.kappa : std::prev(it)->first;
    const double hi = it == ends_.end() ? p_.hi.kappa : std::nextafter(it->first, 0.0);
    lj::PathPiece q{lj::point_at(c_, lo), lj::point_at(c_, hi), false, false};
    return lj::solve_piece(c_, q, delta);
  }

 private:
  const lj::Curve& c_;
  const lj::PathPiece& p_;
  std::vector<std::pair<double, double>> ends_;  // (kappa at a panel end inside the piece, delta there)
};

constexpr int kCellOctaves = -detail::kOctaveLo;  // y = |c/eps - anchor|/length in [2^-60, 1]
constexpr std::uint64_t kCellsPerPiece = static_cast<std::uint64_t>(kCellOctaves) * detail::kCellsPerOctave;

}  // namespace

LJTableAsperity::LJTableAsperity(const Material& m, const lj::TableData& t)
    : material_(m),
      mu_(tabor_mu(m.gamma_bar(), m.p0_bar())),
      eps_(lj_range_over_rho(m.gamma_bar())),
      inv_eps_(1.0 / eps_),
      delta_cut_(t.domain.delta_cut),
      c_max_(std::min(max_c_over_rho, t.domain.delta_max * eps_)) {
  const lj::Curve c = lj::interpolate(t.family, mu_);
  const lj::Analysis an = lj::analyse(c);
  // Scales (rho units): c = Delta eps, q = P pi w rho with w/(E* rho) = gammabar p0bar, a = A sqrt(rho eps).
  const double F = pi * m.work_over_Estar_rho(), A = std::sqrt(eps_);
  const auto state = [&](const lj::CurvePoint& p) {
    return AsperityState{p.delta * eps_, p.P * F, p.A * A, 0.0,
                         p.A > 0 ? ContactKind::contact : ContactKind::no_contact};
  };
  if (an.delta_r) c_r_ = *an.delta_r * eps_;
  if (an.delta_l) c_l_ = *an.delta_l * eps_;
  if (an.jump_in) jump_in_ = state(*an.jump_in);
  if (an.jump_out) jump_out_ = state(*an.jump_out);
  dw_ = an.dw * F * eps_;
  pull_off_ = an.pull_off.P * F;
  // Each path piece in cells, graded towards its ends.
  auto cells = std::make_shared<std::vector<double>>();
  double tc[detail::kCellCoeffs], fq[detail::kCellCoeffs], fa[detail::kCellCoeffs], mq[detail::kCellCoeffs],
      ma[detail::kCellCoeffs];
  for (int j = 0; j < detail::kCellCoeffs; ++j) tc[j] = detail::chebyshev_point(detail::kCellCoeffs, j);
  const auto tabulate = [&](const lj::PathPiece& p, std::vector<Piece>& out) {
    const Inverter inv(c, p);
    const auto add = [&](double lo, double hi, bool at_lo) {
      const double len = hi - lo, anchor = at_lo ? lo : hi, sign = at_lo ? 1.0 : -1.0;
      out.push_back(Piece{lo, anchor, sign / len, cells->size() / detail::kCellStride, kCellsPerPiece});
      for (std::uint64_t cell = 0; cell < kCellsPerPiece; ++cell) {
        const int e = detail::kOctaveLo + static_cast<int>(cell / detail::kCellsPerOctave);
        const int sub = static_cast<int>(cell % detail::kCellsPerOctave);
        for (int j = 0; j < detail::kCellCoeffs; ++j) {
          // y at t of this cell (detail::cell_of: the top 3 mantissa bits pick the cell, the rest give t).
          const double y = std::ldexp(1.0 + (sub + 0.5 * (tc[j] + 1.0)) / detail::kCellsPerOctave, e);
          const lj::CurvePoint s = lj::point_at(c, inv(anchor + sign * y * len));
          fq[j] = s.P * F;
          fa[j] = s.A * A;
        }
        detail::interpolate_monomial(detail::kCellCoeffs, tc, fq, mq);
        detail::interpolate_monomial(detail::kCellCoeffs, tc, fa, ma);
        for (int j = 0; j < detail::kCellCoeffs; ++j) {
          cells->push_back(mq[j]);
          cells->push_back(ma[j]);
        }
      }
    };
    // Both ends graded (split at the middle), except at the curve's deep end, where the Hertz tail is a power law
    // in the octaves of the distance from the piece's start. An end that is neither a turning point nor the onset
    // still needs the grading: a landing or a jump-out's far state lies next to the turning point it came from.
    const double lo = p.lo.delta, hi = p.hi.delta;
    if (p.hi.kappa >= std::nextafter(static_cast<double>(c.panels()), 0.0)) {
      add(lo, hi, true);
    } else {
      add(lo, 0.5 * (lo + hi), true);
      add(0.5 * (lo + hi), hi, false);
    }
  };
  for (const lj::PathPiece& p : an.approach) tabulate(p, approach_);
  for (const lj::PathPiece& p : an.withdrawal) tabulate(p, withdrawal_);
  cells_ = std::move(cells);
  cell_data_ = cells_->data();
}

void LJTableAsperity::bad_c(double c) const {
  detail::fail(ErrorKind::bad_argument, "c/rho = " + detail::format_double(c) +
                                            " is outside the supported range (-inf, " + detail::format_double(c_max_) +
                                            "]");
}

AsperityState LJTableAsperity::lookup(double c, const Piece* pieces, std::size_t n) const {
  if (!(c <= c_max_ && c >= -DBL_MAX)) bad_c(c);
  const double d = c * inv_eps_;
  if (d < delta_cut_) return AsperityState{c, 0.0, 0.0, 0.0, ContactKind::none};
  // The piece: the deep one (the last, where most states of a packing lie) by one comparison, else a search from
  // the far field.
  std::size_t k = n - 1;
  if (d < pieces[k].lo) {
    k = 0;
    while (k + 1 < n && d >= pieces[k + 1].lo) ++k;
  }
  const Piece& p = pieces[k];
  const double y = (d - p.anchor) * p.dir;  // in (0, 1]: the distance from the anchor over the piece's length
  detail::CellPos cp = detail::cell_of(y > detail::kYMin ? y : detail::kYMin);
  if (cp.cell >= p.cells) cp = {p.cells - 1, 1.0};  // y = 1: the piece's far end
  const detail::QA v =
      detail::eval_cell<detail::HotClone::baseline>(cell_data_ + (p.offset + cp.cell) * detail::kCellStride, cp.t);
  const double a = v.a > 0.0 ? v.a : 0.0;
  return AsperityState{c, v.q, a, 0.0, a > 0.0 ? ContactKind::contact : ContactKind::no_contact};
}

AsperityState LJTableAsperity::approach(double c) const { return lookup(c, approach_.data(), approach_.size()); }
AsperityState LJTableAsperity::withdrawal(double c) const { return lookup(c, withdrawal_.data(), withdrawal_.size()); }

void LJTableAsperity::check_batch(const double* c, std::size_t n) const {
  if (n > 0 && c == nullptr) detail::fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
  for (std::size_t i = 0; i < n; ++i)
    if (!(c[i] <= c_max_ && c[i] >= -DBL_MAX)) bad_c(c[i]);
}

void LJTableAsperity::approach(const double* c, std::size_t n, double* q, double* a) const {
  check_batch(c, n);
  for (std::size_t i = 0; i < n; ++i) {
    const AsperityState s = lookup(c[i], approach_.data(), approach_.size());
    if (q) q[i] = s.q_over_Estar_rho2;
    if (a) a[i] = s.a_over_rho;
  }
}

void LJTableAsperity::withdrawal(const double* c, std::size_t n, double* q, double* a) const {
  check_batch(c, n);
  for (std::size_t i = 0; i < n; ++i) {
    const AsperityState s = lookup(c[i], withdrawal_.data(), withdrawal_.size());
    if (q) q[i] = s.q_over_Estar_rho2;
    if (a) a[i] = s.a_over_rho;
  }
}

// ---------------------------------------------------------------------------------------------------------

LJTable LJTable::open(const std::string& path) {
  return LJTable(std::make_shared<const lj::TableData>(lj::load_table(h5::File::open_read(path))));
}

LJTable LJTable::from_image(const void* data, std::size_t size, const std::string& name) {
  return LJTable(std::make_shared<const lj::TableData>(
      lj::load_table(h5::File::open_image(data, size, name, h5::ImageBytes::borrowed))));
}

LJTable LJTable::embedded() {
  static const LJTable table = [] {
    const std::size_t n = static_cast<std::size_t>(adhroll_lj_table_end - adhroll_lj_table_begin);
    if (n == 0)
      detail::fail(ErrorKind::bad_table,
                   "embedded:lennard_jones: this build embeds no Lennard-Jones table (tables/lennard_jones.h5 was "
                   "missing at configure time)");
    return LJTable::from_image(adhroll_lj_table_begin, n, "embedded:lennard_jones");
  }();
  return table;
}

const LJTableInfo& LJTable::info() const noexcept { return data_->info; }
const LJTableDomain& LJTable::domain() const noexcept { return data_->domain; }

LJTableAsperity LJTable::asperity(double g, double p) const {
  const Material m(g, p);
  const double mu = tabor_mu(g, p);
  const LJTableDomain& d = data_->domain;
  if (!(mu >= d.mu_min && mu <= d.mu_max))
    detail::fail(ErrorKind::out_of_domain,
                 "gamma/(p0 rho) = " + detail::format_double(g) + ", p0/E* = " + detail::format_double(p) +
                     " give Tabor's mu = " + detail::format_double(mu) +
                     ", outside the Lennard-Jones table's domain [" + detail::format_double(d.mu_min) + ", " +
                     detail::format_double(d.mu_max) + "] (ExactLJAsperity solves mu in [" +
                     detail::format_double(LennardJonesCurve::mu_min) + ", " +
                     detail::format_double(LennardJonesCurve::mu_max) + "])");
  return LJTableAsperity(m, *data_);
}

}  // namespace adhroll
