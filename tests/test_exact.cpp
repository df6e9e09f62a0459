// Tests of the exact Maugis-Dugdale model (issue: exact model). Tags [exact], [hard].
// The integral equation (2.4) checks are in test_integral_equation.cpp.
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/exact.hpp"
#include "adhroll/model.hpp"
#include "adhroll/table.hpp"
#include "reference_maugis.hpp"

using namespace adhroll;

namespace {

using boost::math::double_constants::half_pi;
using boost::math::double_constants::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double qnan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

// gammabar for a Maugis lambda at fixed p0bar: docs/model.md §2, lambda = 2 p0^(2/3) (9/(16 pi g))^(1/3),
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

// All 17 significant digits, for messages about values an ulp apart.
std::string full(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

// ---------------------------------------------------------------------------------------------------
// Regimes
// ---------------------------------------------------------------------------------------------------

TEST_CASE("regime switches found by the branch logic match docs/model.md's closed forms", "[exact]") {
  // toms748 to 52 bits on a smooth function: a few ulps of lambda ~ 1e-15 relative; allow 1e-13.
  CHECK(lambda_fold_switch() == Approx(2.0 * std::cbrt(9.0 * pi / (128.0 * (pi - 1.0)))).epsilon(1e-13));
  CHECK(lambda_landing_switch() == Approx(2.0 * std::cbrt(9.0 / 256.0)).epsilon(1e-13));
  // docs/model.md §4 gives them as 0.93795 and 0.65519.
  CHECK(lambda_fold_switch() == Approx(0.93795).epsilon(0).margin(5e-6));
  CHECK(lambda_landing_switch() == Approx(0.65519).epsilon(0).margin(5e-6));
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
  // The fold on the no-contact branch is the closed form c^l = -gammabar - 8 p0^2/pi^2 (docs/model.md §4),
  // i.e. delta_l = delta_r - beta*^2/2 in Maugis units.
  CHECK(f_lo.delta_l() == Approx(f_lo.delta_r() - 0.5 * f_lo.beta_star() * f_lo.beta_star()).epsilon(4 * eps));
  CHECK(f_hi.fold().kind == ContactKind::contact);
  CHECK(l_lo.landing().kind == ContactKind::no_contact);
  CHECK(l_hi.landing().kind == ContactKind::contact);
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
      INFO("lambda = " << full(l) << " (" << i << " ulps from the switch " << full(ls) << ")");
      try {
        const MaugisCurve m(l);
        m.check_single_fold();
      } catch (const std::exception& e) {
        ++failures;
        FAIL_CHECK("MaugisCurve(" << full(l) << ") threw: " << e.what());
      }
    }
    CHECK(failures == 0);
  }
}

// ---------------------------------------------------------------------------------------------------
// Branches
// ---------------------------------------------------------------------------------------------------

TEST_CASE("the contact and no-contact branches meet at alpha = 0 (theta = pi/2) for every lambda", "[exact]") {
  double max_d = 0.0, max_P = 0.0;
  for (double l : log_space(0.01, 100.0, 41)) {
    const MaugisCurve m(l);
    const MaugisPoint nc = m.no_contact(m.beta0()), ct = m.contact(half_pi);
    INFO("lambda = " << l << ": no-contact (delta, P) = (" << full(nc.delta) << ", " << full(nc.P) << "), contact = ("
                     << full(ct.delta) << ", " << full(ct.P) << ")");
    // (2.10) gives delta = beta^2/2 - beta* beta + delta_r, a sum of terms up to |delta_r| = 2/(pi lambda)
    // (64 at lambda = 0.01) and beta0^2/2: their rounding, not |delta|, sets the scale (ULP budget 1e-14 of it).
    const double dscale = std::max({1.0, std::fabs(m.delta_r()), 0.5 * m.beta0() * m.beta0()});
    const double ed = std::fabs(nc.delta - ct.delta) / dscale;
    const double eP = std::fabs(nc.P - ct.P) / std::max(1.0, std::fabs(nc.P));
    max_d = std::max(max_d, ed);
    max_P = std::max(max_P, eP);
    CHECK(ed <= 1e-14);
    CHECK(eP <= 1e-14);
    // Both branches take b from the same stable root of (2.8): a few ulps.
    CHECK(std::fabs(ct.B - m.beta0()) <= 4 * eps * m.beta0());
    // a = alpha b with alpha = cos(fl(pi/2)) = 6.1e-17.
    CHECK(std::fabs(ct.A) <= 1e-16 * ct.B);
  }
  WARN("branches at alpha = 0: max delta mismatch / scale = " << max_d << ", max P mismatch = " << max_P);
}

// ---------------------------------------------------------------------------------------------------
// Limits and anchor values (docs/model.md §5)
// ---------------------------------------------------------------------------------------------------

TEST_CASE("pull-off tends to -2 F (DMT, lambda -> 0) and -1.5 F (JKR, lambda -> inf)", "[exact]") {
  // Issue: within 0.5% at lambda = 1e-3 and 1e3 (observed 3e-5 and 1e-7).
  CHECK(rel(MaugisCurve(1e-3).pull_off(), -2.0) <= 5e-3);
  CHECK(rel(MaugisCurve(1e3).pull_off(), -1.5) <= 5e-3);
  // The deviation shrinks monotonically towards each limit.
  double prev = inf;
  for (double l : {1e-1, 1e-2, 1e-3, 1e-4}) {
    const double d = std::fabs(MaugisCurve(l).pull_off() + 2.0);
    INFO("lambda = " << l << ": |pull-off/F + 2| = " << d);
    CHECK(d < prev);
    prev = d;
  }
  prev = inf;
  for (double l : {1e1, 1e2, 1e3, 1e4}) {
    const double d = std::fabs(MaugisCurve(l).pull_off() + 1.5);
    INFO("lambda = " << l << ": |pull-off/F + 1.5| = " << d);
    CHECK(d < prev);
    prev = d;
  }
}

