// Tests of the rough cylinder (docs/model.md §6-§7). Tags [cylinder], [hard].
#include <boost/math/constants/constants.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_impl.hpp"  // to bind the cylinder to the test's own models
#include "adhroll/table.hpp"

using namespace adhroll;

namespace {

using boost::math::double_constants::pi;

// 2 sin^2(i pi/N): GM2007 (2.1) with l/(2R) = pi/N, written here independently of the library.
double s_of(long long i, long long N) {
  const double t = std::sin(pi * static_cast<double>(i) / static_cast<double>(N));
  return 2.0 * t * t;
}

// The direct sum of GM2007 (2.13): every asperity up to N/2 on both sides, straight from ExactAsperity.
struct Direct {
  double P = 0, abs_sum = 0, area = 0;
  long long nr = 0, nl = 0;
};
Direct direct_sum(const ExactAsperity& e, double rho, long long N, double c) {
  Direct d;
  const AsperityState centre = e.approach(c / rho);
  if (centre.kind == ContactKind::none) return d;  // below c^r nothing interacts
  const auto add = [&](const AsperityState& st) {
    d.P += st.q_over_Estar_rho2 * rho * rho;
    d.abs_sum += std::fabs(st.q_over_Estar_rho2) * rho * rho;
    d.area += pi * st.a_over_rho * st.a_over_rho * rho * rho;
  };
  add(centre);
  for (long long i = 1; i <= N / 2; ++i) {
    const double ci = (c - s_of(i, N)) / rho;
    const AsperityState r = e.approach(ci), l = e.withdrawal(ci);
    if (r.kind != ContactKind::none) {
      ++d.nr;
      add(r);
    }
    if (l.kind != ContactKind::none) {
      ++d.nl;
      add(l);
    }
  }
  return d;
}

// 2 sin^2(pi t/N) at a lattice position t (in pitches from the bottom), for the lattice phase.
double s_at(double t, long long N) {
  const double v = std::sin(pi * t / static_cast<double>(N));
  return 2.0 * v * v;
}

// Breakpoints of P(c) on [c^r, c_top], computed here: c^r, c^r + s(i + phi) (i >= 0), c^l + s(i - phi)
// (i >= 1), R units. At phase 0 these are c^r, c^r + s_i, c^l + s_i.
std::vector<double> breakpoints(double cr, double cl, long long N, double c_top, double phase = 0.0) {
  std::vector<double> b{cr};
  for (long long i = phase == 0.0 ? 1 : 0; 4 * (i + phase) <= N && cr + s_at(i + phase, N) <= c_top; ++i)
    b.push_back(cr + s_at(i + phase, N));
  for (long long i = 1; 4 * (i - phase) <= N && cl + s_at(i - phase, N) <= c_top; ++i)
    if (cl + s_at(i - phase, N) > cr) b.push_back(cl + s_at(i - phase, N));
  std::sort(b.begin(), b.end());
  return b;
}

// A dense brute-force picture of P(c) on [c^r, c_top]: K + 1 samples per piece, clustered towards the piece
// start (where a newly entered left asperity makes P fall like -sqrt), nudged 1e-9 of the piece inside it.
struct Scan {
  std::vector<double> bp;                 // piece starts
  std::vector<std::vector<double>> c, P;  // per piece
};
template <class Cylinder>
Scan dense_scan(const Cylinder& cyl, double c_top, int K) {
  Scan s;
  s.bp = breakpoints(cyl.c_r_over_R(), cyl.c_l_over_R(), cyl.geometry().N, c_top, cyl.phase());
  for (std::size_t k = 0; k < s.bp.size(); ++k) {
    const double a = s.bp[k], b = k + 1 < s.bp.size() ? s.bp[k + 1] : c_top, w = b - a;
    std::vector<double> cs, ps;
    for (int j = 0; j <= K; ++j) {
      const double t = static_cast<double>(j) / K;
      const double c = a + w * (1e-9 + (1.0 - 2e-9) * t * t);
      cs.push_back(c);
      ps.push_back(cyl.load_over_EstarR2(c));
    }
    s.c.push_back(cs);
    s.P.push_back(ps);
  }
  return s;
}

// Compares solve_load(T) with the scan: every sign change of P - T inside a piece holds exactly one returned
// root and no root lies elsewhere; every sign change across a breakpoint (from P = 0 below c^r at the first)
// is a returned gap at that breakpoint, and there are no others.
template <class Cylinder>
void check_against_scan(const Cylinder& cyl, const Scan& s, double T, double force_scale, double c_top) {
  INFO("target P/(E* R^2) = " << T);
  const LoadSolutions sol = cyl.solve_load(T);
  std::vector<double> roots;
  for (double r : sol.c_over_R)
    if (r < c_top) roots.push_back(r);
  std::vector<std::pair<double, double>> brute_roots;
  std::vector<double> brute_gaps;
  double prev = 0.0;  // P below c^r
  for (std::size_t k = 0; k < s.c.size(); ++k) {
    if (std::min(prev, s.P[k][0]) < T && T < std::max(prev, s.P[k][0])) brute_gaps.push_back(s.bp[k]);
    for (std::size_t j = 0; j + 1 < s.c[k].size(); ++j)
      if ((s.P[k][j] < T) != (s.P[k][j + 1] < T)) brute_roots.emplace_back(s.c[k][j], s.c[k][j + 1]);
    prev = s.P[k].back();
  }
  REQUIRE(roots.size() == brute_roots.size());
  for (std::size_t i = 0; i < roots.size(); ++i) {
    CHECK(roots[i] >= brute_roots[i].first);
    CHECK(roots[i] <= brute_roots[i].second);
  }
  for (double r : sol.c_over_R) {
    // c is converged to ~2e-15 relative; P's slope times that is ~1e-13 of the load scale, so 1e-10 is loose.
    CHECK(std::fabs(cyl.load_over_EstarR2(r) - T) <= 1e-10 * std::max(std::fabs(T), force_scale));
  }
  std::vector<double> gaps;
  for (const LoadGap& g : sol.gaps) {
    if (g.c_over_R >= c_top) continue;
    gaps.push_back(g.c_over_R);
    // A gap is a real jump over the target.
    CHECK(std::min(g.load_below_over_EstarR2, g.load_above_over_EstarR2) < T);
    CHECK(std::max(g.load_below_over_EstarR2, g.load_above_over_EstarR2) > T);
    // P(c+) is reported as the sum at c itself (P is continuous from the right): equal up to rounding.
    CHECK(g.load_above_over_EstarR2 == Approx(cyl.load_over_EstarR2(g.c_over_R)).epsilon(1e-12));
  }
  REQUIRE(gaps.size() == brute_gaps.size());
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    // The test's breakpoint c* + s_i and the library's (the smallest double where the asperity counts)
    // differ by rounding only: a few ulps of the c^r/R scale.
    CHECK(std::fabs(gaps[i] - brute_gaps[i]) <= 1e-14);
  }
}

