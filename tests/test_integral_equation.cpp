// The exact model against the integral equation GM2007 (2.4), solved here by quadrature
// (issue: exact model, "The integral equation (2.4)"). Tags [exact], [hard].
//
// Units: rho = 1, E* = 1. (2.4) reads
//   u(r) = (4/pi) int_0^inf p(s) K(k) s ds/(r + s),   k = 2 sqrt(r s)/(r + s),
// and the Landen transformation K(2 sqrt(t)/(1+t)) = (1+t) K(t), t = min(r,s)/max(r,s), turns it into
//   u(r) = (4/pi) [ int_0^r p(s) K(s/r) (s/r) ds + int_r^inf p(s) K(r/s) ds ],
// whose modulus approaches 1 only at s = r, where its complement |r - s|/max(r, s) is formed exactly.
// The gap is h(r) = u(r) + r^2/2 - c (parabolic tip, c > 0 pressed in).
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_rf.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "adhroll/exact.hpp"

using namespace adhroll;

namespace {

using boost::math::double_constants::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();

// gammabar for a Maugis lambda at fixed p0bar: docs/model.md §2, lambda = 2 p0^(2/3) (9/(16 pi g))^(1/3).
double gamma_for_lambda(double lambda, double p0) { return 9.0 / (16.0 * pi) * std::pow(2.0 / lambda, 3) * p0 * p0; }

// K(t) given t and its complement 1 - t. Away from t = 1 this is Boost's ellint_1; near t = 1 (where t
// itself may round to 1 and ellint_1 overflows) K = R_F(0, 1 - t^2, 1) (DLMF 19.25.1) with 1 - t^2 built
// from the exact complement.
double K_of(double t, double one_minus_t) {
  if (one_minus_t > 1e-3) return boost::math::ellint_1(t);
  return boost::math::ellint_rf(0.0, one_minus_t * (2.0 - one_minus_t), 1.0);
}

// int_0^len f(d) dd by tanh-sinh. The variable is a distance from a breakpoint, so the endpoint
// singularities (log at s = r, square root at s = a) are resolved in absolute terms. Boost stops once
// successive levels agree to 1e-12 of the L1 norm; the scheme converges double-exponentially, so the
// error left is at the level of rounding (observed ~1e-15).
template <class F>
double integrate_from_0(F f, double len) {
  if (!(len > 0.0)) return 0.0;
  // Built once (its abscissa tables are costly). Not const: Boost 1.74 defines this integrate() overload
  // without the const its declaration has.
  static boost::math::quadrature::tanh_sinh<double> ts;
  return ts.integrate(f, 0.0, len, 1e-12);
}

// int_x0^x1 f(s) ds, each half as a distance from its own endpoint (both endpoints may be singular).
template <class F>
double integrate_piece(F f, double x0, double x1) {
  const double m = 0.5 * (x1 - x0);
  return integrate_from_0([&](double d) -> double { return f(x0 + d, d, 0); }, m) +
         integrate_from_0([&](double d) -> double { return f(x1 - d, d, 1); }, m);
}

// Displacement u(r) of (2.4) for a pressure p(s) vanishing beyond b, with a kink at a.
// The s-integral is split at r, a and b.
template <class Pressure>
double displacement(const Pressure& p, double r, double a, double b) {
  std::vector<double> x{0.0, a, b};
  if (r > 0.0 && r < b) x.push_back(r);
  std::sort(x.begin(), x.end());
  x.erase(std::unique(x.begin(), x.end()), x.end());
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double x0 = x[i], x1 = x[i + 1];
    // dist = |r - s|, exact when the endpoint the distance d is measured from is r itself.
    sum += integrate_piece(
        [&](double s, double d, int from_right) -> double {
          const double end = from_right ? x1 : x0;
          const double dist = (end == r) ? d : std::fabs(r - s);
          if (r == 0.0) return p(s) * (0.5 * pi);                    // K(0) = pi/2
          if (s < r) return p(s) * K_of(s / r, dist / r) * (s / r);  // Landen, s < r
          return p(s) * K_of(r / s, dist / s);                       // Landen, s > r
        },
        x0, x1);
  }
  return 4.0 / pi * sum;  // GM2007 (2.4), E* = 1
}

