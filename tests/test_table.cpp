// The table runtime against the exact model; the committed default table's provenance. Tags [table].
#include <unistd.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/asperity_eigen.hpp"
#include "adhroll/detail/family.hpp"
#include "adhroll/detail/schema.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "build.hpp"
#include "h5.hpp"
#include "spec.hpp"
#include "table_data.hpp"

using namespace adhroll;

namespace {

struct Sample {
  double g, p, c;
};

// Normalized errors: q by max(|q|, F), a by max(a, L), rho units.
struct Errors {
  std::vector<double> q, a;
  void add(const Material& m, const AsperityState& t, const AsperityState& e) {
    const MaugisScales& s = m.scales();
    q.push_back(std::fabs(t.q_over_Estar_rho2 - e.q_over_Estar_rho2) /
                std::max(std::fabs(e.q_over_Estar_rho2), s.F_over_Estar_rho2));
    a.push_back(std::fabs(t.a_over_rho - e.a_over_rho) / std::max(e.a_over_rho, s.L_over_rho));
  }
  static double quantile(std::vector<double> v, double f) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))];
  }
};

// Number of elements that differ (bit for bit, as doubles compare), or -1 for a size mismatch; a
// failing CHECK then prints one number, not a million.
template <class A, class B>
long mismatches(const A& a, const B& b) {
  if (a.size() != b.size()) return -1;
  long n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += !(a[i] == b[i]);
  return n;
}

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

// gamma_bar giving lambda at fixed p0_bar (lambda^3 = 8 p0^2 9/(16 pi g)).
double gamma_for(double lambda, double p0) {
  return 9.0 * p0 * p0 / (2.0 * boost::math::double_constants::pi * lambda * lambda * lambda);
}

}  // namespace

namespace {

// A scratch table file, removed at the end.
struct TempTable {
  std::string path =
      (std::filesystem::temp_directory_path() / ("adhroll-test-table-" + std::to_string(::getpid()) + ".h5")).string();
  ~TempTable() { std::remove(path.c_str()); }
};

// max(e_q, e_a): q by max(|q|, F), a by max(a, L), against the reference x (rho units).
double normalized_error(const MaugisScales& s, const AsperityState& t, const AsperityState& x) {
  return std::max(std::fabs(t.q_over_Estar_rho2 - x.q_over_Estar_rho2) /
                      std::max(std::fabs(x.q_over_Estar_rho2), s.F_over_Estar_rho2),
                  std::fabs(t.a_over_rho - x.a_over_rho) / std::max(x.a_over_rho, s.L_over_rho));
}

// (gammabar, p0bar) inside the domain with lambda = lambda_s e^(+-s), log10 s uniform in [lo, hi], p0bar log-uniform.
std::pair<double, double> material_near(std::mt19937_64& rng, const TableDomain& d, double lambda_s, double lo,
                                        double hi) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double lam = lambda_s * std::exp((u01(rng) < 0.5 ? -1.0 : 1.0) * std::pow(10.0, lo + (hi - lo) * u01(rng)));
  double g, p;
  do {
    p = log_uniform(rng, d.p0_bar_min, d.p0_bar_max);
    g = gamma_for(lam, p);
  } while (g < d.gamma_bar_min || g > d.gamma_bar_max);
  return {g, p};
}

// One state of the sweep against the exact model, with the bound that applies to it.
struct Checked {
  double err = 0, allowed = 0, y = 0;
};

