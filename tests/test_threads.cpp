// Thread safety (docs/design.md: "every evaluation is const, allocates nothing and is safe from many
// threads"; "shared mutable caches" are to be avoided). Tag [threads]; ctest label "threads", which the
// tsan test preset runs under ThreadSanitizer.
//
// Tolerance everywhere: bit-for-bit equality with a single-threaded run. The code paths are the same
// deterministic floating-point operations; only a data race (or hidden shared state) could change a bit.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "reliability_util.hpp"

using namespace adhroll;

namespace {

constexpr int kThreads = 8;

/// Runs f(thread index) on kThreads threads released together (to maximise overlap).
void run_together(const std::function<void(int)>& f) {
  std::atomic<int> ready{0};
  std::atomic<bool> go{false};
  std::vector<std::thread> ts;
  for (int t = 0; t < kThreads; ++t)
    ts.emplace_back([&, t] {
      ready.fetch_add(1);
      while (!go.load()) std::this_thread::yield();
      f(t);
    });
  while (ready.load() < kThreads) std::this_thread::yield();
  go.store(true);
  for (auto& th : ts) th.join();
}

struct Mat {
  double g, p;
};

/// Materials across the default table's domain (gamma/(p0 rho) in [1e-5, 1], p0/E* in [1e-3, 1]),
/// including lambdas near the fold switch (0.938) and the landing switch (0.655).
std::vector<Mat> materials() {
  std::vector<Mat> m;
  for (double g : {2e-5, 3e-4, 0.01, 0.2, 0.9})
    for (double p : {2e-3, 0.03, 0.1, 0.7}) m.push_back({g, p});
  return m;
}

/// Penetrations from below c^r up to the supported max 10 rho.
std::vector<double> penetrations(double gamma_bar) {
  std::vector<double> c;
  const double lo = -2.0 * gamma_bar, hi = 10.0;
  for (int k = 0; k < 150; ++k) c.push_back(lo + (hi - lo) * k / 149.0);
  return c;
}

/// Every output of a scene at every c, flattened.
template <class Model>
std::vector<double> evaluate(const Model& s, const std::vector<double>& cs) {
  std::vector<double> out;
  out.reserve(cs.size() * 4 + 5);
  out.push_back(s.c_r());
  out.push_back(s.c_l());
  out.push_back(s.dw());
  out.push_back(s.pull_off());
  out.push_back(s.lambda());
  for (double c : cs) {
    const AsperityState r = s.approach(c), l = s.withdrawal(c);
    out.push_back(r.q_over_Estar_rho2);
    out.push_back(r.a_over_rho);
    out.push_back(l.q_over_Estar_rho2);
    out.push_back(l.a_over_rho);
  }
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

TEST_CASE("scenes bound and evaluated on 8 threads give the single-threaded results bit for bit", "[threads][table]") {
  const std::vector<Mat> ms = materials();
  // Threads first, so that the first AsperityTable::embedded() (the lazy load of the image) is concurrent too.
  std::vector<std::vector<std::vector<double>>> got(kThreads, std::vector<std::vector<double>>(ms.size()));
  std::atomic<int> errors{0};
  run_together([&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep)
        for (std::size_t k = 0; k < ms.size(); ++k) {
          const std::size_t i = (k + static_cast<std::size_t>(t)) % ms.size();  // a different order per thread
          const TableAsperity a = AsperityTable::embedded().asperity(ms[i].g, ms[i].p);
          got[t][i] = evaluate(a, penetrations(ms[i].g));
        }
    } catch (...) {
      errors.fetch_add(1);
    }
  });
  REQUIRE(errors.load() == 0);
  for (std::size_t i = 0; i < ms.size(); ++i) {
    INFO("gamma/(p0 rho) = " << ms[i].g << ", p0/E* = " << ms[i].p);
    const std::vector<double> ref =
        evaluate(AsperityTable::embedded().asperity(ms[i].g, ms[i].p), penetrations(ms[i].g));
    for (int t = 0; t < kThreads; ++t) CHECK(same_bits(got[t][i], ref));
  }
}

TEST_CASE("one shared scene evaluated from 8 threads, scalar and batch", "[threads][table]") {
  const TableAsperity a = AsperityTable::embedded().asperity(0.01, 0.1);
  const std::vector<double> cs = penetrations(0.01);
  const std::vector<double> ref = evaluate(a, cs);
  std::vector<double> ref_q(cs.size()), ref_a(cs.size());
  a.withdrawal(cs.data(), cs.size(), ref_q.data(), ref_a.data());
  std::atomic<int> bad{0};
  run_together([&](int) {
    std::vector<double> q(cs.size()), ar(cs.size());
    for (int rep = 0; rep < 20; ++rep) {
      if (!same_bits(evaluate(a, cs), ref)) bad.fetch_add(1);
      a.withdrawal(cs.data(), cs.size(), q.data(), ar.data());
      if (!same_bits(q, ref_q) || !same_bits(ar, ref_a)) bad.fetch_add(1);
      const TableAsperity copy = a;  // copies share the bound curve
      if (!same_bits(evaluate(copy, cs), ref)) bad.fetch_add(1);
    }
  });
  CHECK(bad.load() == 0);
}

