// The exact model against a second opinion from another library, GSL (generator/second_opinion.cpp): the fold,
// the landing, the loss and the pull-off by GSL's Brent solvers and QAGP quadrature; the force as the integral of
// the pressure by QAGP; and the integral equation GM2007 (2.4) with GSL's complete elliptic integral. GSL is GPL-3:
// it is linked into the generator and the tests only. Tags [exact][gsl].
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_sf_ellint.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "adhroll/exact.hpp"
#include "second_opinion.hpp"

using namespace adhroll;

namespace {

constexpr double kPi = 3.14159265358979323846;

double gamma_for_lambda(double lambda, double p0) { return 9.0 * p0 * p0 / (2.0 * kPi * lambda * lambda * lambda); }

// int_lo^hi f by GSL's QAGP with the interior breakpoints `pts` (ascending, inside (lo, hi)), to epsrel.
template <class F>
double qagp(F f, double lo, std::vector<double> pts, double hi, double epsrel) {
  gsl_set_error_handler_off();
  gsl_function g;
  g.function = [](double x, void* p) { return (*static_cast<F*>(p))(x); };
  g.params = &f;
  pts.insert(pts.begin(), lo);
  pts.push_back(hi);
  std::unique_ptr<gsl_integration_workspace, void (*)(gsl_integration_workspace*)> w(
      gsl_integration_workspace_alloc(1000), gsl_integration_workspace_free);
  double r = 0, err = 0;
  const int status = gsl_integration_qagp(&g, pts.data(), pts.size(), 0.0, epsrel, 1000, w.get(), &r, &err);
  INFO("QAGP: " << gsl_strerror(status) << ", estimated error " << err);
  // GSL_EROUND: the tolerance asked lies below the integrand's own rounding there; the comparison that follows
  // bounds the result either way.
  CHECK((status == GSL_SUCCESS || status == GSL_EROUND));
  return r;
}

}  // namespace

TEST_CASE("GSL's second opinion agrees with the exact model: fold, landing, loss and pull-off", "[exact][gsl]") {
  std::vector<double> lambdas;
  for (int i = 0; i <= 36; ++i) lambdas.push_back(std::pow(10.0, -3.0 + 6.0 * i / 36.0));
  for (const double ls : {lambda_fold_switch(), lambda_landing_switch()})
    for (const double x : {-1e-2, -1e-4, 1e-4, 1e-2}) lambdas.push_back(ls * (1.0 + x));
  double worst[7] = {0};
  for (const double l : lambdas) {
    const MaugisCurve m(l);
    const gen::SecondOpinion o = gen::second_opinion(l);
    INFO("lambda = " << l);
    // What both sides solve to a few ulps (c^l at a minimum of c, the landing's root of a smooth equation, the
    // pull-off at a minimum of q): 1e-11 leaves a thousand.
    const double e[7] = {std::fabs(m.delta_l() - o.delta_l) / std::fabs(o.delta_l),
                         std::fabs(m.fold().P - o.P_fold),
                         std::fabs(m.landing().P - o.P_landing),
                         std::fabs(m.pull_off() - o.pull_off),
                         std::fabs(m.fold().A - o.A_fold),
                         std::fabs(m.landing().A - o.A_landing),
                         std::fabs(m.dw() - o.dw) / (std::fabs(o.dw) + 1e-5)};
    CHECK(e[0] <= 1e-11);
    CHECK(e[2] <= 1e-11);
    CHECK(e[3] <= 1e-11);
    CHECK(e[5] <= 1e-11);
    // The fold's P and A: GSL finds the fold as the root of a differenced slope, whose rounding (eps |delta|/h,
    // h = 1e-3 theta) over the slope's own slope puts theta off by up to ~1e-11 (observed 3e-11 in P); within
    // 2 % of lambda_1 that slope is flat (the fold and onset merge) and A moves by up to ~1e-8 (observed 2.5e-8).
    CHECK(e[1] <= 1e-10);
    CHECK(e[4] <= (std::fabs(l / lambda_fold_switch() - 1.0) < 0.02 ? 1e-7 : 1e-10));
    // dw: QAGP asked for 1e-11 over an integrand with a square root at the fold; 1e-9 relative, 1e-14 absolute.
    CHECK(e[6] <= 1e-9);
    for (int k = 0; k < 7; ++k) worst[k] = std::max(worst[k], e[k]);
  }
  WARN("GSL against the exact model, worst: c^l "
       << worst[0] << ", P at the fold " << worst[1] << ", at the landing " << worst[2] << ", pull-off " << worst[3]
       << "; A at the fold " << worst[4] << ", at the landing " << worst[5] << "; dw " << worst[6]);
}

