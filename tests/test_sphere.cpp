// The rough sphere (adhroll/sphere.hpp; docs/model.md §12-§13): the bound curves against exact-model integrals,
// the 1-D reductions against direct integrals over the contact plane, the moment from the forces against the
// energy balance, the inverse's completeness, Gaussian heights, the warnings and bad input, and the ground
// truth: discrete asperities at random positions, each stepped with its own ContactHistory, through steady
// rolling, normal press-and-pull cycles and combined paths, against the continuum and the reduced DEM state.
#include <algorithm>
#include <array>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "adhroll/contact.hpp"
#include "adhroll/detail/sphere_impl.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"
#include "sphere_tracking.hpp"

using namespace adhroll;
using boost::math::double_constants::pi;
using namespace adhroll::tracking;

namespace {

// Materials across the regimes of docs/model.md §4: the loop on the no-contact branch (lambda 0.05 and 0.52), the
// contact onset inside the band [c^l, c^r] (lambda 0.89), the paper's material (1.13) and a JKR-like one (7.1).
struct MaterialCase {
  double gamma_bar, p0_bar;
};
const MaterialCase kMaterials[] = {{1.0, 0.01}, {0.1, 0.1}, {0.02, 0.1}, {0.01, 0.1}, {0.001, 0.5}};

// The paper's material (Fig. 4) on a sphere: rho/R = 0.01, ETA = 1e5.
constexpr double kGamma = 0.01, kP0 = 0.1, kRho = 0.01, kEta = 1e5;

const TableAsperity& paper_table() {
  static const TableAsperity t = AsperityTable::embedded().asperity(kGamma, kP0);
  return t;
}

/// Adaptive Gauss-Kronrod (61 points, at most 8 bisections) to 1e-13 of the integrand's L1 norm: the reference
/// quadrature, independent of the library's Chebyshev panels. (The exact model's states are root solves to about
/// 1e-15: a tighter tolerance would bisect on their noise.)
template <class F>
double gk(const F& f, double a, double b, double tol = 1e-13) {
  if (!(b > a)) return 0.0;
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, 8, tol);
}

/// int_a^b g(u) du for g with square-root behaviour at both ends: u = a + tau^2 on the lower half, u = b - tau^2
/// on the upper.
template <class F>
double gk_sqrt_ends(const F& g, double a, double b) {
  if (!(b > a)) return 0.0;
  const double m = 0.5 * (a + b), h = std::sqrt(m - a);
  return gk([&](double t) { return 2.0 * t * g(a + t * t); }, 0.0, h) +
         gk([&](double t) { return 2.0 * t * g(b - t * t); }, 0.0, h);
}

/// The same, split at an interior kink if there is one (the contact onset).
template <class F>
double gk_split(const F& g, double a, double b, double kink) {
  if (kink > a && kink < b) return gk_sqrt_ends(g, a, kink) + gk_sqrt_ends(g, kink, b);
  return gk_sqrt_ends(g, a, b);
}

/// Prints a measured figure when ADHROLL_SPHERE_REPORT is set (the numbers docs/model.md §12-§13 quote); the tests
/// assert on them either way.
void report(const std::string& what, double value) {
  if (std::getenv("ADHROLL_SPHERE_REPORT")) std::printf("sphere report: %s = %.6g\n", what.c_str(), value);
}

/// The exact model's stable branch f(u) = q and a(u)^2 at u >= c^l.
struct ExactBranch {
  const ExactAsperity& m;
  double f(double u) const { return m.withdrawal(std::max(u, m.c_l())).q_over_Estar_rho2; }
  double a2(double u) const {
    const double a = m.withdrawal(std::max(u, m.c_l())).a_over_rho;
    return a * a;
  }
};

}  // namespace

// --- the Chebyshev machinery -----------------------------------------------------------------------------------

TEST_CASE("sphere: Chebyshev panels fit, integrate and differentiate polynomials of degree 16 exactly", "[sphere]") {
  // p(t) = sum_k t^k/(k + 1): on the nodes, the fit of a degree-16 polynomial is exact, its antiderivative and
  // derivative too, up to rounding (a few ulps times the coefficients' sum, < 1e-13).
  const auto p = [](double t) {
    double s = 0, tk = 1;
    for (int k = 0; k <= detail::kSphereDegree; ++k, tk *= t) s += tk / (k + 1);
    return s;
  };
  const auto P = [](double t) {  // antiderivative, P(-1) = 0 below
    double s = 0, tk = t;
    for (int k = 0; k <= detail::kSphereDegree; ++k, tk *= t) s += tk / ((k + 1.0) * (k + 1.0));
    return s;
  };
  const auto dp = [](double t) {
    double s = 0, tk = 1;
    for (int k = 1; k <= detail::kSphereDegree; ++k, tk *= t) s += k * tk / (k + 1);
    return s;
  };
  const std::vector<double>& x = detail::sphere_nodes();
  double v[detail::kSphereDegree + 1], a[detail::kSphereTerms], I[detail::kSphereTerms], d[detail::kSphereTerms];
  for (int j = 0; j <= detail::kSphereDegree; ++j) v[j] = p(x[static_cast<std::size_t>(j)]);
  detail::sphere_fit(v, a);
  detail::sphere_integrate(a, 1.0, 0.0, I);
  detail::sphere_differentiate(a, 1.0, d);
  double c[4 * detail::kSphereTerms];
  for (int j = 0; j < detail::kSphereTerms; ++j)
    c[4 * j] = a[j], c[4 * j + 1] = I[j], c[4 * j + 2] = d[j], c[4 * j + 3] = 0;
  for (double t : {-1.0, -0.7, -0.1, 0.0, 0.3, 0.99, 1.0}) {
    double out[4];
    detail::sphere_clenshaw4(c, t, out);
    CHECK(std::fabs(out[0] - p(t)) <= 1e-13);
    CHECK(std::fabs(out[1] - (P(t) - P(-1.0))) <= 1e-13);
    CHECK(std::fabs(out[2] - dp(t)) <= 1e-12);  // the derivative's coefficients grow like k^2
  }
}

// --- the bound curves against exact-model integrals --------------------------------------------------------------