TEST_CASE("states without binding from 8 threads on one shared table match a single thread bit for bit",
          "[threads][table]") {
  const std::vector<Mat> ms = materials();
  const AsperityTable t = AsperityTable::embedded();
  const auto unbound = [&](std::size_t i) {
    std::vector<double> v;
    for (const double c : penetrations(ms[i].g))
      for (const AsperityState& s : {t.approach(ms[i].g, ms[i].p, c), t.withdrawal(ms[i].g, ms[i].p, c)}) {
        v.push_back(s.q_over_Estar_rho2);
        v.push_back(s.a_over_rho);
      }
    return v;
  };
  std::vector<std::vector<double>> ref(ms.size());
  for (std::size_t i = 0; i < ms.size(); ++i) ref[i] = unbound(i);
  std::atomic<int> bad{0};
  run_together([&](int th) {
    for (int rep = 0; rep < 3; ++rep)
      for (std::size_t k = 0; k < ms.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(th)) % ms.size();
        if (!same_bits(unbound(i), ref[i])) bad.fetch_add(1);
      }
  });
  CHECK(bad.load() == 0);
}

TEST_CASE("the same table file opened from 8 threads at once loads identically", "[threads][table][hdf5]") {
  const std::string path = ADHROLL_DEFAULT_TABLE_PATH;
  const std::vector<Mat> ms = materials();
  std::vector<std::vector<std::vector<double>>> got(kThreads, std::vector<std::vector<double>>(ms.size()));
  std::vector<std::string> hashes(kThreads);
  std::vector<std::size_t> n_lambda(kThreads);
  std::atomic<int> errors{0};
  run_together([&](int t) {
    try {
      for (int rep = 0; rep < 2; ++rep) {
        const AsperityTable ts = AsperityTable::open(path);
        hashes[t] = ts.info().spec_hash;
        n_lambda[t] = ts.info().n_lambda;
        for (std::size_t i = 0; i < ms.size(); ++i)
          got[t][i] = evaluate(ts.asperity(ms[i].g, ms[i].p), penetrations(ms[i].g));
      }
    } catch (...) {
      errors.fetch_add(1);
    }
  });
  REQUIRE(errors.load() == 0);
  const AsperityTable ref = AsperityTable::open(path);
  for (int t = 0; t < kThreads; ++t) {
    CHECK(hashes[t] == ref.info().spec_hash);
    CHECK(n_lambda[t] == ref.info().n_lambda);
    for (std::size_t i = 0; i < ms.size(); ++i)
      CHECK(same_bits(got[t][i], evaluate(ref.asperity(ms[i].g, ms[i].p), penetrations(ms[i].g))));
  }
}

TEST_CASE("ExactAsperity from 8 threads, shared and per thread, matches a single thread", "[threads][exact]") {
  const std::vector<Mat> ms = {{0.01, 0.1}, {2e-4, 0.5}, {0.5, 0.01}, {0.05, 0.05}};
  std::vector<ExactAsperity> shared;
  for (const Mat& m : ms) shared.emplace_back(Material(m.g, m.p));
  std::vector<std::vector<double>> ref;
  std::vector<std::vector<double>> cs;
  for (std::size_t i = 0; i < ms.size(); ++i) {
    std::vector<double> c = penetrations(ms[i].g);
    c.resize(40);  // the exact model solves roots: keep the threaded run short under TSan
    cs.push_back(c);
    ref.push_back(evaluate(shared[i], c));
  }
  std::atomic<int> bad{0}, errors{0};
  run_together([&](int t) {
    try {
      for (std::size_t k = 0; k < ms.size(); ++k) {
        const std::size_t i = (k + static_cast<std::size_t>(t)) % ms.size();
        if (!same_bits(evaluate(shared[i], cs[i]), ref[i])) bad.fetch_add(1);
        const ExactAsperity own(Material(ms[i].g, ms[i].p));
        if (!same_bits(evaluate(own, cs[i]), ref[i])) bad.fetch_add(1);
      }
    } catch (...) {
      errors.fetch_add(1);
    }
  });
  CHECK(errors.load() == 0);
  CHECK(bad.load() == 0);
}

