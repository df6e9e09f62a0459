// The Lennard-Jones solver's meshes: panel layouts, Gauss-Legendre nodes and the ring-kernel matrix
// (adhroll/detail/lj_solver.hpp; docs/model.md §15).
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>
#include <cmath>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/lj_solver.hpp"

namespace adhroll::detail::lj {

namespace {

using boost::math::double_constants::pi;

/// Gauss-Legendre nodes (ascending) and weights on [-1, 1] from Boost's tables (which hold one half).
template <int N>
void gauss_table(std::vector<double>& t, std::vector<double>& w) {
  using G = boost::math::quadrature::gauss<double, N>;
  const auto& a = G::abscissa();
  const auto& b = G::weights();
  t.assign(N, 0.0);
  w.assign(N, 0.0);
  const int half = N / 2;  // even N: a[0] > 0
  for (int i = 0; i < half; ++i) {
    t[half + i] = a[i];
    t[half - 1 - i] = -a[i];
    w[half + i] = w[half - 1 - i] = b[i];
  }
}

void gauss_nodes(int order, std::vector<double>& t, std::vector<double>& w) {
  switch (order) {
    case 8: return gauss_table<8>(t, w);
    case 12: return gauss_table<12>(t, w);
    case 16: return gauss_table<16>(t, w);
    case 20: return gauss_table<20>(t, w);
    default: fail(ErrorKind::internal, "Gauss-Legendre order " + std::to_string(order) + " is not tabulated");
  }
}

/// The nodes and barycentric weights of one order, shared.
struct Rule {
  std::vector<double> t, w, bary;
};
const Rule& rule(int order) {
  static std::mutex m;
  static std::map<int, Rule> rules;
  std::lock_guard<std::mutex> lock(m);
  auto it = rules.find(order);
  if (it != rules.end()) return it->second;
  Rule r;
  gauss_nodes(order, r.t, r.w);
  r.bary.resize(r.t.size());
  for (std::size_t j = 0; j < r.t.size(); ++j) {
    double p = 1.0;
    for (std::size_t k = 0; k < r.t.size(); ++k)
      if (k != j) p *= r.t[j] - r.t[k];
    r.bary[j] = 1.0 / p;
  }
  return rules.emplace(order, std::move(r)).first->second;
}

/// Lagrange basis values at t in [-1, 1] (barycentric form).
void basis_values(const Rule& r, double t, double* l) {
  const std::size_t n = r.t.size();
  double s = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    if (t == r.t[j]) {
      for (std::size_t k = 0; k < n; ++k) l[k] = k == j ? 1.0 : 0.0;
      return;
    }
    l[j] = r.bary[j] / (t - r.t[j]);
    s += l[j];
  }
  for (std::size_t j = 0; j < n; ++j) l[j] /= s;
}

/// The ring kernel (4/pi) K(k) s/(x + s), k = 2 sqrt(x s)/(x + s): the displacement at x of a unit pressure on
/// the ring at s, per unit ring width (Johnson 1985, eq. 3.96 axisymmetric form). K(k) = R_F(0, k'^2, 1) with
/// k' = |x - s|/(x + s) formed directly, so that it keeps its precision next to the logarithmic singularity.
double ring_kernel(double x, double s) {
  if (x == 0.0) return 2.0;  // K(0) = pi/2
  const double kp = std::fabs(x - s) / (x + s);
  if (!(kp * kp > 0.0)) return 0.0;  // s == x: a measure-zero point of an integrable singularity
  return 4.0 / pi * boost::math::ellint_rf(0.0, kp * kp, 1.0) * s / (x + s);
}

/// Adds integral of ring_kernel(x, s) l_j(s) ds over [lo, hi] (a part of panel [a, b]) to out[j], by 16-point
/// Gauss-Legendre.
void add_interval(const Rule& panel, const Rule& q16, double x, double a, double b, double lo, double hi, double* out) {
  const double hw = 0.5 * (hi - lo), c = 0.5 * (hi + lo);
  double l[32];
  for (std::size_t i = 0; i < q16.t.size(); ++i) {
    const double s = c + hw * q16.t[i];
    const double f = ring_kernel(x, s) * hw * q16.w[i];
    basis_values(panel, (2.0 * s - a - b) / (b - a), l);
    for (std::size_t j = 0; j < panel.t.size(); ++j) out[j] += f * l[j];
  }
}

/// The same over [c, e] (either order), graded geometrically towards c, where the singularity sits at distance
/// d >= 0 beyond c: sub-intervals [c + (e - c) q^(k+1), c + (e - c) q^k], q = 0.2, each of which sees the
/// singularity at least a quarter of its width away, until the remainder lies within d (then one more interval)
/// or is below 1e-16 of the panel (an integrable log singularity contributes ~1e-15 of it there).
void add_graded(const Rule& panel, const Rule& q16, double x, double a, double b, double c, double e, double d,
                double* out) {
  const double L = e - c, q = 0.2;
  double f = 1.0;
  for (int k = 0; k < 64; ++k) {
    const double len = std::fabs(L) * f;
    if (len <= d) {
      add_interval(panel, q16, x, a, b, std::fmin(c, c + L * f), std::fmax(c, c + L * f), out);
      return;
    }
    if (len < 1e-16 * (b - a)) return;
    const double x0 = c + L * f * q, x1 = c + L * f;
    add_interval(panel, q16, x, a, b, std::fmin(x0, x1), std::fmax(x0, x1), out);
    f *= q;
  }
}

/// Panel boundaries of the centre design: `uniform` panels on [0, 1], then growing by `grading` up to 2^en, then
/// doubling up to 2^eo.
std::vector<double> centre_bounds(const Numerics& n, int uniform, int en, int eo) {
  std::vector<double> b;
  for (int i = 0; i <= uniform; ++i) b.push_back(static_cast<double>(i) / uniform);
  double x = 1.0;
  const double near = std::ldexp(1.0, en), out = std::ldexp(1.0, eo);
  while (x < out) {
    x *= x < near ? n.grading : 2.0;
    b.push_back(x);
  }
  return b;
}

/// Panel boundaries of edge design k: two panels of 2^-k on each side of the edge at 1, then growing by `grading`
/// inwards to 0 and outwards to 2^en, then doubling to 2^eo.
std::vector<double> edge_bounds(const Numerics& n, int k, int en, int eo) {
  const double r = std::ldexp(1.0, -k), g = n.grading;
  std::vector<double> inner = {0.0, r, 2.0 * r};
  while (inner.back() * g < 1.0) inner.push_back(inner.back() * g);
  std::vector<double> b = {0.0};
  for (auto it = inner.rbegin(); it != inner.rend(); ++it) b.push_back(1.0 - *it);
  double d = r;
  b.push_back(1.0 + d);
  d = 2.0 * r;
  b.push_back(1.0 + d);
  const double near = std::ldexp(1.0, en), out = std::ldexp(1.0, eo);
  while (1.0 + d < out) {
    d *= 1.0 + d < near ? g : 2.0;
    b.push_back(1.0 + d);
  }
  return b;
}

std::shared_ptr<const Design> build(const Numerics& n, int kind, int en, int eo) {
  auto d = std::make_shared<Design>();
  d->order = n.order;
  d->bounds = kind == 0 ? centre_bounds(n, 8, en, eo) : edge_bounds(n, kind, en, eo);
  const Rule& r = rule(n.order);
  const Rule& q16 = rule(16);
  const int P = d->panels(), ng = n.order;
  for (int p = 0; p < P; ++p) {
    const double a = d->bounds[p], b = d->bounds[p + 1];
    for (int j = 0; j < ng; ++j) {
      d->xi.push_back(0.5 * (a + b) + 0.5 * (b - a) * r.t[j]);
      d->w.push_back(0.5 * (b - a) * r.w[j]);
    }
  }
  const int N = d->size();
  d->W.resize(N, N);
  double row[32];
  for (int i = 0; i < N; ++i) {
    const double x = d->xi[i];
    for (int p = 0; p < P; ++p) {
      const double a = d->bounds[p], b = d->bounds[p + 1], h = 0.5 * (b - a);
      const double dist = x < a ? a - x : (x > b ? x - b : 0.0);
      if (dist > 3.0 * h) {
        // Well separated: the panel's own rule converges like (7.9)^(-2 order) (Bernstein ellipse through x).
        for (int j = 0; j < ng; ++j) d->W(i, p * ng + j) = ring_kernel(x, d->xi[p * ng + j]) * d->w[p * ng + j];
        continue;
      }
      for (int j = 0; j < ng; ++j) row[j] = 0.0;
      if (x > a && x < b) {
        add_graded(r, q16, x, a, b, x, a, 0.0, row);
        add_graded(r, q16, x, a, b, x, b, 0.0, row);
      } else if (x <= a) {
        add_graded(r, q16, x, a, b, a, b, a - x, row);
      } else {
        add_graded(r, q16, x, a, b, b, a, x - b, row);
      }
      for (int j = 0; j < ng; ++j) d->W(i, p * ng + j) = row[j];
    }
  }
  return d;
}

}  // namespace

