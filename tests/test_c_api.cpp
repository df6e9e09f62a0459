// The C API (adhroll/adhroll.h) from C++: results equal the C++ calls they wrap bit for bit, every failure
// returns its code with a message naming the value and writes nothing, the message is per thread, and shared
// handles give the same bits from many threads. Tags [c_api]; ctest label "threads" (the tsan preset runs it).
// tests/consumer/c/ exercises the same interface from a C99 program against the installed package.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "adhroll/adhroll.h"
#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"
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
  const TableAsperity a = AsperityTable::embedded().asperity(0.01, 0.1);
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

  const BasicCylinder<TableAsperity> cyl(a, Geometry{0.01, 5000});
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
  const BasicCylinder<TableAsperity> ref4(a, Geometry{0.01, 10000});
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
  CHECK(adhroll_asperity_bind(h.table, 0.01, 1e-4, 0, &a) == ADHROLL_OUT_OF_DOMAIN);
  CHECK_THAT(last(), Contains("p0/E* = 1e-04") && Contains("exact_fallback = 1"));
  // Outside the model's range too: the table's refusal, without a hint the exact model would refuse.
  CHECK(adhroll_asperity_bind(h.table, 0.01, 2.0, 0, &a) == ADHROLL_OUT_OF_DOMAIN);
  CHECK_THAT(last(), Contains("p0/E* = 2") && Contains("exact model cannot serve") && !Contains("exact_fallback"));
  CHECK(adhroll_asperity_bind(h.table, 0.01, 2.0, 1, &a) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("p0/E* = 2") && Contains("model's range [1e-09, 1]"));
  CHECK(adhroll_asperity_bind(nullptr, 1e-300, 0.1, 0, &a) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(last(), Contains("gamma/(p0 rho) = 1e-300") && Contains("[1e-04, 10000]"));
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

TEST_CASE("C API: messages are per thread and shared handles give the same bits on every thread", "[c_api][threads]") {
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
        if (adhroll_asperity_eval(h.asperity, ADHROLL_WITHDRAWAL, c.size(), c.data(), q.data(), nullptr) !=
                ADHROLL_OK ||
            q != ref)
          ++mismatches;
        double P;
        if (adhroll_cylinder_state(h.cylinder, 9e-4, &P, nullptr, nullptr, nullptr, nullptr) != ADHROLL_OK ||
            P != P_ref)
          ++mismatches;
        if (adhroll_contact_step(h.asperity, &k, 0.0, &qs, nullptr) != ADHROLL_OK) ++mismatches;
        if (std::strcmp(adhroll_last_error(), "") != 0) ++bad_messages;  // never another thread's failure
      }
    });
  for (auto& th : ts) th.join();
  CHECK(mismatches == 0);
  CHECK(bad_messages == 0);
}

