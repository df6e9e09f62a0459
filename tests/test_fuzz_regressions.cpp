// The fuzzers' findings, replayed through the fuzz targets' own entry points (fuzz/entry_points.hpp). Each
// file in fuzz/regressions/<target>/ is an input that once crashed or broke the policy; the seeds of
// fuzz/corpus/cli_args/ are replayed too. Run under the asan preset, these catch memory errors again.
// Tags [reliability][fuzz].
//
// Paths come from CMake: ADHROLL_CLI (the built adhroll), ADHROLL_DEFAULT_TABLE_PATH, ADHROLL_FUZZ_DIR (fuzz/).
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "commands.hpp"      // runtime/cli: adhroll::cli::run
#include "entry_points.hpp"  // fuzz/: what the fuzz targets do with one input
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::read_bytes;
using adhroll::testing::run_program;
using adhroll::testing::RunResult;
using adhroll::testing::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string cli_exe = ADHROLL_CLI;

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> v;
  if (!fs::is_directory(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string().rfind("README", 0) != 0) v.push_back(e.path().string());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST_CASE("fuzz findings: table images are rejected, or load and evaluate to finite numbers",
          "[reliability][fuzz][table]") {
  std::vector<std::string> files = files_in(std::string(ADHROLL_FUZZ_DIR) + "/regressions/table_image");
  REQUIRE_FALSE(files.empty());
  // HDF5's own out-of-bounds reads (fuzz/findings/hdf5/): safe to replay now that the loader refuses
  // pre-1.8 superblocks before HDF5 parses them; under ASan a regression there aborts this test.
  for (const std::string& f : files_in(std::string(ADHROLL_FUZZ_DIR) + "/findings/hdf5"))
    if (fs::path(f).filename().string().rfind("heap-overflow-", 0) == 0) files.push_back(f);
  for (const std::string& f : files) {
    INFO("replaying " << f);
    const std::vector<unsigned char> b = read_bytes(f);
    adhroll::fuzz::TableOutcome o;
    REQUIRE_NOTHROW(o = adhroll::fuzz::load_and_evaluate(b.data(), b.size()));
    if (!o.loaded) CHECK(static_cast<int>(o.kind) == static_cast<int>(ErrorKind::bad_table));
    INFO("non-finite value " << o.value << " at " << o.where);
    CHECK_FALSE(o.non_finite);
  }
}

TEST_CASE("fuzz findings and seeds: argument vectors give JSON (or help) or adhroll::Error",
          "[reliability][fuzz][cli]") {
  TempDir sandbox;
  adhroll::fuzz::make_cli_sandbox(sandbox.path(), ADHROLL_DEFAULT_TABLE_PATH);
  std::vector<std::string> files = files_in(std::string(ADHROLL_FUZZ_DIR) + "/regressions/cli_args");
  const std::vector<std::string> seeds = files_in(std::string(ADHROLL_FUZZ_DIR) + "/corpus/cli_args");
  files.insert(files.end(), seeds.begin(), seeds.end());
  REQUIRE(files.size() >= seeds.size());
  REQUIRE_FALSE(seeds.empty());
  for (const std::string& f : files) {
    INFO("replaying " << f);
    const std::vector<unsigned char> b = read_bytes(f);
    std::vector<std::string> args;
    if (!adhroll::fuzz::cli_args(b.data(), b.size(), sandbox.path(), args)) continue;
    if (fs::path(f).filename().string().rfind("timeout-", 0) == 0) {
      // A hang: replayed through the built tool with a time limit, so that the suite cannot hang. Valid
      // queries answer in well under a second; 60 s leaves room for a loaded machine and sanitizers.
      const RunResult r = run_program(cli_exe, std::vector<std::string>(args.begin() + 1, args.end()), 60.0);
      CHECK_FALSE(r.timed_out);
      CHECK(r.signal == 0);
      CHECK((r.exit_code == 0 || r.exit_code == 1 || r.exit_code == 2));
      continue;
    }
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    try {
      const adhroll::cli::Output out = adhroll::cli::run(static_cast<int>(args.size()), argv.data());
      CHECK(adhroll::fuzz::is_valid_output(out.text, out.json));
    } catch (const adhroll::Error&) {
      SUCCEED("rejected with adhroll::Error");
    } catch (const std::exception& e) {
      FAIL_CHECK("not an adhroll::Error: " << e.what());
    }
  }
}

// Found by fuzz_table_image (fuzz/regressions/table_image/oom-huge-dataset-dims.h5): a 57 KB file whose
// /grid/c_r claims ~2^28 values. The loader sized its buffer from the claimed dimensions before checking
// them against the grid axes (or the bytes actually stored), so the release build spent ~20 s and 1.6 GB
// before rejecting it. The default 10 MB table loads in ~25-35 MB; 256 MB is far above any legitimate
// need for a 57 KB file, and 30 s far above the milliseconds a rejection takes.
TEST_CASE("a small corrupt file cannot make the loader allocate gigabytes", "[reliability][fuzz][table]") {
  const std::string f = std::string(ADHROLL_FUZZ_DIR) + "/regressions/table_image/oom-huge-dataset-dims.h5";
  REQUIRE(fs::exists(f));
  const RunResult r = run_program(cli_exe, {"info", "--table", f}, 30.0);
  INFO("stderr: " << r.err);
  CHECK_FALSE(r.timed_out);
  CHECK(r.exit_code == 2);
  CHECK(r.max_rss_kb < 256 * 1024);
}

// Found by fuzz_table_image (fuzz/findings/hdf5/runaway-local-heap.h5): a 19 KB file with a corrupt
// group local heap. HDF5 1.10.8 itself (H5Lexists -> H5G__stab_lookup -> H5HL_protect) then allocates
// without end (~130 MB/s; 7.8 GB after 60 s). The bug is HDF5's, but `adhroll info --table F` is what
// eats the memory; the fix on adhroll's side is to make HDF5 verify metadata checksums (see the
// reliability report). The child is killed after 5 s (by then it holds ~1.5 GB); a rejection takes ms.
TEST_CASE("a corrupt group heap cannot make the loader run away", "[reliability][fuzz][table][hdf5]") {
  const std::string f = std::string(ADHROLL_FUZZ_DIR) + "/findings/hdf5/runaway-local-heap.h5";
  REQUIRE(fs::exists(f));
  const RunResult r = run_program(cli_exe, {"info", "--table", f}, 5.0);
  INFO("stderr: " << r.err << "\npeak RSS: " << r.max_rss_kb << " KB");
  CHECK_FALSE(r.timed_out);
  CHECK(r.exit_code == 2);
  CHECK(r.max_rss_kb < 256 * 1024);  // as above: the default table needs ~25-35 MB
}

// Found by fuzz_cli_args (fuzz/regressions/cli_args/cylinder-few-asperities-load): with N = 12 and
// rho/R = 0.01 no neighbour can ever interact (2 sin^2(pi/12) = 0.134 > c_max/R = 0.1), and the inverse's
// lower-bound band for the left side read s_[2] of a 2-element table (heap-buffer-overflow under ASan;
// a silently garbage bound otherwise). The root must be the one state P(c) = target.
TEST_CASE("a cylinder with no interacting neighbours inverts its load", "[reliability][fuzz][cylinder]") {
  const Geometry geom{0.01, 12};
  const BasicCylinder<TableAsperity> cyl(AsperityTable::embedded().asperity(0.01, 0.2), geom);
  REQUIRE(cyl.counts(cyl.max_c_over_R()).N_r == 0);
  const LoadSolutions s = cyl.solve_load(1e-4);
  REQUIRE(s.c_over_R.size() == 1);
  // Roots converge to ~2e-15 relative in c (cylinder.hpp); P is smooth there, so 1e-9 relative in P is
  // a loose bound that only a wrong root would miss.
  CHECK(cyl.load_over_EstarR2(s.c_over_R[0]) == Approx(1e-4).epsilon(1e-9));
  const ExactCylinder ecyl(ExactAsperity(Material(0.01, 0.2)), geom);
  CHECK(ecyl.solve_load(1e-4).c_over_R.size() == 1);
}
