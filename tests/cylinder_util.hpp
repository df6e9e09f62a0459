// What the rough-cylinder tests share: the lattice written out independently of the library, direct sums of
// GM2007 (2.13), dense brute-force scans of P(c) with the check of solve_load against them, and test models
// bound to the engine (runtime/internal/adhroll/detail/cylinder_engine.hpp).
#pragma once
#include <boost/math/constants/constants.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "adhroll/detail/cylinder_impl.hpp"
#include "adhroll/table.hpp"

namespace adhroll::test {

using boost::math::double_constants::pi;

// 2 sin^2(i pi/N): GM2007 (2.1) with l/(2R) = pi/N, written here independently of the library.
inline double s_of(long long i, long long N) {
  const double t = std::sin(pi * static_cast<double>(i) / static_cast<double>(N));
  return 2.0 * t * t;
}

// The direct sum of GM2007 (2.13): every asperity up to N/2 on both sides, straight from ExactAsperity.
struct Direct {
  double P = 0, abs_sum = 0, area = 0;
  long long nr = 0, nl = 0;
};
inline Direct direct_sum(const ExactAsperity& e, double rho, long long N, double c) {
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
inline double s_at(double t, long long N) {
  const double v = std::sin(pi * t / static_cast<double>(N));
  return 2.0 * v * v;
}

// Breakpoints of P(c) on [c^r, c_top], computed here: c^r, c^r + s(i + phi) (i >= 0), c^l + s(i - phi)
// (i >= 1), R units. At phase 0 these are c^r, c^r + s_i, c^l + s_i.
inline std::vector<double> breakpoints(double cr, double cl, long long N, double c_top, double phase = 0.0) {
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
inline Targets targets_from(const Scan& s) {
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

// GM2007 (2.13) summed directly over the lattice at phase phi: approach side t = i + phi (i >= 0), leaving
// side t = i - phi (i >= 1), c_t = c - 2 sin^2(pi t/N); the leaving side counts only for c >= c^r.
inline Direct direct_sum_at_phase(const ExactAsperity& e, double rho, long long N, double phi, double c) {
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

// Seeded Monte Carlo over independent heights, written out from the model's definition: asperity i at
// c_i + z_i; approach side on q^r, leaving side on q^l if c + z_i >= c^r and c_i + z_i >= c^l. Every asperity
// whose c_i is within 10 sigma of its threshold is drawn (the library cuts at 8).
struct MonteCarlo {
  double P = 0, P_se = 0, S = 0, S_se = 0, Nr = 0, Nr_se = 0, Nl = 0, Nl_se = 0;
};
inline MonteCarlo monte_carlo(const TableAsperity& m, double rho, long long N, double c, double sigma, int samples,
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

}  // namespace adhroll::test