TEST_CASE("C API: Gaussian heights, the lattice phase, the phase range and the warnings equal the C++ calls",
          "[c_api]") {
  Handles h;
  const TableAsperity a = AsperityTable::embedded().asperity(0.01, 0.1);
  const BasicCylinder<TableAsperity> cyl(a, Geometry{0.01, 5000});
  const GaussianHeights heights{1e-4};
  double P, Nr, Nl, Sr, Sn;

  // sigma 0, no average: adhroll_cylinder_state's values, bit for bit.
  long long nr, nl;
  double P1, Sr1, Sn1;
  REQUIRE(adhroll_cylinder_state(h.cylinder, 9e-4, &P1, &nr, &nl, &Sr1, &Sn1) == ADHROLL_OK);
  REQUIRE(adhroll_cylinder_expected_state(h.cylinder, 9e-4, 0.0, 0, &P, &Nr, &Nl, &Sr, &Sn) == ADHROLL_OK);
  CHECK((P == P1 && Nr == static_cast<double>(nr) && Nl == static_cast<double>(nl) && Sr == Sr1 && Sn == Sn1));

  const auto same = [&](const CylinderState& s) {
    return P == s.load_over_EstarR2 && Nr == s.N_r && Nl == s.N_l && Sr == s.real_area_over_R2 &&
           Sn == s.nominal_area_over_R2;
  };
  REQUIRE(adhroll_cylinder_expected_state(h.cylinder, 9e-4, 1e-4, 0, &P, &Nr, &Nl, &Sr, &Sn) == ADHROLL_OK);
  CHECK(same(cyl.state(9e-4, heights)));
  CHECK(P != P1);
  REQUIRE(adhroll_cylinder_expected_state(h.cylinder, 9e-4, 0.0, 1, &P, &Nr, &Nl, &Sr, &Sn) == ADHROLL_OK);
  CHECK(same(cyl.phase_average(9e-4)));
  REQUIRE(adhroll_cylinder_expected_state(h.cylinder, 9e-4, 1e-4, 1, &P, nullptr, nullptr, nullptr, nullptr) ==
          ADHROLL_OK);
  CHECK(P == cyl.phase_average(9e-4, heights).load_over_EstarR2);

  // The roots of each load.
  double roots[4];
  std::size_t n = 0;
  REQUIRE(adhroll_cylinder_solve_load_ex(h.cylinder, 1.25e-4, 0.0, 0, 4, roots, &n) == ADHROLL_OK);
  CHECK(std::vector<double>(roots, roots + n) == cyl.solve_load(1.25e-4).c_over_R);
  REQUIRE(adhroll_cylinder_solve_load_ex(h.cylinder, 1.25e-4, 1e-4, 0, 4, roots, &n) == ADHROLL_OK);
  CHECK((n >= 1 && std::vector<double>(roots, roots + n) == cyl.solve_load(1.25e-4, heights).c_over_R));
  REQUIRE(adhroll_cylinder_solve_load_ex(h.cylinder, 1.25e-4, 0.0, 1, 4, roots, &n) == ADHROLL_OK);
  CHECK((n >= 1 && std::vector<double>(roots, roots + n) == cyl.solve_load_phase_average(1.25e-4).c_over_R));

  // A cylinder at another phase; phase 0 is adhroll_cylinder_new's.
  adhroll_cylinder *at0 = nullptr, *shifted = nullptr;
  REQUIRE(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, 0.0, &at0) == ADHROLL_OK);
  REQUIRE(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, 0.5, &shifted) == ADHROLL_OK);
  REQUIRE(adhroll_cylinder_state(at0, 9e-4, &P, nullptr, nullptr, nullptr, nullptr) == ADHROLL_OK);
  CHECK(P == P1);
  REQUIRE(adhroll_cylinder_state(shifted, 9e-4, &P, &nr, &nl, nullptr, nullptr) == ADHROLL_OK);
  const CylinderState half = cyl.with_phase(0.5).state(9e-4);
  CHECK((P == half.load_over_EstarR2 && nr == half.N_r && nl == half.N_l && P != P1));

  // How much it bobs: the C++ range, and phase 0's root inside it.
  int reached = 7;
  double lo, hi, phi_lo, phi_hi;
  REQUIRE(adhroll_cylinder_phase_range(h.cylinder, 1.25e-4, &reached, &lo, &hi, &phi_lo, &phi_hi) == ADHROLL_OK);
  const PhaseRange range = cyl.phase_range(1.25e-4);
  CHECK((reached == 1 && lo == range.c_min_over_R && hi == range.c_max_over_R && phi_lo == range.phase_at_min &&
         phi_hi == range.phase_at_max));
  REQUIRE(adhroll_cylinder_solve_load(h.cylinder, 1.25e-4, 4, roots, &n) == ADHROLL_OK);
  CHECK((n == 1 && lo <= roots[0] && roots[0] <= hi));
  lo = 7.0;
  REQUIRE(adhroll_cylinder_phase_range(h.cylinder, 1e3, &reached, &lo, nullptr, nullptr, nullptr) == ADHROLL_OK);
  CHECK((reached == 0 && lo == 7.0));  // never reached: nothing else written

  // The warnings: the C++ messages, one per line; truncated to the capacity with the full length reported.
  std::string expected;
  for (const Warning& w : cyl.warnings(9e-4)) expected += w.message + "\n";
  REQUIRE(!expected.empty());  // a = 3.2e-3 R against l/2 = 6.3e-4 R: the spots overlap
  std::vector<char> buf(expected.size() + 1, 'x');
  std::size_t length = 0;
  REQUIRE(adhroll_cylinder_warnings(h.cylinder, 9e-4, 0.0, buf.data(), buf.size(), &length) == ADHROLL_OK);
  CHECK((length == expected.size() && std::string(buf.data()) == expected));
  char small[8];
  REQUIRE(adhroll_cylinder_warnings(h.cylinder, 9e-4, 0.0, small, sizeof small, &length) == ADHROLL_OK);
  CHECK((length == expected.size() && std::string(small) == expected.substr(0, 7)));
  REQUIRE(adhroll_cylinder_warnings(h.cylinder, 9e-4, 0.0, nullptr, 0, &length) == ADHROLL_OK);
  CHECK(length == expected.size());
  std::string gaussian;
  for (const Warning& w : cyl.warnings(9e-4, heights)) gaussian += w.message + "\n";
  REQUIRE(adhroll_cylinder_warnings(h.cylinder, 9e-4, 1e-4, buf.data(), buf.size(), &length) == ADHROLL_OK);
  CHECK((length == gaussian.size() && length < buf.size() && std::string(buf.data()) == gaussian));
  adhroll_cylinder* benign = nullptr;  // N = 1000 at c = 1e-4 R: small spots far apart
  REQUIRE(adhroll_cylinder_new(h.asperity, 0.01, 1000, &benign) == ADHROLL_OK);
  REQUIRE(adhroll_cylinder_warnings(benign, 1e-4, 0.0, buf.data(), buf.size(), &length) == ADHROLL_OK);
  CHECK((length == 0 && buf[0] == '\0'));
  adhroll_cylinder_free(benign);
  adhroll_cylinder_free(shifted);
  adhroll_cylinder_free(at0);
}