// 2 pi int_0^b s f(s) ds, split at a.
template <class F>
double disc_integral(const F& f, double a, double b) {
  const auto g = [&](double s, double, int) -> double { return 2.0 * pi * s * f(s); };
  return integrate_piece(g, 0.0, a) + integrate_piece(g, a, b);
}

// One test state: a Material with the wanted lambda and a contact-branch state at 1 - alpha.
struct ContactCase {
  double lambda, one_minus_alpha, p0;
};

// The (alpha, lambda) points the accuracy requirement names: lambda in {0.05, 1, 20}, alpha from 0.02 to 0.999999.
const std::vector<ContactCase>& contact_cases() {
  static const std::vector<ContactCase> cases = [] {
    std::vector<ContactCase> v;
    const double p0s[] = {0.05, 0.1, 0.3};
    const double lambdas[] = {0.05, 1.0, 20.0};
    for (int i = 0; i < 3; ++i)
      for (double oma : {0.98, 0.5, 0.1, 1e-2, 1e-6}) v.push_back({lambdas[i], oma, p0s[i]});
    return v;
  }();
  return cases;
}

struct Built {
  ExactAsperity ex;
  AsperityState s;
  double theta;
};

Built build(const ContactCase& k) {
  ExactAsperity ex(Material(gamma_for_lambda(k.lambda, k.p0), k.p0));
  // theta = arccos(alpha) from 1 - alpha without cancellation: cos(theta) = 1 - 2 sin^2(theta/2).
  const double theta = 2.0 * std::asin(std::sqrt(0.5 * k.one_minus_alpha));
  const AsperityState s = ex.to_rho_units(ex.curve().contact(theta));
  return {ex, s, theta};
}

}  // namespace

TEST_CASE("the (2.4) quadrature reproduces the Hertz displacement (checks the test's own kernel)", "[exact]") {
  // Johnson (1985) eqs. 3.41-3.42 for p = (2/pi) sqrt(a^2 - r^2) (E* = rho = 1):
  //   u = a^2 - r^2/2 for r <= a, u = ((2a^2 - r^2) asin(a/r) + a sqrt(r^2 - a^2))/pi for r > a.
  const double a = 1.7;
  const auto pH = [a](double s) { return s < a ? 2.0 / pi * std::sqrt((a - s) * (a + s)) : 0.0; };
  double max_err = 0.0;
  for (double f : {0.0, 0.3, 0.9, 0.999999, 1.0, 1.000001, 1.5, 4.0}) {
    const double r = f * a;
    const double exact =
        r <= a ? a * a - 0.5 * r * r : ((2.0 * a * a - r * r) * std::asin(a / r) + a * std::sqrt(r * r - a * a)) / pi;
    const double u = displacement(pH, r, a, a);
    const double err = std::fabs(u - exact) / (a * a);
    max_err = std::max(max_err, err);
    INFO("r/a = " << f << ", u = " << u << ", Johnson = " << exact);
    // Quadrature converged to rounding (~1e-15 of a^2); 1e-13 leaves a margin of 100.
    CHECK(err <= 1e-13);
  }
  // The Landen form of the kernel equals the original one where the original is well conditioned.
  for (double r : {0.3, 1.0, 2.5})
    for (double s : {0.1, 0.7, 4.0}) {
      const double k = 2.0 * std::sqrt(r * s) / (r + s);
      const double direct = boost::math::ellint_1(k) * s / (r + s);
      const double landen = s < r ? K_of(s / r, 1.0 - s / r) * s / r : K_of(r / s, 1.0 - r / s);
      // Both are a few ulps from the true value (ellint_1 is accurate to ~2 eps); 16 eps budget.
      CHECK(std::fabs(landen - direct) <= 16.0 * eps * direct);
    }
  WARN("Hertz displacement by (2.4) quadrature: max error / a^2 = " << max_err);
}