int Design::panel_of(double x) const noexcept {
  // Bisection on the (few dozen) boundaries.
  int lo = 0, hi = panels() - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (bounds[static_cast<std::size_t>(mid)] <= x)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

void Design::basis(int p, double x, double* l, double* dl) const {
  const Rule& r = rule(order);
  const double a = bounds[static_cast<std::size_t>(p)], b = bounds[static_cast<std::size_t>(p) + 1];
  const double t = (2.0 * x - a - b) / (b - a), scale = 2.0 / (b - a);
  const std::size_t n = r.t.size();
  // Barycentric values and derivatives: l_j = v_j / S, v_j = bary_j/(t - t_j), S = sum v_j,
  // l_j' = (-v_j/(t - t_j) S - v_j S') / S^2 with S' = -sum v_j/(t - t_j).
  double v[32], S = 0.0, dS = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const double dt = t - r.t[j];
    if (dt == 0.0) {
      // At a node: l_j = delta_jk; l_k'(t_j) from the barycentric differentiation matrix.
      for (std::size_t k = 0; k < n; ++k) {
        l[k] = k == j ? 1.0 : 0.0;
        if (dl) dl[k] = 0.0;
      }
      if (dl) {
        double diag = 0.0;
        for (std::size_t k = 0; k < n; ++k)
          if (k != j) {
            dl[k] = r.bary[k] / r.bary[j] / (r.t[j] - r.t[k]) * scale;
            diag -= dl[k];
          }
        dl[j] = diag;
      }
      return;
    }
    v[j] = r.bary[j] / dt;
    S += v[j];
    dS -= v[j] / dt;
  }
  for (std::size_t j = 0; j < n; ++j) {
    l[j] = v[j] / S;
    if (dl) dl[j] = (-v[j] / (t - r.t[j]) * S - v[j] * dS) / (S * S) * scale;
  }
}

std::shared_ptr<const Design> design(const Numerics& n, int kind, int en, int eo) {
  using Key = std::tuple<int, double, int, int, int>;
  static std::mutex m;
  static std::map<Key, std::weak_ptr<const Design>> cache;
  const Key key{n.order, n.grading, kind, en, eo};
  {
    std::lock_guard<std::mutex> lock(m);
    if (auto it = cache.find(key); it != cache.end())
      if (auto d = it->second.lock()) return d;
  }
  std::shared_ptr<const Design> d = build(n, kind, en, eo);  // outside the lock: building is slow
  std::lock_guard<std::mutex> lock(m);
  auto& slot = cache[key];
  if (auto other = slot.lock()) return other;
  slot = d;
  return d;
}

}  // namespace adhroll::detail::lj
