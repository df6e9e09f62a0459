// The Lennard-Jones family: its layout, the mu stencil, a material's interpolated curve and its analysis
// (adhroll/detail/lj_family.hpp; docs/model.md §15).
#include "adhroll/detail/lj_family.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll::detail::lj {

Layout default_layout(int v_octaves) {
  Layout l;
  // N: u = -sigma from 0 (the switch, where nothing is singular) to 2^11 (the far field, past the tail's cut).
  l.bounds[0] = {0.0, 0.25, 0.5, 1.0};
  for (int e = 1; e <= 11; ++e) l.bounds[0].push_back(std::ldexp(1.0, e));
  // T: u = H0 - 1 from 1/2 down to 0, graded towards 0 where, at large mu, the contact spreads at a centre gap
  // within 1e-2 of eps.
  l.bounds[1] = {0.0};
  for (int e = -21; e <= -1; ++e) l.bounds[1].push_back(std::ldexp(1.0, e));
  // C: v = sigma - sigma_a, graded towards the traction's onset, then octaves into the Hertz tail.
  l.bounds[2] = {0.0};
  for (int e = -8; e <= v_octaves; ++e) l.bounds[2].push_back(std::ldexp(1.0, e));
  return l;
}

double coordinate_of(const Layout& l, int piece, std::size_t panel, double tau) noexcept {
  const std::vector<double>& b = l.bounds[static_cast<std::size_t>(piece)];
  return b[panel] + 0.5 * (tau + 1.0) * (b[panel + 1] - b[panel]);
}

MuStencil mu_stencil(const Family& f, double mu) noexcept {
  // Lagrange in ln mu on kMuStencil uniform nodes around mu (the family extends kMuStencil/2 nodes past the
  // domain on each side, so inside it the stencil is centred; the clamp only guards the ends).
  const double r = (std::log(mu) - f.log_mu_lo) / f.log_mu_step;
  long k = static_cast<long>(std::floor(r)) - (kMuStencil / 2 - 1);
  k = std::clamp(k, 0L, static_cast<long>(f.mu.size()) - kMuStencil);
  MuStencil st;
  st.first = static_cast<std::size_t>(k);
  const double x = r - static_cast<double>(k);
  for (int i = 0; i < kMuStencil; ++i) {
    double w = 1.0;
    for (int j = 0; j < kMuStencil; ++j)
      if (j != i) w *= (x - j) / static_cast<double>(i - j);
    st.weight[static_cast<std::size_t>(i)] = w;
  }
  return st;
}

Curve interpolate(const Family& f, double mu) {
  const MuStencil st = mu_stencil(f, mu);
  Curve c;
  c.mu = mu;
  c.degree = f.degree;
  c.layout = &f.layout;
  const std::size_t n = f.layout.panels() * f.stride();
  c.coeffs.assign(n, 0.0);
  for (int i = 0; i < kMuStencil; ++i) {
    const double w = st.weight[static_cast<std::size_t>(i)];
    const double* src = f.at(st.first + static_cast<std::size_t>(i), 0);
    for (std::size_t k = 0; k < n; ++k) c.coeffs[k] += w * src[k];
    c.sigma_a += w * f.sigma_a[st.first + static_cast<std::size_t>(i)];
  }
  return c;
}

namespace {

std::string at_mu(const Curve& c) {
  return "the Lennard-Jones table's curve at mu = " + detail::format_double(c.mu) + ": ";
}

/// The stored panel and piece of ordered panel i, and d tau/d kappa there.
struct Where {
  std::size_t panel;
  int piece;
  double dtau;
};
Where where(const Layout& l, std::size_t i) noexcept {
  const std::size_t nN = l.panels(0), nT = l.panels(1);
  if (i < nN) return {nN - 1 - i, 0, -2.0};  // N and T are crossed from their far ends (their u falls)
  if (i < nN + nT) return {nN + (nN + nT - 1 - i), 1, -2.0};
  return {i, 2, 2.0};
}

}  // namespace

void Curve::eval(double kappa, double* v, double* d) const noexcept {
  const std::size_t n = panels();
  std::size_t i = kappa <= 0 ? 0 : static_cast<std::size_t>(kappa);
  if (i >= n) i = n - 1;
  const Where w = where(*layout, i);
  const double s = kappa - static_cast<double>(i);
  const double tau = w.dtau > 0 ? 2.0 * s - 1.0 : 1.0 - 2.0 * s;
  const int m = degree + 1;
  const double* c = coeffs.data() + w.panel * static_cast<std::size_t>(kTableFunctions * m);
  for (int fn = 0; fn < kTableFunctions; ++fn) {
    const double* a = c + fn * m;
    double p = a[m - 1], dp = 0.0;
    for (int k = m - 2; k >= 0; --k) {
      dp = dp * tau + p;
      p = p * tau + a[k];
    }
    v[fn] = p;
    if (d) d[fn] = dp * w.dtau;
  }
}