// Targets that probe one scan: levels across the range of P, negative ones, and dips inside pieces
// (both ends above the target, a minimum below it: two roots in one piece).
struct Targets {
  std::vector<double> t;
  int dips = 0;  // targets inside a dip of one piece
};
Targets targets_from(const Scan& s) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : s.P)
    for (double v : p) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  std::vector<double> t{
      0.0, 0.5 * s.P[0][0], 0.999 * lo + 0.001 * hi, 0.9 * lo + 0.1 * hi, 0.5 * (lo + hi), 0.99 * hi + 0.01 * lo};
  int dips = 0;
  for (std::size_t k = 0; k < s.P.size() && dips < 3; ++k) {
    const auto& p = s.P[k];
    const double ends = std::min(p.front(), p.back());
    const double m = *std::min_element(p.begin(), p.end());
    if (m < ends - 1e-6 * std::fabs(ends)) {
      t.push_back(0.5 * (m + ends));
      ++dips;
    }
  }
  return Targets{t, dips};
}

}  // namespace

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

TEST_CASE("solve_load finds every root and gap that a dense scan finds (N = 500, whole domain)", "[cylinder][hard]") {
  const double rho = 0.01;
  const long long N = 500;
  for (const double gamma : {0.01, 1.0, 1e-4}) {
    const ExactAsperity e(Material(gamma, 0.1));
    const ExactCylinder cyl(e, Geometry{rho, N});
    const double c_top = cyl.max_c_over_R();
    const Scan s = dense_scan(cyl, c_top, 64);
    const double force = std::fabs(e.pull_off()) * rho * rho;
    const Targets t = targets_from(s);
    CHECK(t.dips >= 1);  // the two-roots-in-one-piece case is exercised
    for (double T : t.t) check_against_scan(cyl, s, T, force, std::numeric_limits<double>::infinity());
    // Targets above every P in the domain: nothing, cleanly.
    const LoadSolutions none = cyl.solve_load(2.0 * cyl.load_over_EstarR2(c_top));
    CHECK(none.c_over_R.empty());
    CHECK(none.gaps.empty());
  }
}

TEST_CASE("solve_load at Fig. 4's geometry against a dense scan, positive and negative targets", "[cylinder][hard]") {
  const double rho = 0.01;
  const long long N = 5000;
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder cyl(e, Geometry{rho, N});
  // The scan covers c/R <= 3e-3 (P there is ~10x the paper's load); targets stay well below P(3e-3).
  const double c_top = 3e-3;
  const Scan s = dense_scan(cyl, c_top, 48);
  const double force = std::fabs(e.pull_off()) * rho * rho;
  const Targets tg = targets_from(s);
  CHECK(tg.dips >= 1);  // the two-roots-in-one-piece case is exercised
  std::vector<double> targets = tg.t;
  targets.erase(std::remove_if(targets.begin(), targets.end(), [&](double t) { return t > 0.5 * s.P.back().back(); }),
                targets.end());
  for (double t : {1.25e-4, 5e-5, -1e-6, -1e-5}) targets.push_back(t);
  for (double T : targets) check_against_scan(cyl, s, T, force, c_top);
  // The paper's load is reached at one c, with a handful of sums (tens of P evaluations, not thousands).
  const LoadSolutions sol = cyl.solve_load(1.25e-4);
  const Counts n = cyl.counts(sol.c_over_R.at(0));
  CHECK(sol.asperity_evaluations < 40 * (1 + n.N_r + n.N_l));
}

TEST_CASE("the same code serves the table model: loads, and every root against a dense scan",
          "[cylinder][table][hard]") {
  const double rho = 0.01;
  const long long N = 5000;
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const ExactAsperity e(Material(0.01, 0.1));
  const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, N});
  const ExactCylinder ref(e, Geometry{rho, N});
  for (double c : {-5e-5, 1e-4, 9.27e-4, 3e-3, 0.05}) {
    const Direct d = direct_sum(e, rho, N, c);
    INFO("c/R = " << c);
    CHECK(cyl.counts(c).N_r == ref.counts(c).N_r);
    CHECK(cyl.counts(c).N_l == ref.counts(c).N_l);
    // Each table state is within 1e-7 of max(|q_i|, F) (the runtime's bound; measured 5e-8), so the sum is
    // within 1e-7 (sum |q_i| + n F), n the interacting asperities: the issue's "1e-7 normalized".
    const Counts k = ref.counts(c);
    const double F_R = std::fabs(Material(0.01, 0.1).scales().F_over_Estar_rho2) * rho * rho;
    const double n = c >= ref.c_r_over_R() ? static_cast<double>(1 + k.N_r + k.N_l) : 0.0;
    CHECK(std::fabs(cyl.load_over_EstarR2(c) - ref.load_over_EstarR2(c)) <= 1e-7 * (d.abs_sum + n * F_R));
  }
  const double c_top = 3e-3;
  const Scan s = dense_scan(cyl, c_top, 48);
  const double force = std::fabs(e.pull_off()) * rho * rho;
  for (double T : {1.25e-4, 5e-5, 0.0, -1e-6, -1e-5, -1.3e-5}) check_against_scan(cyl, s, T, force, c_top);
  const LoadSolutions a = cyl.solve_load(1.25e-4), b = ref.solve_load(1.25e-4);
  REQUIRE(a.c_over_R.size() == 1);
  REQUIRE(b.c_over_R.size() == 1);
  // dc = dP / P'(c) with dP ~ 1e-7 relative of the sum: ~1e-7 relative in c.
  CHECK(a.c_over_R[0] == Approx(b.c_over_R[0]).epsilon(1e-6));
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

namespace {

// A toy asperity with exactly the structure the cylinder relies on, in rho units: the stable branch is the
// parabola f(c) = k (c - c_m)^2 + q_min (unimodal, convex, negative minimum), jump-in at c_r, jump-out at
// c_l < c_r. Bound through adhroll/detail/cylinder_impl.hpp, as a user's own model would be.
struct ParabolaAsperity {
  static constexpr double max_c_over_rho = 10.0;
  double k = 2.0, c_m = -0.3, q_min = -0.1, cr = -0.2, cl = -0.45;
  double f(double c) const { return k * (c - c_m) * (c - c_m) + q_min; }
  AsperityState on_branch(double c) const {
    return AsperityState{c, f(c), std::sqrt(c - cl), 0.0, ContactKind::contact};
  }
  AsperityState approach(double c) const {
    return c < cr ? AsperityState{c, 0, 0, 0, ContactKind::none} : on_branch(c);
  }
  AsperityState withdrawal(double c) const {
    return c < cl ? AsperityState{c, 0, 0, 0, ContactKind::none} : on_branch(c);
  }
  double c_r() const { return cr; }
  double c_l() const { return cl; }
  double dw() const {  // -int_{c_l}^{c_r} f dc
    return -(k / 3.0 * (std::pow(cr - c_m, 3) - std::pow(cl - c_m, 3)) + q_min * (cr - cl));
  }
  AsperityState landing() const { return on_branch(cr); }
};

// The same exact model behind a wrapper type: a second instantiation of the template.
struct WrappedExact {
  static constexpr double max_c_over_rho = ExactAsperity::max_c_over_rho;
  ExactAsperity e;
  AsperityState approach(double c) const { return e.approach(c); }
  AsperityState withdrawal(double c) const { return e.withdrawal(c); }
  double c_r() const { return e.c_r(); }
  double c_l() const { return e.c_l(); }
  double dw() const { return e.dw(); }
  AsperityState landing() const { return e.landing(); }
};

// The table behind a wrapper with its batch call but without withdrawal_slope: solve_load's pieces then use
// TOMS 748 instead of Newton steps on the slopes, on the same sums bit for bit.
struct TableWithoutSlope {
  static constexpr double max_c_over_rho = TableAsperity::max_c_over_rho;
  TableAsperity t;
  AsperityState approach(double c) const { return t.approach(c); }
  AsperityState withdrawal(double c) const { return t.withdrawal(c); }
  void withdrawal(const double* c, std::size_t n, double* q, double* a) const { t.withdrawal(c, n, q, a); }
  double c_r() const { return t.c_r(); }
  double c_l() const { return t.c_l(); }
  double dw() const { return t.dw(); }
  AsperityState landing() const { return t.landing(); }
};

}  // namespace