TEST_CASE("contact-branch states satisfy the contact condition u(r) = c - r^2/2 of (2.4)", "[exact][hard]") {
  double max_err = 0.0, max_err_adh = 0.0, max_err_adh_ill = 0.0;  // the last at alpha = 0.999999
  for (const ContactCase& k : contact_cases()) {
    const Built B = build(k);
    const AsperityState& s = B.s;
    const double a = s.a_over_rho, b = s.b_over_rho, c = s.c_over_rho;
    const auto p = [&](double r) { return B.ex.pressure(s, r); };
    // The same pressure less its Hertz part, whose displacement is a^2 - r^2/2 inside a (Johnson 3.41).
    const auto pA = [&](double r) { return p(r) - (r < a ? 2.0 / pi * std::sqrt((a - r) * (a + r)) : 0.0); };
    for (double f : {0.0, 0.3, 0.7, 0.99, 0.999999}) {
      const double r = f * a;
      INFO("lambda = " << k.lambda << ", 1 - alpha = " << k.one_minus_alpha << ", r/a = " << f << ", a = " << a
                       << ", b = " << b << ", c = " << c);
      // c = a^2 - 2 p0 b sqrt(1-alpha^2) (corrected 2.9) can cancel, so the error is measured against
      // max(|c|, a^2), the size of the larger of the two terms u is built from.
      const double err = std::fabs(displacement(p, r, a, b) - (c - 0.5 * r * r)) / std::max(std::fabs(c), a * a);
      max_err = std::max(max_err, err);
      // Issue bound 1e-9; observed <= 1e-14 (quadrature at rounding level).
      CHECK(err <= 1e-9);
      // Adhesive part alone: u_A(r) = c - a^2 = -2 p0 b sqrt(1-alpha^2). As alpha -> 1 this is ~1e-10 of a^2,
      // invisible above; here it is tested on its own scale. The library's p carries the Hertz part with
      // rounding eps * (2a/pi), which (2.4) maps to ~eps * a^2 in u: that floor is added to the 1e-9.
      const double adh = c - a * a;
      const double err_adh = std::fabs(displacement(pA, r, a, b) - adh) / std::fabs(adh);
      const double floor = 4.0 * eps * a * a / std::fabs(adh);
      double& worst = floor < 1e-10 ? max_err_adh : max_err_adh_ill;
      worst = std::max(worst, err_adh);
      CHECK(err_adh <= 1e-9 + floor);
    }
  }
  WARN("contact condition: max |u - (c - r^2/2)| / max(|c|, a^2) = "
       << max_err << "; adhesive part u_A = c - a^2, relative: " << max_err_adh << " (alpha <= 0.99), "
       << max_err_adh_ill << " (alpha = 0.999999, rounding floor)");
}

TEST_CASE("the gap at the edge of the adhesive zone equals h0: h(b) = u(b) + b^2/2 - c = gammabar", "[exact][hard]") {
  double max_err = 0.0, max_err_ill = 0.0;  // relative to gammabar; well and ill conditioned points
  const auto check_gap = [&](const ExactAsperity& ex, const AsperityState& s) {
    const double a = s.a_over_rho, b = s.b_over_rho, c = s.c_over_rho, g = ex.material().gamma_bar();
    const double h = displacement([&](double r) { return ex.pressure(s, r); }, b, a, b) + 0.5 * b * b - c;
    // h(b) is the difference of u(b) and c - b^2/2, both ~b^2/2, so rounding in the pressure and in the
    // quadrature sum leaves ~eps * b^2/2 (observed <= 1.2 eps * b^2/2). That floor (32 ulps of b^2/2) is
    // allowed on top of the required 1e-9 * gammabar; it matters only where b^2/(2 gammabar) > 1e5, i.e. at
    // alpha = 0.999999 (b^2/(2 gammabar) ~ 4e8).
    const double floor = 32.0 * eps * 0.5 * b * b;
    const double err = std::fabs(h - g) / g;
    double& worst = floor < 1e-10 * g ? max_err : max_err_ill;
    worst = std::max(worst, err);
    INFO("lambda = " << ex.lambda() << ", branch " << to_string(s.kind) << ", a = " << a << ", b = " << b
                     << ", c = " << c << ", gammabar = " << g << ", h(b) = " << h);
    CHECK(std::fabs(h - g) <= 1e-9 * g + floor);
  };
  for (const ContactCase& k : contact_cases()) {
    const Built B = build(k);
    check_gap(B.ex, B.s);
  }
  // No-contact branch (2.10): uniform tension -p0 on the disc of radius b.
  for (double lambda : {0.05, 0.5, 3.0}) {
    const ExactAsperity ex(Material(gamma_for_lambda(lambda, 0.1), 0.1));
    for (double f : {0.2, 0.6, 1.0}) check_gap(ex, ex.to_rho_units(ex.curve().no_contact(f * ex.curve().beta0())));
  }
  WARN("gap at b: max |h(b) - gammabar| / gammabar = " << max_err << " (alpha <= 0.99 and no-contact), " << max_err_ill
                                                       << " (alpha = 0.999999, rounding floor)");
}