// The table's state against the exact model's at c (rho units), both branches. Errors are normalized (q by
// max(|q|, F), a by max(a, L)). The bound: 1e-9, plus, within y = c/D - c_s/D < 1e-10 of the piece start,
// the fold floor (detail::fold_floor: the exact state's change over 8 ulps of delta_s, which rounds the fold's
// own position and limits any method, the exact solve included).
Checked check_state(const TableAsperity& a, const ExactAsperity& e, double c, bool approach) {
  const AsperityState t = approach ? a.approach(c) : a.withdrawal(c), x = approach ? e.approach(c) : e.withdrawal(c);
  // The same branch: none below the threshold, no_contact on the closed-form piece, contact on the tabulated one.
  CHECK(static_cast<int>(t.kind) == static_cast<int>(x.kind));
  const MaugisScales& s = e.material().scales();
  Checked r;
  r.err = normalized_error(s, t, x);
  r.allowed = 1e-9;
  if (x.kind == ContactKind::contact) {
    const double delta = std::fmax(c * (1.0 / s.D_over_rho), e.curve().delta_l());
    const double delta_s = detail::piece_start(e.curve()).delta_s;
    r.y = delta - delta_s;
    if (r.y < 1e-10) r.allowed += detail::fold_floor(e.curve().stable(delta), delta_s);
  } else {
    r.y = HUGE_VAL;  // exact (closed form or zero): held to 1e-9 like the rest
  }
  return r;
}

}  // namespace

TEST_CASE("embedded default table matches the exact model to 1e-9 over the whole domain (seeded sweep)",
          "[table][hard]") {
  const AsperityTable t = AsperityTable::embedded();
  const TableDomain& d = t.domain();
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double l1 = lambda_fold_switch(), l2 = lambda_landing_switch();
  double max_err = 0, max_floor_ratio = 0, worst_lambda = 0, worst_y = 0;
  long states = 0, floor_states = 0;
  const int materials = 1500, per_material = 80;
  for (int m = 0; m < materials; ++m) {
    double g, p;
    const int kind = m % 6;
    if (kind < 2) {  // log-uniform over the rectangle
      g = log_uniform(rng, d.gamma_bar_min, d.gamma_bar_max);
      p = log_uniform(rng, d.p0_bar_min, d.p0_bar_max);
    } else if (kind == 2) {  // the corners
      g = (m / 6) % 2 ? d.gamma_bar_min : d.gamma_bar_max;
      p = (m / 12) % 2 ? d.p0_bar_min : d.p0_bar_max;
    } else {  // the fold band: lambda within 1e-10..0.3 (relative) of lambda_1, both sides; and the landing switch
      std::tie(g, p) = material_near(rng, d, kind == 5 ? l2 : l1, -10.0, -0.5);
    }
    const TableAsperity a = t.asperity(g, p);
    const ExactAsperity e(Material(g, p));
    const double D = e.material().scales().D_over_rho;
    for (int k = 0; k < per_material; ++k) {
      const auto near = [&](double c0) {
        return c0 + D * std::pow(10.0, -16.0 + 15.0 * u01(rng)) * (u01(rng) < 0.5 ? 1 : -1);
      };
      double c;
      switch (k % 8) {
        case 0: c = e.c_l() + D * std::pow(10.0, -16.0 + 15.0 * u01(rng)); break;  // c -> c^l
        case 1: c = near(e.c_r()); break;
        case 2: c = near(e.c_contact()); break;
        case 3: c = e.c_l() + (e.c_r() - e.c_l()) * u01(rng); break;  // the hysteresis band
        case 4:
          c = e.c_r() + std::pow(10.0, std::log10(1e-6) + (1.0 - std::log10(1e-6)) * u01(rng));
          break;                                                                     // up to 10 rho
        case 5: c = TableAsperity::max_c_over_rho * (1.0 - 1e-3 * u01(rng)); break;  // the top of the range
        case 6: c = std::nextafter(k % 16 < 8 ? e.c_l() : e.c_contact(), HUGE_VAL); break;
        default: c = e.c_l() + (TableAsperity::max_c_over_rho - e.c_l()) * u01(rng); break;
      }
      c = std::min(c, TableAsperity::max_c_over_rho);
      for (const bool approach : {false, true}) {
        const Checked r = check_state(a, e, c, approach);
        INFO("gamma/(p0 rho) = " << g << ", p0/E* = " << p << ", lambda = " << a.lambda() << ", c/rho = " << c
                                 << ", y = " << r.y);
        CHECK(r.err <= r.allowed);
        ++states;
        if (r.y >= 1e-10 && r.err > max_err) {
          max_err = r.err;
          worst_lambda = a.lambda();
          worst_y = r.y;
        }
        if (r.y < 1e-10) {
          ++floor_states;
          max_floor_ratio = std::max(max_floor_ratio, r.err / r.allowed);
        }
      }
    }
  }
  WARN("table vs exact over " << states << " states: max " << max_err
                              << " above the fold floor (at lambda = " << worst_lambda << ", y = " << worst_y << "); "
                              << floor_states << " states within y < 1e-10 of the piece start, at most "
                              << max_floor_ratio << " of their bound");
  CHECK(max_err <= 1e-9);
  CHECK(states == 2L * materials * per_material);
}

