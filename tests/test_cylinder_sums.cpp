// The rough cylinder's sums (docs/model.md §6-§7): P(c), the counts, the areas, the profile and the moment
// against direct sums over every asperity; the paper's Fig. 4 and Fig. 5 claims; bad input. Tags [cylinder].
#include <boost/math/constants/constants.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_impl.hpp"  // to bind the engine to the tests' own models
#include "adhroll/table.hpp"
#include "cylinder_util.hpp"

using namespace adhroll;
using namespace adhroll::test;

TEST_CASE("P(c), counts and S_r equal a direct sum over all asperities", "[cylinder]") {
  struct Case {
    double gamma, p0, rho;
    long long N;
  };
  // Fig. 4's material (lambda 1.13), a small lambda (fold and landing on the no-contact branch), lambda ~ 5.
  for (const Case k : {Case{0.01, 0.1, 0.01, 5000}, Case{1.0, 0.1, 0.01, 500}, Case{1e-4, 0.1, 0.02, 2000}}) {
    const ExactAsperity e(Material(k.gamma, k.p0));
    const ExactCylinder cyl(e, Geometry{k.rho, k.N});
    const double cr = e.c_r() * k.rho, cl = e.c_l() * k.rho;
    // Not c^r itself: there the test's test in rho units and the library's in R units may differ by an ulp.
    std::vector<double> cs{cr - 1e-9, cr * (1 - 1e-12), -0.5 * cr, 0.0, 1e-4, 1e-3, 0.01, cyl.max_c_over_R()};
    for (long long i : {1LL, 2LL, 5LL, 11LL}) {  // just above and below breakpoints on both sides
      for (double b : {cr + s_of(i, k.N), cl + s_of(i, k.N)}) {
        if (b <= cr) continue;
        cs.push_back(b + 1e-12 * std::fabs(b) + 1e-18);
        cs.push_back(b - 1e-12 * std::fabs(b) - 1e-18);
      }
    }
    for (double c : cs) {
      INFO("gamma " << k.gamma << " N " << k.N << " c/R = " << c);
      const Direct d = direct_sum(e, k.rho, k.N, c);
      const CylinderState st = cyl.state(c);
      // The same terms summed in another order: rounding grows with sum |q_i| (about 1e-16 per term, <= ~1e3
      // terms), not with |P|, which cancels where the adhesive edges balance the middle.
      CHECK(std::fabs(cyl.load_over_EstarR2(c) - d.P) <= 1e-13 * d.abs_sum);
      CHECK(std::fabs(st.load_over_EstarR2 - d.P) <= 1e-13 * d.abs_sum);
      CHECK(st.N_r == d.nr);
      CHECK(st.N_l == d.nl);
      CHECK(cyl.counts(c).N_r == d.nr);
      CHECK(cyl.counts(c).N_l == d.nl);
      // Sum of positive terms: only summation order differs (exactly 0 when no spot is in contact).
      CHECK(cyl.real_area_over_R2(c) == Approx(d.area).epsilon(1e-13).margin(1e-300));
      CHECK(st.real_area_over_R2 == Approx(d.area).epsilon(1e-13).margin(1e-300));
      const double sn = c < cr ? 0.0 : std::pow(2 * pi / k.N, 2) * static_cast<double>(1 + d.nr + d.nl);
      CHECK(cyl.nominal_area_over_R2(c) == Approx(sn).epsilon(1e-15));  // one product, a few ulps
    }
  }
}

TEST_CASE("below c^r nothing interacts", "[cylinder]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder cyl(e, Geometry{0.01, 5000});
  for (double c : {std::nextafter(cyl.c_r_over_R(), -1.0), 0.5 * (cyl.c_r_over_R() + cyl.c_l_over_R()), -1.0, -1e300}) {
    CHECK(cyl.load_over_EstarR2(c) == 0.0);
    CHECK(cyl.counts(c).N_r == 0);
    CHECK(cyl.counts(c).N_l == 0);
    CHECK(cyl.real_area_over_R2(c) == 0.0);
    CHECK(cyl.nominal_area_over_R2(c) == 0.0);
    CHECK(cyl.profile(c).empty());
    CHECK(cyl.moment_over_EstarR3(c) == 0.0);
  }
  // At c^r exactly the central asperity has jumped in, and left ones with c_i >= c^l hang on.
  const Counts n = cyl.counts(cyl.c_r_over_R());
  CHECK(n.N_r == 0);
  CHECK(n.N_l > 0);
  CHECK(cyl.load_over_EstarR2(cyl.c_r_over_R()) < 0.0);
}