TEST_CASE("sphere: the bound curves reproduce the exact model's integrals", "[sphere][accuracy]") {
  // G(u) = int_{c^l}^u f, H likewise with a^2, and the crescent Cq(s) = int_{c^l}^{c^r} f arctan(s/sqrt(c^r - u)),
  // normalised as a sphere's load is (docs/model.md §12): by int |f| (or a^2) over [c^l, max(u, c^r)], what every
  // interacting asperity of a sphere at c = u contributes in absolute value, and by dw = int_{c^l}^{c^r} |f| for the
  // crescent. The exact model's curves to 1e-12 (their Chebyshev panels converge to ~1e-15; the reference
  // quadrature and the root solves are good to ~1e-13) plus the floor below, the table's to 1e-8 (the table
  // itself is within 1e-10 of the force scale, tables/README.md).
  double worst_exact = 0, worst_table = 0;
  for (const MaterialCase& mc : kMaterials) {
    const ExactAsperity ex(Material(mc.gamma_bar, mc.p0_bar));
    const ExactBranch br{ex};
    const auto ce = detail::build_sphere_curves(ex);
    const auto ct = detail::build_sphere_curves(AsperityTable::embedded().asperity(mc.gamma_bar, mc.p0_bar));
    const double cl = ex.c_l(), cr = ex.c_r(), on = ex.c_contact(), W = cr - cl;
    const auto f = [&](double u) { return br.f(u); };
    const auto af = [&](double u) { return std::fabs(br.f(u)); };
    const auto a2 = [&](double u) { return br.a2(u); };
    // Where the band is narrow against |c^l| (lambda -> 0), penetrations there are resolved only to an ulp of
    // c^l: a relative floor of 64 ulps times |c^l|/W on any integral over it (1.7e-10 at lambda 0.05).
    const double floor = 64.0 * std::numeric_limits<double>::epsilon() * std::fabs(cl) / W;
    const auto note = [&](double err_exact, double err_table) {
      worst_exact = std::max(worst_exact, err_exact / (1.0 + floor / 1e-12));
      worst_table = std::max(worst_table, err_table);
    };
    for (double y : {1e-9, 1e-4, 0.3, 1.0, 3.0, 30.0, 1e3, 1e9}) {  // u = c^l + y W, up to the largest c
      const double u = std::min(cl + y * W, ex.max_c_over_rho);
      const double ref = gk_split(f, cl, u, on), L1 = gk_split(af, cl, std::max(u, cr), on);
      const double Href = gk_split(a2, cl, u, on), Hscale = gk_split(a2, cl, std::max(u, cr), on);
      note(std::fabs(ce->branch(u).G - ref) / L1, std::fabs(ct->branch(u).G - ref) / L1);
      if (Hscale > 0.0) note(std::fabs(ce->branch(u).H - Href) / Hscale, std::fabs(ct->branch(u).H - Href) / Hscale);
    }
    const double s_max = std::sqrt(ex.max_c_over_rho - cr);
    for (double r : {1e-7, 1e-3, 0.1, 1.0, 10.0, 1e9}) {  // s = r sqrt(W), up to the largest c
      const double s = std::min(r * std::sqrt(W), s_max);
      const auto g = [&](double u) { return br.f(u) * std::atan2(s, std::sqrt(std::max(cr - u, 0.0))); };
      const double ref = gk_split(g, cl, cr, on);
      double oe[4], ot[4];
      ce->crescent_at(s, oe);
      ct->crescent_at(s, ot);
      note(std::fabs(oe[0] - ref) / ex.dw(), std::fabs(ot[0] - ref) / ex.dw());
    }
  }
  CHECK(worst_exact <= 1e-12);
  CHECK(worst_table <= 1e-8);
  report("curves: worst error of the exact model's (relative to 1e-12 plus its floor, x 1e-12)", worst_exact);
  report("curves: worst error of the table's", worst_table);
}

TEST_CASE("sphere: the loss per cycle from the bound branch equals the model's", "[sphere]") {
  // -G(c^r) = -int_{c^l}^{c^r} f = dw (GM2007 (4.1), corrected): the moment from the forces is -2 eta R y_m G(c^r),
  // the energy balance's 2 eta R y_m dw, so the two agree as these do: to 1e-12 relative for the exact model (its
  // dw in closed form or by Gauss-Kronrod along theta, the curves' by Chebyshev panels in c), plus 64 ulps of
  // |c^l|/W: the band's penetrations are resolved only to an ulp of c^l (9e-12 measured at lambda 0.05, where W
  // is 8e-5 |c^l|); 1e-8 for the table.
  for (const MaterialCase& mc : kMaterials) {
    const ExactAsperity ex(Material(mc.gamma_bar, mc.p0_bar));
    const auto ce = detail::build_sphere_curves(ex);
    const auto ct = detail::build_sphere_curves(AsperityTable::embedded().asperity(mc.gamma_bar, mc.p0_bar));
    const double floor = 64.0 * std::numeric_limits<double>::epsilon() * std::fabs(ex.c_l()) / (ex.c_r() - ex.c_l());
    CHECK(std::fabs(-ce->G_r - ex.dw()) <= (1e-12 + floor) * ex.dw());
    CHECK(std::fabs(-ct->G_r - ex.dw()) <= 1e-8 * ex.dw());
  }
}

// --- the reductions against direct integrals over the contact plane ------------------------------------------