TEST_CASE("C API: the rough-cylinder extensions refuse bad input, name the value and write nothing", "[c_api]") {
  Handles h;
  double out = 7.0, roots[2] = {7.0, 7.0};
  std::size_t n = 7;
  int reached = 7;
  char buf[4] = {'x', 'x', 'x', 'x'};
  const auto untouched = [&] {
    return out == 7.0 && roots[0] == 7.0 && roots[1] == 7.0 && n == 7 && reached == 7 && buf[0] == 'x';
  };
  const auto fails = [&](int rc, const char* function, const char* value) {
    CHECK(rc == ADHROLL_BAD_ARGUMENT);
    CHECK_THAT(last(), Contains(function) && Contains(value));
  };
  fails(adhroll_cylinder_expected_state(h.cylinder, kNaN, 1e-4, 0, &out, &out, &out, &out, &out),
        "adhroll_cylinder_expected_state", "nan");
  fails(adhroll_cylinder_expected_state(h.cylinder, 9e-4, -1e-4, 0, &out, nullptr, nullptr, nullptr, nullptr),
        "adhroll_cylinder_expected_state", "sigma/R = -1e-04");
  fails(adhroll_cylinder_expected_state(h.cylinder, 9e-4, kNaN, 0, &out, nullptr, nullptr, nullptr, nullptr),
        "adhroll_cylinder_expected_state", "sigma/R = nan");
  fails(adhroll_cylinder_expected_state(h.cylinder, 9e-4, 0.0, 2, &out, nullptr, nullptr, nullptr, nullptr),
        "adhroll_cylinder_expected_state", "phase_average = 2");
  fails(adhroll_cylinder_expected_state(nullptr, 9e-4, 0.0, 0, &out, nullptr, nullptr, nullptr, nullptr),
        "adhroll_cylinder_expected_state", "cylinder is NULL");
  fails(adhroll_cylinder_solve_load_ex(h.cylinder, kNaN, 1e-4, 0, 2, roots, &n), "adhroll_cylinder_solve_load_ex",
        "nan");
  fails(adhroll_cylinder_solve_load_ex(h.cylinder, 1e-4, 0.0, -1, 2, roots, &n), "adhroll_cylinder_solve_load_ex",
        "phase_average = -1");
  fails(adhroll_cylinder_solve_load_ex(h.cylinder, 1e-4, 0.0, 0, 2, nullptr, &n), "adhroll_cylinder_solve_load_ex",
        "c_roots is NULL");
  fails(adhroll_cylinder_solve_load_ex(h.cylinder, 1e-4, 0.0, 0, 2, roots, nullptr), "adhroll_cylinder_solve_load_ex",
        "n_roots");
  fails(adhroll_cylinder_phase_range(h.cylinder, kNaN, &reached, &out, &out, &out, &out),
        "adhroll_cylinder_phase_range", "nan");
  fails(adhroll_cylinder_phase_range(h.cylinder, 1e-4, nullptr, &out, &out, &out, &out), "adhroll_cylinder_phase_range",
        "reached");
  fails(adhroll_cylinder_phase_range(nullptr, 1e-4, &reached, &out, &out, &out, &out), "adhroll_cylinder_phase_range",
        "cylinder is NULL");
  fails(adhroll_cylinder_warnings(h.cylinder, kNaN, 0.0, buf, sizeof buf, &n), "adhroll_cylinder_warnings", "nan");
  fails(adhroll_cylinder_warnings(h.cylinder, 9e-4, -1.0, buf, sizeof buf, &n), "adhroll_cylinder_warnings",
        "sigma/R = -1");
  fails(adhroll_cylinder_warnings(h.cylinder, 9e-4, 0.0, nullptr, 4, &n), "adhroll_cylinder_warnings",
        "buf is NULL with capacity = 4");
  fails(adhroll_cylinder_warnings(nullptr, 9e-4, 0.0, buf, sizeof buf, &n), "adhroll_cylinder_warnings",
        "cylinder is NULL");
  CHECK(untouched());

  // A bad phase, and the phase average on a cylinder at another phase.
  adhroll_cylinder* cy = nullptr;
  fails(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, 1.0, &cy), "adhroll_cylinder_new_phase", "phase = 1");
  fails(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, kNaN, &cy), "adhroll_cylinder_new_phase", "phase = nan");
  fails(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, -0.5, &cy), "adhroll_cylinder_new_phase", "phase = -0.5");
  fails(adhroll_cylinder_new_phase(nullptr, 0.01, 5000, 0.5, &cy), "adhroll_cylinder_new_phase", "asperity is NULL");
  fails(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, 0.5, nullptr), "adhroll_cylinder_new_phase", "out");
  CHECK(cy == nullptr);
  REQUIRE(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, 0.25, &cy) == ADHROLL_OK);
  fails(adhroll_cylinder_expected_state(cy, 9e-4, 0.0, 1, &out, nullptr, nullptr, nullptr, nullptr),
        "adhroll_cylinder_expected_state", "lattice phase = 0.25");
  fails(adhroll_cylinder_solve_load_ex(cy, 1e-4, 0.0, 1, 2, roots, &n), "adhroll_cylinder_solve_load_ex",
        "lattice phase = 0.25");
  CHECK(untouched());
  adhroll_cylinder_free(cy);
}