TEST_CASE("Newton steps on the table's slopes find TOMS 748's roots", "[cylinder][table]") {
  const double rho = 0.01;
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const Geometry g{rho, 5000};
  const BasicCylinder<TableAsperity> newton(table, g);
  const BasicCylinder<TableWithoutSlope> toms(TableWithoutSlope{table}, g);
  int roots = 0;
  for (double T : {1.25e-4, 8e-5, 2e-4, 1e-5, 1e-7, -1e-6, -1e-5, -2e-5}) {
    const LoadSolutions a = newton.solve_load(T), b = toms.solve_load(T);
    INFO("P = " << T);
    REQUIRE(a.c_over_R.size() == b.c_over_R.size());
    CHECK(a.gaps.size() == b.gaps.size());
    // Both stop within 2e-15 |c| + 1e-16 rho of the root of the same sums (TOMS 748 by its bracket, Newton by
    // its last step, the error after which is far smaller): twice that apart at most.
    for (std::size_t i = 0; i < a.c_over_R.size(); ++i, ++roots)
      CHECK(std::fabs(a.c_over_R[i] - b.c_over_R[i]) <= 2.0 * (2e-15 * std::fabs(b.c_over_R[i]) + 1e-16 * rho));
  }
  CHECK(roots >= 8);
  // At the paper's load Newton needs fewer sums (a cost diagnostic: two or three per root against five).
  CHECK(newton.solve_load(1.25e-4).asperity_evaluations < toms.solve_load(1.25e-4).asperity_evaluations);
}

TEST_CASE("a custom model binds through the implementation header: parabola asperities, solved in closed form",
          "[cylinder]") {
  const ParabolaAsperity m;
  const double rho = 0.01;
  const long long N = 2000;
  const BasicCylinder<ParabolaAsperity> cyl(m, Geometry{rho, N});
  const double cr = m.cr * rho, cl = m.cl * rho, c_top = 3e-3;
  REQUIRE(cyl.c_r_over_R() == cr);
  CHECK(cyl.dw_over_EstarR3() == Approx(m.dw() * rho * rho * rho).epsilon(1e-15));
  // On a piece with interacting offsets d_i = s_i + c_m rho (n of them, mean d), GM2007 (2.13) gives
  // P(c) = k sum (c - d_i)^2 + n q_min rho^2 = k n (c - d)^2 + k sum (d_i - d)^2 + n q_min rho^2.
  struct Piece {
    double a, b, d, n, k, base;  // [a, b), mean offset, count, curvature, P at c = d
    double P(double c) const { return k * n * (c - d) * (c - d) + base; }
  };
  const std::vector<double> bp = breakpoints(cr, cl, N, c_top);
  std::vector<Piece> pieces;
  for (std::size_t j = 0; j + 1 < bp.size(); ++j) {
    const double mid = 0.5 * (bp[j] + bp[j + 1]);
    // Right i >= 0 with c_i >= c^r, left i >= 1 with c_i >= c^l (docs/model.md §6).
    std::vector<double> d;
    for (long long i = 0; i <= N / 4; ++i) {
      const double ci = mid - s_of(i, N);
      if (ci >= cr) d.push_back(s_of(i, N) + m.c_m * rho);
      if (i >= 1 && ci >= cl) d.push_back(s_of(i, N) + m.c_m * rho);
    }
    double mean = 0, var = 0;
    for (double x : d) mean += x;
    mean /= static_cast<double>(d.size());
    for (double x : d) var += (x - mean) * (x - mean);
    const double n = static_cast<double>(d.size());
    pieces.push_back(Piece{bp[j], bp[j + 1], mean, n, m.k, m.k * var + n * m.q_min * rho * rho});
  }
  double P_lo = 0, P_hi = 0;
  for (const Piece& p : pieces) {
    P_lo = std::min({P_lo, p.P(p.a), p.P(std::clamp(p.d, p.a, p.b))});
    P_hi = std::max(P_hi, p.P(p.b));
  }
  int roots_checked = 0, gaps_checked = 0;
  double max_err = 0;
  for (int t = 0; t <= 40; ++t) {
    const double T = P_lo + (0.5 * P_hi - P_lo) * (t + 0.37) / 41.0;  // off the grid of round values
    INFO("target " << T);
    std::vector<double> want_roots, want_gaps;
    double prev = 0.0;  // P below c^r
    for (const Piece& p : pieces) {
      const double w = (T - p.base) / (p.k * p.n);
      if (w >= 0)
        for (double c : {p.d - std::sqrt(w), p.d + std::sqrt(w)})
          if (c >= p.a && c < p.b) want_roots.push_back(c);
      const double at = p.P(p.a);
      if ((prev < T && T < at) || (at < T && T < prev)) want_gaps.push_back(p.a);
      prev = p.P(p.b);
    }
    std::sort(want_roots.begin(), want_roots.end());
    const LoadSolutions sol = cyl.solve_load(T);
    std::vector<double> roots, gaps;
    for (double c : sol.c_over_R)
      if (c < bp.back()) roots.push_back(c);
    for (const LoadGap& g : sol.gaps)
      if (g.c_over_R < bp.back()) gaps.push_back(g.c_over_R);
    REQUIRE(roots.size() == want_roots.size());
    for (std::size_t i = 0; i < roots.size(); ++i) {
      // The library stops TOMS 748 at 2e-15 |c| + 1e-16 rho; the closed form carries a few ulps of c and of
      // the mean offset d. The targets stay off tangencies (two roots merging), where c is ill-conditioned.
      CHECK(std::fabs(roots[i] - want_roots[i]) <= 1e-14 * std::fabs(want_roots[i]) + 1e-17);
      max_err = std::max(max_err, std::fabs(roots[i] - want_roots[i]));
      ++roots_checked;
    }
    REQUIRE(gaps.size() == want_gaps.size());
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      CHECK(std::fabs(gaps[i] - want_gaps[i]) <= 1e-14);  // breakpoints, computed two ways: a few ulps of c^l
      ++gaps_checked;
    }
  }
  CHECK(roots_checked >= 40);
  CHECK(gaps_checked >= 5);
  WARN("parabola asperities: " << roots_checked << " roots, max |c - closed form| = " << max_err << " R");
}

TEST_CASE("a second instantiation of the template gives the library's results bit for bit", "[cylinder]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder lib(e, Geometry{0.01, 5000});
  const BasicCylinder<WrappedExact> own(WrappedExact{e}, Geometry{0.01, 5000});
  for (double c : {-5e-5, 1e-4, 9.27e-4, 2e-3}) {
    CHECK(own.load_over_EstarR2(c) == lib.load_over_EstarR2(c));
    CHECK(own.real_area_over_R2(c) == lib.real_area_over_R2(c));
  }
  for (double T : {1.25e-4, -1e-6}) {
    const LoadSolutions a = own.solve_load(T), b = lib.solve_load(T);
    CHECK(a.c_over_R == b.c_over_R);
    CHECK(a.asperity_evaluations == b.asperity_evaluations);
  }
}