TEST_CASE("branch labels of table states are the exact model's at and next to every threshold", "[table]") {
  const AsperityTable t = AsperityTable::embedded();
  // lambda below lambda_1 (a closed-form no-contact piece before contact onset), at it, and above.
  const double l1 = lambda_fold_switch();
  for (const double lam : {0.05, 0.6, l1 * (1 - 1e-9), l1 * (1 + 1e-9), 1.127, 20.0}) {
    const double p = lam < 0.1 ? 0.003 : lam > 10 ? 0.5 : 0.1, g = gamma_for(lam, p);
    const TableAsperity a = t.asperity(g, p);
    const ExactAsperity e(Material(g, p));
    for (const double c0 : {e.c_l(), e.c_contact(), e.c_r()})
      for (double c = c0, k = 0; k < 4; ++k, c = std::nextafter(c, HUGE_VAL)) {
        for (const double x : {c, 2 * c0 - c}) {
          INFO("lambda = " << lam << ", c/rho = " << x);
          CHECK(static_cast<int>(a.withdrawal(x).kind) == static_cast<int>(e.withdrawal(x).kind));
          CHECK(static_cast<int>(a.approach(x).kind) == static_cast<int>(e.approach(x).kind));
        }
      }
  }
}

TEST_CASE("cells: index and position from a double's bits", "[table]") {
  // y = 2^e (1 + (m + f)/8): cell (e - kOctaveLo) * 8 + m, t = 2 f - 1.
  for (const int e : {detail::kOctaveLo, -30, -1, 0, 5, 20})
    for (int m = 0; m < detail::kCellsPerOctave; ++m)
      for (const double f : {0.0, 0.25, 0.5, 0.875}) {
        const detail::CellPos pos = detail::cell_of(std::ldexp(1.0 + (m + f) / 8.0, e));
        CHECK(pos.cell == static_cast<std::uint64_t>((e - detail::kOctaveLo) * 8 + m));
        CHECK(pos.t == 2.0 * f - 1.0);  // exact: f has few bits
      }
  // The octave map the family is stored in: y = 2^e (1.5 + t/2).
  CHECK(detail::y_at(-3, -1.0) == 0.125);
  CHECK(detail::y_at(-3, 1.0) == 0.25);
  CHECK(detail::octave_of(0.2) == -3);
}