TEST_CASE("the force is the integral of the pressure (GSL's QAGP split at a and b)", "[exact][gsl]") {
  // q = 2 pi int_0^b r p(r) dr (docs/model.md §3): p has a square-root edge at a and jumps to 0 at b. QAGP to 1e-12
  // with a and b as breakpoints; compared to 1e-10 of max(|q|, F).
  for (const double l : {0.3, 1.0, 5.0})
    for (const double p0 : {1e-3, 0.1}) {
      const ExactAsperity ex{Material(gamma_for_lambda(l, p0), p0)};
      const double F = ex.material().scales().F_over_Estar_rho2;
      std::vector<AsperityState> states = {ex.jump_out_state(), ex.jump_in_state(),
                                           ex.to_rho_units(ex.curve().pull_off_point())};
      for (const double c : {0.0, 0.01, 0.3}) states.push_back(ex.approach(c));
      for (const AsperityState& s : states) {
        if (s.kind == ContactKind::none) continue;
        // The jump states carry b; the fold's and the landing's b come from the curve.
        const double b = s.b_over_rho, a = s.a_over_rho;
        REQUIRE(b > 0.0);
        const auto f = [&](double r) { return 2.0 * kPi * r * ex.pressure(s, r); };
        const double q = a > 0.0 ? qagp(f, 0.0, {a}, b, 1e-12) : qagp(f, 0.0, {}, b, 1e-12);
        INFO("lambda = " << l << ", p0 = " << p0 << ", c/rho = " << s.c_over_rho);
        CHECK(std::fabs(q - s.q_over_Estar_rho2) <= 1e-10 * std::max(std::fabs(s.q_over_Estar_rho2), F));
      }
    }
}

TEST_CASE("the integral equation (2.4) holds with GSL's complete elliptic integral", "[exact][gsl][hard]") {
  // u(r) = (4/pi) [int_0^r p(s) K(s/r) (s/r) ds + int_r^b p(s) K(r/s) ds] (Landen's form of (2.4), modulus below
  // 1 but at s = r, where K has an integrable logarithm: a breakpoint for QAGP). The gap h(r) = u(r) + r^2/2 - c
  // vanishes in contact (r < a) and equals h0 = gammabar at the edge of the adhesive zone (r = b, Dugdale's
  // condition). K(k) = R_F(0, 1 - k^2, 1) (DLMF 19.25.1) by GSL, with 1 - k^2 from the complement 1 - k = |r - s|/
  // max(r, s), formed from the distance so that it keeps its digits at s -> r. QAGP to 1e-10; the gap checked to 1e-8
  // of gammabar.
  const auto K = [](double one_minus_k) {
    const double m = std::max(one_minus_k, 1e-300);  // s rounded onto r: the integrable logarithm's far end
    return gsl_sf_ellint_RF(0.0, m * (2.0 - m), 1.0, GSL_PREC_DOUBLE);
  };
  for (const double l : {0.5, 1.5})
    for (const double c_over_D : {0.0, 1.0}) {
      const double p0 = 0.1, g = gamma_for_lambda(l, p0);
      const ExactAsperity ex{Material(g, p0)};
      const AsperityState s = ex.approach(c_over_D * ex.material().scales().D_over_rho);
      REQUIRE(s.kind == ContactKind::contact);
      const double a = s.a_over_rho, b = s.b_over_rho, c = s.c_over_rho;
      const auto u = [&](double r) {
        const auto inner = [&](double x) { return ex.pressure(s, x) * K((r - x) / r) * (x / r); };
        const auto outer = [&](double x) { return ex.pressure(s, x) * K((x - r) / x); };
        double sum = 0.0;
        if (r > 0.0) sum += r < a ? qagp(inner, 0.0, {}, r, 1e-10) : qagp(inner, 0.0, {a}, r, 1e-10);
        if (r < b) sum += r < a ? qagp(outer, r, {a}, b, 1e-10) : qagp(outer, r, {}, b, 1e-10);
        return 4.0 / kPi * sum;
      };
      INFO("lambda = " << l << ", c/D = " << c_over_D << ": a = " << a << ", b = " << b);
      for (const double x : {0.2, 0.5, 0.8}) {
        const double r = x * a, gap = u(r) + 0.5 * r * r - c;
        INFO("r/a = " << x << ": gap = " << gap);
        CHECK(std::fabs(gap) <= 1e-8 * g);
      }
      const double edge = u(b) + 0.5 * b * b - c;
      CHECK(std::fabs(edge - g) <= 1e-8 * g);
    }
}