// ---------------------------------------------------------------------------------------------------
// The lattice phase (docs/model.md §8)
// ---------------------------------------------------------------------------------------------------

namespace {

// GM2007 (2.13) summed directly over the lattice at phase phi: approach side t = i + phi (i >= 0), leaving
// side t = i - phi (i >= 1), c_t = c - 2 sin^2(pi t/N); the leaving side counts only for c >= c^r.
Direct direct_sum_at_phase(const ExactAsperity& e, double rho, long long N, double phi, double c) {
  Direct d;
  if (e.approach(c / rho).kind == ContactKind::none) return d;
  const auto add = [&](const AsperityState& st) {
    d.P += st.q_over_Estar_rho2 * rho * rho;
    d.abs_sum += std::fabs(st.q_over_Estar_rho2) * rho * rho;
    d.area += pi * st.a_over_rho * st.a_over_rho * rho * rho;
  };
  for (long long i = 0; 4 * (i + phi) <= N; ++i) {
    const AsperityState r = e.approach((c - s_at(i + phi, N)) / rho);
    if (r.kind == ContactKind::none) continue;
    if (i > 0 || phi > 0) ++d.nr;  // at phase 0 the centre is not counted on the right
    add(r);
  }
  for (long long i = 1; 4 * (i - phi) <= N; ++i) {
    const AsperityState l = e.withdrawal((c - s_at(i - phi, N)) / rho);
    if (l.kind == ContactKind::none) continue;
    ++d.nl;
    add(l);
  }
  return d;
}

}  // namespace

TEST_CASE("at any lattice phase the state equals a direct sum over the shifted lattice", "[cylinder][phase]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const double rho = 0.01;
  const long long N = 5000;
  const ExactCylinder base(e, Geometry{rho, N});
  for (double phi : {0.0, 0.25, 0.5, 0.9, 0.999}) {
    const ExactCylinder cyl = base.with_phase(phi);
    CHECK(cyl.phase() == phi);
    for (double c : {base.c_r_over_R(), -5e-5, 0.0, 3e-4, 9.27e-4, 2e-3}) {
      INFO("phase " << phi << " c/R = " << c);
      const Direct d = direct_sum_at_phase(e, rho, N, phi, c);
      const CylinderState st = cyl.state(c);
      // The same terms in another order: rounding grows with sum |q_i| (as at phase 0).
      CHECK(std::fabs(st.load_over_EstarR2 - d.P) <= 1e-13 * d.abs_sum);
      CHECK(st.N_r == d.nr);
      CHECK(st.N_l == d.nl);
      CHECK(cyl.counts(c).N_r == d.nr);
      CHECK(st.real_area_over_R2 == Approx(d.area).epsilon(1e-13).margin(1e-300));
      // Every interacting asperity once: at phase 0 the centre plus both sides.
      const double n = static_cast<double>(d.nr + d.nl + (phi == 0.0 ? 1 : 0));
      CHECK(st.nominal_area_over_R2 == Approx(std::pow(2 * pi / N, 2) * n).epsilon(1e-15));
      const std::vector<ProfilePoint> p = cyl.profile(c);
      REQUIRE(p.size() == static_cast<std::size_t>(n));
      for (std::size_t k = 1; k < p.size(); ++k) CHECK(p[k].x_over_R > p[k - 1].x_over_R);
      for (const ProfilePoint& a : p) {
        // x = +(i + phi) l on the approach side, -(i - phi) l on the leaving side; a centre only at phase 0.
        const double t = a.side == Side::left ? -(a.index - phi) : a.index + phi;
        CHECK(a.x_over_R == Approx(t * 2 * pi / N).epsilon(1e-15).margin(1e-300));
        CHECK((a.side == Side::center) == (phi == 0.0 && a.index == 0));
      }
    }
  }
  // Phase 0 through with_phase is the constructor's lattice, bit for bit; just below phase 1 the lattice
  // is nearly the phase-0 one with the centre on the leaving side, where q^l = q^r above c^r: P is continuous.
  const ExactCylinder zero = base.with_phase(0.0), near_one = base.with_phase(1.0 - 1e-9);
  for (double c : {0.0, 9.27e-4}) {
    CHECK(zero.load_over_EstarR2(c) == base.load_over_EstarR2(c));
    // Moving every asperity by 1e-9 pitch changes each c_i by < 2 (1e-9 pi/N) sqrt(2 (c - c_i)): far below
    // 1e-9 of the force scale.
    const Direct d = direct_sum(e, rho, N, c);
    CHECK(std::fabs(near_one.load_over_EstarR2(c) - base.load_over_EstarR2(c)) <= 1e-9 * d.abs_sum);
  }
  // The moment does not depend on the phase (every asperity passes the bottom at penetration c).
  CHECK(base.with_phase(0.3).moment_over_EstarR3(9e-4) == base.moment_over_EstarR3(9e-4));
  for (double bad : {-0.1, 1.0, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
    REQUIRE_THROWS_AS(base.with_phase(bad), Error);
    REQUIRE_THROWS_AS(ExactCylinder(e, Geometry{rho, N}, bad), Error);
  }
}

TEST_CASE("solve_load at a lattice phase finds every root and gap that a dense scan finds", "[cylinder][phase][hard]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const ExactAsperity e(Material(0.01, 0.1));
  const double rho = 0.01, c_top = 3e-3;
  const double force = std::fabs(e.pull_off()) * rho * rho;
  for (double phi : {0.3, 0.75}) {
    const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, 5000}, phi);
    const Scan s = dense_scan(cyl, c_top, 48);
    const Targets tg = targets_from(s);
    std::vector<double> targets = tg.t;
    targets.erase(std::remove_if(targets.begin(), targets.end(), [&](double t) { return t > 0.5 * s.P.back().back(); }),
                  targets.end());
    for (double t : {1.25e-4, -1e-6, -1e-5}) targets.push_back(t);
    for (double T : targets) check_against_scan(cyl, s, T, force, c_top);
  }
}