namespace {

/// P, M, S_r and N of the model's rule (docs/model.md §12), integrated over the contact plane line by line (y outer, x
/// inner) with the table model's own q and a: the attached x-interval of each line y, as the rule states it, in R
/// units.
struct PlaneSums {
  double P = 0, M = 0, S = 0, N = 0;
  double Q2 = 0, M2 = 0;  // int q^2 and int (q x)^2: Poisson positions sample P and M with these variances
};

using Six = std::array<double, 6>;

/// Adaptive Gauss-Kronrod (15 points) of a six-valued g on [a, b] to tol of each component's own L1 norm.
template <class G>
Six gk6(const G& g, double a, double b, double tol, int depth = 14) {
  using Rule = boost::math::quadrature::gauss_kronrod<double, 15>;
  using Gauss = boost::math::quadrature::gauss<double, 7>;
  const double m = 0.5 * (a + b), h = 0.5 * (b - a);
  const auto& x = Rule::abscissa();
  const auto& wk = Rule::weights();
  const auto& wg = Gauss::weights();
  Six k{}, gs{}, l1{};
  for (std::size_t i = 0; i < x.size(); ++i)
    for (int r = 0; r < (x[i] == 0.0 ? 1 : 2); ++r) {
      const Six v = g(r == 0 ? m + h * x[i] : m - h * x[i]);
      for (int j = 0; j < 6; ++j) {
        k[j] += h * wk[i] * v[j], l1[j] += h * wk[i] * std::fabs(v[j]);
        if (i % 2 == 0) gs[j] += h * wg[i / 2] * v[j];
      }
    }
  bool done = true;
  for (int j = 0; j < 6; ++j) done = done && std::fabs(k[j] - gs[j]) <= tol * l1[j];
  if (done || depth == 0) return k;
  const Six lo = gk6(g, a, m, tol, depth - 1), hi = gk6(g, m, b, tol, depth - 1);
  for (int j = 0; j < 6; ++j) k[j] = lo[j] + hi[j];
  return k;
}

PlaneSums plane_integral(const TableAsperity& m, double k, double eta, MotionKind kind, double c, double c_max) {
  const double cr = m.c_r() * k, cl = m.c_l() * k, on = m.c_contact() * k;
  // Per line |y| <= y0: x from -xb(y) (behind) to xf(y) (ahead); d = c - (x^2 + y^2)/2.
  double y0 = 0, back = 0, front = 0;  // xb^2 = 2 (c - back) - y^2, xf^2 = 2 (c - front) - y^2
  if (kind == MotionKind::rolling) {   // lines whose deepest point reaches c^r: ahead to c^r, behind to c^l
    if (c < cr) return {};
    y0 = std::sqrt(2.0 * (c - cr)), front = cr, back = cl;
  } else if (kind == MotionKind::approach) {
    if (c < cr) return {};
    y0 = std::sqrt(2.0 * (c - cr)), front = back = cr;
  } else {  // attached iff c_max - r^2/2 >= c^r and d >= c^l
    const double lo = std::max(cl, c - (c_max - cr));
    if (c_max < cr || c < lo) return {};
    y0 = std::sqrt(2.0 * (c - lo)), front = back = lo;
  }
  // The line's integrals of q, q x, a^2, 1, q^2 and (q x)^2 over x in [-xb, xf], split where d crosses the contact
  // onset; at the ends d = front or back, where the fold's square root sits (behind, at c^l): x = end -+ tau^2.
  const auto line = [&](double y) {
    const double xb = std::sqrt(std::max(2.0 * (c - back) - y * y, 0.0));
    const double xf = std::sqrt(std::max(2.0 * (c - front) - y * y, 0.0));
    std::vector<double> cuts = {-xb, xf};
    const double x_on2 = 2.0 * (c - on) - y * y;
    if (x_on2 > 0.0)
      for (double x_on : {-std::sqrt(x_on2), std::sqrt(x_on2)})
        if (x_on > -xb && x_on < xf) cuts.push_back(x_on);
    std::sort(cuts.begin(), cuts.end());
    const auto at = [&](double x) {
      const AsperityState st = m.withdrawal((c - 0.5 * (x * x + y * y)) / k);
      const double q = st.q_over_Estar_rho2;
      return Six{q, q * x, st.a_over_rho * st.a_over_rho, 1.0, q * q, q * q * x * x};
    };
    Six v{};
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      const double a = cuts[i], b = cuts[i + 1], h = std::sqrt(0.5 * (b - a));
      const auto lower = [&](double t) {
        Six r = at(a + t * t);
        for (double& e : r) e *= 2.0 * t;
        return r;
      };
      const auto upper = [&](double t) {
        Six r = at(b - t * t);
        for (double& e : r) e *= 2.0 * t;
        return r;
      };
      const Six p = gk6(lower, 0.0, h, 1e-12), q = gk6(upper, 0.0, h, 1e-12);
      for (int j = 0; j < 6; ++j) v[j] += p[j] + q[j];
    }
    return v;
  };
  // Outer integral over y = y0 sin(theta) (the lines' lengths go like sqrt(y0 - |y|) at the edge), split where a
  // line is tangent to the onset circle.
  const auto outer = [&](double th) {
    Six v = line(y0 * std::sin(th));
    for (double& e : v) e *= 2.0 * y0 * std::cos(th);  // both signs of y
    return v;
  };
  std::vector<double> ths = {0.0, 0.5 * pi};
  const double r_on2 = 2.0 * (c - on);
  if (r_on2 > 0.0 && r_on2 < y0 * y0) ths.insert(ths.begin() + 1, std::asin(std::sqrt(r_on2) / y0));
  Six t{};
  for (std::size_t i = 0; i + 1 < ths.size(); ++i) {
    const Six v = gk6(outer, ths[i], ths[i + 1], 1e-11);
    for (int j = 0; j < 6; ++j) t[j] += v[j];
  }
  // q in E* rho^2 and a in rho: P/(E* R^2) = eta R^2 k^2 int q, S_r/R^2 = pi eta R^2 k^2 int a^2, N = eta R^2 int 1;
  // the variances of Poisson sums, eta int q^2 and eta int (q x)^2, in the same units squared.
  PlaneSums out;
  out.P = eta * k * k * t[0], out.M = eta * k * k * t[1], out.S = pi * eta * k * k * t[2], out.N = eta * t[3];
  out.Q2 = eta * std::pow(k, 4) * t[4], out.M2 = eta * std::pow(k, 4) * t[5];
  return out;
}

}  // namespace

TEST_CASE("sphere: the 1-D reductions equal the integrals over the contact plane", "[sphere][reduction]") {
  // The model's rule (docs/model.md §12) integrated line by line over (x, y), against the library's reduction to
  // integrals over the penetration (r dr = R du, the crescent's arc 2 arcsin(y_m/r)); both on the table model, so only
  // the reduction and the quadratures differ: 1e-8 of the plane integral's |P| scale (its nested Gauss-Kronrod is good
  // to ~1e-10). M from the forces (the plane's int q x) against the state's energy balance 2 eta R y_m dw: 1e-7
  // relative (the table's q integrates to dw within 1e-9, the plane's quadrature ~1e-10).
  const TableAsperity& m = paper_table();
  const RoughSphere sp(m, SphereGeometry{kRho, kEta});
  const double cr = sp.c_r_over_R();
  struct Case {
    MotionKind kind;
    double c, c_max;
  };
  const Case cases[] = {{MotionKind::rolling, cr + 1e-6, 0},     {MotionKind::rolling, 0.0, 0},
                        {MotionKind::rolling, 1e-3, 0},          {MotionKind::approach, 2e-4, 0},
                        {MotionKind::withdrawal, -1.2e-4, 1e-3}, {MotionKind::withdrawal, 5e-4, 1e-3}};
  for (const Case& cs : cases) {
    const Motion mo = cs.kind == MotionKind::withdrawal
                          ? Motion::withdrawal(cs.c_max)
                          : (cs.kind == MotionKind::approach ? Motion::approach() : Motion{});
    const SphereState st = sp.state(cs.c, mo);
    const PlaneSums ref = plane_integral(m, kRho, kEta, cs.kind, cs.c, cs.c_max);
    const double scale = std::fabs(ref.P) + std::fabs(st.load_over_EstarR2) + 1e-300;
    CHECK(std::fabs(st.load_over_EstarR2 - ref.P) <= 1e-8 * scale);
    CHECK(std::fabs(st.real_area_over_R2 - ref.S) <= 1e-8 * ref.S);
    CHECK(std::fabs(st.N - ref.N) <= 1e-8 * ref.N);
    if (cs.kind == MotionKind::rolling) {
      CHECK(ref.M > 0.0);
      CHECK(std::fabs(st.moment_over_EstarR3 - ref.M) <= 1e-7 * ref.M);
    } else {
      CHECK(st.moment_over_EstarR3 == 0.0);  // M = 0 without rolling (docs/model.md §12)
    }
  }
}

// --- the public states against exact-model integrals -------------------------------------------------------