TEST_CASE("fixed-grip jump-out tends to the JKR values c^l/D = -3 6^(-2/3) and q/F = -5/6", "[exact]") {
  const double delta_jkr = -3.0 * std::pow(6.0, -2.0 / 3.0);  // -0.90856 (docs/model.md §4)
  CHECK(delta_jkr == Approx(-0.90856).epsilon(0).margin(5e-6));
  const MaugisCurve m2(1e2), m3(1e3);
  const double dd2 = std::fabs(m2.delta_l() - delta_jkr), dd3 = std::fabs(m3.delta_l() - delta_jkr);
  const double dP2 = std::fabs(m2.fold().P + 5.0 / 6.0), dP3 = std::fabs(m3.fold().P + 5.0 / 6.0);
  INFO("|c^l/D - JKR| = " << dd2 << " (lambda 1e2), " << dd3 << " (1e3); |q/F + 5/6| = " << dP2 << ", " << dP3);
  // Observed convergence is O(lambda^-2): the deviation falls by ~100 per decade (checked, 50..200).
  CHECK(dd2 / dd3 == Approx(100.0).epsilon(0).margin(50.0));
  CHECK(dP2 / dP3 == Approx(100.0).epsilon(0).margin(50.0));
  // At lambda = 1e3 that rate predicts 1.4e-7 and 3.8e-8; tolerances are twice and thrice those.
  CHECK(dd3 <= 3e-7);
  CHECK(dP3 <= 1e-7);
  CHECK(m3.fold().kind == ContactKind::contact);
  WARN("JKR jump-out at lambda = 1e3: |c^l/D + 0.908560| = " << dd3 << ", |q/F + 5/6| = " << dP3);
}

TEST_CASE("Hertz tail: q -> (4/3) c^(3/2) at small adhesion, with a deviation falling as c grows", "[exact]") {
  const ExactAsperity ex(Material(1e-5, 1e-3));  // lambda = 0.52, F = pi w rho = 3.1e-8
  const double F = ex.material().scales().F_over_Estar_rho2;
  double prev = inf;
  for (double c : {0.01, 0.1, 1.0, 3.0, 10.0}) {
    const double qH = 4.0 / 3.0 * std::pow(c, 1.5);  // Hertz, rho = E* = 1
    const AsperityState s = ex.withdrawal(c);
    const double dev = 1.0 - s.q_over_Estar_rho2 / qH;
    INFO("c = " << c << ": 1 - q/qH = " << dev << ", (qH - q)/F = " << (qH - s.q_over_Estar_rho2) / F);
    // Adhesion only pulls (dev > 0), and in this DMT-like case by less than the DMT pull-off 2F
    // (observed qH - q = 1.00 F for c >= 0.1).
    CHECK(dev > 0.0);
    CHECK(qH - s.q_over_Estar_rho2 <= 2.0 * F);
    CHECK(dev < prev);
    prev = dev;
    // approach and withdrawal agree above c^r.
    CHECK(ex.approach(c).q_over_Estar_rho2 == s.q_over_Estar_rho2);
  }
  // At the supported maximum c = 10 rho the ratio is 1 within 2F/qH = 1.5e-9.
  CHECK(ex.withdrawal(10.0).q_over_Estar_rho2 / (4.0 / 3.0 * std::pow(10.0, 1.5)) == Approx(1.0).epsilon(1.5e-9));
}

TEST_CASE("the pull-off is the minimum of dense withdrawal samples, from both sides", "[exact]") {
  // The sweep below checks one side (no state falls below the pull-off). Here the minimum of dense samples
  // of q^l must also come down to it: 1001 uniform samples on [c^l, min(c^l + 2 (c_po - c^l), 10)], then
  // 1001 on the two spacings around the best one, three times (a final spacing 8e-9 of the first).
  // q^l is convex in c (tested in test_cylinder.cpp over lambda), so its minimizer lies within one spacing h
  // of the best sample c_k, and the slope there is at most the steeper of the two neighbouring secants: the
  // best sample lies above the pull-off by at most max(|q_{k+1} - q_k|, |q_k - q_{k-1}|) (O(h^2) at a smooth
  // minimum, O(h) at the contact-onset corner of the DMT-like curves). 1e-13 relative is added for the
  // states' rounding.
  const int n = 1001;
  double max_ratio = 0.0, max_tol = 0.0;
  for (double lambda : log_space(0.005, 200.0, 24)) {
    const ExactAsperity ex = asperity_with_lambda(lambda, 0.1);
    const double D = ex.material().scales().D_over_rho, cl = ex.c_l(), po = ex.pull_off();
    const double c_po = ex.curve().pull_off_point().delta * D;
    INFO("lambda = " << full(lambda) << ", c^l = " << full(cl) << ", pull-off point c = " << full(c_po));
    REQUIRE(c_po > cl);
    double lo = cl, hi = std::min(cl + 2.0 * (c_po - cl), ExactAsperity::max_c_over_rho);
    for (int level = 0; level < 4; ++level) {
      const double h = (hi - lo) / (n - 1);
      std::vector<double> q(n);
      for (int j = 0; j < n; ++j) q[j] = ex.withdrawal(lo + h * j).q_over_Estar_rho2;
      const int k = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin());
      INFO("level " << level << ": samples on [" << full(lo) << ", " << full(hi) << "], best at " << k);
      REQUIRE(k > 0);
      REQUIRE(k < n - 1);
      const double tol = std::max(std::fabs(q[k + 1] - q[k]), std::fabs(q[k] - q[k - 1])) + 1e-13 * std::fabs(po);
      INFO("best sample q = " << full(q[k]) << " at c = " << full(lo + h * k) << ", pull-off " << full(po)
                              << ", tolerance " << tol);
      CHECK(q[k] >= po - 1e-13 * std::fabs(po));
      CHECK(q[k] - po <= tol);
      // The minimizer within one spacing of the best sample, while the spacing is far above the width over
      // which q is flat to rounding (~1e-8 of the scale: finer levels resolve the value, not the place).
      if (level == 0) CHECK(std::fabs(lo + h * k - c_po) <= h * (1 + 1e-6));
      if (level == 3) {
        max_ratio = std::max(max_ratio, (q[k] - po) / tol);
        max_tol = std::max(max_tol, tol / std::fabs(po));
      }
      const double c_k = lo + h * k;
      lo = c_k - h;
      hi = c_k + h;
    }
  }
  WARN("pull-off against dense samples: max (best sample - pull-off) / tolerance = "
       << max_ratio << ", max final tolerance / |pull-off| = " << max_tol);
}