TEST_CASE("the phase average is the continuum integral: a dense phase scan agrees with it", "[cylinder][phase]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const double rho = 0.01;
  const long long N = 5000;
  const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, N});
  const int M = 4096;  // midpoint rule over phi
  // P(c, phi) is smooth in phi except where an asperity enters: once per side per period, by the threshold
  // force (landing or fold). The midpoint rule's error at a jump J is at most |J|/(2M), plus O(1/M^2) for the
  // smooth rest: the tolerance is twice the jumps' share. The counts jump by 1 there: 2/M.
  const double jumps =
      (std::fabs(table.landing().q_over_Estar_rho2) + std::fabs(table.withdrawal(table.c_l()).q_over_Estar_rho2)) *
      rho * rho;
  const double jumps_a =
      (std::pow(table.landing().a_over_rho, 2) + std::pow(table.withdrawal(table.c_l()).a_over_rho, 2)) * pi * rho *
      rho;
  for (double c : {cyl.c_r_over_R() * (1 - 1e-9), -5e-5, 0.0, 5e-4, 9.27e-4, 2e-3}) {
    INFO("c/R = " << c);
    double P = 0, S = 0, Nr = 0, Nl = 0;
    for (int j = 0; j < M; ++j) {
      const CylinderState st = cyl.with_phase((j + 0.5) / M).state(c);
      P += st.load_over_EstarR2 / M;
      S += st.real_area_over_R2 / M;
      Nr += static_cast<double>(st.N_r) / M;
      Nl += static_cast<double>(st.N_l) / M;
    }
    const MeanCylinderState avg = cyl.phase_average(c);
    CHECK(std::fabs(avg.load_over_EstarR2 - P) <= jumps / M + avg.load_error_over_EstarR2);
    CHECK(std::fabs(avg.real_area_over_R2 - S) <= jumps_a / M + 1e-9 * S);
    CHECK(std::fabs(avg.N_r - Nr) <= 2.0 / M);
    CHECK(std::fabs(avg.N_l - Nl) <= 2.0 / M);
    CHECK(avg.nominal_area_over_R2 == Approx(std::pow(2 * pi / N, 2) * (avg.N_r + avg.N_l)).epsilon(1e-15));
    // The quadrature's own error estimate is far below the scan's resolution.
    CHECK(avg.load_error_over_EstarR2 <= 1e-9 * std::max(std::fabs(P), jumps));
  }
  // Below c^r nothing interacts at any phase.
  const MeanCylinderState none = cyl.phase_average(std::nextafter(cyl.c_r_over_R(), -1.0));
  CHECK(none.load_over_EstarR2 == 0.0);
  CHECK(none.N_r == 0.0);
  CHECK(none.N_l == 0.0);
}

TEST_CASE("roots of the phase-averaged load, and the bobbing range over the phase", "[cylinder][phase]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  // A scan of the averaged P(c) on [c^r, 3e-3] (it is continuous above c^r): every sign change holds a root.
  std::vector<double> cs, Ps;
  const double c0 = cyl.c_r_over_R(), c1 = 3e-3;
  for (int j = 0; j <= 600; ++j) {
    const double t = j / 600.0, c = c0 + (c1 - c0) * t * t;
    cs.push_back(c);
    Ps.push_back(cyl.phase_average(c).load_over_EstarR2);
  }
  for (double T : {1.25e-4, 5e-5, 0.0, -5e-6, -1e-5, -2e-5}) {
    INFO("target " << T);
    const LoadSolutions sol = cyl.solve_load_phase_average(T);
    int changes = 0;
    for (std::size_t j = 0; j + 1 < cs.size(); ++j) changes += (Ps[j] < T) != (Ps[j + 1] < T);
    std::size_t below = 0;
    for (double c : sol.c_over_R) {
      if (c < c1) ++below;
      const MeanCylinderState m = cyl.phase_average(c);
      // Roots are converged to ~1e-15 relative in c; P's slope times that, plus the integrals' error.
      CHECK(std::fabs(m.load_over_EstarR2 - T) <= 1e-12 * std::max(std::fabs(T), 1e-4) + 2 * m.load_error_over_EstarR2);
    }
    CHECK(below == static_cast<std::size_t>(changes));
    // The jump at c^r from 0 to the hanging leaving side is the only gap.
    const double at_cr = cyl.phase_average(c0).load_over_EstarR2;
    const bool over = (0.0 < T && T < at_cr) || (at_cr < T && T < 0.0);
    CHECK(sol.gaps.size() == (over ? 1u : 0u));
  }
  // Bobbing: at the paper's load every phase has its roots within [c_min, c_max], and both ends are roots.
  const PhaseRange r = cyl.phase_range(1.25e-4);
  REQUIRE(r.reached);
  CHECK(r.c_min_over_R < r.c_max_over_R);
  for (int j = 0; j < 40; ++j) {
    const LoadSolutions s = cyl.with_phase((j + 0.37) / 40).solve_load(1.25e-4);
    for (double c : s.c_over_R) {
      CHECK(c >= r.c_min_over_R);
      CHECK(c <= r.c_max_over_R);
    }
  }
  const auto has = [&](double phi, double c) {
    for (double x : cyl.with_phase(phi).solve_load(1.25e-4).c_over_R)
      if (x == c) return true;
    return false;
  };
  CHECK(has(r.phase_at_min, r.c_min_over_R));
  CHECK(has(r.phase_at_max, r.c_max_over_R));
  // An unreachable load is reached at no phase.
  CHECK_FALSE(cyl.phase_range(10.0).reached);
}

TEST_CASE("the bobbing range is the infimum and the supremum of the roots over every phase", "[cylinder][phase]") {
  // Fig. 4's asperity on two lattices. At Fig. 4's load the highest root's piece ends (an asperity leaves it
  // at its threshold) between grid phases: the supremum is that end, not a grid phase. On N = 1000 the
  // extremes sit at grid phases 0 and 31/32, so the pieces are followed across the wrap from 1 to 0.
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  struct Scene {
    long long N;
    double P;
  };
  for (const Scene sc : {Scene{5000, 1.25e-4}, Scene{5000, -1e-6}, Scene{1000, 1.25e-4}, Scene{1000, 1e-6}}) {
    INFO("N = " << sc.N << ", P/(E* R^2) = " << sc.P);
    const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, sc.N});
    const PhaseRange r = cyl.phase_range(sc.P);
    REQUIRE(r.reached);
    CHECK(r.load_over_EstarR2 == sc.P);
    // The cost stays within the stated budget: 32 grid phases, two bisections and a Brent search per extreme.
    CHECK(r.solves <= 32 + 2 * (2 * 64 + 60));
    // Both are roots at the phase reported (the search keeps only roots it has solved for).
    const auto has = [&](double phi, double c) {
      const std::vector<double> roots = cyl.with_phase(phi).solve_load(sc.P).c_over_R;
      return std::find(roots.begin(), roots.end(), c) != roots.end();
    };
    CHECK(has(r.phase_at_min, r.c_min_over_R));
    CHECK(has(r.phase_at_max, r.c_max_over_R));
    // No root at any phase lies outside the range: a dense scan of 4000 phases and a fine one (steps of
    // 1e-9) within 2e-7 of each reported phase, where a piece's end is. solve_load converges each root to
    // about 2e-15 relative, so the same root solved at another phase may land that far on either side: the
    // tolerance is twice that.
    const double tol_min = 4e-15 * std::fabs(r.c_min_over_R), tol_max = 4e-15 * std::fabs(r.c_max_over_R);
    const auto roots_at = [&](double phi) { return cyl.with_phase(phi - std::floor(phi)).solve_load(sc.P).c_over_R; };
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    const auto scan = [&](double phi) {
      for (double c : roots_at(phi)) lo = std::min(lo, c), hi = std::max(hi, c);
    };
    for (int j = 0; j < 4000; ++j) scan((j + 0.5) / 4000);
    for (int j = -200; j <= 200; ++j) {
      scan(r.phase_at_min + j * 1e-9);
      scan(r.phase_at_max + j * 1e-9);
    }
    CHECK(lo >= r.c_min_over_R - tol_min);
    CHECK(hi <= r.c_max_over_R + tol_max);
    // Roots at the phases 1e-9 on either side approach both ends (one side may be off the piece): near the
    // reported phases the roots move by less than 1e-5 R per unit phase (measured: up to 3e-6), so by less
    // than 1e-14 R, plus the solver's tolerance.
    const auto nearest = [&](double phi, double c) {
      double d = std::numeric_limits<double>::infinity();
      for (double x : roots_at(phi - 1e-9)) d = std::min(d, std::fabs(x - c));
      for (double x : roots_at(phi + 1e-9)) d = std::min(d, std::fabs(x - c));
      return d;
    };
    CHECK(nearest(r.phase_at_min, r.c_min_over_R) <= 1e-14 + tol_min);
    CHECK(nearest(r.phase_at_max, r.c_max_over_R) <= 1e-14 + tol_max);
  }
}

