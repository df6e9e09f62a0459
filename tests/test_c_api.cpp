// The C API (adhroll/adhroll.h) from C++: results equal the C++ calls they wrap bit for bit, every failure
// returns its code with a message naming the value and writes nothing, the message is per thread, and shared
// handles give the same bits from many threads. Tags [c_api]; ctest label "threads" (the tsan preset runs it).
// tests/consumer/c/ exercises the same interface from a C99 program against the installed package.
#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "adhroll/adhroll.h"
#include "adhroll/cylinder.hpp"
#include "adhroll/table.hpp"

using namespace adhroll;
using Catch::Matchers::Contains;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Handles {
  adhroll_table* table = nullptr;
  adhroll_asperity* asperity = nullptr;
  adhroll_asperity* exact = nullptr;
  adhroll_cylinder* cylinder = nullptr;
  Handles() {
    REQUIRE(adhroll_table_open(nullptr, &table) == ADHROLL_OK);
    REQUIRE(adhroll_asperity_bind(table, 0.01, 0.1, 0, &asperity) == ADHROLL_OK);
    REQUIRE(adhroll_asperity_bind(nullptr, 0.01, 0.1, 0, &exact) == ADHROLL_OK);
    REQUIRE(adhroll_cylinder_new(asperity, 0.01, 5000, &cylinder) == ADHROLL_OK);
  }
  ~Handles() {
    adhroll_cylinder_free(cylinder);
    adhroll_asperity_free(exact);
    adhroll_asperity_free(asperity);
    adhroll_table_free(table);
  }
};

std::string last() { return adhroll_last_error(); }

std::vector<double> c_values() {
  std::vector<double> c;
  for (int i = 0; i < 200; ++i) c.push_back(-0.03 + 0.5 * i / 199.0);
  return c;
}

}  // namespace

TEST_CASE("C API: results equal the C++ calls bit for bit", "[c_api]") {
  Handles h;
  const Asperity a = TableSet::embedded().asperity(0.01, 0.1);
  const ExactAsperity e(Material(0.01, 0.1));
  const std::vector<double> c = c_values();
  std::vector<double> q(c.size()), r(c.size()), qc(c.size()), rc(c.size());
  REQUIRE(adhroll_asperity_eval(h.asperity, ADHROLL_WITHDRAWAL, c.size(), c.data(), q.data(), r.data()) == ADHROLL_OK);
  a.withdrawal(c.data(), c.size(), qc.data(), rc.data());
  CHECK(q == qc);
  CHECK(r == rc);
  REQUIRE(adhroll_asperity_eval(h.exact, ADHROLL_APPROACH, c.size(), c.data(), q.data(), nullptr) == ADHROLL_OK);
  for (std::size_t i = 0; i < c.size(); ++i) CHECK(q[i] == e.approach(c[i]).q_over_Estar_rho2);
  // In place: q may be the input array.
  std::vector<double> inout = c;
  REQUIRE(adhroll_asperity_eval(h.asperity, ADHROLL_WITHDRAWAL, inout.size(), inout.data(), inout.data(), nullptr) ==
          ADHROLL_OK);
  CHECK(inout == qc);

  double lam, cr, cl, dw, po;
  REQUIRE(adhroll_asperity_scalars(h.asperity, &lam, &cr, &cl, &dw, &po) == ADHROLL_OK);
  CHECK(lam == a.lambda());
  CHECK(cr == a.c_r());
  CHECK(cl == a.c_l());
  CHECK(dw == a.dw());
  CHECK(po == a.pull_off());

  const BasicCylinder<Asperity> cyl(a, Geometry{0.01, 5000});
  double P, Sr, Sn, M;
  long long nr, nl;
  REQUIRE(adhroll_cylinder_state(h.cylinder, 9e-4, &P, &nr, &nl, &Sr, &Sn) == ADHROLL_OK);
  const CylinderState s = cyl.state(9e-4);
  CHECK(P == s.load_over_EstarR2);
  CHECK(nr == s.N_r);
  CHECK(nl == s.N_l);
  CHECK(Sr == s.real_area_over_R2);
  CHECK(Sn == s.nominal_area_over_R2);
  REQUIRE(adhroll_cylinder_moment(h.cylinder, 9e-4, 0.01, &M) == ADHROLL_OK);
  CHECK(M == cyl.moment_over_EstarR3(9e-4, GaussianHeights{0.01}));

  // N = 1e4 has loads with several roots: capacity 1 writes the first and reports them all.
  adhroll_cylinder* c4 = nullptr;
  REQUIRE(adhroll_cylinder_new(h.asperity, 0.01, 10000, &c4) == ADHROLL_OK);
  const BasicCylinder<Asperity> ref4(a, Geometry{0.01, 10000});
  bool tested = false;
  for (double target = 2e-6; target < 1e-3 && !tested; target *= 1.3) {
    const LoadSolutions sol = ref4.solve_load(target);
    if (sol.c_over_R.size() < 2) continue;
    double roots[2] = {7.0, 7.0};
    std::size_t n = 0;
    REQUIRE(adhroll_cylinder_solve_load(c4, target, 1, roots, &n) == ADHROLL_OK);
    CHECK(n == sol.c_over_R.size());
    CHECK(roots[0] == sol.c_over_R[0]);
    CHECK(roots[1] == 7.0);
    tested = true;
  }
  CHECK(tested);
  adhroll_cylinder_free(c4);
}

