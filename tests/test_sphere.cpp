// The rough sphere (adhroll/sphere.hpp; docs/model.md §12-§13): the bound curves against exact-model integrals,
// the 1-D reductions against direct integrals over the contact plane, the moment from the forces against the
// energy balance, the inverse's completeness, Gaussian heights, the warnings and bad input, and the ground
// truth: discrete asperities at random positions, each stepped with its own ContactHistory, through steady
// rolling, normal press-and-pull cycles and combined paths, against the continuum and the reduced DEM state.
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "adhroll/contact.hpp"
#include "adhroll/detail/sphere_impl.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"

using namespace adhroll;
using boost::math::double_constants::pi;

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

TEST_CASE("sphere: Chebyshev panels fit, integrate and differentiate polynomials of degree 16 exactly",
          "[sphere]") {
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
  for (int j = 0; j < detail::kSphereTerms; ++j) c[4 * j] = a[j], c[4 * j + 1] = I[j], c[4 * j + 2] = d[j], c[4 * j + 3] = 0;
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

/// P, M, S_r and N of the contract's rule, integrated over the contact plane line by line (y outer, x inner) with
/// the table model's own q and a: the attached x-interval of each line y, as the contract states it, in R units.
struct PlaneSums {
  double P = 0, M = 0, S = 0, N = 0;
};

PlaneSums plane_integral(const TableAsperity& m, double k, double eta, MotionKind kind, double c, double c_max) {
  const double cr = m.c_r() * k, cl = m.c_l() * k, on = m.c_contact() * k;
  // Per line |y| <= y0: x from -xb(y) (behind) to xf(y) (ahead); d = c - (x^2 + y^2)/2.
  double y0 = 0, back = 0, front = 0;  // xb^2 = 2 (c - back) - y^2, xf^2 = 2 (c - front) - y^2
  if (kind == MotionKind::rolling) {  // lines whose deepest point reaches c^r: ahead to c^r, behind to c^l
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
  const auto state = [&](double x, double y) { return m.withdrawal((c - 0.5 * (x * x + y * y)) / k); };
  // Inner integrals over x in [-xb, xf] of q, q x, a^2 and 1, split where d crosses the contact onset; the
  // ends have d = front or back, where the fold's square root sits (behind, at c^l): x = end -+ tau^2.
  const auto line = [&](double y) {
    PlaneSums s;
    const double xb = std::sqrt(std::max(2.0 * (c - back) - y * y, 0.0));
    const double xf = std::sqrt(std::max(2.0 * (c - front) - y * y, 0.0));
    std::vector<double> cuts = {-xb, xf};
    const double x_on2 = 2.0 * (c - on) - y * y;
    if (x_on2 > 0.0) {
      const double x_on = std::sqrt(x_on2);
      if (-x_on > -xb && -x_on < xf) cuts.push_back(-x_on);
      if (x_on > -xb && x_on < xf) cuts.push_back(x_on);
    }
    std::sort(cuts.begin(), cuts.end());
    for (int what = 0; what < 3; ++what) {
      const auto g = [&](double x) {
        const AsperityState st = state(x, y);
        return what == 0 ? st.q_over_Estar_rho2 : (what == 1 ? st.q_over_Estar_rho2 * x : st.a_over_rho * st.a_over_rho);
      };
      double v = 0;
      for (std::size_t i = 0; i + 1 < cuts.size(); ++i) v += gk_sqrt_ends(g, cuts[i], cuts[i + 1]);
      (what == 0 ? s.P : (what == 1 ? s.M : s.S)) = v;
    }
    s.N = xb + xf;
    return s;
  };
  // Outer integral over y = y0 sin(theta): the lines' lengths go like sqrt(y0 - |y|) at the edge.
  PlaneSums out;
  for (int what = 0; what < 4; ++what) {
    const auto g = [&](double th) {
      const PlaneSums s = line(y0 * std::sin(th));
      const double v = what == 0 ? s.P : (what == 1 ? s.M : (what == 2 ? s.S : s.N));
      return v * y0 * std::cos(th);
    };
    const double v = 2.0 * gk(g, 0.0, 0.5 * pi, 1e-11);  // both signs of y
    (what == 0 ? out.P : (what == 1 ? out.M : (what == 2 ? out.S : out.N))) = v;
  }
  // q in E* rho^2 and a in rho: P/(E* R^2) = eta R^2 k^2 int q, S_r/R^2 = pi eta R^2 k^2 int a^2, N = eta R^2 int 1.
  out.P *= eta * k * k, out.M *= eta * k * k, out.S *= pi * eta * k * k, out.N *= eta;
  return out;
}

}  // namespace

TEST_CASE("sphere: the 1-D reductions equal the integrals over the contact plane", "[sphere][reduction]") {
  // The contract's rule integrated line by line over (x, y), against the library's reduction to integrals over
  // the penetration (r dr = R du, the crescent's arc 2 arcsin(y_m/r)); both on the table model, so only the
  // reduction and the quadratures differ: 1e-8 of the plane integral's |P| scale (its nested Gauss-Kronrod is
  // good to ~1e-10). M from the forces (the plane's int q x) against the state's energy balance
  // 2 eta R y_m dw: 1e-7 relative (the table's q integrates to dw within 1e-9, the plane's quadrature ~1e-10).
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
    const Motion mo = cs.kind == MotionKind::withdrawal ? Motion::withdrawal(cs.c_max)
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
      CHECK(st.moment_over_EstarR3 == 0.0);  // M = 0 without rolling (the contract)
    }
  }
}