CurvePoint point_at(const Curve& c, double kappa) noexcept {
  double v[kTableFunctions];
  c.eval(kappa, v);
  // A^2 is stored as 0 before sigma_a and is >= 0 after it up to rounding of the fit.
  return CurvePoint{kappa, v[0], v[1], kappa > c.kappa_C() && v[2] > 0.0 ? std::sqrt(v[2]) : 0.0};
}

namespace {

constexpr int kSamples = 48;  // per panel, to bracket the roots of d delta and dP (each a polynomial of degree 11)

double d_delta(const Curve& c, double kappa) {
  double v[kTableFunctions], d[kTableFunctions];
  c.eval(kappa, v, d);
  return d[0];
}
double d_P(const Curve& c, double kappa) {
  double v[kTableFunctions], d[kTableFunctions];
  c.eval(kappa, v, d);
  return d[1];
}

/// Roots of g (d delta or dP along kappa) with a sign change from - to + (rising) or either, over the whole
/// curve; each bracketed between samples and refined by TOMS 748 to 52 bits.
template <class G>
std::vector<double> roots(const Curve& c, G g, bool minima_only) {
  std::vector<double> out;
  const std::size_t n = c.panels();
  double k0 = 0.0, g0 = g(c, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (int j = 1; j <= kSamples; ++j) {
      const double k1 = static_cast<double>(i) + static_cast<double>(j) / kSamples;
      // The panel's end sample is taken on the panel itself (its polynomial), not the next one.
      const double g1 = g(c, j == kSamples ? std::nextafter(k1, 0.0) : k1);
      const bool change = minima_only ? (g0 < 0 && g1 > 0) : ((g0 > 0) != (g1 > 0));
      if (change && g0 != 0.0) {
        const auto f = [&](double k) { return g(c, k); };
        out.push_back(
            bracketed_root(f, k0, k1, g0, g1, boost::math::tools::eps_tolerance<double>(52), RootPick::midpoint));
      }
      k0 = k1;
      g0 = g1;
    }
  return out;
}

/// integral of P d delta over kappa in [a, b]: Gauss-Legendre per ordered panel, exact for the polynomials (degree
/// up to 2 * 20 - 1 < 2 * 24).
double work(const Curve& c, double a, double b) {
  using G = boost::math::quadrature::gauss<double, 24>;
  double sum = 0.0;
  for (double lo = a; lo < b;) {
    const double hi = std::min(b, std::floor(lo) + 1.0);
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    sum += G::integrate(
               [&](double t) {
                 const double k = std::min(mid + half * t, std::nextafter(std::floor(lo) + 1.0, 0.0));
                 double v[kTableFunctions], d[kTableFunctions];
                 c.eval(k, v, d);
                 return v[1] * d[0];
               },
               -1.0, 1.0) *
           half;
    lo = hi;
  }
  return sum;
}

struct Segment {
  double lo, hi;  // kappa
  bool rising;
};

/// The loss: the closed integral of P d delta, approach minus withdrawal. The two paths share the far field and
/// the deep contact, where the integral of P d delta reaches ~1e13 (P ~ delta^(3/2) up to delta_max): those parts
/// are left out exactly (each piece of kappa counts up-paths minus down-paths covering it), or their rounding
/// would swamp a loss of order 1.
double loop_work(const Curve& c, const std::vector<std::pair<double, double>>& up,
                 const std::vector<std::pair<double, double>>& down) {
  std::vector<double> cuts;
  for (const auto* path : {&up, &down})
    for (const auto& [lo, hi] : *path) {
      cuts.push_back(lo);
      cuts.push_back(hi);
    }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  const auto covered = [](const std::vector<std::pair<double, double>>& path, double k) {
    int n = 0;
    for (const auto& [lo, hi] : path) n += lo < k && k < hi ? 1 : 0;
    return n;
  };
  double dw = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    const int weight = covered(up, mid) - covered(down, mid);
    if (weight != 0) dw += weight * work(c, cuts[i], cuts[i + 1]);
  }
  return dw;
}

}  // namespace

double solve_piece(const Curve& c, const PathPiece& p, double delta) {
  if (delta <= p.lo.delta) return p.lo.kappa;
  if (delta >= p.hi.delta) return p.hi.kappa;
  // delta(kappa) rises on the piece: bracket by the panels it spans, then Newton inside the bracket.
  double lo = p.lo.kappa, hi = p.hi.kappa;
  for (double k = std::floor(lo) + 1.0; k < hi; k += 1.0) {
    double v[kTableFunctions];
    c.eval(std::nextafter(k, 0.0), v);
    if (v[0] >= delta) {
      hi = std::nextafter(k, 0.0);
      break;
    }
    lo = k;
  }
  double vl[kTableFunctions], vh[kTableFunctions];
  c.eval(lo, vl);
  c.eval(hi, vh);
  return bracketed_newton(
      [&](double k) {
        double v[kTableFunctions], d[kTableFunctions];
        c.eval(k, v, d);
        return std::pair<double, double>(v[0] - delta, d[0]);
      },
      lo, hi, vl[0] - delta, vh[0] - delta, 0.5 * (lo + hi));
}

