// The table runtime against the exact model; the committed default table's provenance. Tags [table].
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <vector>

#include "adhroll/asperity_eigen.hpp"
#include "adhroll/detail/schema.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "build.hpp"
#include "h5.hpp"
#include "spec.hpp"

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
    q.push_back(std::fabs(t.q_over_Estar_rho2 - e.q_over_Estar_rho2) / std::max(std::fabs(e.q_over_Estar_rho2), s.F_over_Estar_rho2));
    a.push_back(std::fabs(t.a_over_rho - e.a_over_rho) / std::max(e.a_over_rho, s.L_over_rho));
  }
  static double quantile(std::vector<double> v, double f) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[static_cast<std::size_t>(f * static_cast<double>(v.size() - 1))];
  }
};

// Number of elements that differ (bit for bit, as doubles compare), or -1 for a size mismatch; a
// failing CHECK then prints one number, not a million.
long mismatches(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return -1;
  long n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += !(a[i] == b[i]);
  return n;
}

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
}

// gamma_bar giving lambda at fixed p0_bar (lambda^3 = 8 p0^2 9/(16 pi g)).
double gamma_for(double lambda, double p0) { return 9.0 * p0 * p0 / (2.0 * 3.141592653589793 * lambda * lambda * lambda); }

}  // namespace

TEST_CASE("embedded default table matches the exact model over the whole domain (seeded sweep)", "[table][hard]") {
  const TableSet t = TableSet::embedded();
  const TableDomain& d = t.domain();
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Errors err;
  const double l1 = lambda_fold_switch(), l2 = lambda_landing_switch();
  const int materials = 1200, per_material = 90;  // 108000 points
  for (int m = 0; m < materials; ++m) {
    double g, p;
    const int kind = m % 6;
    if (kind < 3) {  // uniform over the rectangle (log)
      g = log_uniform(rng, d.gamma_bar_min, d.gamma_bar_max);
      p = log_uniform(rng, d.p0_bar_min, d.p0_bar_max);
    } else if (kind == 3) {  // corners
      g = (m / 6) % 2 ? d.gamma_bar_min : d.gamma_bar_max;
      p = (m / 12) % 2 ? d.p0_bar_min : d.p0_bar_max;
    } else {  // lambda next to the regime switches (and inside the fold band)
      const double ls = kind == 4 ? l1 : l2;
      const double lam = ls * std::exp(std::uniform_real_distribution<double>(-0.2, 0.2)(rng) * (u01(rng) < 0.5 ? 1.0 : 1e-3));
      p = log_uniform(rng, 0.01, 1.0);
      g = gamma_for(lam, p);
      if (g < d.gamma_bar_min || g > d.gamma_bar_max) { g = log_uniform(rng, d.gamma_bar_min, d.gamma_bar_max); }
    }
    const Asperity a = t.asperity(g, p);
    const ExactAsperity e(Material(g, p));
    const double D = e.material().scales().D_over_rho;
    for (int k = 0; k < per_material; ++k) {
      double c;
      const int ck = k % 6;
      if (ck == 0) c = e.c_l() + D * std::pow(10.0, std::uniform_real_distribution<double>(-12, -1)(rng));  // at the fold
      else if (ck == 1) c = e.c_r() + D * std::pow(10.0, std::uniform_real_distribution<double>(-12, -1)(rng)) * (u01(rng) < 0.5 ? 1 : -1);
      else if (ck == 2) c = e.c_contact() + D * std::pow(10.0, std::uniform_real_distribution<double>(-12, -1)(rng)) * (u01(rng) < 0.5 ? 1 : -1);
      else if (ck == 3) c = e.c_l() + (1.0 - e.c_l()) * std::pow(u01(rng), 4.0);  // dense near the fold
      else c = e.c_l() + (1.0 - e.c_l()) * u01(rng);
      c = std::min(std::max(c, e.c_l()), 1.0);
      err.add(e.material(), a.withdrawal(c), e.withdrawal(c));
      err.add(e.material(), a.approach(c), e.approach(c));
    }
  }
  const double max_q = *std::max_element(err.q.begin(), err.q.end()), max_a = *std::max_element(err.a.begin(), err.a.end());
  WARN("table vs exact over " << err.q.size() << " states: q max " << max_q << " p99 " << Errors::quantile(err.q, 0.99)
                              << "; a max " << max_a << " p99 " << Errors::quantile(err.a, 0.99));
  // The runtime issue's accuracy bound: 1e-7 normalized on q and a.
  CHECK(max_q <= 1e-7);
  CHECK(max_a <= 1e-7);
}