TEST_CASE("an asperity entering at a left breakpoint carries the fold force", "[cylinder]") {
  // At the breakpoint c_i sits on c^l to the ulp (R units converted to rho units): the entering asperity
  // must carry its fold state, never a silent 0 from a threshold test that rounds the other way.
  for (const double gamma : {9.0 / (16 * pi) * std::pow(std::pow(0.1, 2.0 / 3), 3), 0.01}) {
    const ExactAsperity e(Material(gamma, 0.1));
    const double rho = 0.01;
    const long long N = 5000;
    const ExactCylinder cyl(e, Geometry{rho, N});
    // The fold force from just above the fold: q - q(c^l) ~ sqrt(c - c^l), so 1e-14 relative moves q ~1e-7.
    const double q_fold = e.withdrawal(e.c_l() * (1 - 1e-14)).q_over_Estar_rho2 * rho * rho;
    REQUIRE(q_fold < 0.0);
    for (long long k : {3LL, 10LL, 25LL}) {
      // The smallest c at which left asperity k counts (the library's breakpoint, found through counts()).
      double b = cyl.c_l_over_R() + s_of(k, N);
      if (b <= cyl.c_r_over_R()) continue;
      while (cyl.counts(b).N_l < k) b = std::nextafter(b, 1.0);
      while (cyl.counts(std::nextafter(b, -1.0)).N_l >= k) b = std::nextafter(b, -1.0);
      const std::vector<ProfilePoint> p = cyl.profile(b);
      REQUIRE(p.front().side == Side::left);
      REQUIRE(p.front().index == k);
      CHECK(p.front().kind != ContactKind::none);
      CHECK(p.front().q_over_EstarR2 == Approx(q_fold).epsilon(1e-6));
      // And P jumps there by that force.
      const double jump = cyl.load_over_EstarR2(b) - cyl.load_over_EstarR2(std::nextafter(b, -1.0));
      CHECK(jump == Approx(q_fold).epsilon(1e-6).margin(1e-12 * std::fabs(cyl.load_over_EstarR2(b))));
    }
  }
}

TEST_CASE("closed-form counts match brute-force counting", "[cylinder]") {
  for (long long N : {1LL, 3LL, 4LL, 7LL, 100LL, 5000LL, 1000003LL}) {
    const ExactAsperity e(Material(0.01, 0.1));
    const double rho = N < 10 ? 0.05 : 0.01;
    const ExactCylinder cyl(e, Geometry{rho, N});
    const double cr = e.c_r() * rho, cl = e.c_l() * rho;
    std::vector<double> cs;
    for (int j = 0; j <= 400; ++j) cs.push_back(cr + (cyl.max_c_over_R() - cr) * std::pow(j / 400.0, 3));
    for (long long i = 1; i <= std::min(N / 2, 300LL); i += 7)
      for (double b : {cr + s_of(i, N), cl + s_of(i, N)})
        for (double d : {-1e-13, 0.0, 1e-13}) cs.push_back(b + d);
    for (double c : cs) {
      if (!(c <= cyl.max_c_over_R()) || c < cr) continue;
      long long nr = 0, nl = 0;  // the definitions of docs/model.md §6, counted one by one
      for (long long i = 1; i <= N / 2 && c - s_of(i, N) >= cl; ++i) {  // s_i increases up to N/2
        if (c - s_of(i, N) >= cr) ++nr;
        ++nl;
      }
      INFO("N " << N << " c/R = " << c);
      const Counts n = cyl.counts(c);
      CHECK(n.N_r == nr);
      CHECK(n.N_l == nl);
    }
  }
}