TEST_CASE("sphere: states on the table are within 1e-8 of exact-model integrals", "[sphere][accuracy]") {
  // The rolling load, area and crescent, and the approach and withdrawal loads, against the same reductions
  // integrated from the exact model by the reference quadrature. Normalised by what every interacting
  // asperity contributes in absolute value: ETA (rho/R)^3 2 pi int_{c^l}^{max(c, c^r)} |f| du (and a^2 for the
  // area). The table's states to 1e-8 (the table's own 1e-10 integrated); the exact model's to 1e-12.
  const ExactAsperity ex(Material(kGamma, kP0));
  const ExactBranch br{ex};
  const SphereGeometry g{kRho, kEta};
  const RoughSphere st(paper_table(), g), se(ex, g);
  const double k = kRho, sP = kEta * k * k * k, cr = ex.c_r(), cl = ex.c_l(), on = ex.c_contact();
  const auto G = [&](double u) { return gk_split([&](double v) { return br.f(v); }, cl, u, on); };
  const auto H = [&](double u) { return gk_split([&](double v) { return br.a2(v); }, cl, u, on); };
  const auto crescent = [&](double s, bool area) {
    const auto w = [&](double u) {
      return (area ? br.a2(u) : br.f(u)) * std::atan2(s, std::sqrt(std::max(cr - u, 0.0)));
    };
    return gk_split(w, cl, cr, on);
  };
  const double G_r = G(cr), H_r = H(cr);
  double worst_table = 0, worst_exact = 0;
  for (double A : {1e-9, 1e-6, 1e-3, 0.01, 0.1, 0.5, 1.0, 4.0, 9.9}) {  // c/rho = c^r + A
    const double x = cr + A, c = x * k;
    const double L1 = 2.0 * pi * gk_split([&](double v) { return std::fabs(br.f(v)); }, cl, x, on);
    const double A1 = 2.0 * pi * pi * std::max(H(x), H_r);
    const double P_roll = 2.0 * pi * (G(x) - G_r) + 2.0 * crescent(std::sqrt(A), false);
    const double S_roll = pi * (2.0 * pi * (H(x) - H_r) + 2.0 * crescent(std::sqrt(A), true));
    const double P_app = 2.0 * pi * (G(x) - G_r);
    const double xm = std::min(x + 0.3, ex.max_c_over_rho), L = std::max(cl, x - (xm - cr));
    const double P_wd = 2.0 * pi * (G(x) - G(L));
    for (const RoughSphere* sp : {&st, &se}) {
      double& worst = sp == &st ? worst_table : worst_exact;
      const SphereState r = sp->state(c), a = sp->state(c, Motion::approach()),
                        w = sp->state(c, Motion::withdrawal(xm * k));
      worst = std::max(worst, std::fabs(r.load_over_EstarR2 / sP - P_roll) / L1);
      worst = std::max(worst, std::fabs(r.real_area_over_R2 / sP - S_roll) / A1);
      worst = std::max(worst, std::fabs(a.load_over_EstarR2 / sP - P_app) / L1);
      worst = std::max(worst, std::fabs(w.load_over_EstarR2 / sP - P_wd) / L1);
    }
  }
  CHECK(worst_table <= 1e-8);
  CHECK(worst_exact <= 1e-12);
  report("states: worst normalised error on the table", worst_table);
  report("states: worst normalised error on the exact model", worst_exact);
}

TEST_CASE("sphere: the geometry only scales the bound curves", "[sphere]") {
  // P/(E* R^2) = ETA (rho/R)^3 P(c/rho), N = ETA (rho/R) N(c/rho), M/(E* R^3) = ETA (rho/R)^(7/2) M(c/rho): two
  // geometries at the same c/rho give the same reduced values to a few ulps (one multiplication each).
  const RoughSphere a(paper_table(), SphereGeometry{0.01, 1e5});
  const RoughSphere b = a.with_geometry(SphereGeometry{0.003, 7e3});
  for (double x : {-0.01, -0.005, 0.02, 1.0}) {  // c/rho
    const SphereState sa = a.state(x * 0.01), sb = b.state(x * 0.003);
    const double ka = 1e5 * 1e-6, kb = 7e3 * 0.003 * 0.003 * 0.003;
    CHECK(std::fabs(sa.load_over_EstarR2 / ka - sb.load_over_EstarR2 / kb) <=
          1e-14 * std::fabs(sa.load_over_EstarR2 / ka));
    CHECK(std::fabs(sa.N / (1e5 * 0.01) - sb.N / (7e3 * 0.003)) <= 1e-14 * sa.N / (1e5 * 0.01));
    CHECK(std::fabs(sa.moment_over_EstarR3 / (ka * 0.1) - sb.moment_over_EstarR3 / (kb * std::sqrt(0.003))) <=
          1e-14 * sa.moment_over_EstarR3 / (ka * 0.1));
  }
  CHECK(a.memory_bytes() == b.memory_bytes());  // the curves are shared
}

// --- the inverse -------------------------------------------------------------------------------------------

namespace {

/// The sign changes of P - target on a dense grid over [lo, hi] (graded towards lo, where P starts): a count that
/// the inverse's roots must match (the grid resolves every crossing that is not a tangency).
template <class F>
int sign_changes(const F& P, double target, double lo, double hi, int n = 20000) {
  int changes = 0;
  double prev = P(lo) - target;
  for (int i = 1; i <= n; ++i) {
    const double t = static_cast<double>(i) / n, c = lo + (hi - lo) * t * t * t;
    const double v = P(c) - target;
    if ((v < 0.0) != (prev < 0.0) && prev != 0.0) ++changes;
    if (v != 0.0) prev = v;
  }
  return changes;
}

}  // namespace

TEST_CASE("sphere: the inverse returns every root of P(c) = P and no gap", "[sphere][inverse]") {
  // Each motion's load falls from 0 at its threshold to a minimum and rises (docs/model.md §12), so a target
  // has two roots between the minimum and 0, one above 0 up to the load at the largest c, none elsewhere. Each
  // root is checked by its residual (4 ulps of c times the slope, plus 1e-14 of the load's scale) and the set by a
  // dense scan of sign changes; P is continuous, so there are no gaps.
  const RoughSphere sp(paper_table(), SphereGeometry{kRho, kEta});
  const double cr = sp.c_r_over_R(), cl = sp.c_l_over_R(), cmax = sp.max_c_over_R();
  for (const Motion m : {Motion::rolling(), Motion::approach(), Motion::withdrawal(2e-3)}) {
    const double lo = m.kind == MotionKind::withdrawal ? cl : cr, hi = m.c_max_over_R ? *m.c_max_over_R : cmax;
    const auto P = [&](double c) { return sp.state(c, m).load_over_EstarR2; };
    double Pmin = 0;
    for (int i = 1; i <= 4000; ++i) Pmin = std::min(Pmin, P(lo + (hi - lo) * std::pow(i / 4000.0, 3)));
    const double scale = std::fabs(Pmin);
    for (double target : {1.5 * Pmin, 0.999 * Pmin, 0.5 * Pmin, -1e-3 * scale, 0.0, 1e-3 * scale, 10 * scale,
                          0.5 * P(hi), 1.01 * P(hi)}) {
      const LoadSolutions r = sp.solve_load(target, m);
      CHECK(r.gaps.empty());
      CHECK(r.zero_without_contact == (target == 0.0));
      CHECK(std::is_sorted(r.c_over_R.begin(), r.c_over_R.end()));
      for (double c : r.c_over_R) {
        const double h = 1e-9 * std::fabs(c) + 1e-12, slope = std::fabs(P(std::min(c + h, hi)) - P(c - h)) / (2 * h);
        CHECK(std::fabs(P(c) - target) <= 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(c) * slope +
                                              1e-14 * (scale + std::fabs(target)));
      }
      CHECK(static_cast<int>(r.c_over_R.size()) == sign_changes(P, target, lo, hi));
    }
  }
}