TEST_CASE("anchor values of docs/model.md: pull-off, loss and jump-in", "[exact]") {
  SECTION("pull-off/F to the 6 printed digits") {
    // The anchors are rounded to 6 significant digits: the true value lies within half a unit of the last.
    CHECK(MaugisCurve(0.1).pull_off() == Approx(-1.95059).epsilon(0).margin(5e-6));
    CHECK(MaugisCurve(1.0).pull_off() == Approx(-1.60073).epsilon(0).margin(5e-6));
    CHECK(MaugisCurve(5.0).pull_off() == Approx(-1.50635).epsilon(0).margin(5e-6));
  }
  SECTION("dw/(F D) to the printed digits") {
    // Half a unit of each anchor's last printed digit.
    CHECK(MaugisCurve(0.1).dw() == Approx(1.2e-5).epsilon(0).margin(0.05e-5));
    CHECK(MaugisCurve(1.0).dw() == Approx(0.4963).epsilon(0).margin(5e-5));
    CHECK(MaugisCurve(5.0).dw() == Approx(1.112).epsilon(0).margin(5e-4));
    CHECK(MaugisCurve(100.0).dw() == Approx(1.2665).epsilon(0).margin(5e-5));
    // JKR limit 1.27494: dw converges as 1/lambda (observed: the gap to the limit falls 10x per decade), so
    // Richardson extrapolation of lambda = 1e3, 1e4 removes it; the O(lambda^-2) rest is < 1e-6.
    const double d3 = MaugisCurve(1e3).dw(), d4 = MaugisCurve(1e4).dw();
    CHECK(d4 + (d4 - d3) / 9.0 == Approx(1.27494).epsilon(0).margin(5e-6 + 1e-6));
  }
  SECTION("jump-in c^r/D = -2/(pi lambda), i.e. c^r = -gammabar exactly") {
    for (double g : {1e-4, 0.01, 1.0, 30.0})
      for (double p0 : {1e-3, 0.1, 0.5}) {
        const ExactAsperity ex(Material(g, p0));
        INFO("gammabar = " << g << ", p0bar = " << p0);
        // gammabar/D = 2/(pi lambda) is an identity between the formulas for D and lambda (docs/model.md
        // sections 2 and 4); each side carries a few roundings of cbrt and pow: 8 ulps.
        CHECK(rel(ex.c_r() / ex.material().scales().D_over_rho, -2.0 / (pi * ex.lambda())) <= 8 * eps);
        CHECK(ex.c_r() == -g);
        CHECK(rel(ex.curve().delta_r(), -2.0 / (pi * ex.lambda())) <= 2 * eps);
        // Nothing acts below c^r; at c^r the state jumps onto the landing state.
        CHECK(ex.approach(std::nextafter(-g, -inf)).kind == ContactKind::none);
        const AsperityState at = ex.approach(-g), land = ex.landing();
        CHECK(at.kind == land.kind);
        // Both solve the same curve at delta_r (up to the rounding of c^r/D): the force agrees to ~1e-15 of F.
        CHECK(std::fabs(at.q_over_Estar_rho2 - land.q_over_Estar_rho2) <=
              1e-12 * ex.material().scales().F_over_Estar_rho2);
      }
  }
}

// ---------------------------------------------------------------------------------------------------
// Peer code
// ---------------------------------------------------------------------------------------------------

TEST_CASE("the contact branch matches the ContactEngineering/Adhesion reference values", "[exact]") {
  const std::string path = std::string(ADHROLL_TEST_DATA) + "/maugis_contact_branch_reference.csv";
  std::ifstream in(path);
  INFO("reference file " << path);
  REQUIRE(in.good());
  std::map<double, MaugisCurve> curves;
  std::string line;
  int rows = 0;
  double max_err = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("lambda", 0) == 0) continue;
    std::istringstream ss(line);
    std::string tok;
    std::vector<double> v;
    while (std::getline(ss, tok, ',')) v.push_back(std::stod(tok));
    REQUIRE(v.size() == 5);
    const double lambda = v[0], m = v[1];
    const MaugisCurve& curve = curves.emplace(lambda, MaugisCurve(lambda)).first->second;
    // m = b/a = 1/alpha, so tan(theta) = sqrt(m^2 - 1), formed without cancellation.
    const MaugisPoint p = curve.contact(std::atan(std::sqrt((m - 1.0) * (m + 1.0))));
    INFO("lambda = " << lambda << ", m = " << m << ": A = " << full(p.A) << ", P = " << full(p.P)
                     << ", delta = " << full(p.delta));
    // Printed to 6 decimals: rounding alone leaves up to 5e-7 (observed 4.97e-7); one unit of the last
    // decimal, 1e-6, is allowed for it and the peer's own solve, plus 1e-12 relative for the largest values
    // (~7e7, which agree to 1.2e-13).
    const auto tol = [](double ref) { return 1e-6 + 1e-12 * std::fabs(ref); };
    CHECK(std::fabs(p.A - v[2]) <= tol(v[2]));
    CHECK(std::fabs(p.P - v[3]) <= tol(v[3]));
    CHECK(std::fabs(p.delta - v[4]) <= tol(v[4]));
    for (int i = 2; i < 5; ++i) {
      const double x = i == 2 ? p.A : i == 3 ? p.P : p.delta;
      max_err = std::max(max_err, std::fabs(x - v[i]) / tol(v[i]));
    }
    ++rows;
  }
  CHECK(rows == 30);
  WARN("peer CSV: " << rows << " rows, max |error| / (1e-6 + 1e-12 |ref|) = " << max_err);
}

// ---------------------------------------------------------------------------------------------------
// Similarity and the rho-unit closed forms
// ---------------------------------------------------------------------------------------------------

