// Gaussian asperity heights in the load, the areas and the counts (docs/model.md §8). Included by
// detail/cylinder_impl.hpp.
//
// Each asperity has its own height z ~ N(0, sigma^2): asperity i sits at penetration c_i + z. On the approach
// side it carries q^r(c_i + z) (nothing below c^r); on the leaving side it carries q^l(c_i + z) if it jumped in
// at its deepest point (c + z >= c^r) and has not jumped out (c_i + z >= c^l). So, with x = c_i,
//   E[q_i] = int_{L_i}^inf f(u) phi((u - x)/sigma) du/sigma,   L_i = c^r (approach), max(c^l, c^r - s_i) (leaving),
// E[a_i^2] alike, and P(asperity i interacts) = Phi((x - L_i)/sigma): the counts are reals. The centre's is
// Phi((c - c^r)/sigma), the moment's N1/N. By linearity every expectation equals the single-level function of
// c smoothed by the Gaussian, E[F(c + sigma Z)]: the same lattice lifted by one common z.
//
// Quadrature. Heights are cut at |z| <= 8 (2 Phi(-8) = 1.2e-15 of the mass is left out). An asperity whose
// window [x - 8 sigma, x + 8 sigma] holds neither its threshold L_i nor the contact onset (where f has a kink)
// sees a smooth integrand: Gauss-Hermite with 16 nodes, whose difference from the 10-node rule is the error
// estimate. The others: Gauss-Kronrod panels over z in [(L_i - x)/sigma, 8] (normal_panels), split at the
// onset, with z = z0 + tau^2 when L_i = c^l (the fold's sqrt). Asperities with x + 8 sigma < L_i are not
// touched.
#pragma once
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <vector>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/detail/cylinder_quadrature.hpp"
#include "adhroll/detail/roots.hpp"

namespace adhroll::detail {

/// Gauss-Hermite rule for the standard normal weight: sum_k w[k] g(x[k]) = E[g(Z)] for polynomials g of degree
/// < 2n (sum w = 1). n = 10 or 16, computed once (src/cylinder.cpp).
struct NormalRule {
  std::vector<double> x, w;
};
const NormalRule& normal_rule(int n);

/// int_{z0}^{z1} g(z) dz for an integrand carrying the standard normal density: split at z = -4, -2, 0, 2, 4
/// (a 15-point rule is exact to rounding for the density on such panels), each panel by K15 with its
/// |K15 - G7| error estimate (refined only above 1e-9 of its L1 norm), with z = z0 + tau^2 on the first panel
/// when g ~ g(z0) + k sqrt(z - z0) there (the fold).
template <class G>
auto normal_panels(G& g, double z0, double z1, bool sqrt_at_z0, double& err) {
  using V = decltype(g(z0));
  constexpr double tol = 1e-9;
  V sum = 0;
  double a = z0;
  for (double e : {-4.0, -2.0, 0.0, 2.0, 4.0, kGaussianCut}) {
    const double b = std::min(e, z1);
    if (!(b > a)) continue;
    if (sqrt_at_z0 && a == z0) {
      const auto h = [&](double tau) { return 2.0 * tau * g(a + tau * tau); };
      sum += integrate_panel(h, 0.0, std::sqrt(b - a), err, tol);
    } else {
      sum += integrate_panel(g, a, b, err, tol);
    }
    a = b;
  }
  return sum;
}

/// Expected sums over independent Gaussian heights at one c (rho units for q and a^2).
template <class Model>
class GaussianSums {
 public:
  GaussianSums(const BasicCylinder<Model>& cylinder, double sigma_over_R) : cyl_(cylinder), sigma_(sigma_over_R) {}

  struct Sums {
    double q = 0, a2 = 0;     // sum of E[q_i], E[a_i^2]
    double n_r = 0, n_l = 0;  // expected counts (at phase 0 n_r leaves out the centre)
    double n_all = 0;         // expected number of interacting asperities
    double err = 0;           // error estimate of q
  };