// --- Gaussian heights -----------------------------------------------------------------------------------------

TEST_CASE("sphere: Gaussian heights smooth the single-level states", "[sphere][gaussian]") {
  // E[F](c) = int F_single(c + sigma z) phi(z) dz, by the library's panels against a composite trapezoid rule in
  // tau (z = z0 + tau^2 from the threshold, which makes the start smooth) with 20000 panels: O(h^2) ~ 1e-9 of the
  // scale. Withdrawal at c = c_max is approach, with heights as without. As sigma -> 0 the smoothed load tends to
  // the single-level one like sigma^2 P''/2: halving sigma divides the difference by about 4 (3.5 to 4.5).
  const RoughSphere sp(paper_table(), SphereGeometry{kRho, kEta});
  const double cr = sp.c_r_over_R(), sig = 2e-5;
  for (const Motion m : {Motion::rolling(), Motion::approach(), Motion::withdrawal(1e-3)}) {
    for (double c : {cr - 3 * sig, cr + sig, 0.0, 8e-4}) {
      const SphereState e = sp.state(c, m, SphereHeights{sig});
      const double thr = m.kind == MotionKind::withdrawal ? std::max(sp.c_l_over_R(), c - (1e-3 - cr)) : cr;
      const double z0 = std::max(-8.0, (thr - c) / sig), t1 = std::sqrt(8.0 - z0);
      double P = 0, M = 0, N = 0, L1 = 0;
      const int n = 20000;
      for (int i = 0; i <= n; ++i) {
        const double tau = t1 * i / n, z = z0 + tau * tau, w = (i == 0 || i == n ? 0.5 : 1.0) * t1 / n * 2.0 * tau;
        const Motion mz = m.kind == MotionKind::withdrawal ? Motion::withdrawal(1e-3 + sig * z) : m;
        const SphereState s = sp.state(c + sig * z, mz);
        const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2 * pi);
        P += w * pdf * s.load_over_EstarR2, M += w * pdf * s.moment_over_EstarR3, N += w * pdf * s.N;
        L1 += w * pdf * std::fabs(s.load_over_EstarR2);
      }
      CHECK(std::fabs(e.load_over_EstarR2 - P) <= 1e-8 * L1);
      CHECK(std::fabs(e.moment_over_EstarR3 - M) <= 1e-8 * std::fabs(M) + 1e-30);
      CHECK(std::fabs(e.N - N) <= 1e-8 * N + 1e-30);
    }
  }
  const SphereState a = sp.state(5e-4, Motion::approach(), SphereHeights{sig});
  const SphereState w = sp.state(5e-4, Motion::withdrawal(5e-4), SphereHeights{sig});
  CHECK(std::fabs(a.load_over_EstarR2 - w.load_over_EstarR2) <= 1e-13 * std::fabs(a.load_over_EstarR2));
  const double c = 8e-4, P0 = sp.state(c).load_over_EstarR2;
  const double d1 = sp.state(c, Motion{}, SphereHeights{4e-6}).load_over_EstarR2 - P0;
  const double d2 = sp.state(c, Motion{}, SphereHeights{2e-6}).load_over_EstarR2 - P0;
  CHECK(d1 / d2 >= 3.5);
  CHECK(d1 / d2 <= 4.5);
}

TEST_CASE("sphere: the inverse over Gaussian heights", "[sphere][gaussian][inverse]") {
  // The smoothed load also falls and then rises (docs/model.md §12): every root by its residual (1e-10 of the
  // load's scale: the roots are converged to 4e-15 in c and the load to 1e-11 of its L1 norm) and the set by
  // a scan of sign changes.
  const RoughSphere sp(paper_table(), SphereGeometry{kRho, kEta});
  const SphereHeights h{2e-5};
  const double cr = sp.c_r_over_R();
  const auto P = [&](double c) { return sp.state(c, Motion{}, h).load_over_EstarR2; };
  const double lo = cr - 8 * h.sigma_over_R, hi = 2e-3;
  double Pmin = 0;
  for (int i = 1; i <= 400; ++i) Pmin = std::min(Pmin, P(lo + (hi - lo) * i / 400.0));
  for (double target : {1.1 * Pmin, 0.5 * Pmin, 0.0, 1e-6}) {
    const LoadSolutions r = sp.solve_load(target, Motion{}, h);
    for (double c : r.c_over_R) CHECK(std::fabs(P(c) - target) <= 1e-10 * std::fabs(Pmin));
    CHECK(static_cast<int>(r.c_over_R.size()) == sign_changes(P, target, lo, hi, 1500));
  }
}

// --- warnings and bad input -------------------------------------------------------------------------------