TEST_CASE("similarity: (gammabar, p0bar) pairs with equal lambda give the same curve in Maugis units", "[exact]") {
  double max_err = 0.0;
  for (double lambda : {0.4, 0.8, 3.0}) {
    // gammabar ~ p0bar^2 keeps lambda fixed (docs/model.md §2).
    std::vector<ExactAsperity> family;
    for (double p0 : {1e-3, 1e-2, 0.05, 0.2, 0.5}) family.push_back(asperity_with_lambda(lambda, p0));
    const auto scaled = [](const ExactAsperity& ex) {
      const MaugisScales& s = ex.material().scales();
      const double D = s.D_over_rho, F = s.F_over_Estar_rho2;
      std::vector<double> v{ex.c_l() / D, ex.c_r() / D, ex.dw() / s.energy_over_Estar_rho3(), ex.pull_off() / F};
      const double dl = ex.c_l() / D, dr = ex.c_r() / D;
      for (double delta : {dl + 1e-3, 0.5 * (dl + dr), dr, 0.0, 0.7, 2.0})
        v.push_back(ex.withdrawal(delta * D).q_over_Estar_rho2 / F);
      return v;
    };
    const std::vector<double> ref = scaled(family[0]);
    for (std::size_t k = 1; k < family.size(); ++k) {
      const std::vector<double> v = scaled(family[k]);
      for (std::size_t i = 0; i < v.size(); ++i) {
        // Relative for c^l, c^r, dw and pull-off (never 0); the forces q/F are O(1) and cross 0, so
        // max(|P|, 1) for them. lambda itself differs by a few ulps between the pairs (cbrt), and the curve's
        // condition number in lambda is O(1): 1e-12 is ~1e4 ulps.
        const double err = std::fabs(v[i] - ref[i]) / std::max(i < 4 ? 0.0 : 1.0, std::fabs(ref[i]));
        max_err = std::max(max_err, err);
        INFO("lambda = " << lambda << ", pair " << k << ", quantity " << i << ": " << full(v[i]) << " vs "
                         << full(ref[i]));
        CHECK(err <= 1e-12);
      }
    }
  }
  WARN("similarity: max scaled mismatch between equal-lambda pairs = " << max_err);
}

namespace {

struct RhoState {
  long double c, q, a, b;
};

// Contact branch in rho units, written out from docs/model.md §3 (GM2007 (2.8)-(2.9), corrected), in long
// double: A1 = O(theta^3) is built from O(theta) terms and loses ~2 log10(1/theta) digits (< 4 at the
// theta >= 0.05 used here), leaving ~1e-15.
RhoState contact_closed_form(double theta, double g, double p0) {
  const long double pi_l = boost::math::long_double_constants::pi;
  const long double t = theta, al = std::cos(t), sa = std::sin(t);
  const long double A1 = al * sa + (1 - 2 * al * al) * t, A2 = t * sa - 1 + al;
  // (2.8): (b^2/pi) A1 + (4 p0 b/pi) A2 = gammabar, the root that does not cancel.
  const long double A = A1 / pi_l, B = 4 * p0 * A2 / pi_l;
  const long double b = 2 * g / (B + std::sqrt(B * B + 4 * A * g));
  // corrected (2.9)
  return {al * al * b * b - 2 * p0 * b * sa, 4.0L / 3 * al * al * al * b * b * b - 2 * p0 * b * b * (al * sa + t),
          al * b, b};
}

}  // namespace

TEST_CASE("the library's branches, scaled by D, F and L, equal docs/model.md's rho-unit closed forms", "[exact]") {
  double max_err = 0.0;
  const auto check = [&](const char* what, double lib, long double ref, long double scale) {
    const double err = static_cast<double>(std::fabs(lib - ref) / scale);
    max_err = std::max(max_err, err);
    INFO(what << ": library " << full(lib) << ", closed form " << full(static_cast<double>(ref)));
    // Issue bound 1e-12. The library works in Maugis units and rescales; each value carries a few ulps of
    // its scale, and the closed form ~1e-15 (above).
    CHECK(err <= 1e-12);
  };
  for (auto [g, p0] : {std::pair<double, double>{0.01, 0.1}, {1.0, 0.01}, {1e-4, 0.3}, {50.0, 0.2}}) {
    const ExactAsperity ex(Material(g, p0));
    INFO("gammabar = " << g << ", p0bar = " << p0 << ", lambda = " << ex.lambda());
    for (double theta : {half_pi, std::acos(0.1), std::acos(0.5), std::acos(0.9), std::acos(0.99), 0.05}) {
      INFO("theta = " << theta);
      const AsperityState s = ex.to_rho_units(ex.curve().contact(theta));
      const RhoState r = contact_closed_form(theta, g, p0);
      const long double al = std::cos(static_cast<long double>(theta)), sa = std::sin(static_cast<long double>(theta));
      // c and q are differences of a Hertz and an adhesive term and can cancel: scale by the larger term.
      check("c", s.c_over_rho, r.c, std::max({std::fabs(r.c), r.a * r.a, 2 * p0 * r.b * sa}));
      check("q", s.q_over_Estar_rho2, r.q,
            std::max({std::fabs(r.q), 4.0L / 3 * r.a * r.a * r.a, 2 * p0 * r.b * r.b * (al * sa + theta)}));
      check("a", s.a_over_rho, r.a, std::max(r.a, 1e-16L * r.b));  // a = 0 at theta = pi/2
      check("b", s.b_over_rho, r.b, r.b);
      CHECK(s.kind == ContactKind::contact);
    }
    // No-contact branch, GM2007 (2.10): c = b^2/2 - 4 p0 b/pi - gammabar, q = -pi p0 b^2, up to b0 (the contact
    // branch's b at alpha = 0).
    const long double b0 = contact_closed_form(half_pi, g, p0).b;
    check("b0", ex.curve().beta0() * ex.material().scales().L_over_rho, b0, b0);
    for (double f : {0.0, 0.3, 0.7, 1.0}) {
      const long double b = f * b0;
      const long double c = b * b / 2 - 4 * p0 * b / pi - g, q = -pi * p0 * b * b;
      const AsperityState s =
          ex.to_rho_units(ex.curve().no_contact(static_cast<double>(b) / ex.material().scales().L_over_rho));
      INFO("no-contact, b/b0 = " << f);
      check("c", s.c_over_rho, c, std::max({std::fabs(c), b * b / 2, static_cast<long double>(g)}));
      check("q", s.q_over_Estar_rho2, q, std::max(std::fabs(q), static_cast<long double>(p0 * b0 * b0)));
      CHECK(s.a_over_rho == 0.0);
      CHECK(s.kind == ContactKind::no_contact);
    }
  }
  WARN("rho-unit closed forms vs library: max error / scale = " << max_err);
}