// ---------------------------------------------------------------------------------------------------
// Gaussian heights in the load, the areas and the counts (docs/model.md §8)
// ---------------------------------------------------------------------------------------------------

TEST_CASE("the Gauss-Hermite rules integrate the normal moments exactly", "[cylinder][gaussian]") {
  for (int n : {10, 16}) {
    const detail::NormalRule& r = detail::normal_rule(n);
    REQUIRE(r.x.size() == static_cast<std::size_t>(n));
    // E[Z^(2k)] = (2k - 1)!!, exact for 2k < 2n; rounding of n terms of size up to (2k-1)!!: 1e-13 relative.
    double dfact = 1;
    for (int k = 0; 2 * k < 2 * n; ++k) {
      if (k > 0) dfact *= 2 * k - 1;
      double m = 0, odd = 0;
      for (int j = 0; j < n; ++j) {
        m += r.w[j] * std::pow(r.x[j], 2 * k);
        odd += r.w[j] * std::pow(r.x[j], 2 * k + 1);
      }
      INFO("n = " << n << ", E[Z^" << 2 * k << "]");
      CHECK(m == Approx(dfact).epsilon(1e-13));
      CHECK(std::fabs(odd) <= 1e-13 * dfact * 10);  // symmetric nodes: 0 up to rounding
    }
  }
}

namespace {

// Seeded Monte Carlo over independent heights, written out from the model's definition: asperity i at
// c_i + z_i; approach side on q^r, leaving side on q^l if c + z_i >= c^r and c_i + z_i >= c^l. Every asperity
// whose c_i is within 10 sigma of its threshold is drawn (the library cuts at 8).
struct MonteCarlo {
  double P = 0, P_se = 0, S = 0, S_se = 0, Nr = 0, Nr_se = 0, Nl = 0, Nl_se = 0;
};
MonteCarlo monte_carlo(const TableAsperity& m, double rho, long long N, double c, double sigma, int samples,
                       std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> z(0.0, sigma);
  const double cr = m.c_r() * rho, cl = m.c_l() * rho;
  double s[4][2] = {};
  for (int k = 0; k < samples; ++k) {
    double P = 0, S = 0, Nr = 0, Nl = 0;
    for (long long i = 0; 4 * i <= N && c - s_of(i, N) + 10 * sigma >= cr; ++i) {
      const double u = c - s_of(i, N) + z(rng);
      if (u < cr) continue;
      const AsperityState st = m.approach(u / rho);
      P += st.q_over_Estar_rho2 * rho * rho;
      S += pi * st.a_over_rho * st.a_over_rho * rho * rho;
      if (i > 0) Nr += 1;
    }
    for (long long i = 1; 4 * i <= N && c - s_of(i, N) + 10 * sigma >= cl; ++i) {
      const double zi = z(rng), u = c - s_of(i, N) + zi;
      if (c + zi < cr || u < cl) continue;
      const AsperityState st = m.withdrawal(u / rho);
      P += st.q_over_Estar_rho2 * rho * rho;
      S += pi * st.a_over_rho * st.a_over_rho * rho * rho;
      Nl += 1;
    }
    const double v[4] = {P, S, Nr, Nl};
    for (int q = 0; q < 4; ++q) {
      s[q][0] += v[q];
      s[q][1] += v[q] * v[q];
    }
  }
  MonteCarlo r;
  double* out[4][2] = {{&r.P, &r.P_se}, {&r.S, &r.S_se}, {&r.Nr, &r.Nr_se}, {&r.Nl, &r.Nl_se}};
  for (int q = 0; q < 4; ++q) {
    const double mean = s[q][0] / samples, var = s[q][1] / samples - mean * mean;
    *out[q][0] = mean;
    *out[q][1] = std::sqrt(std::max(var, 0.0) / (samples - 1));
  }
  return r;
}

}  // namespace

TEST_CASE("Gaussian heights: seeded Monte Carlo agrees with the quadrature within 4 standard errors",
          "[cylinder][gaussian]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const double rho = 0.01;
  const long long N = 5000;
  const BasicCylinder<TableAsperity> cyl(table, Geometry{rho, N});
  double worst = 0;
  for (double sigma : {1e-4, 2e-5}) {
    const GaussianHeights h{sigma};
    for (double c : {-1.5e-4, -5e-5, 0.0, 5e-4, 9.27e-4}) {
      INFO("sigma/R = " << sigma << ", c/R = " << c);
      const MeanCylinderState e = cyl.state(c, h);
      const MonteCarlo mc =
          monte_carlo(table, rho, N, c, sigma, 4000, 0x5eed0000 + static_cast<std::uint64_t>(c * 1e7 + 1e4));
      const auto within = [&](double x, double mean, double se) {
        worst = std::max(worst, std::fabs(x - mean) / se);
        return std::fabs(x - mean) <= 4.0 * se;
      };
      CHECK(within(e.load_over_EstarR2, mc.P, mc.P_se));
      CHECK(within(e.real_area_over_R2, mc.S, mc.S_se));
      CHECK(within(e.N_r, mc.Nr, mc.Nr_se));
      CHECK(within(e.N_l, mc.Nl, mc.Nl_se));
      CHECK(e.load_over_EstarR2 == Approx(cyl.load_over_EstarR2(c, h)).epsilon(0));
      // The centre interacts with probability Phi((c - c^r)/sigma), the moment's N1/N: S_n counts it.
      const double centre = 0.5 * std::erfc(-(c - cyl.c_r_over_R()) / (sigma * std::sqrt(2.0)));
      CHECK(e.nominal_area_over_R2 == Approx(std::pow(2 * pi / N, 2) * (centre + e.N_r + e.N_l)).epsilon(1e-12));
      CHECK(cyl.moment_over_EstarR3(c, h) == Approx(N * centre * cyl.dw_over_EstarR3() / (2 * pi)).epsilon(1e-14));
      // The quadrature's error estimate is far below the Monte Carlo's resolution.
      CHECK(e.load_error_over_EstarR2 <= 1e-3 * mc.P_se);
    }
  }
  WARN("Gaussian heights against Monte Carlo (4000 samples): worst |difference| = " << worst << " standard errors");
}

