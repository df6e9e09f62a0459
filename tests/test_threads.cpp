// Thread safety (engineering.md: "every evaluation is const, allocates nothing and is safe from many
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
  // Threads first, so that the first TableSet::embedded() (the lazy load of the image) is concurrent too.
  std::vector<std::vector<std::vector<double>>> got(kThreads, std::vector<std::vector<double>>(ms.size()));
  std::atomic<int> errors{0};
  run_together([&](int t) {
    try {
      for (int rep = 0; rep < 3; ++rep)
        for (std::size_t k = 0; k < ms.size(); ++k) {
          const std::size_t i = (k + static_cast<std::size_t>(t)) % ms.size();  // a different order per thread
          const Asperity a = TableSet::embedded().asperity(ms[i].g, ms[i].p);
          got[t][i] = evaluate(a, penetrations(ms[i].g));
        }
    } catch (...) {
      errors.fetch_add(1);
    }
  });
  REQUIRE(errors.load() == 0);
  for (std::size_t i = 0; i < ms.size(); ++i) {
    INFO("gamma/(p0 rho) = " << ms[i].g << ", p0/E* = " << ms[i].p);
    const std::vector<double> ref = evaluate(TableSet::embedded().asperity(ms[i].g, ms[i].p), penetrations(ms[i].g));
    for (int t = 0; t < kThreads; ++t) CHECK(same_bits(got[t][i], ref));
  }
}

TEST_CASE("one shared scene evaluated from 8 threads, scalar and batch", "[threads][table]") {
  const Asperity a = TableSet::embedded().asperity(0.01, 0.1);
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
      const Asperity copy = a;  // copies share the bound curve
      if (!same_bits(evaluate(copy, cs), ref)) bad.fetch_add(1);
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
        const TableSet ts = TableSet::open(path);
        hashes[t] = ts.info().spec_hash;
        n_lambda[t] = ts.info().n_lambda;
        for (std::size_t i = 0; i < ms.size(); ++i) got[t][i] = evaluate(ts.asperity(ms[i].g, ms[i].p), penetrations(ms[i].g));
      }
    } catch (...) {
      errors.fetch_add(1);
    }
  });
  REQUIRE(errors.load() == 0);
  const TableSet ref = TableSet::open(path);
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
  const BasicCylinder<Asperity> cyl(TableSet::embedded().asperity(0.01, 0.1), Geometry{0.01, 1000});
  std::vector<double> cs;
  for (int k = 0; k < 60; ++k) cs.push_back(cyl.c_l_over_R() + (0.5 * cyl.max_c_over_R() - cyl.c_l_over_R()) * k / 59.0);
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

// The HDF5 layer silences HDF5's own error printing once (std::call_once), but Debian's thread-safe
// HDF5 keeps that setting per thread: a load that fails on any other thread prints an HDF5-DIAG stack
// on stderr besides throwing. Expected to fail until h5.cpp silences every thread (see the report).
TEST_CASE("a corrupt table rejected on a worker thread prints nothing on stderr", "[threads][hdf5]") {
  adhroll::testing::TempDir tmp;
  // The HDF5 signature followed by junk: HDF5 itself fails (H5Fopen), not adhroll's checks.
  std::vector<unsigned char> junk = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  for (int i = 0; i < 2000; ++i) junk.push_back(static_cast<unsigned char>(i * 37 + 11));
  const std::string bad = tmp / "junk.h5";
  adhroll::testing::write_bytes(bad, junk);
  const std::string err_path = tmp / "stderr.txt";

  // Redirect fd 2 to a file while the two loads run.
  std::fflush(stderr);
  const int saved = ::dup(2);
  REQUIRE(saved >= 0);
  FILE* capture = std::fopen(err_path.c_str(), "w");
  REQUIRE(capture != nullptr);
  ::dup2(::fileno(capture), 2);
  int kinds[2] = {-1, -1};
  const auto load = [&](int slot) {
    try {
      (void)TableSet::open(bad);
    } catch (const adhroll::Error& e) {
      kinds[slot] = static_cast<int>(e.kind());
    } catch (...) {
    }
  };
  load(0);  // the main thread (which also runs the library's one-time silencing)
  std::thread worker(load, 1);
  worker.join();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::fclose(capture);

  CHECK(kinds[0] == static_cast<int>(ErrorKind::bad_table));
  CHECK(kinds[1] == static_cast<int>(ErrorKind::bad_table));
  const std::string printed = adhroll::testing::read_text(err_path);
  INFO("stderr during the loads:\n" << printed);
  CHECK(printed.empty());
}
