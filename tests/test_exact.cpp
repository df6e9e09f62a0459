// Tests of the exact Maugis-Dugdale model (issue: exact model). Tags [exact], [hard].
// The integral equation (2.4) checks are in test_integral_equation.cpp.
#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll/exact.hpp"

using namespace adhroll;

namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
constexpr double half_pi = 1.570796326794896619231321691639751442;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

// gammabar for a Maugis lambda at fixed p0bar: physics.md section 2, lambda = 2 p0^(2/3) (9/(16 pi g))^(1/3),
// so gammabar = (9/(16 pi)) (2/lambda)^3 p0^2 (gammabar ~ p0^2 at fixed lambda).
double gamma_for_lambda(double lambda, double p0) { return 9.0 / (16.0 * pi) * std::pow(2.0 / lambda, 3) * p0 * p0; }

ExactAsperity asperity_with_lambda(double lambda, double p0 = 0.1) {
  return ExactAsperity(Material(gamma_for_lambda(lambda, p0), p0));
}

std::vector<double> log_space(double lo, double hi, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (n - 1)));
  return v;
}

double rel(double x, double ref) { return std::fabs(x - ref) / std::fabs(ref); }

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Regimes
// ---------------------------------------------------------------------------------------------------

TEST_CASE("regime switches found by the branch logic match physics.md's closed forms", "[exact]") {
  // toms748 to 52 bits on a smooth function: a few ulps of lambda ~ 1e-15 relative; allow 1e-13.
  CHECK(lambda_fold_switch() == Approx(2.0 * std::cbrt(9.0 * pi / (128.0 * (pi - 1.0)))).epsilon(1e-13));
  CHECK(lambda_landing_switch() == Approx(2.0 * std::cbrt(9.0 / 256.0)).epsilon(1e-13));
  // physics.md section 4 prints them as 0.93795 and 0.65519.
  CHECK(lambda_fold_switch() == Approx(0.93795).margin(5e-6));
  CHECK(lambda_landing_switch() == Approx(0.65519).margin(5e-6));
}

TEST_CASE("the fold and landing predicates flip exactly at the switch points", "[exact]") {
  const double lf = lambda_fold_switch(), ll = lambda_landing_switch();
  const MaugisCurve f_lo(lf * (1 - 1e-9)), f_hi(lf * (1 + 1e-9));
  const MaugisCurve l_lo(ll * (1 - 1e-9)), l_hi(ll * (1 + 1e-9));
  CHECK(f_lo.fold_on_no_contact());
  CHECK_FALSE(f_hi.fold_on_no_contact());
  CHECK(l_lo.lands_on_no_contact());
  CHECK_FALSE(l_hi.lands_on_no_contact());
  // Each switch moves only its own predicate.
  CHECK_FALSE(f_lo.lands_on_no_contact());
  CHECK_FALSE(f_hi.lands_on_no_contact());
  CHECK(l_lo.fold_on_no_contact());
  CHECK(l_hi.fold_on_no_contact());
  // The fold on the no-contact branch is the closed form c^l = -gammabar - 8 p0^2/pi^2 (physics.md section 4),
  // i.e. delta_l = delta_r - beta*^2/2 in Maugis units.
  CHECK(f_lo.delta_l() == Approx(f_lo.delta_r() - 0.5 * f_lo.beta_star() * f_lo.beta_star()).epsilon(4 * eps));
  CHECK(f_hi.fold().branch == Branch::contact);
  CHECK(l_lo.landing().branch == Branch::no_contact);
  CHECK(l_hi.landing().branch == Branch::contact);
}

TEST_CASE("jump-out, loss, pull-off and stable states are continuous across the regime switches", "[exact][hard]") {
  // The quantities are continuous but not smooth in lambda at the switches. Across a gap of relative width h
  // they then move by O(h): the change across 2e-9 must be ~1e-4 of the change across 2e-5 (observed
  // 1.0000e-4 within 1e-3). A branch-logic jump J would show as ~J across both. Factor 2 margin on the
  // linear ratio, plus 1e-13 for rounding (the values are O(1) and computed to ~1e-15).
  for (double ls : {lambda_fold_switch(), lambda_landing_switch()}) {
    const MaugisCurve n_lo(ls * (1 - 1e-9)), n_hi(ls * (1 + 1e-9));
    const MaugisCurve w_lo(ls * (1 - 1e-5)), w_hi(ls * (1 + 1e-5));
    const auto check = [&](const char* what, double (*f)(const MaugisCurve&)) {
      const double narrow = std::fabs(f(n_hi) - f(n_lo)), wide = std::fabs(f(w_hi) - f(w_lo));
      INFO("switch lambda = " << ls << ": " << what << " changes by " << narrow << " across 2e-9, " << wide
                              << " across 2e-5");
      CHECK(narrow <= 2e-4 * wide + 1e-13);
    };
    check("c^l/D", [](const MaugisCurve& m) { return m.delta_l(); });
    check("dw/(F D)", [](const MaugisCurve& m) { return m.dw(); });
    check("pull-off/F", [](const MaugisCurve& m) { return m.pull_off(); });
    check("landing B", [](const MaugisCurve& m) { return m.landing().B; });
    check("q/F at c/D = -0.97", [](const MaugisCurve& m) { return m.stable(-0.97).P; });
    check("q/F at c/D = -0.5", [](const MaugisCurve& m) { return m.stable(-0.5).P; });
    check("q/F at c/D = 0", [](const MaugisCurve& m) { return m.stable(0.0).P; });
    check("q/F at c/D = 2", [](const MaugisCurve& m) { return m.stable(2.0).P; });
  }
}

TEST_CASE("the curve can be built for every lambda within 64 ulps of each switch point", "[exact][hard]") {
  // The regime predicates (beta* < beta0, 2 beta* <= beta0) and the fold search on the contact branch must
  // agree even where beta* and beta0 differ by an ulp: every lambda must give a curve with one fold.
  for (double ls : {lambda_fold_switch(), lambda_landing_switch()}) {
    double l = ls;
    for (int i = 0; i < 64; ++i) l = std::nextafter(l, 0.0);
    int failures = 0;
    for (int i = -64; i <= 64; ++i, l = std::nextafter(l, inf)) {
      INFO("lambda = " << detail_format(l) << " (" << i << " ulps from the switch " << ls << ")");
      try {
        const MaugisCurve m(l);
        m.check_single_fold();
      } catch (const std::exception& e) {
        ++failures;
        FAIL_CHECK("MaugisCurve(" << l << ") threw: " << e.what());
      }
    }
    CHECK(failures == 0);
  }
}