TEST_CASE("Gaussian heights tend to single level as sigma -> 0", "[cylinder][gaussian]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  // Away from breakpoints the single-level P is smooth, and E[P(c + sigma Z)] - P(c) = sigma^2 P''(c)/2 + ...:
  // the difference falls 100 times per decade of sigma until rounding (1e-16 of sum |q_i|) is reached.
  for (double c : {2.5e-4, 9.1e-4}) {
    const CylinderState single = cyl.state(c);
    double prev = std::numeric_limits<double>::infinity();
    for (double sigma : {1e-7, 1e-8, 1e-9}) {
      INFO("c/R = " << c << ", sigma/R = " << sigma);
      const MeanCylinderState g = cyl.state(c, GaussianHeights{sigma});
      const double d = std::fabs(g.load_over_EstarR2 - single.load_over_EstarR2);
      CHECK(d <= std::max(0.02 * prev, 1e-13 * std::fabs(single.load_over_EstarR2)));
      CHECK(d <= 1e-6 * std::fabs(single.load_over_EstarR2));
      prev = d;
      CHECK(g.N_r == Approx(static_cast<double>(single.N_r)).epsilon(1e-12));
      CHECK(g.N_l == Approx(static_cast<double>(single.N_l)).epsilon(1e-12));
      CHECK(g.real_area_over_R2 == Approx(single.real_area_over_R2).epsilon(1e-6));
      CHECK(g.nominal_area_over_R2 == Approx(single.nominal_area_over_R2).epsilon(1e-12));
    }
  }
  // Below c^r - 8 sigma nothing reaches its threshold.
  const MeanCylinderState none = cyl.state(cyl.c_r_over_R() - 9e-6, GaussianHeights{1e-6});
  CHECK(none.load_over_EstarR2 == 0.0);
  CHECK(none.N_l == 0.0);
}

TEST_CASE("Gaussian roots of P(c) = P satisfy it, and no sign change of the expected load is missed",
          "[cylinder][gaussian]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  for (double sigma : {1e-4, 1e-5}) {
    const GaussianHeights h{sigma};
    // A scan of the expected load (smooth) at sigma/4 over [c^r - 8 sigma, 2e-3].
    const double c0 = cyl.c_r_over_R() - 8 * sigma, c1 = 2e-3;
    std::vector<double> cs, Ps;
    for (double c = c0; c <= c1; c += 0.25 * sigma) {
      cs.push_back(c);
      Ps.push_back(cyl.load_over_EstarR2(c, h));
    }
    for (double T : {1.25e-4, 2e-5, 0.0, -3e-6, -8e-6}) {
      INFO("sigma/R = " << sigma << ", target " << T);
      const LoadSolutions sol = cyl.solve_load(T, h);
      CHECK(sol.gaps.empty());
      CHECK(sol.zero_without_contact == (T == 0.0));
      int changes = 0;
      for (std::size_t j = 0; j + 1 < cs.size(); ++j) changes += (Ps[j] < T) != (Ps[j + 1] < T) && Ps[j] != 0.0;
      std::size_t inside = 0;
      for (double c : sol.c_over_R) {
        if (c > c0 && c < c1) ++inside;
        const MeanCylinderState m = cyl.state(c, h);
        // TOMS 748 stops at 2e-15 of c; P's slope is at most ~1e2 of the load scale per unit c/R.
        CHECK(std::fabs(m.load_over_EstarR2 - T) <=
              1e-12 * std::max(std::fabs(T), 1e-4) + 2 * m.load_error_over_EstarR2);
      }
      CHECK(inside == static_cast<std::size_t>(changes));
    }
  }
}

TEST_CASE("Gaussian heights with the phase: the phase average smoothed, and its roots", "[cylinder][gaussian][phase]") {
  const TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(table, Geometry{0.01, 5000});
  const double sigma = 5e-5;
  const GaussianHeights h{sigma};
  // Smoothing commutes with averaging: the phase average of the expected load equals the expectation of the
  // phase average. A 64-phase midpoint average of the expected load (smooth in phi once heights are random:
  // its error falls fast) against the smoothed continuum.
  for (double c : {0.0, 9e-4}) {
    double avg = 0;
    for (int j = 0; j < 64; ++j) avg += cyl.with_phase((j + 0.5) / 64).load_over_EstarR2(c, h) / 64;
    const MeanCylinderState m = cyl.phase_average(c, h);
    INFO("c/R = " << c);
    CHECK(std::fabs(m.load_over_EstarR2 - avg) <= 1e-6 * std::fabs(avg));
  }
  const LoadSolutions sol = cyl.solve_load_phase_average(1.25e-4, h);
  REQUIRE(sol.c_over_R.size() == 1);
  CHECK(std::fabs(cyl.phase_average(sol.c_over_R[0], h).load_over_EstarR2 - 1.25e-4) <= 1e-12);
}

TEST_CASE("Gaussian calls reject bad sigma and c beyond the domain less 8 sigma", "[cylinder][gaussian]") {
  const ExactCylinder cyl(ExactAsperity(Material(0.01, 0.1)), Geometry{0.01, 5000});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double sg : {0.0, -1e-4, nan, std::numeric_limits<double>::infinity()}) {
    REQUIRE_THROWS_AS(cyl.state(0.0, GaussianHeights{sg}), Error);
    REQUIRE_THROWS_AS(cyl.solve_load(1e-4, GaussianHeights{sg}), Error);
  }
  const GaussianHeights h{1e-3};
  const double hi = cyl.max_c_over_R() - 8e-3;
  CHECK_NOTHROW(cyl.load_over_EstarR2(hi * (1 - 1e-12), h));
  REQUIRE_THROWS_AS(cyl.load_over_EstarR2(std::nextafter(hi, 1.0) + 1e-12, h), Error);
  REQUIRE_THROWS_AS(cyl.state(nan, h), Error);
  try {
    cyl.state(0.095, h);
    FAIL("no throw");
  } catch (const Error& err) {
    CHECK(err.kind() == ErrorKind::bad_argument);
    CHECK_THAT(err.what(), Catch::Contains("0.095") && Catch::Contains("8 sigma"));
  }
}

// ---------------------------------------------------------------------------------------------------
// Validity warnings (docs/model.md §9)
// ---------------------------------------------------------------------------------------------------