TEST_CASE("the profile lists every interacting asperity with its state", "[cylinder]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const double rho = 0.01;
  const long long N = 5000;
  const ExactCylinder cyl(e, Geometry{rho, N});
  const double c = 1e-3;
  const std::vector<ProfilePoint> p = cyl.profile(c);
  const Counts n = cyl.counts(c);
  REQUIRE(p.size() == static_cast<std::size_t>(1 + n.N_r + n.N_l));
  double sum = 0, abs_sum = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const ProfilePoint& a = p[k];
    if (k > 0) CHECK(a.x_over_R > p[k - 1].x_over_R);  // increasing x
    const double ci = c - s_of(a.index, N);
    const AsperityState st = a.side == Side::left ? e.withdrawal(ci / rho) : e.approach(ci / rho);
    // One or two roundings each, ordered differently than here: 1e-15 relative.
    CHECK(a.x_over_R == Approx((a.side == Side::left ? -1.0 : 1.0) * a.index * 2 * pi / N).epsilon(1e-15));
    CHECK(a.c_over_R == Approx(ci).epsilon(1e-15));
    // The same model call, converted with products rounded differently: a few ulps.
    CHECK(a.q_over_EstarR2 == Approx(st.q_over_Estar_rho2 * rho * rho).epsilon(1e-15));
    CHECK(a.a_over_R == Approx(st.a_over_rho * rho).epsilon(1e-15));
    CHECK(a.kind == st.kind);
    CHECK(a.kind != ContactKind::none);
    sum += a.q_over_EstarR2;
    abs_sum += std::fabs(a.q_over_EstarR2);
  }
  CHECK(std::fabs(sum - cyl.load_over_EstarR2(c)) <= 1e-13 * abs_sum);  // summation order only
}

TEST_CASE("Fig. 4: the paper's case, and its adhesion-free limit", "[cylinder]") {
  const double rho = 0.01;
  const long long N = 5000;
  const double P = 1.25e-4;
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder cyl(e, Geometry{rho, N});
  const LoadSolutions sol = cyl.solve_load(P);
  REQUIRE(sol.c_over_R.size() == 1);
  CHECK(sol.gaps.empty());
  const double c = sol.c_over_R[0];
  const Counts n = cyl.counts(c);
  // The corrected model does not reproduce the paper's N^r = 46, N^l = 53 (docs/model.md §6); it gives
  // fewer, with the leaving side still the longer one.
  CHECK(n.N_l > n.N_r);
  const std::vector<ProfilePoint> p = cyl.profile(c);
  const auto centre = std::find_if(p.begin(), p.end(), [](const ProfilePoint& a) { return a.side == Side::center; });
  CHECK(centre->q_over_EstarR2 > 0.0);    // positive in the middle
  CHECK(p.front().q_over_EstarR2 < 0.0);  // negative at both edges
  CHECK(p.back().q_over_EstarR2 < 0.0);
  // Asymmetric: the first moment of the forces about the centre does not vanish. Its scale is sum |q x|.
  double m = 0, m_abs = 0;
  for (const ProfilePoint& a : p) {
    m += a.q_over_EstarR2 * a.x_over_R;
    m_abs += std::fabs(a.q_over_EstarR2 * a.x_over_R);
  }
  CHECK(std::fabs(m) > 1e-6 * m_abs);  // rounding alone would leave ~1e-14 of the scale; the edges give ~1e-2

  // Without adhesion (gamma -> 0 at fixed p0: w = gamma p0 -> 0): the same load gives a symmetric, positive
  // profile and a vanishing moment.
  const ExactAsperity e0(Material(1e-9, 0.1));
  const ExactCylinder cyl0(e0, Geometry{rho, N});
  const LoadSolutions sol0 = cyl0.solve_load(P);
  REQUIRE(sol0.c_over_R.size() == 1);
  const std::vector<ProfilePoint> p0 = cyl0.profile(sol0.c_over_R[0]);
  const Counts n0 = cyl0.counts(sol0.c_over_R[0]);
  double qmax = 0;
  for (const ProfilePoint& a : p0) qmax = std::max(qmax, std::fabs(a.q_over_EstarR2));
  CHECK(n0.N_l - n0.N_r <= 1);  // the hysteresis band [c^l, c^r] is ~1e-9 R wide: at most one extra
  std::map<long long, double> left, right;
  for (const ProfilePoint& a : p0) {
    // Adhesive forces scale with w/(E* rho) = 1e-10 against Hertz forces ~ (c/rho)^1.5 ~ 1: 1e-6 is loose.
    CHECK(a.q_over_EstarR2 >= -1e-6 * qmax);
    (a.side == Side::left ? left : right)[a.index] = a.q_over_EstarR2;
  }
  REQUIRE(std::min(n0.N_r, n0.N_l) >= 10);
  for (long long i = 1; i <= std::min(n0.N_r, n0.N_l); ++i)
    CHECK(std::fabs(left.at(i) - right.at(i)) <= 1e-6 * qmax);  // the same 1e-10 adhesion scale
  // The loss scales like (F D) ~ w^(5/3) in the JKR-like limit: far below Fig. 4's.
  CHECK(cyl0.moment_over_EstarR3(sol0.c_over_R[0]) < 1e-8 * cyl.moment_over_EstarR3(c));
}

