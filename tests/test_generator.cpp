// The generator's refusals and interruptions: a bad spec (key or value), a table that fails its spot checks
// and a curve with other than one fold are refused with a message naming the problem, and nothing is left
// at --out (no file, no temporary, a previous table untouched); a generator stopped by SIGINT or SIGKILL
// mid-run or mid-write leaves no table and keeps the previous one. Tags [reliability][generator].
//
// Paths come from CMake: ADHROLL_GENERATE (the built adhroll-generate, "" if not built),
// ADHROLL_DEFAULT_TABLE_PATH (tables/default.h5).
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "adhroll_tools/files.hpp"
#include "build.hpp"  // generator/
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::files_named;
using adhroll::testing::read_bytes;
using adhroll::testing::run_program;
using adhroll::testing::RunResult;
using adhroll::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string generator = ADHROLL_GENERATE;
const std::string default_table = ADHROLL_DEFAULT_TABLE_PATH;

/// A spec small enough to build in milliseconds (a 2 x 2 grid, 4 lambda nodes per decade, 16 curve nodes).
const std::string kSmallSpec =
    "gamma_bar_min = 0.001\ngamma_bar_max = 0.01\ngamma_bar_count = 2\np0_bar_min = 0.1\np0_bar_max = 0.2\n"
    "p0_bar_count = 2\nlambda_step = 1\noctave_degree = 6\nverify_tolerance = 1\n";

/// The generator's temporary files in `dir` (.adhroll-generate.PID.tmp).
std::vector<std::string> temp_files(const std::string& dir) { return files_named(dir, ".adhroll-generate.", ".tmp"); }

/// Runs adhroll-generate --spec SPEC --out DIR/table.h5 (the spec written beside, in its own directory) and
/// checks that it refused: exit 1, the message on stderr, nothing on stdout, nothing written into DIR.
void check_refusal(const std::string& spec_text, const std::vector<std::string>& needles) {
  TempDir spec_dir, out_dir;
  const std::string spec = spec_dir / "t.spec", out = out_dir / "table.h5";
  tools::write_text(spec, spec_text);
  const RunResult r = run_program(generator, {"--spec", spec, "--out", out});
  INFO("spec:\n" << spec_text << "stderr: " << r.err);
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 1);
  CHECK(r.out.empty());
  for (const std::string& n : needles) CHECK_THAT(r.err, Catch::Matchers::Contains(n));
  CHECK(fs::is_empty(out_dir.path()));  // no table, no temporary file
}

}  // namespace

TEST_CASE("adhroll-generate refuses a bad spec, naming the line, and writes nothing", "[reliability][generator]") {
  if (generator.empty()) {
    WARN("SKIPPED: this build has no adhroll-generate (ADHROLL_BUILD_GENERATOR=OFF)");
    return;
  }
  struct Case {
    std::string spec;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {"octave_degree = 8\nbogus_key = 1\n", {"t.spec:2: unknown key 'bogus_key'"}},
      {"octave_degree 8\n", {"t.spec:1: expected 'key = value', got 'octave_degree 8'"}},
      {"octave_degree = eight\n", {"t.spec:1: octave_degree = 'eight' is not a finite number"}},
      {"octave_degree =\n", {"t.spec:1: octave_degree = '' is not a finite number"}},
      {"verify_tolerance = nan\n", {"t.spec:1: verify_tolerance = 'nan' is not a finite number"}},
      {"gamma_bar_max = inf\n", {"'inf' is not a finite number"}},
      {"octave_degree = 8.5\n", {"octave_degree = 8.5 is outside the valid range [4, 20] (a whole number)"}},
      {"octave_degree = 3\n", {"octave_degree = 3 is outside the valid range [4, 20]"}},
      {"curve_nodes = 700\n", {"t.spec:1: unknown key 'curve_nodes'"}},  // a format-1 key
      {"c_max_over_rho = 11\n", {"c_max_over_rho = 11 is outside the valid range [1e-06, 10]"}},
      {"lambda_step = 5\n", {"lambda_step = 5 is outside the valid range [0.01, 2]"}},
      {"lambda_switch_gap = 0.1\n", {"lambda_switch_gap = 0.1 is outside the valid range [1e-12, 0.01]"}},
      {"verify_tolerance = 0\n", {"verify_tolerance = 0 is outside the valid range [1e-12, 1]"}},
      {"gamma_bar_min = 0.5\ngamma_bar_max = 0.1\n", {"t.spec: gamma_bar_min > gamma_bar_max"}},
      {"p0_bar_min = 0.5\np0_bar_max = 0.1\n", {"t.spec: p0_bar_min > p0_bar_max"}},
  };
  for (const Case& c : cases) check_refusal(c.spec, c.needles);
  // A spec that cannot be read.
  TempDir out_dir;
  const RunResult r = run_program(generator, {"--spec", out_dir / "missing.spec", "--out", out_dir / "t.h5"});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Matchers::Contains("--spec " + out_dir / "missing.spec" + ": cannot be read"));
  CHECK(fs::is_empty(out_dir.path()));
}