TEST_CASE("validity warnings appear and disappear where they should", "[cylinder][warnings]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const auto kinds = [](const std::vector<Warning>& w) {
    std::vector<WarningKind> k;
    for (const Warning& x : w) k.push_back(x.kind);
    return k;
  };
  SECTION("Fig. 4 at the paper's load stretches the spot assumptions") {
    const ExactCylinder cyl(e, Geometry{0.01, 5000});
    const std::vector<Warning> w = cyl.warnings(9.27e-4);
    CHECK(kinds(w) == std::vector<WarningKind>{WarningKind::spots_overlap, WarningKind::large_contact_radius});
    const double a = e.approach(9.27e-4 / 0.01).a_over_rho * 0.01;
    CHECK(w[0].value == a);
    CHECK(w[0].limit == Approx(pi / 5000).epsilon(1e-15));
    CHECK(w[1].value == Approx(a / 0.01).epsilon(1e-15));
    CHECK(w[1].limit == 0.2);
    CHECK_THAT(w[0].message,
               Catch::Contains("half the pitch") && Catch::Contains("0.003557") && Catch::Contains("0.0006283"));
    CHECK_THAT(w[1].message, Catch::Contains("a/rho = 0.3557") && Catch::Contains("> 0.2"));
  }
  SECTION("a sparse lattice under a light load stretches nothing") {
    const ExactCylinder cyl(e, Geometry{0.01, 500});
    CHECK(cyl.warnings(1e-5).empty());
    CHECK(cyl.warnings(-1.0).empty());  // nothing interacts
    CHECK(cyl.warnings(1e-5, GaussianHeights{1e-6}).empty());
  }
  SECTION("the spot warnings switch on exactly where a crosses its limit") {
    const double rho = 0.01;
    const long long N = 500;
    const ExactCylinder cyl(e, Geometry{rho, N});
    // a(c) rises with c: bisect for a = l/2 and a = 0.2 rho on the model's own approach branch.
    const auto crossing = [&](double limit) {
      double lo = 0.0, hi = 0.09;
      for (int k = 0; k < 200; ++k) {
        const double m = 0.5 * (lo + hi);
        (e.approach(m / rho).a_over_rho * rho > limit ? hi : lo) = m;
      }
      return std::pair<double, double>(lo, hi);
    };
    for (auto [limit, kind] : {std::pair<double, WarningKind>{pi / N, WarningKind::spots_overlap},
                               {0.2 * rho, WarningKind::large_contact_radius}}) {
      const auto [lo, hi] = crossing(limit);
      const auto has = [&, kind = kind](double c) {
        const std::vector<WarningKind> k = kinds(cyl.warnings(c));
        return std::find(k.begin(), k.end(), kind) != k.end();
      };
      CHECK_FALSE(has(lo));
      CHECK(has(hi));
    }
  }
  SECTION("a long adhesive range is flagged at every c, and only then") {
    const ExactCylinder long_range(ExactAsperity(Material(1.0, 0.1)), Geometry{0.02, 500});  // |c^l| >= 0.02 R
    const std::vector<Warning> w = long_range.warnings(-1.0);
    REQUIRE(w.size() == 1);
    CHECK(w[0].kind == WarningKind::long_adhesive_range);
    CHECK(w[0].value == Approx(-long_range.c_l_over_R()).epsilon(1e-15));
    CHECK(std::string(to_string(w[0].kind)) == "long_adhesive_range");
    const ExactCylinder short_range(e, Geometry{0.02, 500});
    CHECK(short_range.warnings(-1.0).empty());
  }
  SECTION("with Gaussian heights the spot is the r.m.s. one at the bottom") {
    const ExactCylinder cyl(e, Geometry{0.01, 5000});
    // Below c^r single level has no spots; tall asperities reach contact with Gaussian heights.
    const double c = cyl.c_r_over_R() - 2e-4;
    CHECK(cyl.warnings(c).empty());
    CHECK_FALSE(cyl.warnings(c, GaussianHeights{1e-3}).empty());
  }
}

TEST_CASE("Gaussian heights on parabola asperities equal the truncated-normal moments in closed form",
          "[cylinder][gaussian]") {
  // For f(u) = k (u - c_m)^2 + q_min and u = x + sigma Z counted for Z >= beta = (L - x)/sigma:
  //   E[f 1] = k (d^2 P + 2 d sigma phi(beta) + sigma^2 (P + beta phi(beta))) + q_min P,  d = x - c_m,
  //   P = 1 - Phi(beta), and a^2 = u - c_l gives E[a^2 1] = (x - c_l) P + sigma phi(beta)
  // (E[Z 1] = phi(beta), E[Z^2 1] = P + beta phi(beta)). Both Gauss-Hermite (asperities far from their
  // threshold) and the Gauss-Kronrod panels (near it) are checked; rho units inside, R units outside.
  const ParabolaAsperity m;
  const double rho = 0.01;
  const long long N = 2000;
  const BasicCylinder<ParabolaAsperity> cyl(m, Geometry{rho, N});
  const double cr = m.cr, cl = m.cl;  // rho units
  for (double sigma_rho : {0.02, 0.2}) {
    const GaussianHeights h{sigma_rho * rho};
    for (double c_rho : {-0.3, 0.0, 0.2}) {
      double P = 0, S = 0, Nr = 0, Nl = 0, scale = 0;
      const auto add = [&](double x, double L, bool right, long long i) {
        const double beta = (L - x) / sigma_rho, pr = 0.5 * std::erfc(beta / std::sqrt(2.0));
        const double ph = std::exp(-0.5 * beta * beta) / std::sqrt(2 * pi), d = x - m.c_m;
        const double q =
            m.k * (d * d * pr + 2 * d * sigma_rho * ph + sigma_rho * sigma_rho * (pr + beta * ph)) + m.q_min * pr;
        P += q * rho * rho;
        scale += std::fabs(q) * rho * rho;
        S += pi * ((x - cl) * pr + sigma_rho * ph) * rho * rho;
        (right ? Nr : Nl) += (right && i == 0) ? 0.0 : pr;
      };
      for (long long i = 0; 4 * i <= N; ++i) {
        const double x = c_rho - s_of(i, N) / rho;
        if (x + 10 * sigma_rho < cl) break;
        add(x, cr, true, i);
        if (i > 0) add(x, std::max(cl, cr - s_of(i, N) / rho), false, i);
      }
      INFO("sigma/rho = " << sigma_rho << ", c/rho = " << c_rho);
      const MeanCylinderState e = cyl.state(c_rho * rho, h);
      // Quadrature to ~1e-12 of the force scale (Gauss-Hermite is exact for this quadratic; the panels'
      // estimate bounds the rest), and the 8-sigma cut leaves 1e-15 of the mass.
      CHECK(std::fabs(e.load_over_EstarR2 - P) <= 1e-11 * scale + e.load_error_over_EstarR2);
      // The area has no error estimate of its own: the panels accept at 1e-9 of the L1 norm of (q, a^2)
      // together, up to 6 panels per asperity (measured: 4e-9 at the tail-dominated c/rho = -0.3).
      CHECK(e.real_area_over_R2 == Approx(S).epsilon(1e-8));
      CHECK(e.N_r == Approx(Nr).epsilon(1e-12).margin(1e-14));
      CHECK(e.N_l == Approx(Nl).epsilon(1e-12).margin(1e-14));
    }
  }
}

TEST_CASE("Gaussian heights: the exact model and the table agree to the table's accuracy", "[cylinder][gaussian]") {
  const double rho = 0.01;
  const BasicCylinder<TableAsperity> table(AsperityTable::embedded().asperity(0.01, 0.1), Geometry{rho, 5000});
  const ExactCylinder exact(ExactAsperity(Material(0.01, 0.1)), Geometry{rho, 5000});
  const GaussianHeights h{2e-5};
  for (double c : {-5e-5, 5e-4, 9.27e-4}) {
    INFO("c/R = " << c);
    const MeanCylinderState a = table.state(c, h), b = exact.state(c, h);
    // Each table state is within 1e-7 of max(|q|, F) (the runtime's bound), so the expectation of the sum is
    // within 1e-7 (sum E|q_i| + n F); sum E|q_i| <= 2 max(|P|, ...) is bounded here by the single-level scale.
    const double F = Material(0.01, 0.1).scales().F_over_Estar_rho2 * rho * rho;
    const Direct d = direct_sum(exact.model(), rho, 5000, c);
    CHECK(std::fabs(a.load_over_EstarR2 - b.load_over_EstarR2) <= 1e-7 * (2 * d.abs_sum + (b.N_r + b.N_l + 1) * F));
    CHECK(a.N_r == Approx(b.N_r).epsilon(1e-12));
    CHECK(a.N_l == Approx(b.N_l).epsilon(1e-12));
  }
}