TEST_CASE("states without binding equal the bound material's and the exact model's (seeded sweep)",
          "[table][unbound]") {
  const AsperityTable t = AsperityTable::embedded();
  const TableDomain& d = t.domain();
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const double l1 = lambda_fold_switch();
  double max_vs_bound = 0, max_vs_exact = 0;
  for (int m = 0; m < 600; ++m) {
    double g, p;
    if (m % 2 == 0) {
      g = log_uniform(rng, d.gamma_bar_min, d.gamma_bar_max);
      p = log_uniform(rng, d.p0_bar_min, d.p0_bar_max);
    } else {  // next to lambda_1, down to s = 1e-11 (below the first node, 1e-8)
      std::tie(g, p) = material_near(rng, d, l1, -11.0, -0.5);
    }
    const TableAsperity a = t.asperity(g, p);
    const ExactAsperity e(Material(g, p));
    const MaugisScales& sc = e.material().scales();
    for (int k = 0; k < 40; ++k) {
      double c = k % 4 == 0 ? e.c_l() + sc.D_over_rho * std::pow(10.0, -12.0 + 11.0 * u01(rng))
                            : e.c_l() - 0.1 * (e.c_r() - e.c_l()) +
                                  (1.2 * (e.c_r() - e.c_l()) + std::pow(u01(rng), 3) * 10.0) * u01(rng);
      c = std::min(c, TableAsperity::max_c_over_rho);
      for (const bool approach : {false, true}) {
        const AsperityState x = approach ? t.approach(g, p, c) : t.withdrawal(g, p, c);
        const AsperityState b = approach ? a.approach(c) : a.withdrawal(c);
        const Checked r = check_state(a, e, c, approach);  // bound vs exact, with the branch (its bound: r.allowed)
        INFO("gamma/(p0 rho) = " << g << ", p0/E* = " << p << ", lambda = " << a.lambda() << ", c/rho = " << c
                                 << ", y = " << r.y);
        // The thresholds c^l and contact onset may sit an ulp or two apart (the fold's panels, the scales'
        // rounding): the branch must agree except within 16 ulps of them.
        const auto near_threshold = [&](double c0) {
          return std::fabs(c - c0) <= 16 * (std::nextafter(std::fabs(c0), HUGE_VAL) - std::fabs(c0));
        };
        if (!near_threshold(e.c_l()) && !near_threshold(e.c_contact()) && !near_threshold(e.c_r()))
          CHECK(static_cast<int>(x.kind) == static_cast<int>(b.kind));
        const AsperityState ex = approach ? e.approach(c) : e.withdrawal(c);
        const double vs_bound = normalized_error(sc, x, b), vs_exact = normalized_error(sc, x, ex);
        if (x.kind != b.kind) continue;  // next to a threshold (above)
        // 1e-9 plus the fold floor at twice the bound path's: the state's change over 16 ulps of delta_l.
        // Unlike a bound material, which uses the exact model's own scales and fold, this path rounds D, lambda
        // and the fold's position on its own, an ulp or a few apart, which the square-root (or cube-root)
        // start amplifies next to it (on the no-contact piece too).
        double allowed = 1e-9;
        if (ex.kind != ContactKind::none) {
          const double delta = std::fmax(c * (1.0 / sc.D_over_rho), e.curve().delta_l());
          allowed += 2.0 * detail::fold_floor(e.curve().stable(delta), e.curve().delta_l());
        }
        CHECK(vs_exact <= allowed);
        CHECK(vs_bound <= allowed + r.allowed);
        if (r.y >= 1e-10) {
          max_vs_bound = std::max(max_vs_bound, vs_bound);
          max_vs_exact = std::max(max_vs_exact, vs_exact);
        }
      }
    }
  }
  WARN("states without binding, above y = 1e-10: max " << max_vs_exact << " against the exact model, " << max_vs_bound
                                                       << " against the bound material");
}

TEST_CASE("states without binding: errors and the exact fallback as for a bound material", "[table][unbound]") {
  const AsperityTable t = AsperityTable::embedded();
  REQUIRE_THROWS_WITH(t.withdrawal(0.1, 2.0, 0.0),
                      Catch::Contains("outside the table's domain") && Catch::Contains("p0/E* in [0.001, 1]"));
  REQUIRE_THROWS_AS(t.approach(std::nan(""), 0.1, 0.0), adhroll::Error);
  REQUIRE_THROWS_AS(t.approach(0.01, -0.1, 0.0), adhroll::Error);
  REQUIRE_THROWS_WITH(t.withdrawal(0.01, 0.1, 10.5), Catch::Contains("c/rho = 10.5") && Catch::Contains("(-inf, 10]"));
  REQUIRE_THROWS_AS(t.withdrawal(0.01, 0.1, std::nan("")), adhroll::Error);
  REQUIRE_THROWS_AS(t.withdrawal(0.01, 0.1, -HUGE_VAL), adhroll::Error);
  // Outside the domain with ModelSource::table_or_exact: the exact model's state itself.
  const ExactAsperity e(Material(2.0, 0.1));
  const AsperityState x = t.withdrawal(2.0, 0.1, 0.1, ModelSource::table_or_exact), y = e.withdrawal(0.1);
  CHECK(x.q_over_Estar_rho2 == y.q_over_Estar_rho2);
  CHECK(x.a_over_rho == y.a_over_rho);
  // Below the thresholds: no interaction.
  const TableAsperity a = t.asperity(0.01, 0.1);
  CHECK(t.approach(0.01, 0.1, -0.0101).kind == ContactKind::none);  // c < c^r = -0.01
  CHECK(t.withdrawal(0.01, 0.1, a.c_l() * 1.001).kind == ContactKind::none);
  CHECK(t.withdrawal(0.01, 0.1, a.c_l() * 1.001).q_over_Estar_rho2 == 0.0);
}