TEST_CASE("there is contact at negative loads (the paper's Fig. 5 claim)", "[cylinder]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder cyl(e, Geometry{0.01, 10000});
  // Just above c^r the load is already negative (the central asperity lands adhesively, left ones hang on).
  const double P_r = cyl.load_over_EstarR2(cyl.c_r_over_R());
  REQUIRE(P_r < 0.0);
  const double T = 0.5 * P_r;
  const LoadSolutions sol = cyl.solve_load(T);
  REQUIRE(!sol.c_over_R.empty());
  for (double c : sol.c_over_R) {
    const CylinderState st = cyl.state(c);
    CHECK(st.N_r + st.N_l + 1 > 0);
    CHECK(st.real_area_over_R2 > 0.0);  // real contact spots, not only adhesive discs
    CHECK(st.load_over_EstarR2 < 0.0);
  }
  // The jump at c^r from P = 0 passes over T.
  REQUIRE(!sol.gaps.empty());
  CHECK(sol.gaps.front().c_over_R == cyl.c_r_over_R());
  CHECK(sol.gaps.front().load_below_over_EstarR2 == 0.0);
}

TEST_CASE("the stable branch is unimodal and convex in c (the inverse relies on it)", "[cylinder][hard]") {
  for (double lambda : {0.05, 0.2, 0.5, 0.65, 0.66, 0.9, 0.94, 1.13, 2.0, 5.0, 30.0, 200.0}) {
    const double p0 = 0.1, gamma = 9.0 / (16 * pi) * std::pow(2 * std::pow(p0, 2.0 / 3) / lambda, 3);
    const ExactAsperity e(Material(gamma, p0));
    const double D = e.material().scales().D_over_rho;
    const double span = std::min(std::max(30 * D, 3 * (e.c_r() - e.c_l())), 9.9 - e.c_l());
    const int n = 3000;
    std::vector<double> c(n), q(n);
    for (int i = 0; i < n; ++i) {
      const double t = (i + 1.0) / n;
      c[i] = e.c_l() + span * t * t * t;  // dense near the fold
      q[i] = e.withdrawal(c[i]).q_over_Estar_rho2;
    }
    int minima = 0;
    for (int i = 1; i + 1 < n; ++i) {
      const double s1 = (q[i] - q[i - 1]) / (c[i] - c[i - 1]), s2 = (q[i + 1] - q[i]) / (c[i + 1] - c[i]);
      INFO("lambda " << lambda << " c/rho " << c[i]);
      // Slopes from states solved to ~1e-15 over steps >= 1e-9 span: 1e-7 relative covers their rounding.
      CHECK(s2 >= s1 - 1e-7 * std::fabs(s1));
      if (s1 < 0 && s2 >= 0) ++minima;
    }
    CHECK(minima == 1);
  }
}