Analysis analyse(const Curve& c) {
  Analysis a;
  const double end = static_cast<double>(c.panels());
  // Turning points and the monotone segments between them.
  const std::vector<double> folds = roots(c, d_delta, false);
  for (double k : folds) a.turning_points.push_back(point_at(c, k));
  std::vector<Segment> seg;
  double k0 = 0.0;
  for (std::size_t i = 0; i <= folds.size(); ++i) {
    const double k1 = i < folds.size() ? folds[i] : std::nextafter(end, 0.0);
    seg.push_back({k0, k1, point_at(c, k0).delta < point_at(c, k1).delta});
    k0 = k1;
  }
  const auto landing = [&](std::size_t s, double delta) {
    PathPiece p{point_at(c, seg[s].lo), point_at(c, seg[s].hi), false, false};
    return point_at(c, solve_piece(c, p, delta));
  };
  // The paths, as in the exact model (LennardJonesCurve): kappa intervals visited, in order.
  std::vector<std::pair<double, double>> up, down;
  const std::size_t n = seg.size();
  double from = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    if (!seg[j].rising) continue;
    if (j + 1 == n) {
      up.emplace_back(from, seg[j].hi);
      break;
    }
    const CurvePoint f = point_at(c, seg[j].hi);
    std::size_t k = j + 1;
    while (k < n && !(seg[k].rising && point_at(c, seg[k].hi).delta > f.delta)) ++k;
    if (k == n) fail(ErrorKind::internal, at_mu(c) + "an approach jump has nowhere to land");
    const CurvePoint l = landing(k, f.delta);
    up.emplace_back(from, f.kappa);
    a.jumps.emplace_back(f, l);
    from = l.kappa;
    j = k - 1;
  }
  const std::size_t n_in = a.jumps.size();
  double to = seg.back().hi;
  for (std::size_t j = n; j-- > 0;) {
    if (!seg[j].rising) continue;
    if (j == 0) {
      down.emplace_back(seg[0].lo, to);
      break;
    }
    const CurvePoint f = point_at(c, seg[j].lo);
    std::size_t k = j;
    while (k-- > 0)
      if (seg[k].rising && point_at(c, seg[k].lo).delta < f.delta) break;
    if (k == static_cast<std::size_t>(-1))
      fail(ErrorKind::internal, at_mu(c) + "a withdrawal jump has nowhere to land");
    const CurvePoint l = landing(k, f.delta);
    down.emplace_back(f.kappa, to);
    a.jumps.emplace_back(f, l);
    to = l.kappa;
    j = k + 1;
  }
  std::reverse(down.begin(), down.end());
  if (n_in > 0) {
    a.delta_r = a.jumps.front().first.delta;
    a.jump_in = a.jumps.front().second;
  }
  if (a.jumps.size() > n_in) {
    a.delta_l = a.jumps.back().first.delta;
    a.jump_out = a.jumps.back().first;
  }
  a.dw = loop_work(c, up, down);
  // The pieces in delta, split where the traction's sign change appears (a ~ sqrt there).
  const double kc = c.kappa_C();
  const auto pieces = [&](const std::vector<std::pair<double, double>>& iv) {
    std::vector<PathPiece> out;
    for (const auto& [lo, hi] : iv) {
      const bool fold_lo = std::find(folds.begin(), folds.end(), lo) != folds.end();
      const bool fold_hi = std::find(folds.begin(), folds.end(), hi) != folds.end();
      if (lo < kc && kc < hi) {
        out.push_back({point_at(c, lo), point_at(c, kc), fold_lo, true});
        out.push_back({point_at(c, kc), point_at(c, hi), true, fold_hi});
      } else {
        out.push_back({point_at(c, lo), point_at(c, hi), fold_lo || lo == kc, fold_hi || hi == kc});
      }
    }
    return out;
  };
  a.approach = pieces(up);
  a.withdrawal = pieces(down);
  // The pull-off: the least P at a local minimum of P or at an end.
  a.pull_off = point_at(c, 0.0);
  for (double k : roots(c, d_P, true)) {
    const CurvePoint p = point_at(c, k);
    if (p.P < a.pull_off.P) a.pull_off = p;
  }
  const CurvePoint last = point_at(c, std::nextafter(end, 0.0));
  if (last.P < a.pull_off.P) a.pull_off = last;
  return a;
}

}  // namespace adhroll::detail::lj