TEST_CASE("bound scalars equal the exact model's (they are solved exactly at bind time)", "[table]") {
  const AsperityTable t = AsperityTable::embedded();
  for (double g : {1e-5, 3e-4, 0.01, 0.2, 1.0})
    for (double p : {1e-3, 0.02, 0.1, 1.0}) {
      const TableAsperity a = t.asperity(g, p);
      const ExactAsperity e(Material(g, p));
      // Same closed forms and solvers on the same lambda: equal to the last ulps (1e-13 allows for the
      // Gauss-Kronrod loss and the toms748 end points).
      CHECK(a.c_r() == e.c_r());
      CHECK(a.c_l() == Approx(e.c_l()).epsilon(1e-13));
      CHECK(a.dw() == Approx(e.dw()).epsilon(1e-13));
      CHECK(a.pull_off() == Approx(e.pull_off()).epsilon(1e-13));
      CHECK(a.lambda() == Approx(e.lambda()).epsilon(1e-15));
    }
}

TEST_CASE("the grid datasets equal the exact model at the grid points", "[table][hdf5]") {
  const h5::File f = h5::File::open_read(ADHROLL_DEFAULT_TABLE_PATH);
  const auto gam = f.read_doubles(detail::schema::grid_gamma).data, p0 = f.read_doubles(detail::schema::grid_p0).data;
  const auto cl = f.read_doubles(detail::schema::grid_c_l).data, dw = f.read_doubles(detail::schema::grid_dw).data;
  const auto po = f.read_doubles(detail::schema::grid_pull_off).data,
             cr = f.read_doubles(detail::schema::grid_c_r).data;
  for (std::size_t i = 0; i < gam.size(); i += 7)
    for (std::size_t j = 0; j < p0.size(); j += 5) {
      const ExactAsperity e(Material(gam[i], p0[j]));
      const std::size_t k = i * p0.size() + j;
      // Written from the same exact model: identical doubles.
      CHECK(cl[k] == e.c_l());
      CHECK(dw[k] == e.dw());
      CHECK(po[k] == e.pull_off());
      CHECK(cr[k] == -gam[i]);
    }
}