TEST_CASE("the moment: single level jumps at c^r, Gaussian rises smoothly and saturates (Fig. 6)", "[cylinder]") {
  const double rho = 0.01, sigma = 0.01;
  const long long N = 10000;
  const ExactAsperity e(Material(0.1, 0.1));
  const ExactCylinder cyl(e, Geometry{rho, N});
  const double cr = cyl.c_r_over_R();
  const double M_sat = N * e.dw() * rho * rho * rho / (2 * pi);  // GM2007 (4.2), dw converted to R units
  CHECK(cyl.moment_over_EstarR3(std::nextafter(cr, -1.0)) == 0.0);
  CHECK(cyl.moment_over_EstarR3(cr) == Approx(M_sat).epsilon(1e-15));    // the same products, reordered
  CHECK(cyl.moment_over_EstarR3(0.05) == Approx(M_sat).epsilon(1e-15));  // the same: flat above c^r

  const GaussianHeights g{sigma};
  double prev = 0;
  const double slope_max = M_sat / (sigma * std::sqrt(2 * pi));  // N dw/(2 pi) times phi(0)/sigma
  for (int j = 0; j <= 2000; ++j) {
    const double c = cr - 8 * sigma + (cyl.max_c_over_R() - cr + 8 * sigma) * j / 2000.0;
    const double M = cyl.moment_over_EstarR3(c, g);
    const double dc = (cyl.max_c_over_R() - cr + 8 * sigma) / 2000.0;
    CHECK(M >= prev);                                            // monotone
    if (j > 0) CHECK(M - prev <= slope_max * dc * (1 + 1e-12));  // continuous: no step above the max slope
    prev = M;
  }
  CHECK(cyl.moment_over_EstarR3(cr, g) == Approx(0.5 * M_sat).epsilon(1e-15));  // Phi(0) = 1/2
  // Phi(8) = 1 - 6.2e-16: saturated to rounding.
  CHECK(cyl.moment_over_EstarR3(cr + 8 * sigma, g) == Approx(M_sat).epsilon(2e-15));
  // The paper's option drops the c^r shift: N Phi(c/sigma), checked against erf (another formula for Phi,
  // accurate to ~1e-16 absolute here).
  const GaussianHeights gp{sigma, GaussianN1::paper};
  for (double c : {-0.03, -0.01, -1e-3, 0.0, 0.005, 0.02}) {
    const double phi = 0.5 * (1.0 + std::erf(c / (sigma * std::sqrt(2.0))));
    CHECK(cyl.moment_over_EstarR3(c, gp) ==
          Approx(N * phi * e.dw() * std::pow(rho, 3) / (2 * pi)).epsilon(1e-13).margin(1e-30));
    // The shift identity N Phi(c/sigma) = N Phi(((c + c^r) - c^r)/sigma): c + c^r - c^r rounds by ~1e-19,
    // times Phi' / sigma: far below 1e-13 relative.
    CHECK(cyl.moment_over_EstarR3(c, gp) == Approx(cyl.moment_over_EstarR3(c + cr, g)).epsilon(1e-13).margin(1e-30));
  }
}

TEST_CASE("every entry point rejects bad input with adhroll::Error", "[cylinder]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double r : {0.0, -0.01, 1.0, 1.5, nan, inf, -inf}) {
    REQUIRE_THROWS_AS(validate(Geometry{r, 100}), Error);
    REQUIRE_THROWS_AS(ExactCylinder(e, Geometry{r, 100}), Error);
  }
  for (long long N : {0LL, -5LL, Geometry::max_N + 1}) REQUIRE_THROWS_AS(ExactCylinder(e, Geometry{0.01, N}), Error);
  // Nothing can interact: the loop (c^r - c^l)/R would exceed the 90-degree arc.
  REQUIRE_THROWS_AS(ExactCylinder(ExactAsperity(Material(1.0, 10.0)), Geometry{0.9, 100}), Error);

  const ExactCylinder cyl(e, Geometry{0.01, 5000});
  const GaussianHeights g{0.01};
  const double above = std::nextafter(cyl.max_c_over_R(), inf);
  for (double c : {nan, inf, -inf, above, 1.0}) {
    REQUIRE_THROWS_AS(cyl.counts(c), Error);
    REQUIRE_THROWS_AS(cyl.load_over_EstarR2(c), Error);
    REQUIRE_THROWS_AS(cyl.real_area_over_R2(c), Error);
    REQUIRE_THROWS_AS(cyl.nominal_area_over_R2(c), Error);
    REQUIRE_THROWS_AS(cyl.state(c), Error);
    REQUIRE_THROWS_AS(cyl.profile(c), Error);
    REQUIRE_THROWS_AS(cyl.moment_over_EstarR3(c), Error);
    REQUIRE_THROWS_AS(cyl.moment_over_EstarR3(c, g), Error);
  }
  CHECK_NOTHROW(cyl.load_over_EstarR2(cyl.max_c_over_R()));
  for (double sg : {0.0, -0.01, nan, inf}) REQUIRE_THROWS_AS(cyl.moment_over_EstarR3(0.0, GaussianHeights{sg}), Error);
  for (double T : {nan, inf, -inf}) REQUIRE_THROWS_AS(cyl.solve_load(T), Error);
  // The message names the value and the range.
  try {
    cyl.load_over_EstarR2(1.0);
    FAIL("no throw");
  } catch (const Error& err) {
    CHECK(err.kind() == ErrorKind::bad_argument);
    CHECK_THAT(err.what(), Catch::Contains("c/R = 1") && Catch::Contains("0.1"));
  }
}