TEST_CASE("bound scalars equal the exact model's (they are solved exactly at bind time)", "[table]") {
  const TableSet t = TableSet::embedded();
  for (double g : {1e-5, 3e-4, 0.01, 0.2, 1.0})
    for (double p : {1e-3, 0.02, 0.1, 1.0}) {
      const Asperity a = t.asperity(g, p);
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
  const auto po = f.read_doubles(detail::schema::grid_pull_off).data, cr = f.read_doubles(detail::schema::grid_c_r).data;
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
  const Asperity a = TableSet::embedded().asperity(0.01, 0.1);
  std::vector<double> c;
  for (int i = 0; i <= 400; ++i) c.push_back(-0.02 + 1.02 * std::pow(i / 400.0, 3));
  std::vector<double> q(c.size()), r(c.size()), qr(c.size()), rr(c.size());
  a.withdrawal(c.data(), c.size(), q.data(), r.data());
  a.approach(c.data(), c.size(), qr.data(), rr.data());
  for (std::size_t i = 0; i < c.size(); ++i) {
    CHECK(q[i] == a.q_l(c[i]));
    CHECK(r[i] == a.a_l(c[i]));
    CHECK(qr[i] == a.q_r(c[i]));
    CHECK(rr[i] == a.a_r(c[i]));
  }
  std::vector<double> bad = {0.0, std::nan("")};
  REQUIRE_THROWS_AS(a.withdrawal(bad.data(), bad.size(), q.data(), nullptr), adhroll::Error);
}

TEST_CASE("outside the domain: an error naming the domain, or the exact model on request", "[table]") {
  const TableSet t = TableSet::embedded();
  REQUIRE_THROWS_AS(t.asperity(2.0, 0.1), adhroll::Error);
  REQUIRE_THROWS_WITH(t.asperity(0.1, 2.0), Catch::Contains("outside the table's domain") && Catch::Contains("p0/E* in [0.001, 1]"));
  try {
    (void)t.asperity(1e-7, 0.1);
    FAIL("expected an error");
  } catch (const adhroll::Error& e) {
    CHECK(e.kind() == ErrorKind::out_of_domain);
  }
  const Asperity a = t.asperity(2.0, 0.1, Fallback::exact);
  CHECK(a.uses_exact_fallback());
  const ExactAsperity e(Material(2.0, 0.1));
  CHECK(a.q_l(0.1) == e.withdrawal(0.1).q_over_Estar_rho2);  // the same exact solve
  REQUIRE_THROWS_AS(t.asperity(std::nan(""), 0.1, Fallback::exact), adhroll::Error);
  REQUIRE_THROWS_AS(t.asperity(0.1, 0.1).q_l(10.5), adhroll::Error);
  REQUIRE_THROWS_AS(t.asperity(0.1, 0.1).q_r(std::nan("")), adhroll::Error);
}

TEST_CASE("the committed spec's hash is the committed table's spec hash", "[table][hdf5]") {
  std::ifstream in(ADHROLL_DEFAULT_SPEC_PATH);
  std::stringstream s;
  s << in.rdbuf();
  const gen::Spec spec = gen::parse_spec(s.str(), ADHROLL_DEFAULT_SPEC_PATH);
  const TableSet t = TableSet::open(ADHROLL_DEFAULT_TABLE_PATH);
  CHECK(t.info().spec == spec.canonical());
  CHECK(t.info().spec_hash == gen::spec_hash(spec.canonical()));
  CHECK(t.info().spec == gen::Spec{}.canonical());  // the built-in default is the committed spec
  CHECK(TableSet::embedded().info().spec_hash == t.info().spec_hash);
}

TEST_CASE("regenerating the committed spec on one thread gives the committed data bit for bit", "[table][generator][slow]") {
  std::ifstream in(ADHROLL_DEFAULT_SPEC_PATH);
  std::stringstream s;
  s << in.rdbuf();
  const gen::Spec spec = gen::parse_spec(s.str(), ADHROLL_DEFAULT_SPEC_PATH);
  const detail::CurveFamily fam = gen::build_family(spec, 1, nullptr);  // committed file: 2 threads
  const gen::GridScalars grid = gen::build_grid(spec, 1, nullptr);
  const h5::File f = h5::File::open_read(ADHROLL_DEFAULT_TABLE_PATH);
  CHECK(mismatches(f.read_doubles(detail::schema::family_curves).data, fam.nodes) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::family_lambda).data, fam.lambda) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_c_l).data, grid.c_l) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_dw).data, grid.dw) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_pull_off).data, grid.pull_off) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_lambda).data, grid.lambda) == 0);
  CHECK(mismatches(f.read_doubles(detail::schema::grid_c_contact).data, grid.c_contact) == 0);
  CHECK(f.read_double_attr(detail::schema::family_curves, detail::schema::attr_x_step) == fam.x_step);
}

TEST_CASE("Eigen batch overloads agree with the scalar calls and check sizes", "[table]") {
  const Asperity a = TableSet::embedded().asperity(0.003, 0.05);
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