TEST_CASE("batch calls give the scalar calls' results exactly", "[table]") {
  const AsperityTable t = AsperityTable::embedded();
  for (const double g : {0.01, 0.5}) {  // lambda 1.13 (the paper's) and 0.14 (a no-contact piece)
    const TableAsperity a = t.asperity(g, 0.1);
    std::vector<double> c;
    for (int i = 0; i <= 400; ++i) c.push_back(a.c_l() - 0.01 + (10.0 - a.c_l() + 0.01) * std::pow(i / 400.0, 3));
    std::vector<double> q(c.size()), r(c.size()), qr(c.size()), rr(c.size());
    a.withdrawal(c.data(), c.size(), q.data(), r.data());
    a.approach(c.data(), c.size(), qr.data(), rr.data());
    for (std::size_t i = 0; i < c.size(); ++i) {
      CHECK(q[i] == a.q_l(c[i]));
      CHECK(r[i] == a.a_l(c[i]));
      CHECK(qr[i] == a.q_r(c[i]));
      CHECK(rr[i] == a.a_r(c[i]));
    }
    // Either output may be null: the other is still written, and identical.
    std::vector<double> q_only(c.size(), -1.0), a_only(c.size(), -1.0);
    a.withdrawal(c.data(), c.size(), q_only.data(), nullptr);
    a.withdrawal(c.data(), c.size(), nullptr, a_only.data());
    a.withdrawal(c.data(), c.size(), nullptr, nullptr);  // nothing to write: still validates, writes nothing
    CHECK(mismatches(q_only, q) == 0);
    CHECK(mismatches(a_only, r) == 0);
  }
  const TableAsperity a = t.asperity(0.01, 0.1);
  // n = 0 writes nothing and accepts null pointers.
  std::vector<double> q(2, -7.0);
  double c0 = 0.0;
  a.withdrawal(&c0, 0, q.data(), q.data() + 1);
  a.approach(nullptr, 0, nullptr, nullptr);
  CHECK(q[0] == -7.0);
  CHECK(q[1] == -7.0);
  // A bad c anywhere: an error before anything is written; and c null with n > 0.
  std::vector<double> bad = {0.0, 0.1, std::nan("")};
  REQUIRE_THROWS_AS(a.withdrawal(bad.data(), bad.size(), q.data(), nullptr), adhroll::Error);
  CHECK(q[0] == -7.0);
  REQUIRE_THROWS_WITH(a.approach(nullptr, 3, q.data(), nullptr), Catch::Contains("c is null"));
}

TEST_CASE("withdrawal_slope: withdrawal's q bit for bit, and the slope of the interpolant", "[table]") {
  const AsperityTable t = AsperityTable::embedded();
  for (const double g : {1e-4, 0.01, 0.5}) {  // lambda 1.13 (the paper's), and 0.14 with a no-contact piece
    const TableAsperity a = t.asperity(g, 0.1);
    std::vector<double> c;
    for (int i = 0; i <= 400; ++i) c.push_back(a.c_l() - 0.01 + (10.0 - a.c_l() + 0.01) * std::pow(i / 400.0, 3));
    std::vector<double> q(c.size()), d(c.size()), q_ref(c.size());
    a.withdrawal_slope(c.data(), c.size(), q.data(), d.data());
    a.withdrawal(c.data(), c.size(), q_ref.data(), nullptr);
    CHECK(mismatches(q, q_ref) == 0);
    int compared = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (c[i] < a.c_l()) {
        CHECK(d[i] == 0.0);
        continue;
      }
      // Central differences of the scalar calls, h = 1e-5 of the distance to the nearest kink or square-root
      // end (c_l, contact onset) or to the table's end: truncation ~(h/dist)^2 ~ 1e-10 of the scale q/dist,
      // rounding ~eps q/h ~ 2e-11 of it; a wrong cell scale or chain-rule factor is off by O(1).
      const double dist = std::min({std::fabs(c[i] - a.c_l()), std::fabs(c[i] - a.c_contact()), 10.0 - c[i]});
      if (!(dist > 1e-3)) continue;
      const double h = 1e-5 * dist;
      const double fd = (a.q_l(c[i] + h) - a.q_l(c[i] - h)) / (2.0 * h);
      CHECK(std::fabs(fd - d[i]) <= 1e-7 * std::max(std::fabs(d[i]), std::fabs(q[i]) / dist));
      ++compared;
    }
    CHECK(compared > 300);
  }
  // No interpolant (the exact fallback): NaN where the model interacts, 0 below c_l; bad c throws first.
  const TableAsperity x = t.asperity(2.0, 0.1, ModelSource::table_or_exact);
  const double cx[2] = {x.c_l() - 0.1, 0.1};
  double qx[2], dx[2];
  x.withdrawal_slope(cx, 2, qx, dx);
  CHECK(dx[0] == 0.0);
  CHECK(std::isnan(dx[1]));
  CHECK(qx[1] == x.q_l(0.1));
  const double bad[2] = {0.1, 10.5};
  double qb[2] = {-7.0, -7.0}, db[2] = {-7.0, -7.0};
  REQUIRE_THROWS_AS(t.asperity(0.01, 0.1).withdrawal_slope(bad, 2, qb, db), adhroll::Error);
  CHECK(qb[0] == -7.0);
  CHECK(db[0] == -7.0);
}