// The spot checks compare the interpolant with the exact model at mid-cell points; 16 curve nodes give
// errors near 1e-4, far above the tightest tolerance the spec allows (1e-12).
TEST_CASE("adhroll-generate refuses a table that fails its spot checks, and writes nothing",
          "[reliability][generator]") {
  if (generator.empty()) {
    WARN("SKIPPED: this build has no adhroll-generate (ADHROLL_BUILD_GENERATOR=OFF)");
    return;
  }
  const std::string tight = kSmallSpec + "verify_tolerance = 1e-12\n";  // the later line wins
  check_refusal(tight, {"interpolation error ", " above the tolerance 1e-12 at lambda = "});
  // The same spec at a tolerance it meets is written: the refusal above is the tolerance's doing.
  TempDir dir;
  tools::write_text(dir / "ok.spec", kSmallSpec);
  const RunResult ok = run_program(generator, {"--spec", dir / "ok.spec", "--out", dir / "ok.h5"});
  INFO("stderr: " << ok.err);
  CHECK(ok.exit_code == 0);
  CHECK_NOTHROW(AsperityTable::open(dir / "ok.h5"));
  // A refusal leaves a previous table at --out byte for byte.
  const std::string out = dir / "previous.h5";
  fs::copy_file(default_table, out);
  const std::vector<unsigned char> before = read_bytes(out);
  tools::write_text(dir / "tight.spec", tight);
  CHECK(run_program(generator, {"--spec", dir / "tight.spec", "--out", out}).exit_code == 1);
  CHECK(read_bytes(out) == before);
  CHECK(temp_files(dir.path()).empty());
}

// verify_family's refusals on families built by the generator's library and then damaged: these paths
// guard against bugs in build_family, which no spec reaches.
TEST_CASE("the generator's checks refuse a non-finite node, a shrinking contact radius, a bad interpolant",
          "[reliability][generator]") {
  const gen::Spec spec = gen::parse_spec(kSmallSpec, "small");
  const detail::CurveFamily good = gen::build_family(spec, 1, nullptr);
  REQUIRE_NOTHROW(gen::verify_family(good, 1, 1.0, nullptr));
  // Node 1 (the first below lambda_1), octave -3 (y in [1/8, 1/4)): its own checks run before any spot
  // check; the spot check at the node itself sees its values alone.
  const std::size_t i = 1;
  const int e = -3, n = good.degree + 1;
  const auto damaged = [&](int function, int power, double value) {
    detail::CurveFamily f = good;
    f.at(e, i)[function * n + power] = value;
    return f;
  };
  using testing::check_error;
  check_error([&] { gen::verify_family(damaged(0, 0, std::nan("")), 1, 1.0, nullptr); }, ErrorKind::internal,
              {"non-finite table value at lambda = ", "octave -3"});
  check_error([&] { gen::verify_family(damaged(1, 0, -1.0), 1, 1.0, nullptr); }, ErrorKind::internal,
              {"contact radius decreases with c at lambda = "});
  const double P = good.at(e, i)[0];
  check_error([&] { gen::verify_family(damaged(0, 0, P + 0.5), 1, 1e-3, nullptr); }, ErrorKind::internal,
              {"interpolation error ", "above the tolerance 0.001"});
}

// A second fold is not reachable through a spec: the exact curve has exactly one fold at every lambda
// (test_exact sweeps it), so the generator's check_single_fold never refuses a real curve. Its refusal is
// exercised here on the one case the library can construct that fails: a check that samples nothing (no
// sign change of d delta/ds seen: 0 folds).
TEST_CASE("check_single_fold refuses a curve with other than one fold, naming lambda and the count",
          "[reliability][generator]") {
  const MaugisCurve c(1.1);
  CHECK_NOTHROW(c.check_single_fold());
  testing::check_error([&] { c.check_single_fold(0); }, ErrorKind::internal,
                       {"lambda = 1.1:", "the curve has 0 folds, expected exactly one"});
}