// ---------------------------------------------------------------------------------------------------
// The loss per cycle
// ---------------------------------------------------------------------------------------------------

namespace {

// dw = -int_{c^l}^{c^r} q^l(c) dc (GM2007 (4.1), corrected) from withdrawal states alone. c = c^l + t^2 removes
// the square root at the fold (q^l - q(c^l) ~ sqrt(c - c^l)), so the integrand is smooth in t except at
// contact onset (a kink), where the range is split. Gauss-Kronrod (61 points, adaptive) then converges
// exponentially. Its error estimate is the Gauss-Kronrod difference, i.e. the error of the 30-point Gauss
// rule, far above that of the Kronrod result: asking 1e-12 gives ~1e-15 (observed), asking much less only
// subdivides on rounding noise.
double loss_by_c_integral(const ExactAsperity& ex) {
  const double cl = ex.c_l(), cr = ex.c_r();
  std::vector<double> t{0.0};
  if (ex.c_contact() > cl && ex.c_contact() < cr) t.push_back(std::sqrt(ex.c_contact() - cl));
  t.push_back(std::sqrt(cr - cl));
  const auto f = [&](double u) { return 2.0 * u * ex.withdrawal(cl + u * u).q_over_Estar_rho2; };
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < t.size(); ++i)
    sum += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, t[i], t[i + 1], 10, 1e-12);
  return -sum;
}

}  // namespace

TEST_CASE("the loss along the curve parameter equals -int q^l dc over withdrawal states", "[exact]") {
  double max_err = 0.0;
  // Below 0.655 (the loop on the no-contact branch), between 0.655 and 0.938 (fold on the no-contact branch,
  // landing on the contact branch), and above 0.938 (both on the contact branch).
  for (double lambda : {0.05, 0.3, 0.6, 0.7, 0.8, 0.9, 1.0, 5.0, 30.0}) {
    const ExactAsperity ex = asperity_with_lambda(lambda);
    const double by_c = loss_by_c_integral(ex);
    const double err = rel(ex.dw(), by_c);
    max_err = std::max(max_err, err);
    INFO("lambda = " << lambda << ": dw = " << full(ex.dw()) << ", -int q dc = " << full(by_c));
    // Issue bound 1e-10; both quadratures are converged to ~1e-15. The abscissae c^l + t^2 carry rounding
    // eps |c^l| relative to the loop width c^r - c^l (~1e4 times smaller at lambda = 0.05), so that
    // conditioning is added (ULP budget 8).
    CHECK(err <= 1e-10 + 8 * eps * std::fabs(ex.c_l()) / (ex.c_r() - ex.c_l()));
    CHECK(ex.dw() > 0.0);
  }
  WARN("loss two ways: max relative difference = " << max_err);
}

TEST_CASE("the DMT closed-form loss (17/12) pi p0 b*^4 holds while the loop lies on the no-contact branch", "[exact]") {
  double max_err = 0.0;
  for (double p0 : {0.01, 0.1, 0.3})
    for (double lambda : {0.01, 0.05, 0.3, 0.6, 0.65}) {
      const ExactAsperity ex = asperity_with_lambda(lambda, p0);
      REQUIRE(ex.curve().lands_on_no_contact());
      const double bs = 4.0 * p0 / pi;  // b* = 4 p0/pi (docs/model.md §4)
      const double closed = 17.0 / 12.0 * pi * p0 * std::pow(bs, 4);
      const double by_c = loss_by_c_integral(ex);
      INFO("p0 = " << p0 << ", lambda = " << lambda << ": closed form " << full(closed) << ", dw = " << full(ex.dw())
                   << ", -int q dc = " << full(by_c));
      // The library's closed form is in Maugis units; rescaling adds a few roundings of cbrt/pow: 16 ulps.
      CHECK(rel(ex.dw(), closed) <= 16 * eps);
      // The c-integral is converged to ~1e-15, but its abscissae c^l + t^2 carry rounding eps |c^l| relative
      // to the loop width c^r - c^l = 8 p0^2/pi^2 (1.8e6 times smaller than gammabar at lambda = 0.01):
      // that conditioning (ULP budget 8) is added to the required 1e-10.
      CHECK(rel(by_c, closed) <= 1e-10 + 8 * eps * std::fabs(ex.c_l()) / (ex.c_r() - ex.c_l()));
      max_err = std::max(max_err, rel(by_c, closed));
    }
  // At fixed p0 the loss is then independent of gammabar (the saturation of Fig. 7), and it is not above 0.655.
  const double p0 = 0.1, closed = 17.0 / 12.0 * pi * p0 * std::pow(4.0 * p0 / pi, 4);
  CHECK(rel(asperity_with_lambda(0.7, p0).dw(), closed) > 1e-3);
  CHECK(rel(asperity_with_lambda(0.9, p0).dw(), closed) > 1e-3);
  WARN("DMT closed-form loss vs -int q dc: max relative difference = " << max_err);
}

// ---------------------------------------------------------------------------------------------------
// Hard sweep
// ---------------------------------------------------------------------------------------------------