  Sums at(double c) const {
    Sums s;
    const auto& y = cyl_;
    const double K = kGaussianCut * sigma_;
    if (c + K < y.cr_) return s;  // nothing reaches c^r
    // At phase 0 a leaving asperity has its approaching twin's c_i; when the twin's window lies wholly above
    // c^r (and holds no kink) both integrate the same stable branch over the same nodes: reuse it.
    constexpr long long kTwins = 256;
    One twin[kTwins];
    long long n_twins = 0;
    for (long long i = 0; i <= y.right_.i_max; ++i) {
      const double x = c - y.right_.s[i];
      if (x + K < y.cr_) break;
      const One e = expect(true, x, y.cr_);
      s.q += e.q, s.a2 += e.a2, s.err += e.err;
      if (i < kTwins) twin[i] = e, n_twins = i + 1;
      const double p = normal_cdf((x - y.cr_) / sigma_);
      s.n_all += p;
      if (i > 0 || y.phase_ != 0.0) s.n_r += p;
    }
    const bool shared = y.phase_ == 0.0;
    for (long long i = 1; i <= y.left_.i_max; ++i) {
      const double x = c - y.left_.s[i];
      if (x + K < y.cl_) break;
      const double L = std::max(y.cl_, y.cr_ - y.left_.s[i]);  // jumped in at the bottom, not yet out
      const One e = shared && i < n_twins && twin[i].smooth ? twin[i] : expect(false, x, L);
      s.q += e.q, s.a2 += e.a2, s.err += e.err;
      const double p = normal_cdf((x - L) / sigma_);
      s.n_all += p;
      s.n_l += p;
    }
    return s;
  }

  long long calls() const noexcept { return calls_; }

  /// E[a^2] (rho units) of an asperity at the bottom of its path (penetration c).
  double bottom_a2(double c) const {
    return c + kGaussianCut * sigma_ >= cyl_.cr_ ? expect(true, c, cyl_.cr_).a2 : 0.0;
  }

 private:
  using QA = std::complex<double>;  // (q, a^2) integrated together: Boost's rule takes complex values

  struct One {  // no member initializers: an array of them is not cleared on every call
    double q, a2, err;
    bool smooth;  // Gauss-Hermite over the whole window
  };

  /// E[q], E[a^2] of the asperity at c_i = x whose states count for u = x + sigma z >= L.
  One expect(bool approach, double x, double L) const {
    const auto& y = cyl_;
    const double K = kGaussianCut * sigma_;
    const auto state = [&](double u) {
      ++calls_;
      const AsperityState st = approach ? y.right_state(u) : y.left_state(u);
      return QA(st.q_over_Estar_rho2, st.a_over_rho * st.a_over_rho);
    };
    const bool kink = y.c_on_ > std::max(L, x - K) && y.c_on_ < x + K;
    One r{0.0, 0.0, 0.0, false};
    if (x - K >= L && !kink) {  // smooth over the whole window: Gauss-Hermite, 16 nodes against 10
      const QA v16 = hermite(x, 16), v10 = hermite(x, 10);
      r.q = v16.real(), r.a2 = v16.imag(), r.err = std::fabs(v16.real() - v10.real()), r.smooth = true;
      return r;
    }
    const double z0 = std::max(-kGaussianCut, (L - x) / sigma_);
    const auto g = [&](double z) { return state(x + sigma_ * z) * normal_pdf(z); };
    const bool fold = !approach && L == y.cl_ && z0 > -kGaussianCut;
    const double z_on = kink ? (y.c_on_ - x) / sigma_ : z0;
    QA v = normal_panels(g, z0, z_on, fold, r.err);
    v += normal_panels(g, z_on, kGaussianCut, fold && !kink, r.err);
    r.q = v.real(), r.a2 = v.imag();
    return r;
  }

  /// sum_k w_k (q, a^2)(x + sigma x_k) over an n-node rule whose nodes all lie above c^r: the stable branch,
  /// through the model's batch call when it has one.
  QA hermite(double x, int n) const {
    const NormalRule& r = normal_rule(n);
    double u[16], q[16], a[16];
    for (int k = 0; k < n; ++k) u[k] = (x + sigma_ * r.x[k]) / cyl_.rho_;
    calls_ += n;
    if constexpr (has_batch_withdrawal<Model>::value) {
      cyl_.model_.withdrawal(u, static_cast<std::size_t>(n), q, a);
    } else {
      for (int k = 0; k < n; ++k) {
        const AsperityState st = cyl_.model_.withdrawal(u[k]);
        q[k] = st.q_over_Estar_rho2, a[k] = st.a_over_rho;
      }
    }
    QA v = 0;
    for (int k = 0; k < n; ++k) v += r.w[k] * QA(q[k], a[k] * a[k]);
    return v;
  }