TEST_CASE("a shared table cylinder answers loads and inverses from 8 threads like one thread", "[threads][cylinder]") {
  const BasicCylinder<TableAsperity> cyl(AsperityTable::embedded().asperity(0.01, 0.1), Geometry{0.01, 1000});
  std::vector<double> cs;
  for (int k = 0; k < 60; ++k)
    cs.push_back(cyl.c_l_over_R() + (0.5 * cyl.max_c_over_R() - cyl.c_l_over_R()) * k / 59.0);
  const auto run = [&](std::vector<double>& out) {
    for (double c : cs) {
      const CylinderState s = cyl.state(c);
      out.push_back(s.load_over_EstarR2);
      out.push_back(s.real_area_over_R2);
      out.push_back(static_cast<double>(s.N_r + s.N_l));
    }
    for (int k = 0; k < 4; ++k) {
      const LoadSolutions sol = cyl.solve_load(cyl.load_over_EstarR2(cs[static_cast<std::size_t>(10 + 12 * k)]));
      out.insert(out.end(), sol.c_over_R.begin(), sol.c_over_R.end());
      out.push_back(static_cast<double>(sol.gaps.size()));
    }
  };
  std::vector<double> ref;
  run(ref);
  REQUIRE(ref.size() > 3 * cs.size());
  std::vector<std::vector<double>> got(kThreads);
  std::atomic<int> errors{0};
  run_together([&](int t) {
    try {
      run(got[t]);
    } catch (...) {
      errors.fetch_add(1);
    }
  });
  REQUIRE(errors.load() == 0);
  for (int t = 0; t < kThreads; ++t) CHECK(same_bits(got[t], ref));
}

// Two HDF5 quirks make a failed load on a worker thread noisy, found here:
//  * h5.cpp silences HDF5's own error printing once (std::call_once), but Debian's thread-safe HDF5
//    keeps that setting per thread, so a load failing on any other thread prints an HDF5-DIAG stack;
//  * the failed HDF5 calls leave entries on that thread's error stack; once the thread has exited,
//    HDF5's atexit shutdown cannot release them and prints "HDF5: infinite loop closing library".
// Both are only visible on stderr, and the second only at process exit, so the check runs this test
// binary again as a child on the hidden test below and looks at the child's whole stderr.
// Expected to fail until h5.cpp silences and clears per thread (see the reliability report).
TEST_CASE("child: corrupt tables rejected on worker threads", "[.][threads-child]") {
  adhroll::testing::TempDir tmp;
  // The HDF5 signature followed by junk: HDF5 itself fails (H5Fopen), not adhroll's checks.
  std::vector<unsigned char> junk = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  for (int i = 0; i < 2000; ++i) junk.push_back(static_cast<unsigned char>(i * 37 + 11));
  const std::string bad = tmp / "junk.h5";
  adhroll::testing::write_bytes(bad, junk);
  std::atomic<int> rejected{0};
  const auto load = [&] {
    // The image first: the exit-time message needs the failed H5Fopen's entries left on the stack.
    try {
      (void)AsperityTable::from_image(junk.data(), junk.size(), "image:junk");
    } catch (const adhroll::Error& e) {
      if (e.kind() == ErrorKind::bad_table) rejected.fetch_add(1);
    }
    try {
      (void)AsperityTable::open(bad);
    } catch (const adhroll::Error& e) {
      if (e.kind() == ErrorKind::bad_table) rejected.fetch_add(1);
    }
  };
  // Only worker threads: one first (the library's one-time silencing runs there), then three together.
  // (On HDF5 1.10.8 the exit-time message needs failures on exited threads and none on the main one.)
  std::thread first(load);
  first.join();
  std::vector<std::thread> ts;
  for (int t = 0; t < 3; ++t) ts.emplace_back(load);
  for (auto& th : ts) th.join();
  REQUIRE(rejected.load() == 8);
}

TEST_CASE("corrupt tables rejected on worker threads print nothing on stderr, during the run or at exit",
          "[threads][hdf5]") {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  REQUIRE(n > 0);
  self[n] = '\0';
  const adhroll::testing::RunResult r =
      adhroll::testing::run_program(self, {"child: corrupt tables rejected on worker threads"});
  INFO("child stdout:\n" << r.out);
  INFO("child stderr:\n" << r.err);
  REQUIRE(r.signal == 0);
  REQUIRE(r.exit_code == 0);  // the child's own REQUIRE passed: every load was rejected as bad_table
  CHECK(r.err.find("HDF5-DIAG") == std::string::npos);
  CHECK(r.err.find("infinite loop closing library") == std::string::npos);
  CHECK(r.err.empty());
}