TEST_CASE("sweep lambda = 0.005..200: one fold, a finite monotone stable branch, q^r = q^l above c^r",
          "[exact][hard]") {
  const double p0 = 0.1;  // gammabar from lambda: D runs from 9e2 rho (lambda 0.005) to 6e-7 rho (lambda 200)
  const double cmax = ExactAsperity::max_c_over_rho;
  for (double lambda : log_space(0.005, 200.0, 48)) {
    const ExactAsperity ex = asperity_with_lambda(lambda, p0);
    const double D = ex.material().scales().D_over_rho, cl = ex.c_l(), cr = ex.c_r();
    const double po = ex.pull_off(), c_po = ex.curve().pull_off_point().delta * D;
    INFO("lambda = " << full(lambda) << ", c^l = " << full(cl) << ", c^r = " << full(cr) << ", D = " << D);
    CHECK_NOTHROW(ex.curve().check_single_fold());
    CHECK(cl < cr);
    CHECK(cl <= ex.c_contact());
    // Nothing acts below the jump-out.
    const AsperityState below = ex.withdrawal(cl - 1e-9 * D);
    CHECK(below.kind == ContactKind::none);
    CHECK(below.q_over_Estar_rho2 == 0.0);

    // c from c^l + 1e-12 D to 10 rho: log-spaced in c - c^l (dense at the fold), plus c^r, contact onset and
    // the pull-off point.
    std::vector<double> cs;
    for (double d : log_space(1e-12 * D, cmax - cl, 400)) cs.push_back(std::min(cl + d, cmax));
    for (double c : {cr, ex.c_contact(), c_po}) cs.push_back(c);
    std::sort(cs.begin(), cs.end());
    cs.erase(std::unique(cs.begin(), cs.end()), cs.end());

    int bad = 0;
    std::string first_bad;
    const auto fail = [&](const std::string& why, double c) {
      if (bad++ == 0) first_bad = why + " at c = " + full(c);
    };
    AsperityState prev{};
    bool have_prev = false;
    for (double c : cs) {
      const AsperityState w = ex.withdrawal(c), r = ex.approach(c);
      if (!(std::isfinite(w.q_over_Estar_rho2) && std::isfinite(w.a_over_rho) && std::isfinite(w.b_over_rho)))
        fail("non-finite withdrawal state", c);
      if (w.kind == ContactKind::none) fail("no withdrawal state above c^l", c);
      if (c >= cr) {
        if (!(r.q_over_Estar_rho2 == w.q_over_Estar_rho2 && r.a_over_rho == w.a_over_rho &&
              r.b_over_rho == w.b_over_rho && r.kind == w.kind))
          fail("q^r != q^l above c^r", c);
      } else if (!(r.kind == ContactKind::none && r.q_over_Estar_rho2 == 0.0 && r.a_over_rho == 0.0)) {
        fail("q^r != 0 below c^r", c);
      }
      // The force never falls below the pull-off (the minimum of q over the curve), up to rounding.
      if (w.q_over_Estar_rho2 < po * (1 + 1e-12)) fail("q^l below the pull-off", c);
      if (have_prev) {
        // Along the stable branch the curve parameter s increases with c (dc/ds > 0): b grows strictly,
        // a never shrinks. q is not monotone: from the fold to the pull-off point it falls (negative
        // stiffness, stable at fixed grip; JKR: -5/6 F to -3/2 F), beyond it it rises. The pull-off point is
        // itself on the grid, so no pair straddles the minimum.
        const double q = w.q_over_Estar_rho2, q_prev = prev.q_over_Estar_rho2;
        if (!(w.b_over_rho > prev.b_over_rho)) fail("b^l not strictly increasing", c);
        if (!(w.a_over_rho >= prev.a_over_rho)) fail("a^l decreasing", c);
        if (c <= c_po && !(q < q_prev)) fail("q^l not strictly decreasing before the pull-off point", c);
        if (prev.c_over_rho >= c_po && !(q > q_prev)) fail("q^l not strictly increasing after the pull-off point", c);
      }
      prev = w;
      have_prev = true;
    }
    INFO(cs.size() << " penetrations; first failure: " << first_bad);
    CHECK(bad == 0);

    // The jump-in: one ulp below c^r nothing acts on approach, while q^l has no jump there. The two c map to
    // c/D values a few ulps of delta_r apart, so q^l may move by that times the slope dq/dc at the landing,
    // plus the solve's ~1e-15 (observed: 4 ulps).
    const double just_below = std::nextafter(cr, -inf);
    const AsperityState r_below = ex.approach(just_below), w_below = ex.withdrawal(just_below);
    const AsperityState w_at = ex.withdrawal(cr);
    CHECK(r_below.kind == ContactKind::none);
    CHECK(r_below.q_over_Estar_rho2 == 0.0);
    CHECK(ex.approach(cr).q_over_Estar_rho2 == w_at.q_over_Estar_rho2);
    const MaugisPoint& land = ex.curve().landing();
    const double slope_q = std::fabs(land.dP / land.ddelta) * ex.material().scales().F_over_Estar_rho2;  // per delta
    CHECK(std::fabs(w_below.q_over_Estar_rho2 - w_at.q_over_Estar_rho2) <=
          4 * eps * std::fabs(ex.curve().delta_r()) * slope_q + 1e-15 * std::fabs(w_at.q_over_Estar_rho2));
  }
}

// ---------------------------------------------------------------------------------------------------
// Preconditions
// ---------------------------------------------------------------------------------------------------