  const BasicCylinder<Model>& cyl_;
  const double sigma_;
  mutable long long calls_ = 0;  // model calls (a cost diagnostic); a GaussianSums is used by one thread
};

/// The roots of G(c) = E[F(c + sigma Z)] = target, where F - target changes sign exactly at `changes`
/// (ascending; the single-level roots and gaps). A root of G lies within 8 sigma of a change (on a window
/// free of changes F - target keeps one sign, and so does G - target), and G has at most changes.size() roots:
/// the Gaussian kernel is variation diminishing (Schoenberg). Each window holding one change and a sign
/// change of G holds exactly one root, found by TOMS 748; the others are scanned at sigma/4 (extrema without a
/// sign change refined by Brent's method, to catch pairs of close roots). g(c) returns G(c) - target.
/// Returns whether the set is proven complete (as many roots as changes).
template <class Gfun>
bool smoothed_roots(Gfun&& g, const std::vector<double>& changes, double sigma, double lo, double hi, double abs_tol,
                    std::vector<double>& roots) {
  const double K = kGaussianCut * sigma;
  std::size_t found = 0, j = 0;
  const auto root_in = [&](double a, double b, double ga, double gb) {
    roots.push_back(bracketed_root(g, a, b, ga, gb, RelAbsTolerance{2e-15, abs_tol}, RootPick::smaller_residual));
    ++found;
  };
  while (j < changes.size()) {
    // A group of changes whose windows overlap.
    double A = std::max(lo, changes[j] - K), B = std::min(hi, changes[j] + K);
    std::size_t m = 1;
    while (j + m < changes.size() && changes[j + m] - K <= B) B = std::min(hi, changes[j + m++] + K);
    j += m;
    if (!(B > A)) continue;
    const double gA = g(A), gB = g(B);
    if (m == 1 && (gA < 0.0) != (gB < 0.0)) {
      root_in(A, B, gA, gB);
      continue;
    }
    const int n = static_cast<int>(std::min(4096.0, std::ceil((B - A) / (0.25 * sigma)))) + 1;
    std::vector<double> cs(static_cast<std::size_t>(n)), gs(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
      cs[k] = k + 1 == n ? B : A + (B - A) * k / (n - 1);
      gs[k] = k == 0 ? gA : (k + 1 == n ? gB : g(cs[k]));
    }
    for (int k = 0; k + 1 < n; ++k) {
      if ((gs[k] < 0.0) != (gs[k + 1] < 0.0)) root_in(cs[k], cs[k + 1], gs[k], gs[k + 1]);
      if (k == 0 || (gs[k - 1] < 0.0) != (gs[k] < 0.0) || (gs[k] < 0.0) != (gs[k + 1] < 0.0)) continue;
      if (!(std::fabs(gs[k]) < std::fabs(gs[k - 1]) && std::fabs(gs[k]) < std::fabs(gs[k + 1]))) continue;
      // A local extremum of |g| without a sign change: does g cross zero there?
      const double sgn = gs[k] < 0.0 ? -1.0 : 1.0;
      std::uintmax_t iters = 60;
      const auto best =
          boost::math::tools::brent_find_minima([&](double c) { return sgn * g(c); }, cs[k - 1], cs[k + 1], 40, iters);
      if (!(best.second < 0.0)) continue;
      const double gm = sgn * best.second;
      root_in(cs[k - 1], best.first, gs[k - 1], gm);
      root_in(best.first, cs[k + 1], gm, gs[k + 1]);
    }
  }
  std::sort(roots.begin(), roots.end());
  return found == changes.size();
}

}  // namespace adhroll::detail

namespace adhroll::detail {

/// The single-level sign changes of P - target: its roots and gaps, ascending.
inline std::vector<double> sign_changes(const LoadSolutions& s) {
  std::vector<double> x = s.c_over_R;
  for (const LoadGap& g : s.gaps) x.push_back(g.c_over_R);
  std::sort(x.begin(), x.end());
  return x;
}

/// LoadSolutions for a load smoothed over Gaussian heights: the roots of g (= smoothed P - target) on
/// [lo, hi] from the sign changes of the unsmoothed solutions `single` (smoothed_roots); no gaps. Below lo the
/// smoothed load is 0, so a target of 0 is met there too (zero_without_contact), and roots there are dropped.
template <class Gfun>
LoadSolutions smoothed_solutions(Gfun&& g, double target, const LoadSolutions& single, double sigma, double lo,
                                 double hi, double abs_tol) {
  LoadSolutions res;
  res.load_over_EstarR2 = target;
  res.zero_without_contact = target == 0.0;
  smoothed_roots(g, sign_changes(single), sigma, lo, hi, abs_tol, res.c_over_R);
  if (target == 0.0)
    res.c_over_R.erase(std::remove_if(res.c_over_R.begin(), res.c_over_R.end(), [&](double c) { return c <= lo; }),
                       res.c_over_R.end());
  return res;
}

}  // namespace adhroll::detail