TEST_CASE("the contact pressure tends to -p0 at the contact edge, with the square-root rate", "[exact]") {
  for (const ContactCase& k : contact_cases()) {
    const Built B = build(k);
    const AsperityState& s = B.s;
    const double a = s.a_over_rho, b = s.b_over_rho, p0 = B.ex.material().p0_bar();
    INFO("lambda = " << k.lambda << ", 1 - alpha = " << k.one_minus_alpha);
    // At and beyond a the adhesive stress -p0 acts (GM2007 (2.3)).
    CHECK(B.ex.pressure(s, a) == -p0);
    for (double e : {1e-4, 1e-8, 1e-12}) {
      const double r = a * (1.0 - e);
      const double d = B.ex.pressure(s, r) + p0;
      // Exact bounds from arctan X in [pi/2 - 1/X, pi/2], X = sqrt((b^2-a^2)/(a^2-r^2)), in the pressure of
      // docs/model.md §3: (2/pi) w <= p + p0 <= (2/pi) w (1 + p0/sqrt(b^2-a^2)), w = sqrt(a^2 - r^2).
      const double w = std::sqrt((a - r) * (a + r));
      const double lo = 2.0 / pi * w, hi = lo * (1.0 + p0 / std::sqrt((b - a) * (b + a)));
      // p is a difference of terms of size <= max(p0, 2a/pi): 8 ulps of that on either side.
      const double slack = 8.0 * eps * std::max(p0, 2.0 * a / pi);
      INFO("1 - r/a = " << e << ", p + p0 = " << d << ", bounds [" << lo << ", " << hi << "]");
      CHECK(d >= lo - slack);
      CHECK(d <= hi + slack);
    }
  }
}

TEST_CASE("the pressure integrates to the force: 2 pi int_0^b r p dr = q", "[exact]") {
  double max_err = 0.0;
  for (const ContactCase& k : contact_cases()) {
    const Built B = build(k);
    const AsperityState& s = B.s;
    const double a = s.a_over_rho, b = s.b_over_rho, q = s.q_over_Estar_rho2;
    const auto p = [&](double r) { return B.ex.pressure(s, r); };
    const double force = disc_integral(p, a, b);
    // q = (4/3) a^3 - 2 p0 b^2 (...) (corrected 2.9) may nearly cancel; the error of a quadrature is relative
    // to the integral of |integrand|, so that is the scale.
    const double scale = disc_integral([&](double r) { return std::fabs(p(r)); }, a, b);
    const double err = std::fabs(force - q) / scale;
    max_err = std::max(max_err, err);
    INFO("lambda = " << k.lambda << ", 1 - alpha = " << k.one_minus_alpha << ", q = " << q
                     << ", 2pi int r p = " << force);
    // Issue bound ~1e-10; observed ~1e-15 (rounding).
    CHECK(err <= 1e-10);
  }
  WARN("force: max |2 pi int r p dr - q| / (2 pi int r |p| dr) = " << max_err);
}