TEST_CASE("bad input raises adhroll::Error naming the value", "[exact]") {
  SECTION("Material") {
    for (double bad : {qnan, inf, -inf, 0.0, -1.0, -1e-300}) {
      INFO("bad = " << bad);
      CHECK_THROWS_AS(Material(bad, 0.1), Error);
      CHECK_THROWS_AS(Material(0.01, bad), Error);
    }
    // Finite and positive, but the work of adhesion underflows: no length scale.
    CHECK_THROWS_AS(Material(1e-200, 1e-200), Error);
    CHECK_THROWS_WITH(Material(qnan, 0.1), Catch::Contains("gamma") && Catch::Contains("nan"));
    CHECK_THROWS_WITH(Material(0.01, -2.5), Catch::Contains("p0") && Catch::Contains("-2.5"));
    try {
      Material(0.01, inf);
      FAIL("no throw");
    } catch (const Error& e) {
      CHECK(e.kind() == ErrorKind::bad_argument);
    }
  }
  SECTION("MaugisCurve") {
    for (double bad : {qnan, inf, -inf, 0.0, -1.0}) {
      INFO("bad = " << bad);
      CHECK_THROWS_AS(MaugisCurve(bad), Error);
    }
    CHECK_THROWS_WITH(MaugisCurve(-3.0), Catch::Contains("lambda") && Catch::Contains("-3"));
    const MaugisCurve m(1.0);
    CHECK_THROWS_AS(m.stable(qnan), Error);
    CHECK_THROWS_AS(m.stable(-inf), Error);
    CHECK_THROWS_AS(m.stable(inf), Error);
    CHECK_THROWS_AS(m.stable(std::nextafter(m.delta_l(), -inf)), Error);
    CHECK_THROWS_AS(m.stable(m.delta_l() - 1.0), Error);
    CHECK_NOTHROW(m.stable(m.delta_l()));
    CHECK_THROWS_WITH(m.stable(qnan), Catch::Contains("nan"));
  }
  SECTION("ExactAsperity") {
    const ExactAsperity ex(Material(0.01, 0.1));
    const double above = std::nextafter(ExactAsperity::max_c_over_rho, inf);
    for (double bad : {qnan, inf, -inf, above, 11.0, 1e300}) {
      INFO("bad c = " << bad);
      CHECK_THROWS_AS(ex.approach(bad), Error);
      CHECK_THROWS_AS(ex.withdrawal(bad), Error);
    }
    CHECK_NOTHROW(ex.approach(ExactAsperity::max_c_over_rho));
    CHECK_NOTHROW(ex.withdrawal(ExactAsperity::max_c_over_rho));
    CHECK_THROWS_WITH(ex.approach(11.0), Catch::Contains("11") && Catch::Contains("10"));
    CHECK_THROWS_WITH(ex.withdrawal(qnan), Catch::Contains("nan"));
    CHECK_THROWS_AS(ex.pressure(ex.approach(1.0), qnan), Error);
  }
}

// ---------------------------------------------------------------------------------------------------
// Pressure
// ---------------------------------------------------------------------------------------------------

TEST_CASE("the pressure is -p0 in the adhesive zone, 0 beyond b, and compressive at a Hertz-like centre", "[exact]") {
  const ExactAsperity ex = asperity_with_lambda(1.0, 0.1);
  const double p0 = 0.1;
  SECTION("contact state: -p0 on a < r < b, 0 beyond b (GM2007 (2.3))") {
    const AsperityState s = ex.to_rho_units(ex.curve().contact(std::acos(0.5)));
    const double a = s.a_over_rho, b = s.b_over_rho;
    for (double r : {a * (1 + 1e-12), 0.5 * (a + b), b * (1 - 1e-12)}) {
      CHECK(ex.pressure(s, r) == -p0);
      CHECK(ex.pressure(s, -r) == -p0);  // axisymmetric
    }
    for (double r : {b * (1 + 1e-12), 2 * b, 1e6 * b}) CHECK(ex.pressure(s, r) == 0.0);
    CHECK(ex.pressure(s, -0.3 * a) == ex.pressure(s, 0.3 * a));
  }
  SECTION("no-contact state: -p0 on the whole disc r < b") {
    const AsperityState s = ex.to_rho_units(ex.curve().no_contact(0.5 * ex.curve().beta0()));
    const double b = s.b_over_rho;
    for (double r : {0.0, 0.5 * b, b * (1 - 1e-12)}) CHECK(ex.pressure(s, r) == -p0);
    for (double r : {b * (1 + 1e-12), 3 * b}) CHECK(ex.pressure(s, r) == 0.0);
  }
  SECTION("no interaction: p = 0") {
    const AsperityState s = ex.approach(1.5 * ex.c_r());
    REQUIRE(s.kind == ContactKind::none);
    for (double r : {0.0, 1e-3, 1.0}) CHECK(ex.pressure(s, r) == 0.0);
  }
  SECTION("compressed, small adhesion: p(0) > 0 and close to Hertz's (2/pi) a") {
    const ExactAsperity weak(Material(1e-5, 1e-3));
    const AsperityState s = weak.approach(1.0);
    const double pc = weak.pressure(s, 0.0), pH = 2.0 / pi * s.a_over_rho;
    CHECK(pc > 0.0);
    // p(0) = (2/pi) a - (2 p0/pi) arctan(...): below Hertz by at most p0 (arctan < pi/2).
    CHECK(pc < pH);
    CHECK(pH - pc <= 1e-3);
  }
}

// ---------------------------------------------------------------------------------------------------
// Jump states (docs/model.md §4): the fold and the landing, solved exactly
// ---------------------------------------------------------------------------------------------------

namespace {

using reference::R50;

// max over (c, q, a) of the errors the jump states promise: c relative, q by F, a absolute (rho units), each
// against the 50-digit curve of the material's own lambda (the double the library computes: what is compared is the
// solve, not lambda's rounding, which next to lambda_2 moves the landing's a by up to 1e-16/sqrt(lambda - lambda_2)).
struct JumpErrors {
  double c = 0, q = 0, a = 0;
};
JumpErrors jump_errors(const AsperityState& s, const reference::Point50& p, double g, double p0) {
  const R50 w = R50(g) * R50(p0), pi50 = boost::math::constants::pi<R50>();
  const R50 F = pi50 * w, L = cbrt(3 * pi50 * w / 4), D = L * L;
  const R50 c = p.delta * D, q = p.P * F, a = p.A * L;
  return {static_cast<double>(abs((R50(s.c_over_rho) - c) / c)),
          static_cast<double>(abs((R50(s.q_over_Estar_rho2) - q) / F)),
          static_cast<double>(abs(R50(s.a_over_rho) - a))};
}

// gammabar at lambda and p0bar, and the checks of one material's two jump states against the reference.
void check_jump_states(double lambda, double p0, JumpErrors& worst) {
  const double g = gamma_for_lambda(lambda, p0);
  const ExactAsperity ex{Material(g, p0)};
  const reference::Curve50 ref{R50(ex.lambda())};
  for (int which = 0; which < 2; ++which) {
    const AsperityState s = which == 0 ? ex.jump_out_state() : ex.jump_in_state();
    const JumpErrors e = jump_errors(s, which == 0 ? ref.fold() : ref.landing(), g, p0);
    INFO((which == 0 ? "jump-out" : "jump-in") << " at lambda = " << full(ex.lambda()) << ", p0bar = " << p0 << ": c "
                                               << e.c << ", q/F " << e.q << ", a/rho " << e.a);
    // The promise (docs/model.md §4): c and q/F to 1e-12, a/rho to 1e-9.
    CHECK(e.c <= 1e-12);
    CHECK(e.q <= 1e-12);
    CHECK(e.a <= 1e-9);
    worst.c = std::max(worst.c, e.c);
    worst.q = std::max(worst.q, e.q);
    worst.a = std::max(worst.a, e.a);
  }
}

}  // namespace

