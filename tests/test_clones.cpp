// Every clone of the hot paths (detail/family.hpp) against the others, in one process: binding, the scalar and
// batch queries, the slopes and the states without binding, computed under each clone this CPU runs. The
// x86-64-v3 and v4 clones give the same bits; the baseline and portable clones are within a stated budget of them.
// tests/CMakeLists.txt also runs the table and cylinder tests whole under each clone (ADHROLL_HOT_CLONE).
// Tags [clones].
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "adhroll/detail/family.hpp"
#include "adhroll/table.hpp"

using namespace adhroll;
using detail::HotClone;

namespace {

constexpr HotClone kAll[] = {HotClone::x86_64_v4, HotClone::x86_64_v3, HotClone::baseline, HotClone::portable};

// gammabar at lambda and p0bar (docs/model.md §2).
double gamma_for(double lambda, double p0) {
  return 9.0 * p0 * p0 / (2.0 * boost::math::double_constants::pi * lambda * lambda * lambda);
}

// Everything the hot paths compute for a set of materials, flattened, with each value's scale (F for q, L for a,
// F/L for a slope: the normalisation of every accuracy figure of the table) beside it.
struct Results {
  std::vector<double> value, scale;
  void add(double v, double s) {
    value.push_back(v);
    scale.push_back(s);
  }
};

Results compute_everything() {
  const AsperityTable table = AsperityTable::embedded();
  Results r;
  // Both sides of both switches, the paper's material, the DMT and JKR ends of the default domain.
  for (const double lambda : {0.0125, 0.3, 0.65, 0.66, 0.9, 0.95, 1.127, 5.0, 50.0})
    for (const double p0 : {2e-3, 0.1, 0.9}) {
      const double g = gamma_for(lambda, p0);
      if (!(g >= 1e-5 && g <= 1.0)) continue;  // the default table's domain
      const TableAsperity a = table.asperity(g, p0);
      const MaugisScales& s = a.material().scales();
      const double F = s.F_over_Estar_rho2, L = s.L_over_rho;
      std::vector<double> c;
      for (int i = 0; i <= 120; ++i) c.push_back(a.c_l() + (10.0 - a.c_l()) * std::pow(i / 120.0, 4));
      std::vector<double> q(c.size()), aa(c.size()), dq(c.size());
      for (const Branch b : {Branch::approach, Branch::withdrawal}) {
        for (const double x : c) {
          const AsperityState t = b == Branch::approach ? a.approach(x) : a.withdrawal(x);
          r.add(t.q_over_Estar_rho2, F);
          r.add(t.a_over_rho, L);
          const AsperityState u = table.state(b, g, p0, x);
          r.add(u.q_over_Estar_rho2, F);
          r.add(u.a_over_rho, L);
        }
        if (b == Branch::approach)
          a.approach(c.data(), c.size(), q.data(), aa.data());
        else
          a.withdrawal(c.data(), c.size(), q.data(), aa.data());
        for (std::size_t i = 0; i < c.size(); ++i) r.add(q[i], F), r.add(aa[i], L);
      }
      a.withdrawal_slope(c.data(), c.size(), q.data(), dq.data());
      for (std::size_t i = 0; i < c.size(); ++i)
        if (std::isfinite(dq[i])) r.add(dq[i], std::max(std::fabs(dq[i]), F / L));  // infinite at a no-contact fold
    }
  return r;
}

// The largest difference between two result sets, in ulps of each value's scale.
double max_ulps(const Results& x, const Results& y) {
  REQUIRE(x.value.size() == y.value.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < x.value.size(); ++i) {
    const double s = std::max(x.scale[i], std::fabs(x.value[i]));
    worst = std::max(worst, std::fabs(x.value[i] - y.value[i]) / (s * std::numeric_limits<double>::epsilon()));
  }
  return worst;
}

std::size_t mismatches(const Results& x, const Results& y) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < x.value.size(); ++i) n += !(x.value[i] == y.value[i]);
  return n;
}

// Sets the clone for one scope, then restores the one that ran before.
struct UseClone {
  HotClone before = detail::hot_clone();
  explicit UseClone(HotClone k) { detail::set_hot_clone(k); }
  ~UseClone() { detail::set_hot_clone(before); }
};

}  // namespace

TEST_CASE("the hot-path clone ADHROLL_HOT_CLONE names is the one that runs, where the CPU runs it", "[clones]") {
  const char* v = std::getenv("ADHROLL_HOT_CLONE");
  if (!v) {
    // The CPU's choice: the widest clone it runs.
    for (const HotClone k : kAll)
      if (detail::hot_clone_runs_here(k)) {
        CHECK(detail::hot_clone() == k);
        break;
      }
    return;
  }
  const auto named = std::find_if(std::begin(kAll), std::end(kAll),
                                  [&](HotClone k) { return std::strcmp(v, detail::to_string(k)) == 0; });
  REQUIRE(named != std::end(kAll));  // a typo in the ctest setup must not pass as the CPU's choice
  if (detail::hot_clone_runs_here(*named))
    CHECK(detail::hot_clone() == *named);
  else
    WARN("ADHROLL_HOT_CLONE=" << v << ": this CPU cannot run it, so the CPU's choice ran instead");
}

TEST_CASE("a clone this CPU cannot run is refused by name", "[clones]") {
  for (const HotClone k : kAll)
    if (!detail::hot_clone_runs_here(k))
      CHECK_THROWS_WITH(detail::set_hot_clone(k), Catch::Contains(detail::to_string(k)));
  CHECK(detail::hot_clone_runs_here(HotClone::portable));
}

TEST_CASE("every hot-path clone gives the same results: v3 and v4 bit for bit, baseline and portable within 64 ulps",
          "[clones]") {
  std::map<HotClone, Results> r;
  for (const HotClone k : kAll)
    if (detail::hot_clone_runs_here(k)) {
      const UseClone use(k);
      r[k] = compute_everything();
    }
  REQUIRE(r.count(HotClone::portable) == 1);
  const Results& portable = r.at(HotClone::portable);
  // Budget: the cells' degree-5 Horner steps with and without fused multiply-adds differ by a few ulps of the
  // scale; queries without binding sum 8 nodes' Estrin polynomials (vector clones) or Horner polynomials one node
  // after the other (portable), with Lagrange weights of up to ~4 in magnitude: 8 x 4 x a few ulps. 64 ulps of the
  // scale (1.4e-14) bounds both, far below the table's accuracy (1e-9).
  for (const auto& [k, res] : r) {
    INFO("clone " << detail::to_string(k) << " against portable: " << res.value.size() << " values");
    const double u = max_ulps(res, portable);
    CHECK(u <= 64.0);
    WARN("clone " << detail::to_string(k) << ": max " << u << " ulps of the scale from portable, "
                  << mismatches(res, portable) << " of " << res.value.size() << " values differ");
  }
  if (r.count(HotClone::x86_64_v4) && r.count(HotClone::x86_64_v3))
    CHECK(mismatches(r.at(HotClone::x86_64_v4), r.at(HotClone::x86_64_v3)) == 0);
  else
    WARN("this CPU does not run both x86-64-v3 and v4: their bits are not compared here");
}