TEST_CASE("outside the domain: an error naming the domain, or the exact model on request", "[table]") {
  const AsperityTable t = AsperityTable::embedded();
  REQUIRE_THROWS_AS(t.asperity(2.0, 0.1), adhroll::Error);
  REQUIRE_THROWS_WITH(t.asperity(0.1, 2.0),
                      Catch::Contains("outside the table's domain") && Catch::Contains("p0/E* in [0.001, 1]"));
  try {
    (void)t.asperity(1e-7, 0.1);
    FAIL("expected an error");
  } catch (const adhroll::Error& e) {
    CHECK(e.kind() == ErrorKind::out_of_domain);
  }
  const TableAsperity a = t.asperity(2.0, 0.1, ModelSource::table_or_exact);
  CHECK(a.uses_exact_fallback());
  const ExactAsperity e(Material(2.0, 0.1));
  CHECK(a.q_l(0.1) == e.withdrawal(0.1).q_over_Estar_rho2);  // the same exact solve
  REQUIRE_THROWS_AS(t.asperity(std::nan(""), 0.1, ModelSource::table_or_exact), adhroll::Error);
  REQUIRE_THROWS_AS(t.asperity(0.1, 0.1).q_l(10.5), adhroll::Error);
  REQUIRE_THROWS_AS(t.asperity(0.1, 0.1).q_r(std::nan("")), adhroll::Error);
}

TEST_CASE("the committed spec's hash is the committed table's spec hash", "[table][hdf5]") {
  std::ifstream in(ADHROLL_DEFAULT_SPEC_PATH);
  std::stringstream s;
  s << in.rdbuf();
  const gen::Spec spec = gen::parse_spec(s.str(), ADHROLL_DEFAULT_SPEC_PATH);
  const AsperityTable t = AsperityTable::open(ADHROLL_DEFAULT_TABLE_PATH);
  CHECK(t.info().spec == spec.canonical());
  CHECK(t.info().spec_hash == gen::spec_hash(spec.canonical()));
  CHECK(t.info().spec == gen::Spec{}.canonical());  // the built-in default is the committed spec
  CHECK(AsperityTable::embedded().info().spec_hash == t.info().spec_hash);
}

TEST_CASE("regenerating the committed spec on one thread gives the committed data bit for bit",
          "[table][generator][slow]") {
  std::ifstream in(ADHROLL_DEFAULT_SPEC_PATH);
  std::stringstream s;
  s << in.rdbuf();
  const gen::Spec spec = gen::parse_spec(s.str(), ADHROLL_DEFAULT_SPEC_PATH);
  const detail::CurveFamily fam = gen::build_family(spec, 1, nullptr);  // committed file: 2 threads
  const gen::GridScalars grid = gen::build_grid(spec, 1, nullptr);
  const h5::File f = h5::File::open_read(ADHROLL_DEFAULT_TABLE_PATH);
  CHECK(mismatches(f.read_doubles(detail::schema::family_coefficients).data, fam.coeffs) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::family_fold).data, fam.fold.coeffs) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::family_lambda).data, fam.lambda) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_c_l).data, grid.c_l) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_dw).data, grid.dw) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_pull_off).data, grid.pull_off) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_lambda).data, grid.lambda) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_c_contact).data, grid.c_contact) == 0);
  CHECK(f.read_double_attr(detail::schema::family_group, detail::schema::attr_xi_step) == fam.xi_step);
  CHECK(f.read_int_attr(detail::schema::family_group, detail::schema::attr_octave_hi) == fam.octave_hi);
}