TEST_CASE("jump states are exact to 1e-12 in c and q/F and 1e-9 in a/rho next to both regime switches",
          "[exact][hard][jumps]") {
  JumpErrors worst;
  for (const double ls : {lambda_fold_switch(), lambda_landing_switch()})
    for (const double p0 : {1e-3, 1.0}) {
      std::vector<double> lambdas;
      for (const double x : {1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14})
        for (const double sign : {-1.0, 1.0}) lambdas.push_back(ls * (1.0 + sign * x));
      lambdas.push_back(ls);
      for (const int ulps : {1, 4, 64}) {
        double lo = ls, hi = ls;
        for (int k = 0; k < ulps; ++k) lo = std::nextafter(lo, 0.0), hi = std::nextafter(hi, inf);
        lambdas.push_back(lo);
        lambdas.push_back(hi);
      }
      for (const double l : lambdas) check_jump_states(l, p0, worst);
    }
  WARN("jump states next to the switches, worst: c " << worst.c << ", q/F " << worst.q << ", a/rho " << worst.a);
}

TEST_CASE("jump states are exact over the model's whole range (seeded)", "[exact][jumps]") {
  std::mt19937_64 rng(0x5EED'1DEA);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  JumpErrors worst;
  for (int i = 0; i < 40; ++i) {
    // lambda log-uniform over [1e-4, 1e4], p0bar over [1e-9, 1] (ModelDomain).
    const double lambda = std::pow(10.0, -4.0 + 8.0 * u(rng)), p0 = std::pow(10.0, -9.0 * u(rng));
    check_jump_states(lambda, p0, worst);
  }
  WARN("jump states over the model's range, worst: c " << worst.c << ", q/F " << worst.q << ", a/rho " << worst.a);
}

TEST_CASE("the table's and the bound model's jump states are the exact model's, bit for bit", "[exact][jumps]") {
  const AsperityTable table = AsperityTable::embedded();
  const auto same = [](const AsperityState& x, const AsperityState& y) {
    return x.c_over_rho == y.c_over_rho && x.q_over_Estar_rho2 == y.q_over_Estar_rho2 && x.a_over_rho == y.a_over_rho &&
           x.b_over_rho == y.b_over_rho && x.kind == y.kind;
  };
  int compared = 0;
  for (const double l :
       {0.3, lambda_landing_switch() * (1 + 1e-9), 0.8, lambda_fold_switch() * (1 + 1e-9), 1.127, 20.0})
    for (const double p0 : {0.02, 0.1, 0.5}) {
      const double g = gamma_for_lambda(l, p0);
      if (!(g >= 1e-5 && g <= 1.0)) continue;  // inside the default table's domain
      ++compared;
      const ExactAsperity ex{Material(g, p0)};
      const TableAsperity tab = table.asperity(g, p0);
      INFO("lambda = " << l << ", p0bar = " << p0);
      REQUIRE_FALSE(tab.uses_exact_fallback());
      CHECK(same(tab.jump_out_state(), ex.jump_out_state()));
      CHECK(same(tab.jump_in_state(), ex.jump_in_state()));
      CHECK(same(ex.jump_in_state(), ex.landing()));
      CHECK(ex.jump_out_state().c_over_rho == ex.c_l());
      CHECK(ex.jump_in_state().c_over_rho == ex.c_r());
      for (const ModelSource src : {ModelSource::table, ModelSource::exact}) {
        const AsperityModel m = AsperityModel::bind(src, table, g, p0);
        CHECK(same(m.jump_out_state(), ex.jump_out_state()));
        CHECK(same(m.jump_in_state(), ex.jump_in_state()));
      }
    }
  CHECK(compared >= 12);
}

TEST_CASE("the jump states are where the branches end: withdrawal at c^l and approach at c^r", "[exact][jumps]") {
  // At c^l the withdrawal branch is the fold, to its floor: a - a_l ~ sqrt(delta - delta_l), and c^l/D is rounded,
  // so an evaluation there is off by about sqrt(8 ulp) of the scale (docs/model.md §11). At c^r the approach branch
  // is the landing, solved anew from c^r: to the solve's tolerance.
  for (const double l : {0.3, 0.7, lambda_fold_switch() * (1 + 1e-6), 1.127, 20.0}) {
    const ExactAsperity ex = asperity_with_lambda(l, 0.1);
    const MaugisScales& s = ex.material().scales();
    const AsperityState out = ex.jump_out_state(), at_l = ex.withdrawal(ex.c_l());
    const AsperityState in = ex.jump_in_state(), at_r = ex.approach(ex.c_r());
    INFO("lambda = " << l);
    CHECK(std::fabs(at_l.q_over_Estar_rho2 - out.q_over_Estar_rho2) <= 1e-7 * s.F_over_Estar_rho2);
    CHECK(std::fabs(at_l.a_over_rho - out.a_over_rho) <= 1e-7 * s.L_over_rho);
    CHECK(std::fabs(at_r.q_over_Estar_rho2 - in.q_over_Estar_rho2) <= 1e-12 * s.F_over_Estar_rho2);
    CHECK(std::fabs(at_r.a_over_rho - in.a_over_rho) <= 1e-9 * s.L_over_rho);
    CHECK(at_r.kind == in.kind);
  }
}