TEST_CASE("sphere: warnings name the stretched assumption", "[sphere][warnings]") {
  const auto kinds = [](const std::vector<SphereWarning>& w) {
    std::vector<SphereWarningKind> k;
    for (const SphereWarning& x : w) k.push_back(x.kind);
    return k;
  };
  const auto has = [&](const std::vector<SphereWarning>& w, SphereWarningKind k) {
    const std::vector<SphereWarningKind> v = kinds(w);
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  const RoughSphere dense(paper_table(), SphereGeometry{kRho, kEta}), sparse = dense.with_geometry({kRho, 10.0});
  // At c = 1e-3 R the deepest spot has a = 0.74 rho: wider than half the spacing 1/(2 sqrt(1e5)) R = 0.0016 R.
  const std::vector<SphereWarning> w = dense.warnings(1e-3);
  CHECK(has(w, SphereWarningKind::spots_overlap));
  CHECK(has(w, SphereWarningKind::large_contact_radius));
  CHECK_FALSE(has(sparse.warnings(1e-3), SphereWarningKind::spots_overlap));  // spacing 0.16 R
  CHECK(w[0].message.find("0.001581") != std::string::npos);                  // names the limit
  CHECK(dense.warnings(-5e-4).empty());                                       // nothing interacts
  CHECK(dense.warnings(-1e-4 + 1e-9, Motion::approach()).size() <= 1);        // a small landing spot
  // r/R of the outermost interacting asperity: sqrt(2 (c - c^l)) > 0.2 from c/R = 0.02.
  CHECK(has(sparse.warnings(0.03), SphereWarningKind::large_interaction_radius));
  CHECK_FALSE(has(sparse.warnings(0.015), SphereWarningKind::large_interaction_radius));
  // A long adhesive range: |c^l|/R = 1.0001 * 0.02 > 0.01 at every c.
  const RoughSphere wide(AsperityTable::embedded().asperity(1.0, 0.01), SphereGeometry{0.02, 10.0});
  CHECK(has(wide.scene_warnings(), SphereWarningKind::long_adhesive_range));
  CHECK(dense.scene_warnings().empty());
  CHECK(has(dense.warnings(1e-3, Motion{}, SphereHeights{1e-5}), SphereWarningKind::spots_overlap));
}

TEST_CASE("sphere: bad input is an Error naming the value and its range", "[sphere][input]") {
  const auto message = [](auto&& f) {
    try {
      f();
    } catch (const Error& e) {
      CHECK(e.kind() == ErrorKind::bad_argument);
      return std::string(e.what());
    }
    FAIL("no adhroll::Error");
    return std::string();
  };
  const TableAsperity& m = paper_table();
  CHECK(message([&] { RoughSphere(m, SphereGeometry{0.01, 0.0}); }).find("(0, inf)") != std::string::npos);
  CHECK(message([&] { RoughSphere(m, SphereGeometry{0.01, -3.0}); }).find("-3") != std::string::npos);
  CHECK(message([&] { RoughSphere(m, SphereGeometry{0.01, std::nan("")}); }).find("nan") != std::string::npos);
  CHECK(message([&] { RoughSphere(m, SphereGeometry{1.0, 1e5}); }).find("rho/R = 1 is outside") != std::string::npos);
  CHECK(message([&] { RoughSphere(m, SphereGeometry{0.0, 1e5}); }).find("(0, 1)") != std::string::npos);
  const RoughSphere sp(m, SphereGeometry{kRho, kEta});
  CHECK(message([&] { sp.state(1e-3, Motion::withdrawal(5e-4)); }).find("below c/R = 0.001") != std::string::npos);
  CHECK(message([&] {
          sp.state(1e-3, Motion{MotionKind::withdrawal, std::nullopt});
        }).find("needs c_max") != std::string::npos);
  CHECK(message([&] {
          sp.state(1e-3, Motion{MotionKind::rolling, 2e-3});
        }).find("only to withdrawal") != std::string::npos);
  CHECK(message([&] {
          sp.state(1e-3, Motion{static_cast<MotionKind>(7), std::nullopt});
        }).find("motion = 7") != std::string::npos);
  CHECK(message([&] { parse_motion("sliding"); }).find("'sliding' is unknown") != std::string::npos);
  CHECK(parse_motion("withdrawal") == MotionKind::withdrawal);
  CHECK(message([&] { sp.state(0.2); }).find("c/R = 0.2 is outside") != std::string::npos);
  CHECK(message([&] { sp.state(std::nan("")); }).find("nan") != std::string::npos);
  CHECK(message([&] { sp.solve_load(std::nan("")); }).find("P/(E* R^2) = nan") != std::string::npos);
  CHECK(message([&] { sp.state(1e-3, Motion{}, SphereHeights{0.0}); }).find("sigma/R = 0") != std::string::npos);
  CHECK(message([&] { sp.state(0.099, Motion{}, SphereHeights{1e-3}); }).find("8 sigma/R") != std::string::npos);
  SphereContactHistory h;
  CHECK(message([&] { sp.step(h, 1e-3, -1.0); }).find("rolled distance/R = -1") != std::string::npos);
  h.memory_over_R = -1.0;
  const SphereContactHistory bad = h;
  CHECK(message([&] { sp.step(h, 1e-3, 0.0); }).find("memory_over_R = -1") != std::string::npos);
  CHECK(h.memory_over_R == bad.memory_over_R);  // left unchanged
}

// --- ground truth: explicit tracking of discrete asperities (tests/sphere_tracking.hpp) ----------------------

TEST_CASE("sphere: steady rolling agrees with explicit tracking within the sampling error", "[sphere][tracking]") {
  // Poisson asperities (24 seeds) on a strip 40 contact radii long, rolled through at c/R = 1e-3 in steps of
  // r_r/40 and averaged over the steps once the first contact diameter has passed. The seeds' spread gives the
  // standard error (~1/sqrt(N) of the instantaneous spread, N = 712 interacting asperities, reduced by the
  // averaging); the continuum must lie within 4 of them plus 2e-4 of its value, the bias of the step (a line
  // whose deepest point reaches c^r between two steps is missed: (step/y_m)^2/16 = 4e-5 of the lines, twice).
  // The moment is measured three ways: the asperities' sum of q x, the same over the hanging ones alone (the
  // disc d >= c^r contributes zero on average by symmetry, so this estimates the same M with less noise), and
  // the jump-outs per rolled distance times dw (the energy balance).
  const TableAsperity& m = paper_table();
  const RoughSphere sp(m, SphereGeometry{kRho, kEta});
  const double c = 1e-3, cr = sp.c_r_over_R(), cl = sp.c_l_over_R();
  const double rl = std::sqrt(2.0 * (c - cl)), rr = std::sqrt(2.0 * (c - cr)), dx = rr / 40, roll = 40 * rl;
  const SphereState cont = sp.state(c);
  Stat P, M, Mh, Me, N, S;
  double inst_P2 = 0, snaps = 0;
  for (int seed = 0; seed < 24; ++seed) {
    Tracker t(m, kRho, kEta, 0.0, roll + 3 * rl, 1.01 * rl, 1000 + seed, false, 0.0, rl + dx);

    double sP = 0, sM = 0, sMh = 0, sN = 0, sS = 0, n = 0, lost0 = 0;
    const double start = 2 * rl + dx;  // the first asperities have passed the whole contact
    for (double X = 0; X < roll; X += dx) {
      if (X < start && X + dx >= start) lost0 = t.lost();
      const Sums s = t.step(c, dx);
      if (X + dx < start) continue;
      sP += s.P, sM += s.M, sMh += s.M_hang, sN += s.N, sS += s.S, n += 1;
      inst_P2 += (s.P - cont.load_over_EstarR2) * (s.P - cont.load_over_EstarR2), snaps += 1;
    }
    P.add(sP / n), M.add(sM / n), Mh.add(sMh / n), N.add(sN / n), S.add(sS / n);
    Me.add((t.lost() - lost0) / (n * dx));
  }
  const auto agrees = [](const Stat& st, double ref) {
    return std::fabs(st.mean() - ref) <= 4.0 * st.se() + 2e-4 * std::fabs(ref);
  };
  CHECK(agrees(P, cont.load_over_EstarR2));
  CHECK(agrees(M, cont.moment_over_EstarR3));
  CHECK(agrees(Mh, cont.moment_over_EstarR3));
  CHECK(agrees(Me, cont.moment_over_EstarR3));
  CHECK(agrees(N, cont.N));
  CHECK(agrees(S, cont.real_area_over_R2));
  report("steady rolling: tracked P / continuum - 1", P.mean() / cont.load_over_EstarR2 - 1.0);
  report("steady rolling: its standard error (relative)", P.se() / cont.load_over_EstarR2);
  report("steady rolling: tracked M (hanging) / continuum - 1", Mh.mean() / cont.moment_over_EstarR3 - 1.0);
  report("steady rolling: its standard error (relative)", Mh.se() / cont.moment_over_EstarR3);
  report("steady rolling: M from jump-outs / continuum - 1", Me.mean() / cont.moment_over_EstarR3 - 1.0);
  report("steady rolling: its standard error (relative)", Me.se() / cont.moment_over_EstarR3);
  // The instantaneous spread of a Poisson sum is sqrt(eta int q^2 dA) (the plane integral's Q2): the tracked
  // spread within 10 % of it (the estimate from ~40000 correlated steps of 24 strips is good to a few %).
  const PlaneSums plane = plane_integral(m, kRho, kEta, MotionKind::rolling, c, 0.0);
  const double sd = std::sqrt(inst_P2 / snaps), sd_pred = std::sqrt(plane.Q2);
  CHECK(std::fabs(sd / sd_pred - 1.0) <= 0.1);
  // The continuum is within 1 % of one sphere's load (one standard deviation) once N (sd/P)^2/1e-4 asperities
  // interact: sd/P falls like 1/sqrt(N).
  const double n_1pc = cont.N * plane.Q2 / (1e-4 * cont.load_over_EstarR2 * cont.load_over_EstarR2);
  const double n_1pc_moment = cont.N * plane.M2 / (1e-4 * cont.moment_over_EstarR3 * cont.moment_over_EstarR3);
  report("instantaneous relative sd of P at N = 712", sd / cont.load_over_EstarR2);
  report("interacting asperities for 1 % in P", n_1pc);
  report("interacting asperities for 1 % in the instantaneous moment", n_1pc_moment);
  CHECK(n_1pc > 1e4);  // 2.4e4 for this scene: far more than the 712 that interact
  CHECK(n_1pc < 1e5);
}

TEST_CASE("sphere: Gaussian heights agree with tracked asperities of random heights", "[sphere][tracking][gaussian]") {
  // Each asperity has its own height z ~ N(0, sigma^2) (sigma = 0.2 |c^r|) and jumps in iff its own penetration
  // reaches c^r: the tracked means against the expectations over heights, within 4 standard errors plus the
  // step's bias (as above). At c/R = -1e-4 = c^r only the raised asperities interact.
  const TableAsperity& m = paper_table();
  const RoughSphere sp(m, SphereGeometry{kRho, kEta});
  const double sig = 2e-5, cl = sp.c_l_over_R();
  for (double c : {-1e-4, 1e-3}) {
    const SphereState cont = sp.state(c, Motion{}, SphereHeights{sig});
    const double rl = std::sqrt(2.0 * (c + 8 * sig - cl)), dx = rl / 40, roll = 30 * rl;
    Stat P, Mh, N;
    for (int seed = 0; seed < 16; ++seed) {
      Tracker t(m, kRho, kEta, 0.0, roll + 3 * rl, 1.01 * rl, 5000 + seed, false, sig, rl + dx);
      double sP = 0, sM = 0, sN = 0, n = 0;
      for (double X = 0; X < roll; X += dx) {
        const Sums s = t.step(c, dx);
        if (X < 2 * rl) continue;
        sP += s.P, sM += s.M_hang, sN += s.N, n += 1;
      }
      P.add(sP / n), Mh.add(sM / n), N.add(sN / n);
    }
    CHECK(std::fabs(P.mean() - cont.load_over_EstarR2) <= 4.0 * P.se() + 2e-4 * std::fabs(cont.load_over_EstarR2));
    CHECK(std::fabs(Mh.mean() - cont.moment_over_EstarR3) <= 4.0 * Mh.se() + 2e-4 * cont.moment_over_EstarR3);
    CHECK(std::fabs(N.mean() - cont.N) <= 4.0 * N.se() + 2e-4 * cont.N);
  }
}

TEST_CASE("sphere: normal press-and-pull cycles agree with explicit tracking", "[sphere][tracking]") {
  // Poisson asperities (64 seeds) on a square around the contact, no rolling. The path: pressed from far away to
  // 1e-3 R and pulled off (one loop), pressed to 5e-4 R, pulled back to 2e-4 R (still attached), pressed to
  // 6e-4 R and pulled off. The continuum's approach and withdrawal(c_max) motions cover the first press and
  // pull, the second press and the partial pull; the reduced state covers the whole path and is exact for
  // normal motion (its memory disc is the attached disc). Each tracked mean within 4 standard errors of them.
  const TableAsperity& m = paper_table();
  const RoughSphere sp(m, SphereGeometry{kRho, kEta});
  const double far = -2.5e-4;
  std::vector<PathStep> path;
  std::vector<Motion> motion;  // the continuum motion of each step, if one applies
  const auto leg = [&](double from, double to, int n, std::optional<Motion> mo) {
    press(path, from, to, n);
    for (int i = 0; i < n; ++i) motion.push_back(mo ? *mo : Motion{MotionKind::rolling, -1.0});
  };
  leg(far, 1e-3, 60, Motion::approach());
  leg(1e-3, far, 60, Motion::withdrawal(1e-3));
  leg(far, 5e-4, 40, Motion::approach());
  leg(5e-4, 2e-4, 20, Motion::withdrawal(5e-4));
  leg(2e-4, 6e-4, 20, std::nullopt);
  leg(6e-4, far, 40, std::nullopt);
  const double reach = std::sqrt(2.0 * (1e-3 - sp.c_l_over_R())) * 1.01;
  std::vector<Stat> P(path.size());
  std::vector<double> lost(path.size());
  for (int seed = 0; seed < 64; ++seed) {
    Tracker t(m, kRho, kEta, -reach, reach, reach, 9000 + seed, false, 0.0, 2 * reach);
    for (std::size_t j = 0; j < path.size(); ++j) {
      P[j].add(t.step(path[j].c, 0.0).P);
      lost[j] += t.lost() / 64;
    }
  }
  SphereContactHistory h;
  double lost_reduced = 0, worst = 0;
  for (std::size_t j = 0; j < path.size(); ++j) {
    const SphereContactStep r = sp.step(h, path[j].c, 0.0);
    lost_reduced += r.dissipated_over_EstarR3;
    CHECK(std::fabs(P[j].mean() - r.load_over_EstarR2) <= 4.0 * P[j].se() + 1e-12);
    CHECK(r.moment_over_EstarR3 == 0.0);
    if (motion[j].c_max_over_R && *motion[j].c_max_over_R < 0.0) continue;  // no continuum motion here
    const double cont = sp.state(path[j].c, motion[j]).load_over_EstarR2;
    CHECK(std::fabs(P[j].mean() - cont) <= 4.0 * P[j].se() + 1e-12);
    // The reduced state is the continuum itself on normal paths (the same integrals of the bound curves).
    CHECK(std::fabs(r.load_over_EstarR2 - cont) <= 1e-12 * (std::fabs(cont) + 1e-6));
    if (P[j].se() > 0.0) worst = std::max(worst, std::fabs(P[j].mean() - cont) / P[j].se());
  }
  report("normal cycles: worst |tracked - continuum| in standard errors", worst);
  // Energy: two full loops' jump-outs; the reduced state counts the rings it loses, the tracking its jump-outs.
  CHECK(std::fabs(lost_reduced - lost.back()) <= 0.01 * lost.back());
}

TEST_CASE("sphere: the reduced contact state is exact in steady rolling", "[sphere][contact]") {
  // After a press and a roll longer than the band's reach, the reduced state is the steady crescent: its load and
  // moment are state(c) of the rolling motion (the same integrals), and the energy it loses per rolled distance
  // is that moment (docs/model.md §12): 1e-12 relative.
  const RoughSphere sp(paper_table(), SphereGeometry{kRho, kEta});
  const double c = 1e-3, ds = 1e-4;
  SphereContactHistory h;
  for (int i = 1; i <= 50; ++i) sp.step(h, -2e-4 + (c + 2e-4) * i / 50, 0.0);
  SphereContactStep r;
  for (int i = 0; i < 1500; ++i) r = sp.step(h, c, ds);
  const SphereState st = sp.state(c);
  CHECK(std::fabs(r.load_over_EstarR2 - st.load_over_EstarR2) <= 1e-12 * st.load_over_EstarR2);
  CHECK(std::fabs(r.moment_over_EstarR3 - st.moment_over_EstarR3) <= 1e-12 * st.moment_over_EstarR3);
  CHECK(std::fabs(r.dissipated_over_EstarR3 / ds - st.moment_over_EstarR3) <= 1e-12 * st.moment_over_EstarR3);
  const SphereContactStep again = sp.contact_load(h);
  CHECK(again.load_over_EstarR2 == r.load_over_EstarR2);
  // Pulled off without rolling, the memory disc holds: withdrawal after pressing to c.
  r = sp.step(h, 2e-4, 0.0);
  const double wd = sp.state(2e-4, Motion::withdrawal(c)).load_over_EstarR2;
  CHECK(r.load_over_EstarR2 <= wd);    // the band behind adds its hanging (tensile) asperities to the disc
  CHECK(r.moment_over_EstarR3 > 0.0);  // and its moment stays
}

TEST_CASE("sphere: the reduced contact state reproduces tracking on combined paths", "[sphere][tracking][contact]") {
  // Stratified asperities (128 seeds, ETA = 1e5) pressed to c_m = 1e-3 R, rolled 2 contact radii, then pulled off
  // while rolling at dc/ds = kappa r_r (r_r the disc's radius at c_m): gently (0.1), as steeply as the disc's own
  // slope (1), steeply (5); pressed, rolled, stopped and pulled off at rest; and pressed, pulled back to 2e-4 R,
  // rolled and pulled off while rolling. Steps of r_r/100. The reduced state must stay within its bound at every
  // step: the load within 0.2 % of the path's largest |P|, the moment within 3 % of the steady moment at c_m, the
  // energy lost over the path within 1 %, each plus 4.5 standard errors of the tracked mean.
  const TableAsperity& m = paper_table();
  const RoughSphere sp(m, SphereGeometry{kRho, kEta});
  const double cm = 1e-3, far = -2.5e-4, cr = sp.c_r_over_R(), cl = sp.c_l_over_R();
  const double rl = std::sqrt(2.0 * (cm - cl)), rr = std::sqrt(2.0 * (cm - cr)), dx = rr / 100;
  const double M_steady = sp.state(cm).moment_over_EstarR3;
  struct Path {
    const char* name;
    std::vector<PathStep> steps;
  };
  std::vector<Path> paths;
  const auto build = [&](const char* name, double c_roll, double kappa, bool stop) {
    Path p{name, {}};
    press(p.steps, far, cm, 100);
    if (c_roll < cm) press(p.steps, cm, c_roll, 100);
    for (double s = 0; s < 2 * rl; s += dx) p.steps.push_back({c_roll, dx});
    for (double c = c_roll; c > far;) {
      c = std::max(c - (stop ? rr * rr / 80 : kappa * rr * dx), far);
      p.steps.push_back({c, stop ? 0.0 : dx});
    }
    paths.push_back(std::move(p));
  };
  build("press, roll, pull off rolling gently (dc/ds = 0.1 r_r)", cm, 0.1, false);
  build("press, roll, pull off rolling at dc/ds = r_r", cm, 1.0, false);
  build("press, roll, pull off rolling steeply (dc/ds = 5 r_r)", cm, 5.0, false);
  build("press, roll, stop, pull off at rest", cm, 0.0, true);
  build("press, pull back to 2e-4 R, roll, pull off rolling at dc/ds = r_r", 2e-4, 1.0, false);
  // More seeds for the figures docs/model.md §13 quotes: ADHROLL_SPHERE_SEEDS (the bound's test uses 128).
  const char* more = std::getenv("ADHROLL_SPHERE_SEEDS");
  const int seeds = more ? std::max(std::atoi(more), 2) : 128;
  double worst_P = 0, worst_M = 0, worst_E = 0;
  for (const Path& p : paths) {
    double length = 0;
    for (const PathStep& s : p.steps) length += s.ds;
    const std::size_t n = p.steps.size();
    std::vector<Stat> P(n), M(n);
    Stat E;
    for (int seed = 0; seed < seeds; ++seed) {
      Tracker t(m, kRho, kEta, -rl - dx, length + rl + dx, 1.01 * rl, 20000 + seed, true, 0.0, rl + 2 * dx);
      for (std::size_t j = 0; j < n; ++j) {
        const Sums s = t.step(p.steps[j].c, p.steps[j].ds);
        P[j].add(s.P), M[j].add(s.M_hang);
      }
      E.add(t.lost());
    }
    double P_max = 0;
    for (const Stat& s : P) P_max = std::max(P_max, std::fabs(s.mean()));
    SphereContactHistory h;
    double lost = 0, path_M = 0, path_M_se = 0;
    std::size_t at = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const SphereContactStep r = sp.step(h, p.steps[j].c, p.steps[j].ds);
      lost += r.dissipated_over_EstarR3;
      const double dP = std::fabs(r.load_over_EstarR2 - P[j].mean()),
                   dM = std::fabs(r.moment_over_EstarR3 - M[j].mean());
      CHECK(dP <= 2e-3 * P_max + 4.5 * P[j].se());
      CHECK(dM <= 0.03 * M_steady + 4.5 * M[j].se());
      worst_P = std::max(worst_P, dP / P_max), worst_M = std::max(worst_M, dM / M_steady);
      if (dM > path_M) path_M = dM, path_M_se = M[j].se(), at = j;
    }
    report(std::string(p.name) + ": worst |dM| / steady M", path_M / M_steady);
    report(std::string(p.name) + ": its standard error / steady M", path_M_se / M_steady);
    report(std::string(p.name) + ": at step", static_cast<double>(at));
    report(std::string(p.name) + ": of", static_cast<double>(n));
    CHECK(std::fabs(lost - E.mean()) <= 0.01 * E.mean() + 4.5 * E.se());
    worst_E = std::max(worst_E, std::fabs(lost / E.mean() - 1.0));
    report(std::string(p.name) + ": energy reduced/tracked - 1", lost / E.mean() - 1.0);
  }
  report("combined paths: worst |dP| / max |P|", worst_P);
  report("combined paths: worst |dM| / steady M", worst_M);
  report("combined paths: worst energy error", worst_E);
}