TEST_CASE("C API: every failure returns its code, names the value and writes nothing", "[c_api]") {
  Handles h;
  double out[2] = {7.0, 7.0}, c[2] = {0.0, 0.1};
  const auto unchanged = [&] { return out[0] == 7.0 && out[1] == 7.0; };

  CHECK(adhroll_asperity_eval(h.asperity, -1, 2, c, out, out) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("adhroll_asperity_eval") && Contains("branch = -1"));
  c[1] = kNaN;
  CHECK(adhroll_asperity_eval(h.exact, ADHROLL_APPROACH, 2, c, out, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("c/rho = nan"));
  CHECK(unchanged());
  CHECK(adhroll_asperity_scalars(h.asperity, out, nullptr, nullptr, nullptr, nullptr) == ADHROLL_OK);
  CHECK(last().empty());
  out[0] = 7.0;

  adhroll_contact k{{1.0, 2.0}};
  CHECK(adhroll_contact_step(h.asperity, &k, 10.5, out, out + 1) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("10.5"));
  CHECK(unchanged());
  CHECK((k.state[0] == 1.0 && k.state[1] == 2.0));
  k.state[1] = -1.0;
  CHECK(adhroll_contact_step(h.asperity, &k, 0.0, out, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("detachments = -1"));
  CHECK(adhroll_contact_step(nullptr, &k, 0.0, out, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("asperity is NULL"));
  CHECK(unchanged());

  adhroll_asperity* a = nullptr;
  CHECK(adhroll_asperity_bind(h.table, 0.01, 2.0, 0, &a) == ADHROLL_OUT_OF_DOMAIN);
  CHECK_THAT(last(), Contains("p0/E* = 2") && Contains("exact_fallback = 1"));
  CHECK(adhroll_asperity_bind(nullptr, 0.0, 0.1, 0, &a) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("gamma/(p0 rho) = 0"));
  CHECK(adhroll_asperity_bind(nullptr, 0.01, 0.1, -1, &a) == ADHROLL_BAD_ARGUMENT);
  CHECK(a == nullptr);
  adhroll_table* t = nullptr;
  CHECK(adhroll_table_open("/no/such/table.h5", &t) == ADHROLL_BAD_TABLE);
  CHECK_THAT(last(), Contains("/no/such/table.h5"));
  CHECK(t == nullptr);
  adhroll_cylinder* cy = nullptr;
  CHECK(adhroll_cylinder_new(h.asperity, 0.01, 20'000'000, &cy) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("N = 20000000"));
  CHECK(adhroll_cylinder_new(h.asperity, 0.01, 10, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK(cy == nullptr);

  long long n_r = 7;
  CHECK(adhroll_cylinder_state(h.cylinder, kNaN, out, &n_r, nullptr, nullptr, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK(n_r == 7);
  CHECK(adhroll_cylinder_moment(h.cylinder, 1e-3, 0.0, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("M is NULL"));
  std::size_t n = 7;
  CHECK(adhroll_cylinder_solve_load(h.cylinder, 1e-4, 2, out, nullptr) == ADHROLL_BAD_ARGUMENT);
  CHECK(adhroll_cylinder_solve_load(nullptr, 1e-4, 2, out, &n) == ADHROLL_BAD_ARGUMENT);
  CHECK(n == 7);
  CHECK(unchanged());
  double lim = 7.0;
  CHECK(adhroll_cylinder_limits(nullptr, &lim, nullptr, nullptr) == ADHROLL_BAD_ARGUMENT);
  int ex = 7;
  CHECK(adhroll_asperity_is_exact(nullptr, &ex) == ADHROLL_BAD_ARGUMENT);
  CHECK((lim == 7.0 && ex == 7));
}

TEST_CASE("C API: messages are per thread and shared handles give the same bits on every thread",
          "[c_api][threads]") {
  Handles h;
  const std::vector<double> c = c_values();
  std::vector<double> ref(c.size());
  REQUIRE(adhroll_asperity_eval(h.asperity, ADHROLL_WITHDRAWAL, c.size(), c.data(), ref.data(), nullptr) == ADHROLL_OK);
  double P_ref;
  REQUIRE(adhroll_cylinder_state(h.cylinder, 9e-4, &P_ref, nullptr, nullptr, nullptr, nullptr) == ADHROLL_OK);
  constexpr int kThreads = 6;
  std::atomic<int> mismatches{0}, bad_messages{0};
  std::vector<std::thread> ts;
  for (int t = 0; t < kThreads; ++t)
    ts.emplace_back([&, t] {
      std::vector<double> q(c.size());
      for (int rep = 0; rep < 20; ++rep) {
        if (t % 2) {  // odd threads fail every call and must see their own message
          if (adhroll_asperity_eval(h.asperity, 5, 1, c.data(), q.data(), nullptr) != ADHROLL_BAD_ARGUMENT ||
              std::strstr(adhroll_last_error(), "branch = 5") == nullptr)
            ++bad_messages;
          continue;
        }
        adhroll_contact k{{0.0, 0.0}};
        double qs;
        if (adhroll_asperity_eval(h.asperity, ADHROLL_WITHDRAWAL, c.size(), c.data(), q.data(), nullptr) != ADHROLL_OK ||
            q != ref)
          ++mismatches;
        double P;
        if (adhroll_cylinder_state(h.cylinder, 9e-4, &P, nullptr, nullptr, nullptr, nullptr) != ADHROLL_OK || P != P_ref)
          ++mismatches;
        if (adhroll_contact_step(h.asperity, &k, 0.0, &qs, nullptr) != ADHROLL_OK) ++mismatches;
        if (std::strcmp(adhroll_last_error(), "") != 0) ++bad_messages;  // never another thread's failure
      }
    });
  for (auto& th : ts) th.join();
  CHECK(mismatches == 0);
  CHECK(bad_messages == 0);
}