namespace {

/// Runs the default generation into `out`; once a stderr line contains `marker`, waits for `ready()` (up to
/// 20 s) and sends `sig`. Returns what the generator did.
RunResult interrupt_generator(
    const std::string& out, const std::string& marker, int sig,
    const std::function<bool()>& ready = [] { return true; }) {
  bool sent = false;
  tools::RunOptions o;
  o.timeout_s = 600;  // a hung generator fails the test instead of stalling the suite
  o.on_stderr_line = [&](const std::string& line) {
    if (sent || line.find(marker) == std::string::npos) return 0;
    const auto t0 = std::chrono::steady_clock::now();
    while (!ready() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    sent = true;
    return sig;
  };
  RunResult r = tools::run_process({generator, "--out", out}, o);
  INFO("stderr: " << r.err);
  CHECK(sent);
  return r;
}

}  // namespace

TEST_CASE("a generator killed mid-run leaves no table and keeps the previous one", "[reliability][generator][slow]") {
  if (generator.empty()) {
    WARN("SKIPPED: this build has no adhroll-generate (ADHROLL_BUILD_GENERATOR=OFF)");
    return;
  }
  for (int sig : {SIGINT, SIGKILL}) {
    for (bool previous : {false, true}) {
      INFO((sig == SIGINT ? "SIGINT" : "SIGKILL")
           << (previous ? ", with a previous good table at --out" : ", no previous file"));
      TempDir dir;
      const std::string out = dir / "table.h5";
      std::vector<unsigned char> before;
      if (previous) {
        fs::copy_file(default_table, out);
        before = read_bytes(out);
      }
      // The first progress line ("adhroll-generate: curves  k/n") comes while the curves are being built,
      // seconds before anything is written.
      const RunResult r = interrupt_generator(out, "curves", sig);
      CHECK(r.signal == sig);
      if (previous) {
        REQUIRE(fs::exists(out));
        CHECK(read_bytes(out) == before);  // byte-identical
      } else {
        CHECK_FALSE(fs::exists(out));
      }
      CHECK(temp_files(dir.path()).empty());  // stopped before the write phase: no temporary file either
    }
  }
}

namespace {

/// Starts the default generation over a previous good table, waits until the temporary file appears
/// (the write phase, which lasts a few hundred ms for the default table), then sends `sig`.
void kill_while_writing(int sig) {
  TempDir dir;
  const std::string out = dir / "table.h5";
  fs::copy_file(default_table, out);
  const std::vector<unsigned char> before = read_bytes(out);
  struct stat st {};
  ::stat(out.c_str(), &st);
  const ino_t old_inode = st.st_ino;
  bool hit = false;
  // The summary line ("... spot checks ...") is printed just before the temporary file is created. Stop
  // waiting if the generator finished first (its rename replaced --out).
  const auto ready = [&] {
    hit = !temp_files(dir.path()).empty();
    struct stat now {};
    return hit || (::stat(out.c_str(), &now) == 0 && now.st_ino != old_inode);
  };
  const RunResult r = interrupt_generator(out, "spot checks", sig, ready);
  CHECK(hit);  // the signal arrived while the temporary file existed (mid-write)
  REQUIRE(fs::exists(out));
  const std::vector<unsigned char> after = read_bytes(out);
  if (hit) {
    CHECK(r.signal == sig);
    CHECK(after == before);  // the rename comes only after the write and a full re-validation
  } else if (after != before) {
    CHECK_NOTHROW(AsperityTable::open(out));  // it finished first: the new table must be complete
  }
  // After SIGINT the generator removes its temporary file; after SIGKILL it cannot (acceptable).
  if (sig == SIGINT) CHECK(temp_files(dir.path()).empty());
}

}  // namespace

TEST_CASE("a generator interrupted (SIGINT) while writing keeps the old table and removes its temporary file",
          "[reliability][generator][slow]") {
  if (generator.empty()) {
    WARN("SKIPPED: this build has no adhroll-generate (ADHROLL_BUILD_GENERATOR=OFF)");
    return;
  }
  kill_while_writing(SIGINT);
}

TEST_CASE("a generator killed (SIGKILL) while writing keeps the old table", "[reliability][generator][slow]") {
  if (generator.empty()) {
    WARN("SKIPPED: this build has no adhroll-generate (ADHROLL_BUILD_GENERATOR=OFF)");
    return;
  }
  kill_while_writing(SIGKILL);
}