TEST_CASE("a table that stops short of 10 rho solves above its c_max exactly, and says so", "[table][generator]") {
  const gen::Spec spec = gen::parse_spec(
      "gamma_bar_min = 0.001\ngamma_bar_max = 0.1\np0_bar_min = 0.01\np0_bar_max = 0.3\n"
      "c_max_over_rho = 0.001\nlambda_step = 1\noctave_degree = 6\nverify_tolerance = 1\n",
      "test");
  const detail::CurveFamily fam = gen::build_family(spec, 2, nullptr);
  const gen::GridScalars grid = gen::build_grid(spec, 2, nullptr);
  TempTable tmp;
  {
    h5::File f = h5::File::create(tmp.path);
    detail::write_table(
        f, fam, {grid.gamma_bar, grid.p0_bar, grid.lambda, grid.c_r, grid.c_l, grid.dw, grid.pull_off, grid.c_contact},
        spec.canonical(), "2026-01-01T00:00:00Z", spec.c_max_over_rho);
  }
  const AsperityTable t = AsperityTable::open(tmp.path);
  const TableAsperity a = t.asperity(0.01, 0.1);
  const ExactAsperity e(Material(0.01, 0.1));
  CHECK_FALSE(a.uses_exact_fallback());
  CHECK(a.memory_bytes() > 0);
  CHECK_FALSE(a.solved_exactly(0.0005));  // inside the table's c range
  CHECK(a.solved_exactly(5.0));           // far above it: the exact model's own state
  CHECK(a.withdrawal(5.0).q_over_Estar_rho2 == e.withdrawal(5.0).q_over_Estar_rho2);
  CHECK(t.withdrawal(0.01, 0.1, 5.0).q_over_Estar_rho2 == e.withdrawal(5.0).q_over_Estar_rho2);
  // The default table reaches 10 rho for every material: nothing is solved exactly.
  const TableAsperity d = AsperityTable::embedded().asperity(1e-5, 1e-3);  // the corner with the smallest D
  for (const double c : {d.c_l(), 0.0, 1.0, 9.99, 10.0}) CHECK_FALSE(d.solved_exactly(c));
  CHECK(AsperityTable::embedded().asperity(2.0, 0.1, ModelSource::table_or_exact).solved_exactly(0.1));
  CHECK(AsperityTable::embedded().asperity(2.0, 0.1, ModelSource::table_or_exact).memory_bytes() == 0);
}

TEST_CASE("the generator's spot checks refuse a family coarser than its tolerance, and pass it at a looser one",
          "[table][generator]") {
  // A small coarse family (few nodes, low degree): its errors are around 1e-4, far above 1e-9.
  const gen::Spec spec = gen::parse_spec(
      "gamma_bar_min = 0.001\ngamma_bar_max = 0.1\np0_bar_min = 0.01\np0_bar_max = 0.3\nc_max_over_rho = 0.001\n"
      "lambda_step = 1\noctave_degree = 6\n",
      "test");
  const detail::CurveFamily fam = gen::build_family(spec, 2, nullptr);
  REQUIRE_THROWS_WITH(gen::verify_family(fam, 2, 1e-9, nullptr), Catch::Contains("above the tolerance 1"));
  const gen::VerifyReport r = gen::verify_family(fam, 2, 1.0, nullptr);
  CHECK(r.checks > 1000);
  CHECK(std::max(r.max_err_P, r.max_err_A) > 1e-9);  // it is coarse
  CHECK(std::max(r.max_err_P, r.max_err_A) < 1.0);
  CHECK(r.max_start_ulps <= 32);  // the fold panels do not depend on the coarse grid
}

TEST_CASE("Eigen batch overloads agree with the scalar calls and check sizes", "[table]") {
  const TableAsperity a = AsperityTable::embedded().asperity(0.003, 0.05);
  Eigen::ArrayXd c = Eigen::ArrayXd::LinSpaced(64, a.c_l(), 0.5), q(64), r(64);
  withdrawal(a, c, q, r);
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    CHECK(q[i] == a.q_l(c[i]));  // the same code path: identical
    CHECK(r[i] == a.a_l(c[i]));
  }
  approach(a, c, q, r);
  for (Eigen::Index i = 0; i < c.size(); ++i) CHECK(q[i] == a.q_r(c[i]));
  Eigen::ArrayXd small(3);
  REQUIRE_THROWS_AS(withdrawal(a, c, small, r), adhroll::Error);
}