TEST_CASE("two threads evaluating one cylinder get identical results", "[cylinder]") {
  const ExactCylinder cyl(ExactAsperity(Material(0.01, 0.1)), Geometry{0.01, 5000});
  std::vector<double> cs;
  for (int j = 0; j < 60; ++j) cs.push_back(-2e-4 + 2.2e-3 * j / 59.0);
  const std::vector<double> loads{1.25e-4, -1e-6, 3e-5};
  struct Out {
    std::vector<double> v;
  };
  const auto work = [&](Out& o) {
    for (double c : cs) {
      const CylinderState st = cyl.state(c);
      o.v.insert(o.v.end(), {st.load_over_EstarR2, st.real_area_over_R2, static_cast<double>(st.N_r),
                             static_cast<double>(st.N_l), cyl.moment_over_EstarR3(c, GaussianHeights{0.01})});
    }
    for (double P : loads) {
      const LoadSolutions s = cyl.solve_load(P);
      o.v.insert(o.v.end(), s.c_over_R.begin(), s.c_over_R.end());
      for (const LoadGap& g : s.gaps) o.v.push_back(g.c_over_R);
    }
  };
  Out a, b, serial;
  std::thread t1(work, std::ref(a)), t2(work, std::ref(b));
  t1.join();
  t2.join();
  work(serial);
  REQUIRE(a.v.size() == serial.v.size());
  CHECK(a.v == b.v);  // bitwise: evaluation is deterministic and shares no mutable state
  CHECK(a.v == serial.v);
}

TEST_CASE("the README's quoted numbers: Fig. 4's solution and counts, Fig. 5's lowest load with contact",
          "[cylinder]") {
  // README, "The paper's figures": at P/(E* R^2) = 1.25e-4 (gammabar 0.01, p0bar 0.1, rho/R 0.01, N 5000)
  // c/R = 9.27e-4 with N^r = 36, N^l = 37 and one solution; at N = 1e4 there is contact down to
  // P/(E* R^2) = -2.66e-5. Each is asserted to its quoted digits, for the table (which the figures use) and
  // the exact model.
  const auto check = [](const auto& model) {
    const BasicCylinder<std::decay_t<decltype(model)>> fig4(model, Geometry{0.01, 5000});
    const LoadSolutions s = fig4.solve_load(1.25e-4);
    REQUIRE(s.c_over_R.size() == 1);
    CHECK(s.gaps.empty());
    CHECK(std::fabs(s.c_over_R[0] - 9.27e-4) <= 0.005e-4);  // half a unit of the quoted third digit
    CHECK(fig4.counts(s.c_over_R[0]).N_r == 36);
    CHECK(fig4.counts(s.c_over_R[0]).N_l == 37);
    // The lowest load P_min rounds to -2.66e-5: no state reaches -2.665e-5 (no root and no jump over it, and
    // solve_load's set is complete), while -2.655e-5 is reached, with real contact spots.
    const BasicCylinder<std::decay_t<decltype(model)>> fig5(model, Geometry{0.01, 10000});
    const LoadSolutions below = fig5.solve_load(-2.665e-5), above = fig5.solve_load(-2.655e-5);
    CHECK(below.c_over_R.empty());
    CHECK(below.gaps.empty());
    REQUIRE(!above.c_over_R.empty());
    for (double c : above.c_over_R) CHECK(fig5.real_area_over_R2(c) > 0.0);
  };
  SECTION("table") { check(AsperityTable::embedded().asperity(0.01, 0.1)); }
  SECTION("exact") { check(ExactAsperity(Material(0.01, 0.1))); }
}