TEST_CASE("C API: the adhesion law, its scalars and its bad input", "[c_api][law]") {
  // ADHROLL_LAW_MD is the model adhroll_asperity_bind gives, bit for bit.
  adhroll_asperity *md = nullptr, *md_law = nullptr, *lj = nullptr;
  REQUIRE(adhroll_asperity_bind(nullptr, 0.01, 0.1, 0, &md) == ADHROLL_OK);
  REQUIRE(adhroll_asperity_bind_law(ADHROLL_LAW_MD, ADHROLL_SOURCE_EXACT, 0.01, 0.1, &md_law) == ADHROLL_OK);
  double a[5], b[5];
  REQUIRE(adhroll_asperity_scalars(md, &a[0], &a[1], &a[2], &a[3], &a[4]) == ADHROLL_OK);
  REQUIRE(adhroll_asperity_scalars(md_law, &b[0], &b[1], &b[2], &b[3], &b[4]) == ADHROLL_OK);
  for (int i = 0; i < 5; ++i) CHECK(a[i] == b[i]);
  int law = -1, jumps = -1;
  double mu = 0;
  REQUIRE(adhroll_asperity_law(md_law, &law, &mu, &jumps) == ADHROLL_OK);
  CHECK(law == ADHROLL_LAW_MD);
  CHECK(jumps == 1);
  // The Lennard-Jones law, exact, below the critical mu (0.42 here): no jumps, no loss; the states equal C++'s.
  REQUIRE(adhroll_asperity_bind_law(ADHROLL_LAW_LJ, ADHROLL_SOURCE_EXACT, 0.5, 0.2, &lj) == ADHROLL_OK);
  REQUIRE(adhroll_asperity_law(lj, &law, &mu, &jumps) == ADHROLL_OK);
  CHECK(law == ADHROLL_LAW_LJ);
  CHECK(jumps == 0);
  const adhroll::AsperityModel ref =
      adhroll::AsperityModel::bind(adhroll::AdhesionLaw::lennard_jones, adhroll::ModelSource::exact, 0.5, 0.2);
  CHECK(mu == ref.mu());
  double dw = -1;
  REQUIRE(adhroll_asperity_scalars(lj, nullptr, nullptr, nullptr, &dw, nullptr) == ADHROLL_OK);
  CHECK(dw == 0.0);
  const double c[2] = {-0.3, 0.5};
  double q[2];
  REQUIRE(adhroll_asperity_eval(lj, ADHROLL_WITHDRAWAL, 2, c, q, nullptr) == ADHROLL_OK);
  CHECK(q[0] == ref.withdrawal(-0.3).q_over_Estar_rho2);
  CHECK(q[1] == ref.withdrawal(0.5).q_over_Estar_rho2);
  // Bad law, bad source, mu outside the exact model's range: the code, the value named, nothing written.
  adhroll_asperity* none = nullptr;
  CHECK(adhroll_asperity_bind_law(7, ADHROLL_SOURCE_EXACT, 0.5, 0.2, &none) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(std::string(adhroll_last_error()), Catch::Contains("law = 7 is invalid"));
  CHECK(adhroll_asperity_bind_law(ADHROLL_LAW_LJ, 9, 0.5, 0.2, &none) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(std::string(adhroll_last_error()), Catch::Contains("source = 9 is invalid"));
  CHECK(adhroll_asperity_bind_law(ADHROLL_LAW_LJ, ADHROLL_SOURCE_EXACT, 1e-6, 1.0, &none) == ADHROLL_BAD_ARGUMENT);
  CHECK_THAT(std::string(adhroll_last_error()), Catch::Contains("outside the Lennard-Jones model's range [0.02, 20]"));
  CHECK(none == nullptr);
  adhroll_asperity_free(md);
  adhroll_asperity_free(md_law);
  adhroll_asperity_free(lj);
}

TEST_CASE("C API: a call that fails after its NULL checks writes nothing, and *out stays NULL", "[c_api]") {
  // Every output of every call filled with a sentinel; each call then fails on a value (not a NULL pointer), so
  // that it has run past its checks of the pointers into the computation, and must still leave every output as
  // it was: an output written before the failure shows as a changed sentinel.
  Handles h;
  constexpr double S = -7.25;
  constexpr long long SL = -7;
  constexpr std::size_t SZ = 77;
  double d[8];
  long long l[2];
  std::size_t z;
  int k;
  char text[16];
  const auto refill = [&] {
    std::fill(std::begin(d), std::end(d), S);
    l[0] = l[1] = SL;
    z = SZ;
    k = -7;
    std::fill(std::begin(text), std::end(text), 'x');
  };
  const auto untouched = [&] {
    return std::all_of(std::begin(d), std::end(d), [&](double x) { return x == S; }) && l[0] == SL && l[1] == SL &&
           z == SZ && k == -7 && std::all_of(std::begin(text), std::end(text), [](char ch) { return ch == 'x'; });
  };
  const auto check = [&](const char* what, int rc, int expected) {
    INFO(what << ": " << last());
    CHECK(rc == expected);
    CHECK(untouched());
    refill();
  };
  refill();
  const int bad = ADHROLL_BAD_ARGUMENT;

  // Handles: *out stays NULL.
  adhroll_table* t = nullptr;
  CHECK(adhroll_table_open("/dev/null", &t) == ADHROLL_BAD_TABLE);  // exists, is not HDF5
  CHECK(t == nullptr);
  adhroll_asperity* a = nullptr;
  CHECK(adhroll_asperity_bind(h.table, 0.01, 1e-4, 0, &a) == ADHROLL_OUT_OF_DOMAIN);  // outside the table
  CHECK(adhroll_asperity_bind(h.table, 0.01, 2.0, 1, &a) == bad);                     // outside the model
  CHECK(adhroll_asperity_bind(nullptr, 1e-300, 0.1, 0, &a) == bad);                   // lambda outside the model
  CHECK(adhroll_asperity_bind(h.table, 0.01, 0.1, 2, &a) == bad);                     // exact_fallback = 2
  CHECK(a == nullptr);
  adhroll_cylinder* cy = nullptr;
  for (const double rho : {0.0, 1.0, kNaN}) CHECK(adhroll_cylinder_new(h.asperity, rho, 5000, &cy) == bad);
  for (const long long N : {0LL, -3LL, 20'000'000LL}) CHECK(adhroll_cylinder_new(h.asperity, 0.01, N, &cy) == bad);
  for (const double phase : {1.0, -0.25, kNaN})
    CHECK(adhroll_cylinder_new_phase(h.asperity, 0.01, 5000, phase, &cy) == bad);
  CHECK(cy == nullptr);

  // The asperity: a bad c anywhere in a batch (first, middle, last) leaves both arrays whole.
  for (adhroll_asperity* m : {h.asperity, h.exact})
    for (int where = 0; where < 3; ++where) {
      double c[3] = {0.0, 0.01, 0.1};
      c[where] = where == 1 ? kNaN : 10.5;
      check("adhroll_asperity_eval", adhroll_asperity_eval(m, ADHROLL_WITHDRAWAL, 3, c, d, d + 3), bad);
    }
  const double c1 = 0.0;
  check("adhroll_asperity_eval branch", adhroll_asperity_eval(h.asperity, 2, 1, &c1, d, d + 1), bad);
  adhroll_contact hist{{0.0, 0.0}};
  check("adhroll_contact_step c", adhroll_contact_step(h.asperity, &hist, kNaN, d, d + 1), bad);
  hist.state[0] = 0.5;  // neither attached nor detached
  check("adhroll_contact_step history", adhroll_contact_step(h.asperity, &hist, 0.0, d, d + 1), bad);
  CHECK((hist.state[0] == 0.5 && hist.state[1] == 0.0));

  // The cylinder: bad c, sigma, phase average and load, every output given.
  check("adhroll_cylinder_state", adhroll_cylinder_state(h.cylinder, kNaN, d, l, l + 1, d + 1, d + 2), bad);
  check("adhroll_cylinder_state c_max", adhroll_cylinder_state(h.cylinder, 1.0, d, l, l + 1, d + 1, d + 2), bad);
  check("adhroll_cylinder_moment c", adhroll_cylinder_moment(h.cylinder, kNaN, 0.0, d), bad);
  check("adhroll_cylinder_moment sigma", adhroll_cylinder_moment(h.cylinder, 9e-4, -1.0, d), bad);
  check("adhroll_cylinder_solve_load", adhroll_cylinder_solve_load(h.cylinder, kNaN, 4, d, &z), bad);
  check("adhroll_cylinder_expected_state sigma reach",
        adhroll_cylinder_expected_state(h.cylinder, 9e-4, 1.0, 0, d, d + 1, d + 2, d + 3, d + 4), bad);
  check("adhroll_cylinder_expected_state average",
        adhroll_cylinder_expected_state(h.cylinder, 9e-4, 0.0, 3, d, d + 1, d + 2, d + 3, d + 4), bad);
  check("adhroll_cylinder_solve_load_ex", adhroll_cylinder_solve_load_ex(h.cylinder, 1e-4, kNaN, 0, 4, d, &z), bad);
  check("adhroll_cylinder_phase_range", adhroll_cylinder_phase_range(h.cylinder, kNaN, &k, d, d + 1, d + 2, d + 3),
        bad);
  check("adhroll_cylinder_warnings c", adhroll_cylinder_warnings(h.cylinder, kNaN, 0.0, text, sizeof text, &z), bad);
  check("adhroll_cylinder_warnings sigma", adhroll_cylinder_warnings(h.cylinder, 9e-4, kNaN, text, sizeof text, &z),
        bad);
  check("adhroll_asperity_jump_states", adhroll_asperity_jump_states(nullptr, d, d + 3), bad);
}

TEST_CASE("C API: the jump states are the C++ model's, and either array may be NULL", "[c_api][jumps]") {
  Handles h;
  for (adhroll_asperity* m : {h.asperity, h.exact}) {
    const AsperityModel ref = AsperityModel::bind(m == h.exact ? ModelSource::exact : ModelSource::table, 0.01, 0.1);
    double out[3], in[3];
    REQUIRE(adhroll_asperity_jump_states(m, out, in) == ADHROLL_OK);
    const AsperityState o = ref.jump_out_state(), i = ref.jump_in_state();
    CHECK((out[0] == o.c_over_rho && out[1] == o.q_over_Estar_rho2 && out[2] == o.a_over_rho));
    CHECK((in[0] == i.c_over_rho && in[1] == i.q_over_Estar_rho2 && in[2] == i.a_over_rho));
    CHECK(out[0] == ref.c_l());
    CHECK(in[0] == ref.c_r());
    double only[3] = {7.0, 7.0, 7.0};
    REQUIRE(adhroll_asperity_jump_states(m, nullptr, only) == ADHROLL_OK);
    CHECK(only[2] == i.a_over_rho);
    REQUIRE(adhroll_asperity_jump_states(m, nullptr, nullptr) == ADHROLL_OK);
  }
}

// --- the rough sphere -----------------------------------------------------------------------------------------

namespace {

struct SphereHandles : Handles {
  adhroll_sphere* sphere = nullptr;
  SphereHandles() { REQUIRE(adhroll_sphere_new(asperity, 1e-3, 1e5, &sphere) == ADHROLL_OK); }
  ~SphereHandles() { adhroll_sphere_free(sphere); }
};

}  // namespace

TEST_CASE("C API: the rough sphere's states and roots equal the C++ calls bit for bit", "[c_api][sphere]") {
  SphereHandles h;
  const RoughSphere cpp(AsperityModel::bind(ModelSource::table, AsperityTable::embedded(), 0.01, 0.1),
                        SphereGeometry{1e-3, 1e5});
  double cr = 0, cl = 0, cmax = 0, dw = 0;
  REQUIRE(adhroll_sphere_limits(h.sphere, &cr, &cl, &cmax, &dw) == ADHROLL_OK);
  CHECK(cr == cpp.c_r_over_R());
  CHECK(cl == cpp.c_l_over_R());
  CHECK(cmax == cpp.max_c_over_R());
  CHECK(dw == cpp.dw_over_EstarR3());
  const adhroll_sphere_motion withdrawal{ADHROLL_MOTION_WITHDRAWAL, 1, 1.2e-3};
  const adhroll_sphere_motion approach{ADHROLL_MOTION_APPROACH, 0, 0.0};
  const std::pair<const adhroll_sphere_motion*, Motion> motions[] = {
      {nullptr, Motion::rolling()}, {&approach, Motion::approach()}, {&withdrawal, Motion::withdrawal(1.2e-3)}};
  for (const auto& [cm, m] : motions)
    for (double sigma : {0.0, 1e-5})
      for (double c : {-1e-3, -1e-5, 2e-4, 5e-4, 1e-3}) {
        Evaluation e;
        if (sigma > 0) e = Evaluation{Heights::gaussian, sigma};
        const SphereState want = cpp.state(c, m, e);
        adhroll_sphere_point got{};
        REQUIRE(adhroll_sphere_state(h.sphere, c, cm, sigma, &got) == ADHROLL_OK);
        CHECK(last().empty());
        CHECK(got.c_over_R == want.c_over_R);
        CHECK(got.P == want.load_over_EstarR2);
        CHECK(got.M == want.moment_over_EstarR3);
        CHECK(got.S_r == want.real_area_over_R2);
        CHECK(got.N == want.N);
        CHECK(got.has_mu_r == (want.mu_r ? 1 : 0));
        CHECK(got.mu_r == want.mu_r.value_or(0.0));
      }
  for (const auto& [cm, m] : motions)
    for (double P : {-1e-6, 0.0, 1e-5, 1e-4}) {
      const LoadSolutions want = cpp.solve_load(P, m);
      double roots[4] = {0, 0, 0, 0};
      std::size_t n = 99;
      REQUIRE(adhroll_sphere_solve_load(h.sphere, P, cm, 0.0, 4, roots, &n) == ADHROLL_OK);
      REQUIRE(n == want.c_over_R.size());
      for (std::size_t i = 0; i < n; ++i) CHECK(roots[i] == want.c_over_R[i]);
      std::size_t count = 99;
      CHECK(adhroll_sphere_solve_load(h.sphere, P, cm, 0.0, 0, nullptr, &count) == ADHROLL_OK);
      CHECK(count == want.c_over_R.size());
    }
  std::string text;
  for (const SphereWarning& w : cpp.warnings(1e-3)) text += w.message + "\n";
  REQUIRE_FALSE(text.empty());  // a/rho ~ 1 at c/R = 1e-3 (Hertz's small slope fails)
  char buf[1024];
  std::size_t length = 0;
  REQUIRE(adhroll_sphere_warnings(h.sphere, 1e-3, nullptr, 0.0, buf, sizeof buf, &length) == ADHROLL_OK);
  CHECK(std::string(buf) == text);
  CHECK(length == text.size());
  char small[8];
  REQUIRE(adhroll_sphere_warnings(h.sphere, 1e-3, nullptr, 0.0, small, sizeof small, &length) == ADHROLL_OK);
  CHECK(std::string(small) == text.substr(0, 7));
  CHECK(length == text.size());
}

TEST_CASE("C API: the rough sphere's bad input fails naming the value and writes nothing", "[c_api][sphere]") {
  SphereHandles h;
  adhroll_sphere* none = nullptr;
  const auto refused = [&](int rc, const char* needle) {
    CHECK(rc == ADHROLL_BAD_ARGUMENT);
    CHECK_THAT(last(), Contains(needle));
  };
  refused(adhroll_sphere_new(h.asperity, 1e-3, 0.0, &none), "eta R^2 = 0 is outside the valid range (0, inf)");
  refused(adhroll_sphere_new(h.asperity, 1e-3, -2.0, &none), "eta R^2 = -2");
  refused(adhroll_sphere_new(h.asperity, 1e-3, kNaN, &none), "eta R^2 = nan");
  refused(adhroll_sphere_new(h.asperity, 1e-3, std::numeric_limits<double>::infinity(), &none), "eta R^2 = inf");
  refused(adhroll_sphere_new(h.asperity, 1.0, 1e5, &none), "rho/R = 1 is outside the valid range (0, 1)");
  refused(adhroll_sphere_new(nullptr, 1e-3, 1e5, &none), "asperity is NULL");
  refused(adhroll_sphere_new(h.asperity, 1e-3, 1e5, nullptr), "out is NULL");
  CHECK(none == nullptr);

  adhroll_sphere_point st{1, 2, 3, 4, 5, 6, 7};
  const adhroll_sphere_point before = st;
  const adhroll_sphere_motion below{ADHROLL_MOTION_WITHDRAWAL, 1, 1e-4};
  const adhroll_sphere_motion stray{ADHROLL_MOTION_APPROACH, 1, 1e-3};
  const adhroll_sphere_motion lacking{ADHROLL_MOTION_WITHDRAWAL, 0, 0.0};
  const adhroll_sphere_motion unknown{3, 0, 0.0};
  const adhroll_sphere_motion odd_flag{ADHROLL_MOTION_WITHDRAWAL, 2, 1e-3};
  refused(adhroll_sphere_state(h.sphere, 5e-4, &below, 0.0, &st), "c_max/R = 1e-04 is below c/R = 5e-04");
  refused(adhroll_sphere_state(h.sphere, 5e-4, &stray, 0.0, &st), "given with the motion approach");
  refused(adhroll_sphere_state(h.sphere, 5e-4, &lacking, 0.0, &st), "motion withdrawal needs c_max/R");
  refused(adhroll_sphere_state(h.sphere, 5e-4, &unknown, 0.0, &st), "motion->kind = 3 is invalid");
  refused(adhroll_sphere_state(h.sphere, 5e-4, &odd_flag, 0.0, &st), "motion->has_c_max = 2");
  refused(adhroll_sphere_state(h.sphere, kNaN, nullptr, 0.0, &st), "c/R = nan");
  refused(adhroll_sphere_state(h.sphere, 5e-4, nullptr, -1e-5, &st), "sigma/R = -1e-05");
  refused(adhroll_sphere_state(h.sphere, 5e-4, nullptr, 0.0, nullptr), "out is NULL");
  refused(adhroll_sphere_state(nullptr, 5e-4, nullptr, 0.0, &st), "sphere is NULL");
  CHECK(std::memcmp(&st, &before, sizeof st) == 0);

  double roots[2] = {7, 7};
  std::size_t n = 99;
  refused(adhroll_sphere_solve_load(h.sphere, 1e-4, &unknown, 0.0, 2, roots, &n), "motion->kind = 3");
  refused(adhroll_sphere_solve_load(h.sphere, kNaN, nullptr, 0.0, 2, roots, &n), "nan");
  refused(adhroll_sphere_solve_load(h.sphere, 1e-4, nullptr, 0.0, 2, nullptr, &n), "c_roots is NULL");
  CHECK((roots[0] == 7 && roots[1] == 7 && n == 99));
  char buf[16] = "untouched";
  std::size_t length = 99;
  refused(adhroll_sphere_warnings(h.sphere, 5e-4, &stray, 0.0, buf, sizeof buf, &length), "only to withdrawal");
  refused(adhroll_sphere_warnings(h.sphere, 5e-4, nullptr, 0.0, nullptr, 4, &length), "buf is NULL");
  CHECK((std::string(buf) == "untouched" && length == 99));
  CHECK(adhroll_sphere_limits(h.sphere, nullptr, nullptr, nullptr, nullptr) == ADHROLL_OK);
  CHECK(last().empty());
}
