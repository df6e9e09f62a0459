// Reliability: bad input everywhere (library and CLI), corrupt tables (file, file image, CLI), an
// interrupted generator, and the fuzzers' findings replayed. Tags [reliability] plus [input], [cli],
// [table][corrupt], [generator][slow], [fuzz].
//
// Paths come from CMake: ADHROLL_CLI (build/.../adhroll), ADHROLL_GENERATE (adhroll-generate),
// ADHROLL_DEFAULT_TABLE_PATH (tables/default.h5), ADHROLL_FUZZ_DIR (fuzz/).
#include <catch2/catch.hpp>

#include <hdf5.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/schema.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "commands.hpp"       // runtime/cli: adhroll::cli::run
#include "entry_points.hpp"   // fuzz/: what the fuzz targets do with one input
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::RunResult;
using adhroll::testing::TempDir;
using adhroll::testing::read_bytes;
using adhroll::testing::run_program;
using adhroll::testing::write_bytes;
namespace fs = std::filesystem;

namespace {

const double nan_ = std::numeric_limits<double>::quiet_NaN();
const double inf_ = std::numeric_limits<double>::infinity();

const std::string cli_exe = ADHROLL_CLI;
const std::string default_table = ADHROLL_DEFAULT_TABLE_PATH;

/// Runs `call`, which must throw adhroll::Error of `kind` whose message contains every needle.
void check_error(const std::function<void()>& call, ErrorKind kind, const std::vector<std::string>& needles) {
  CHECK_THROWS_AS(call(), adhroll::Error);
  try {
    call();
  } catch (const adhroll::Error& e) {
    const std::string what = e.what();
    INFO("message: " << what);
    CHECK(static_cast<int>(e.kind()) == static_cast<int>(kind));
    for (const std::string& n : needles) CHECK_THAT(what, Catch::Matchers::Contains(n));
  } catch (...) {
    // CHECK_THROWS_AS above already reported the wrong type.
  }
}

std::string strip_spaces(const std::string& s) {
  std::string o;
  for (char ch : s)
    if (ch != ' ' && ch != '\n' && ch != '\t' && ch != '\r') o += ch;
  return o;
}

}  // namespace

// =====================================================================================================
// 1. Bad input through the library.

TEST_CASE("every bad parameter raises adhroll::Error naming the value", "[reliability][input]") {
  const Material good(0.01, 0.1);
  const ExactAsperity ex(good);
  const Asperity tab = TableSet::embedded().asperity(0.01, 0.1);
  const Geometry geom{0.01, 1000};
  const ExactCylinder ecyl(ex, geom);
  const BasicCylinder<Asperity> tcyl(tab, geom);
  const MaugisCurve curve(1.0);
  const double c_max = ecyl.max_c_over_R();

  struct Case {
    std::string name;
    std::function<void()> call;
    ErrorKind kind;
    std::vector<std::string> needles;
  };
  const ErrorKind arg = ErrorKind::bad_argument;
  std::vector<Case> cases;
  const std::vector<std::pair<double, std::string>> not_positive = {
      {nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}, {0.0, "0 is invalid"}, {-1e-3, "-0.001"}};
  // Material: gamma/(p0 rho) and p0/E* must be finite and > 0.
  for (const auto& [v, text] : not_positive) {
    cases.push_back({"Material gamma = " + text, [v = v] { Material(v, 0.1); }, arg, {"gamma/(p0 rho) = " + text}});
    cases.push_back({"Material p0 = " + text, [v = v] { Material(0.01, v); }, arg, {"p0/E* = " + text}});
    cases.push_back({"ExactAsperity gamma = " + text, [v = v] { ExactAsperity(Material(v, 0.1)); }, arg, {"gamma/(p0 rho) = " + text}});
    cases.push_back({"TableSet::asperity gamma = " + text, [v = v] { (void)TableSet::embedded().asperity(v, 0.1); }, arg,
                     {"gamma/(p0 rho) = " + text}});
    cases.push_back({"TableSet::asperity p0 = " + text, [v = v] { (void)TableSet::embedded().asperity(0.01, v); }, arg,
                     {"p0/E* = " + text}});
    cases.push_back({"TableSet::asperity (exact fallback) p0 = " + text,
                     [v = v] { (void)TableSet::embedded().asperity(0.01, v, Fallback::exact); }, arg, {"p0/E* = " + text}});
    cases.push_back({"Gaussian sigma/R = " + text,
                     [&ecyl, v = v] { (void)ecyl.moment_over_EstarR3(0.0, GaussianHeights{v}); }, arg, {"sigma/R = " + text}});
    cases.push_back({"MaugisCurve lambda = " + text, [v = v] { MaugisCurve c(v); }, arg, {"lambda = " + text}});
  }
  cases.push_back({"Material overflowing lambda", [] { Material(1e-300, 1e300); }, arg, {"e-300", "outside double range"}});
  // Outside the table's domain (no fallback): out_of_domain, naming the value and the domain.
  cases.push_back({"table gamma below the domain", [] { (void)TableSet::embedded().asperity(1e-9, 0.1); },
                   ErrorKind::out_of_domain, {"gamma/(p0 rho) = 1.0000000000000001e-09", "outside the table's domain"}});
  cases.push_back({"table p0 above the domain", [] { (void)TableSet::embedded().asperity(0.01, 2.0); },
                   ErrorKind::out_of_domain, {"p0/E* = 2", "outside the table's domain"}});
  // Penetrations: finite and <= 10 rho (the supported max).
  const std::vector<std::pair<double, std::string>> bad_c = {
      {nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}, {10.5, "10.5"}, {1e300, "1.0000000000000001e+300"}};
  for (const auto& [v, text] : bad_c) {
    cases.push_back({"ExactAsperity::approach c = " + text, [&ex, v = v] { (void)ex.approach(v); }, arg, {"c/rho = " + text, "10]"}});
    cases.push_back({"ExactAsperity::withdrawal c = " + text, [&ex, v = v] { (void)ex.withdrawal(v); }, arg, {"c/rho = " + text}});
    cases.push_back({"Asperity::approach c = " + text, [&tab, v = v] { (void)tab.approach(v); }, arg, {"c/rho = " + text, "10]"}});
    cases.push_back({"Asperity::withdrawal c = " + text, [&tab, v = v] { (void)tab.withdrawal(v); }, arg, {"c/rho = " + text}});
    cases.push_back({"Asperity::q_l c = " + text, [&tab, v = v] { (void)tab.q_l(v); }, arg, {"c/rho = " + text}});
  }
  cases.push_back({"Asperity just above 10 rho", [&tab] { (void)tab.approach(std::nextafter(10.0, 11.0)); }, arg, {"c/rho = 10.000000000000002"}});
  cases.push_back({"ExactAsperity::pressure r = nan", [&ex] { (void)ex.pressure(ex.approach(0.1), nan_); }, arg, {"r/rho = nan"}});
  cases.push_back({"MaugisCurve::stable delta = nan", [&curve] { (void)curve.stable(nan_); }, arg, {"c/D = nan"}});
  cases.push_back({"MaugisCurve::stable below the fold", [&curve] { (void)curve.stable(curve.delta_l() - 1.0); }, arg, {"below the jump-out"}});
  cases.push_back({"Asperity batch with a nan", [&tab] {
                     const double c[4] = {0.1, 0.2, nan_, 0.3};
                     double q[4], a[4];
                     tab.approach(c, 4, q, a);
                   }, arg, {"c/rho = nan"}});
  cases.push_back({"Asperity batch with a null input", [&tab] {
                     double q[3];
                     tab.withdrawal(nullptr, 3, q, nullptr);
                   }, arg, {"null"}});
  // Geometry: 0 < rho/R < 1, 1 <= N <= max_N.
  const std::vector<std::pair<double, std::string>> bad_rho = {
      {nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}, {0.0, "0 is outside"}, {-0.01, "-0.01"}, {1.0, "1 is outside"}, {1.5, "1.5"}};
  for (const auto& [v, text] : bad_rho) {
    cases.push_back({"Geometry rho/R = " + text, [v = v] { validate(Geometry{v, 100}); }, arg, {"rho/R = " + text, "(0, 1)"}});
    cases.push_back({"ExactCylinder rho/R = " + text, [&ex, v = v] { ExactCylinder c(ex, Geometry{v, 100}); }, arg, {"rho/R = " + text}});
  }
  for (long long n : {0LL, -5LL, Geometry::max_N + 1}) {
    const std::string text = std::to_string(n);
    cases.push_back({"Geometry N = " + text, [n] { validate(Geometry{0.01, n}); }, arg, {"N = " + text, "[1, 10000000]"}});
    cases.push_back({"table cylinder N = " + text, [&tab, n] { BasicCylinder<Asperity> c(tab, Geometry{0.01, n}); }, arg, {"N = " + text}});
  }
  // Cylinder queries: c/R finite and <= max_c_over_R; loads finite.
  const std::vector<std::pair<double, std::string>> bad_cR = {
      {nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}, {2.0 * c_max, detail::format_double(2.0 * c_max)}};
  for (const auto& [v, text] : bad_cR) {
    cases.push_back({"ExactCylinder::load c/R = " + text, [&ecyl, v = v] { (void)ecyl.load_over_EstarR2(v); }, arg, {"c/R = " + text}});
    cases.push_back({"table cylinder state c/R = " + text, [&tcyl, v = v] { (void)tcyl.state(v); }, arg, {"c/R = " + text}});
    cases.push_back({"ExactCylinder::moment c/R = " + text, [&ecyl, v = v] { (void)ecyl.moment_over_EstarR3(v); }, arg, {"c/R = " + text}});
  }
  cases.push_back({"table cylinder profile c/R = nan", [&tcyl] { (void)tcyl.profile(nan_); }, arg, {"c/R = nan"}});
  cases.push_back({"table cylinder counts c/R = inf", [&tcyl] { (void)tcyl.counts(inf_); }, arg, {"c/R = inf"}});
  for (const auto& [v, text] : std::vector<std::pair<double, std::string>>{{nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}}) {
    cases.push_back({"ExactCylinder::solve_load P = " + text, [&ecyl, v = v] { (void)ecyl.solve_load(v); }, arg, {"P/(E* R^2) = " + text}});
    cases.push_back({"table cylinder solve_load P = " + text, [&tcyl, v = v] { (void)tcyl.solve_load(v); }, arg, {"P/(E* R^2) = " + text}});
  }
  // Files.
  cases.push_back({"TableSet::open of a missing file", [] { (void)TableSet::open("/nonexistent/adhroll/table.h5"); },
                   ErrorKind::bad_table, {"/nonexistent/adhroll/table.h5", "does not exist"}});
  cases.push_back({"TableSet::open of a directory", [] { (void)TableSet::open("/"); }, ErrorKind::bad_table, {"is a directory"}});
  cases.push_back({"TableSet::from_image of nothing", [] { (void)TableSet::from_image(nullptr, 0, "img:empty"); },
                   ErrorKind::bad_table, {"img:empty", "empty file image"}});

  REQUIRE(cases.size() >= 50);
  for (const Case& c : cases) {
    INFO("case: " << c.name);
    check_error(c.call, c.kind, c.needles);
  }
}

TEST_CASE("a rejected batch writes nothing", "[reliability][input]") {
  const Asperity tab = TableSet::embedded().asperity(0.01, 0.1);
  const double c[4] = {0.1, 0.2, 0.3, 11.0};
  double q[4] = {-7, -7, -7, -7}, a[4] = {-7, -7, -7, -7};
  REQUIRE_THROWS_AS(tab.approach(c, 4, q, a), adhroll::Error);
  REQUIRE_THROWS_AS(tab.withdrawal(c, 4, q, a), adhroll::Error);
  for (int i = 0; i < 4; ++i) {
    CHECK(q[i] == -7.0);  // untouched sentinel: validation precedes every write
    CHECK(a[i] == -7.0);
  }
}

TEST_CASE("a load that no state reaches is no solution, not an error", "[reliability][input][cylinder]") {
  const ExactAsperity ex(Material(0.01, 0.1));
  const Geometry geom{0.01, 1000};
  const ExactCylinder ecyl(ex, geom);
  const BasicCylinder<Asperity> tcyl(TableSet::embedded().asperity(0.01, 0.1), geom);
  // P(c_max) bounds P from above (a sum of rising terms dominates there); 10x that and far below the
  // most negative possible sum (N asperities at the pull-off) are both unreachable.
  const double p_top = ecyl.load_over_EstarR2(ecyl.max_c_over_R());
  const double n_pull = static_cast<double>(geom.N) * ex.pull_off() * geom.rho_over_R * geom.rho_over_R;
  REQUIRE(p_top > 0);
  REQUIRE(n_pull < 0);
  for (double target : {10.0 * p_top + 1.0, 10.0 * n_pull - 1.0}) {
    INFO("target P/(E* R^2) = " << target);
    LoadSolutions s;
    REQUIRE_NOTHROW(s = ecyl.solve_load(target));
    CHECK(s.c_over_R.empty());
    CHECK(s.gaps.empty());
    REQUIRE_NOTHROW(s = tcyl.solve_load(target));
    CHECK(s.c_over_R.empty());
    CHECK(s.gaps.empty());
  }
}

// =====================================================================================================
// 1b. Bad input through the CLI.

namespace {

struct CliCase {
  std::string name;
  std::vector<std::string> args;
  int exit_code;
  std::vector<std::string> needles;  // each must appear on stderr
};

void run_cli_cases(const std::vector<CliCase>& cases) {
  for (const CliCase& c : cases) {
    std::string cmdline;
    for (const auto& a : c.args) cmdline += " '" + a + "'";
    INFO("case: " << c.name << "\n  adhroll" << cmdline);
    const RunResult r = run_program(cli_exe, c.args);
    INFO("stdout: " << r.out << "\nstderr: " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == c.exit_code);
    CHECK(r.out.empty());
    CHECK_FALSE(r.err.empty());
    for (const std::string& n : c.needles) CHECK_THAT(r.err, Catch::Matchers::Contains(n));
  }
}

/// `base` with the value of `flag` replaced (or appended if absent).
std::vector<std::string> with(std::vector<std::string> base, const std::string& flag, const std::string& value) {
  for (std::size_t i = 0; i + 1 < base.size(); ++i)
    if (base[i] == flag) {
      base[i + 1] = value;
      return base;
    }
  base.push_back(flag);
  base.push_back(value);
  return base;
}

std::vector<std::string> without(std::vector<std::string> base, const std::string& flag) {
  for (std::size_t i = 0; i + 1 < base.size(); ++i)
    if (base[i] == flag) {
      base.erase(base.begin() + static_cast<long>(i), base.begin() + static_cast<long>(i) + 2);
      break;
    }
  return base;
}

}  // namespace

TEST_CASE("adhroll: bad input exits 1, a bad table path exits 2, stderr only", "[reliability][input][cli]") {
  TempDir tmp;
  const std::vector<std::string> asp = {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "0.5"};
  const std::vector<std::string> asp_exact = with(asp, "--source", "exact");
  std::vector<CliCase> cases;
  // Every numeric flag: NaN, +-inf, non-numbers, empty, out of double range, trailing junk.
  for (const std::string flag : {"--gamma", "--p0", "--c"}) {
    for (const std::string v : {"nan", "NaN", "inf", "-inf", "abc", "", "1e999", "0.5x"}) {
      cases.push_back({flag + " " + v, with(asp, flag, v), 1, {flag, v.empty() ? "empty value" : "'" + v + "'"}});
    }
    cases.push_back({flag + " nan (exact)", with(asp_exact, flag, "nan"), 1, {flag, "'nan'"}});
  }
  // Zero and negative parameters reach the library's checks.
  cases.push_back({"--gamma 0", with(asp, "--gamma", "0"), 1, {"gamma/(p0 rho) = 0 "}});
  cases.push_back({"--gamma -1", with(asp, "--gamma", "-1"), 1, {"gamma/(p0 rho) = -1 "}});
  cases.push_back({"--p0 0 (exact)", with(asp_exact, "--p0", "0"), 1, {"p0/E* = 0 "}});
  cases.push_back({"--p0 -0.1 (exact)", with(asp_exact, "--p0", "-0.1"), 1, {"p0/E* = -0.10000000000000001"}});
  // c above the supported max (10 rho), alone or in a list.
  cases.push_back({"--c 10.5", with(asp, "--c", "10.5"), 1, {"c/rho = 10.5", "10]"}});
  cases.push_back({"--c 1e6 (exact)", with(asp_exact, "--c", "1e6"), 1, {"c/rho = 1000000"}});
  cases.push_back({"--c list with 11", with(asp, "--c", "0.1,0.2,11"), 1, {"c/rho = 11"}});
  cases.push_back({"--c list with nan", with(asp, "--c", "0.1,nan"), 1, {"'nan'"}});
  cases.push_back({"--c list with an empty item", with(asp, "--c", "0.1,,0.2"), 1, {"--c", "empty value"}});
  cases.push_back({"--c list with a trailing comma", with(asp, "--c", "0.1,"), 1, {"--c", "empty value"}});
  cases.push_back({"--c=nan inline", {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c=nan"}, 1, {"--c", "'nan'"}});
  // Outside the table's domain: bad input (1), with the domain named.
  cases.push_back({"gamma below the table", with(asp, "--gamma", "1e-9"), 1, {"outside the table's domain"}});
  // Usage errors.
  cases.push_back({"missing --gamma", without(asp, "--gamma"), 1, {"missing required --gamma"}});
  cases.push_back({"missing --p0", without(asp, "--p0"), 1, {"missing required --p0"}});
  cases.push_back({"missing --c", without(asp, "--c"), 1, {"missing required --c"}});
  cases.push_back({"missing value at the end", {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c"}, 1, {"--c needs a value"}});
  cases.push_back({"unknown flag", with(asp, "--bogus", "1"), 1, {"unknown flag --bogus"}});
  cases.push_back({"unknown switch", {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "0.5", "--profile"}, 1, {"--profile"}});
  cases.push_back({"a single-dash flag", {"asperity", "-gamma", "0.01", "--p0", "0.1", "--c", "0.5"}, 1, {"'-gamma'"}});
  cases.push_back({"a stray positional", {"asperity", "stray", "--gamma", "0.01", "--p0", "0.1", "--c", "0.5"}, 1, {"'stray'"}});
  cases.push_back({"a repeated flag", {"asperity", "--gamma", "0.01", "--gamma", "0.02", "--p0", "0.1", "--c", "0.5"}, 1, {"--gamma given twice"}});
  cases.push_back({"--source bogus", with(asp, "--source", "bogus"), 1, {"'bogus'"}});
  cases.push_back({"--table with --source exact", with(asp_exact, "--table", default_table), 1, {"--table"}});
  cases.push_back({"unknown command", {"frobnicate"}, 1, {"unknown command 'frobnicate'"}});
  cases.push_back({"empty command", {""}, 1, {"unknown command ''"}});
  cases.push_back({"no command", {}, 1, {"usage"}});
  cases.push_back({"info: unknown flag", {"info", "--gamma", "1"}, 1, {"unknown flag --gamma"}});
  cases.push_back({"info: --table without a value", {"info", "--table"}, 1, {"--table needs a value"}});
  // Bad table paths: exit 2, the path named.
  const std::string missing = tmp / "no-such-table.h5";
  fs::create_directory(tmp / "a-directory.h5");
  cases.push_back({"info --table missing", {"info", "--table", missing}, 2, {missing, "does not exist"}});
  cases.push_back({"asperity --table missing", with(asp, "--table", missing), 2, {missing, "does not exist"}});
  cases.push_back({"info --table directory", {"info", "--table", tmp / "a-directory.h5"}, 2, {"a-directory.h5", "is a directory"}});
  cases.push_back({"asperity --table directory", with(asp, "--table", tmp / "a-directory.h5"), 2, {"is a directory"}});
  cases.push_back({"info --table empty path", {"info", "--table", ""}, 2, {"does not exist"}});
  REQUIRE(cases.size() >= 50);
  run_cli_cases(cases);

  // And the valid form of the same command succeeds (so that the cases above fail for their one reason).
  const RunResult ok = run_program(cli_exe, asp);
  CHECK(ok.exit_code == 0);
  CHECK(ok.err.empty());
  CHECK_THAT(ok.out, Catch::Matchers::StartsWith("{\"lambda\""));
}

TEST_CASE("adhroll: an unreadable table exits 2", "[reliability][input][cli]") {
  TempDir tmp;
  const std::string f = tmp / "unreadable.h5";
  fs::copy_file(default_table, f);
  fs::permissions(f, fs::perms::none);
  if (::access(f.c_str(), R_OK) == 0) {
    WARN("running as root (or with CAP_DAC_OVERRIDE): a mode-000 file is still readable; unreadable-table case skipped");
    return;
  }
  const RunResult r = run_program(cli_exe, {"info", "--table", f});
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains("is not readable"));
  CHECK_THROWS_AS(TableSet::open(f), adhroll::Error);
}

TEST_CASE("adhroll cylinder: bad input exits 1, an unreachable load is no solution", "[reliability][input][cli][cylinder]") {
  {
    const RunResult probe = run_program(cli_exe, {"cylinder"});
    if (probe.err.find("unknown command 'cylinder'") != std::string::npos) {
      WARN("SKIPPED: `adhroll cylinder` does not exist yet (stderr: " << probe.err << "); re-run once it does");
      return;
    }
  }
  const std::vector<std::string> cyl = {"cylinder", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.01", "--N", "1000", "--c", "0.001"};
  const std::vector<std::string> cyl_load = with(without(cyl, "--c"), "--load", "0.001");
  std::vector<CliCase> cases;
  for (const std::string v : {"nan", "inf", "-inf", "abc", ""}) {
    const std::string needle = v.empty() ? "empty value" : v;
    for (const std::string flag : {"--gamma", "--p0", "--rho-over-R", "--N", "--c"})
      cases.push_back({flag + " " + v, with(cyl, flag, v), 1, {flag, needle}});
    cases.push_back({"--load " + v, with(cyl_load, "--load", v), 1, {"--load", needle}});
    cases.push_back({"--sigma-over-R " + v, with(cyl, "--sigma-over-R", v), 1, {"--sigma-over-R", needle}});
  }
  // Geometry out of range: rho/R in (0, 1), N >= 1 whole, sigma > 0.
  for (const std::string v : {"0", "-0.01", "1", "1.5"})
    cases.push_back({"--rho-over-R " + v, with(cyl, "--rho-over-R", v), 1, {"= " + v}});
  for (const std::string v : {"0", "-3", "2.5", "1e13", "20000000"})
    cases.push_back({"--N " + v, with(cyl, "--N", v), 1, {v}});
  for (const std::string v : {"0", "-0.001"})
    cases.push_back({"--sigma-over-R " + v, with(cyl, "--sigma-over-R", v), 1, {"= " + v}});
  cases.push_back({"--gamma 0", with(cyl, "--gamma", "0"), 1, {"= 0"}});
  cases.push_back({"--p0 -1", with(cyl, "--p0", "-1"), 1, {"= -1"}});
  // c above the supported max: 10 rho = 0.1 R here.
  cases.push_back({"--c above 10 rho", with(cyl, "--c", "0.5"), 1, {"0.5"}});
  cases.push_back({"--c with --source exact above 10 rho", with(with(cyl, "--source", "exact"), "--c", "0.5"), 1, {"0.5"}});
  // Usage.
  cases.push_back({"both --c and --load", with(cyl, "--load", "0.001"), 1, {"--load"}});
  cases.push_back({"neither --c nor --load", without(cyl, "--c"), 1, {"--c"}});
  cases.push_back({"missing --N", without(cyl, "--N"), 1, {"--N"}});
  cases.push_back({"missing --rho-over-R", without(cyl, "--rho-over-R"), 1, {"--rho-over-R"}});
  cases.push_back({"missing --gamma", without(cyl, "--gamma"), 1, {"--gamma"}});
  cases.push_back({"unknown flag", with(cyl, "--bogus", "1"), 1, {"--bogus"}});
  cases.push_back({"--profile with a value", [&] { auto v = cyl; v.push_back("--profile=yes"); return v; }(), 1, {"--profile"}});
  cases.push_back({"--source bogus", with(cyl, "--source", "bogus"), 1, {"bogus"}});
  cases.push_back({"--N without a value", [&] { auto v = without(cyl, "--N"); v.push_back("--N"); return v; }(), 1, {"--N"}});
  cases.push_back({"--table missing", with(cyl, "--table", "/nonexistent/t.h5"), 2, {"/nonexistent/t.h5"}});
  run_cli_cases(cases);

  // A load no state reaches: exit 0, JSON with no solutions (and no gaps).
  for (const std::string load : {"1e6", "-1e6"}) {
    INFO("--load " << load);
    const RunResult r = run_program(cli_exe, with(cyl_load, "--load", load));
    INFO("stderr: " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 0);
    const std::string j = strip_spaces(r.out);
    CHECK_THAT(j, Catch::Matchers::Contains("\"solutions\":[]"));
    CHECK_THAT(j, Catch::Matchers::Contains("\"gaps\":[]"));
  }
}

// =====================================================================================================
// 2. Corrupt tables.

namespace {

void h5_check(herr_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error("test HDF5 call failed: " + what);
}
hid_t h5_id(hid_t id, const std::string& what) {
  if (id < 0) throw std::runtime_error("test HDF5 call failed: " + what);
  return id;
}

/// A writable HDF5 file for damaging a copy of a table. Every edit of a dataset's values rewrites its
/// checksum (reseal), so that the loader's other checks are what reject it; the checksum itself is tested
/// by the flipped-byte cases.
struct H5Edit {
  hid_t f;
  explicit H5Edit(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    f = h5_id(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open " + path);
  }
  ~H5Edit() { H5Fclose(f); }

  std::vector<hsize_t> dims(const std::string& ds) const {
    const hid_t d = h5_id(H5Dopen2(f, ds.c_str(), H5P_DEFAULT), ds);
    const hid_t s = H5Dget_space(d);
    std::vector<hsize_t> out(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
    H5Sget_simple_extent_dims(s, out.data(), nullptr);
    H5Sclose(s);
    H5Dclose(d);
    return out;
  }
  /// Writes one element (by flat index, row-major) of a floating-point dataset.
  void set_element(const std::string& ds, hsize_t flat, double v) {
    const std::vector<hsize_t> dm = dims(ds);
    std::vector<hsize_t> coord(dm.size());
    for (std::size_t k = dm.size(); k-- > 0;) {
      coord[k] = flat % dm[k];
      flat /= dm[k];
    }
    const hid_t d = h5_id(H5Dopen2(f, ds.c_str(), H5P_DEFAULT), ds);
    const hid_t fs_ = H5Dget_space(d);
    h5_check(H5Sselect_elements(fs_, H5S_SELECT_SET, 1, coord.data()), "select");
    const hsize_t one = 1;
    const hid_t ms = H5Screate_simple(1, &one, nullptr);
    h5_check(H5Dwrite(d, H5T_NATIVE_DOUBLE, ms, fs_, H5P_DEFAULT, &v), "write element of " + ds);
    H5Sclose(ms);
    H5Sclose(fs_);
    H5Dclose(d);
    reseal(ds);
  }
  /// Rewrites the xxh3_64 attribute of a 64-bit float or integer dataset from its current values.
  void reseal(const std::string& ds) {
    const hid_t d = h5_id(H5Dopen2(f, ds.c_str(), H5P_DEFAULT), ds);
    const hid_t t = H5Dget_type(d);
    const bool is_float = H5Tget_class(t) == H5T_FLOAT;
    const bool is_64 = H5Tget_size(t) == 8;
    H5Tclose(t);
    hsize_t n = 1;
    for (hsize_t k : dims(ds)) n *= k;
    std::vector<unsigned char> bytes(static_cast<std::size_t>(n) * 8);
    if (is_64) h5_check(H5Dread(d, is_float ? H5T_NATIVE_DOUBLE : H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()), "read " + ds);
    H5Dclose(d);
    if (is_64) string_attr(ds, detail::schema::attr_checksum, detail::schema::xxh3_64_hex(bytes.data(), bytes.size()));
  }
  void remove(const std::string& link) { h5_check(H5Ldelete(f, link.c_str(), H5P_DEFAULT), "delete " + link); }
  /// Replaces a dataset by one of another shape and type (filled with `fill`).
  void replace(const std::string& ds, const std::vector<hsize_t>& dm, double fill, hid_t file_type = H5T_IEEE_F64LE) {
    remove(ds);
    hsize_t n = 1;
    for (hsize_t d : dm) n *= d;
    std::vector<double> v(static_cast<std::size_t>(n), fill);
    const hid_t s = H5Screate_simple(static_cast<int>(dm.size()), dm.data(), nullptr);
    const hid_t d = h5_id(H5Dcreate2(f, ds.c_str(), file_type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create " + ds);
    h5_check(H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "write " + ds);
    H5Dclose(d);
    H5Sclose(s);
    reseal(ds);
  }
  void remove_attr(const std::string& obj, const std::string& attr) {
    h5_check(H5Adelete_by_name(f, obj.c_str(), attr.c_str(), H5P_DEFAULT), "delete attribute " + attr);
  }
  template <class Write>
  void put_attr(const std::string& obj, const std::string& attr, hid_t type, Write&& write) {
    if (H5Aexists_by_name(f, obj.c_str(), attr.c_str(), H5P_DEFAULT) > 0) remove_attr(obj, attr);
    const hid_t s = H5Screate(H5S_SCALAR);
    const hid_t a = h5_id(H5Acreate_by_name(f, obj.c_str(), attr.c_str(), type, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "create attribute " + attr);
    write(a);
    H5Aclose(a);
    H5Sclose(s);
  }
  void string_attr(const std::string& obj, const std::string& attr, const std::string& value) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, value.size());
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    put_attr(obj, attr, t, [&](hid_t a) { h5_check(H5Awrite(a, t, value.data()), "write " + attr); });
    H5Tclose(t);
  }
  void vlen_string_attr(const std::string& obj, const std::string& attr, const std::string& value) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const char* p = value.c_str();
    put_attr(obj, attr, t, [&](hid_t a) { h5_check(H5Awrite(a, t, &p), "write " + attr); });
    H5Tclose(t);
  }
  void int_attr(const std::string& obj, const std::string& attr, long long v) {
    put_attr(obj, attr, H5T_STD_I64LE, [&](hid_t a) { h5_check(H5Awrite(a, H5T_NATIVE_LLONG, &v), "write " + attr); });
  }
  void double_attr(const std::string& obj, const std::string& attr, double v) {
    put_attr(obj, attr, H5T_IEEE_F64LE, [&](hid_t a) { h5_check(H5Awrite(a, H5T_NATIVE_DOUBLE, &v), "write " + attr); });
  }
};

struct Corruption {
  std::string name;
  std::function<void(const std::string& path)> make;  // writes the damaged file at path
  std::vector<std::string> needles;                   // each must appear in the message (file and image)
  std::vector<std::string> any_of;                    // at least one must appear (if not empty)
};

std::vector<Corruption> corruptions(const TableInfo& good) {
  std::vector<Corruption> v;
  const auto copy_then = [](std::function<void(H5Edit&)> edit) {
    return [edit](const std::string& p) {
      fs::copy_file(default_table, p, fs::copy_options::overwrite_existing);
      H5Edit e(p);
      edit(e);
    };
  };
  const std::vector<std::string> not_hdf5 = {"not an HDF5 file", "not a valid HDF5 file image", "cannot be opened",
                                             "empty file image"};
  // Random bytes, with and without the HDF5 signature in front.
  for (std::size_t n : {1u, 512u, 4096u, 100000u}) {
    v.push_back({"random bytes (" + std::to_string(n) + ")", [n](const std::string& p) {
                   std::mt19937 rng(static_cast<unsigned>(n));
                   std::vector<unsigned char> b(n);
                   for (auto& x : b) x = static_cast<unsigned char>(rng());
                   write_bytes(p, b);
                 }, {}, not_hdf5});
  }
  v.push_back({"HDF5 signature then random bytes", [](const std::string& p) {
                 std::mt19937 rng(7);
                 std::vector<unsigned char> b = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
                 for (int i = 0; i < 4000; ++i) b.push_back(static_cast<unsigned char>(rng()));
                 write_bytes(p, b);
               }, {}, not_hdf5});
  v.push_back({"a text file", [](const std::string& p) {
                 const std::string t = "gamma_bar_min = 1e-05\n";
                 write_bytes(p, reinterpret_cast<const unsigned char*>(t.data()), t.size());
               }, {}, not_hdf5});
  // Truncations.
  const std::size_t size = static_cast<std::size_t>(fs::file_size(default_table));
  for (std::size_t cut : {std::size_t(0), std::size_t(8), std::size_t(100), std::size_t(1000), std::size_t(4096), size / 2,
                          size - 4096, size - 1}) {
    v.push_back({"truncated to " + std::to_string(cut) + " bytes", [cut](const std::string& p) {
                   std::vector<unsigned char> b = read_bytes(default_table);
                   b.resize(cut);
                   write_bytes(p, b);
                 }, {}, not_hdf5});
  }
  // A valid HDF5 file that is not an adhroll table.
  // A foreign HDF5 file in the old format (superblock 0, HDF5's default) and in the 1.8+ format.
  for (const bool modern : {false, true})
  v.push_back({modern ? "an HDF5 1.8-format file with no adhroll attributes" : "an HDF5 file with no adhroll attributes", [modern](const std::string& p) {
                 H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
                 const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
                 if (modern) H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
                 const hid_t f = h5_id(H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "create");
                 H5Pclose(fapl);
                 const hsize_t n = 10;
                 const hid_t s = H5Screate_simple(1, &n, nullptr);
                 const hid_t d = H5Dcreate2(f, "/temperature", H5T_IEEE_F64LE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
                 const std::vector<double> x(10, 300.0);
                 H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, x.data());
                 H5Dclose(d);
                 H5Sclose(s);
                 H5Fclose(f);
               }, {modern ? "missing attribute 'format'" : "superblock version 0"}, {}});
  v.push_back({"format attribute of another format", copy_then([](H5Edit& e) { e.string_attr("/", "format", "netcdf4"); }),
               {"'netcdf4'", "not an adhroll table"}, {}});
  v.push_back({"format attribute as a variable-length string",
               copy_then([](H5Edit& e) { e.vlen_string_attr("/", "format", "adhroll-table"); }), {"'format'", "fixed-length string"}, {}});
  v.push_back({"format attribute as a number", copy_then([](H5Edit& e) { e.double_attr("/", "format", 1.0); }), {"'format'"}, {}});
  // Versions.
  v.push_back({"format_version 1 (the old format)", copy_then([](H5Edit& e) { e.int_attr("/", "format_version", 1); }),
               {"format_version 1 is not supported", "old format", "regenerate"}, {}});
  for (long long ver : {0LL, 3LL, -1LL, 1000000LL})
    v.push_back({"format_version " + std::to_string(ver), copy_then([ver](H5Edit& e) { e.int_attr("/", "format_version", ver); }),
                 {"format_version " + std::to_string(ver) + " is not supported"}, {}});
  v.push_back({"format_version as a string", copy_then([](H5Edit& e) { e.string_attr("/", "format_version", "1"); }),
               {"'format_version'", "not a scalar"}, {}});
  v.push_back({"format_version missing", copy_then([](H5Edit& e) { e.remove_attr("/", "format_version"); }),
               {"missing attribute 'format_version'"}, {}});
  // Spec and its hash.
  v.push_back({"spec modified", copy_then([&good](H5Edit& e) { e.string_attr("/", "spec", good.spec + "curve_nodes = 9\n"); }),
               {"spec_hash " + good.spec_hash, "does not match"}, {}});
  v.push_back({"spec_hash modified", copy_then([](H5Edit& e) { e.string_attr("/", "spec_hash", "0123456789abcdef"); }),
               {"spec_hash 0123456789abcdef", "does not match"}, {}});
  v.push_back({"spec missing", copy_then([](H5Edit& e) { e.remove_attr("/", "spec"); }), {"missing attribute 'spec'"}, {}});
  // Missing datasets and groups.
  for (const std::string ds : {"/grid/gamma_bar", "/grid/p0_bar", "/grid/c_l", "/grid/pull_off", "/family/lambda",
                               "/family/coefficients"})
    v.push_back({"missing " + ds, copy_then([ds](H5Edit& e) { e.remove(ds); }), {"missing dataset '" + ds + "'"}, {}});
  v.push_back({"missing group /family", copy_then([](H5Edit& e) { e.remove("/family"); }), {"missing dataset '/family/"}, {}});
  // Wrong shapes and types.
  const hsize_t ng = good.n_gamma, np = good.n_p0, nl = good.n_lambda, no = good.n_octaves,
                nk = static_cast<hsize_t>(good.octave_degree) + 1;
  v.push_back({"/grid/dw with a wrong shape", copy_then([=](H5Edit& e) { e.replace("/grid/dw", {ng, np + 1}, 1.0); }),
               {"'/grid/dw'", "must have shape"}, {}});
  v.push_back({"/grid/c_r transposed", copy_then([=](H5Edit& e) { e.replace("/grid/c_r", {np, ng}, -0.01); }),
               {"'/grid/c_r'", "must have shape"}, {}});
  v.push_back({"/grid/lambda 1-D", copy_then([=](H5Edit& e) { e.replace("/grid/lambda", {ng * np}, 1.0); }),
               {"'/grid/lambda'", "must have shape"}, {}});
  v.push_back({"/grid/p0_bar 2-D", copy_then([=](H5Edit& e) { e.replace("/grid/p0_bar", {np, 1}, 0.1); }),
               {"'/grid/p0_bar'", "must be 1-D"}, {}});
  v.push_back({"/family/coefficients with 3 functions", copy_then([=](H5Edit& e) { e.replace("/family/coefficients", {no, nl, 3, nk}, 0.0); }),
               {"'/family/coefficients'", "must have shape"}, {}});
  v.push_back({"/family/coefficients with one lambda too few",
               copy_then([=](H5Edit& e) { e.replace("/family/coefficients", {no, nl - 1, 2, nk}, 0.0); }),
               {"'/family/coefficients'", "must have shape"}, {}});
  v.push_back({"/family/coefficients with one octave too few",
               copy_then([=](H5Edit& e) { e.replace("/family/coefficients", {no - 1, nl, 2, nk}, 0.0); }),
               {"'/family/coefficients'", "must have shape"}, {}});
  v.push_back({"/family/coefficients of degree 30", copy_then([=](H5Edit& e) { e.replace("/family/coefficients", {no, nl, 2, 31}, 0.0); }),
               {"'/family/coefficients'", "must have shape"}, {}});
  v.push_back({"/grid/lambda stored as integers", copy_then([=](H5Edit& e) { e.replace("/grid/lambda", {ng, np}, 1.0, H5T_STD_I32LE); }),
               {"'/grid/lambda'", "float"}, {}});
  v.push_back({"nodes_below one too many", copy_then([&good](H5Edit& e) {
                 e.int_attr("/family", "nodes_below", static_cast<long long>(good.n_lambda));
               }), {"'/family/lambda'", "nodes_below + nodes_above"}, {}});
  v.push_back({"nodes_above below a stencil", copy_then([](H5Edit& e) { e.int_attr("/family", "nodes_above", 3); }),
               {"'nodes_above'", "3", "[8, "}, {}});
  v.push_back({"octave_hi out of range", copy_then([](H5Edit& e) { e.int_attr("/family", "octave_hi", 5000); }),
               {"'octave_hi'", "5000"}, {}});
  v.push_back({"octave_hi too low for c_max", copy_then([=](H5Edit& e) {
                 e.int_attr("/family", "octave_hi", -60 + static_cast<long long>(no) - 3);
                 e.replace("/family/coefficients", {no - 3, nl, 2, nk}, 0.0);
               }), {"'/family/coefficients'", "does not reach c_max_over_rho"}, {}});
  // Non-finite values and broken axes.
  v.push_back({"NaN in /family/coefficients", copy_then([](H5Edit& e) { e.set_element("/family/coefficients", 12345, std::nan("")); }),
               {"'/family/coefficients' has a non-finite value at flat index 12345"}, {}});
  v.push_back({"+inf in /family/coefficients (last element)", copy_then([=](H5Edit& e) {
                 e.set_element("/family/coefficients", no * nl * 2 * nk - 1, HUGE_VAL);
               }), {"'/family/coefficients' has a non-finite value at flat index " + std::to_string(no * nl * 2 * nk - 1)}, {}});
  v.push_back({"1e200 in /family/coefficients", copy_then([](H5Edit& e) { e.set_element("/family/coefficients", 777, 1e200); }),
               {"'/family/coefficients'", "implausible value 9.99999", "flat index 777"}, {}});
  v.push_back({"NaN in /grid/c_l", copy_then([=](H5Edit& e) { e.set_element("/grid/c_l", 3 * np + 4, std::nan("")); }),
               {"'/grid/c_l' has a non-finite value at flat index " + std::to_string(3 * np + 4)}, {}});
  v.push_back({"-inf in /grid/dw", copy_then([](H5Edit& e) { e.set_element("/grid/dw", 0, -HUGE_VAL); }),
               {"'/grid/dw' has a non-finite value at flat index 0"}, {}});
  v.push_back({"NaN in /grid/gamma_bar", copy_then([](H5Edit& e) { e.set_element("/grid/gamma_bar", 1, std::nan("")); }),
               {"'/grid/gamma_bar' has a non-finite value at flat index 1"}, {}});
  v.push_back({"NaN in /family/lambda", copy_then([](H5Edit& e) { e.set_element("/family/lambda", 2, std::nan("")); }),
               {"'/family/lambda' has a non-finite value at flat index 2"}, {}});
  v.push_back({"/grid/p0_bar not increasing", copy_then([](H5Edit& e) { e.set_element("/grid/p0_bar", 1, 1e-9); }),
               {"'/grid/p0_bar' is not strictly increasing at index 1"}, {}});
  v.push_back({"/grid/gamma_bar negative", copy_then([](H5Edit& e) { e.set_element("/grid/gamma_bar", 0, -1.0); }),
               {"'/grid/gamma_bar' starts at -1"}, {}});
  v.push_back({"/family/lambda node off its xi grid", copy_then([](H5Edit& e) { e.set_element("/family/lambda", 3, 0.5); }),
               {"'/family/lambda' node 3 = 0.5", "is not at xi"}, {}});
  v.push_back({"/family/lambda node 0 not lambda_1", copy_then([](H5Edit& e) { e.set_element("/family/lambda", 0, 0.9); }),
               {"node 0 of '/family/lambda'", "fold switch"}, {}});
  // Attributes of the family and the domain.
  v.push_back({"xi_step negative", copy_then([](H5Edit& e) { e.double_attr("/family", "xi_step", -0.01); }),
               {"'xi_step'", "-0.01"}, {}});
  v.push_back({"xi_step NaN", copy_then([](H5Edit& e) { e.double_attr("/family", "xi_step", std::nan("")); }),
               {"'xi_step'", "nan"}, {}});
  v.push_back({"xi_step changed", copy_then([](H5Edit& e) { e.double_attr("/family", "xi_step", 0.2); }),
               {"'/family/lambda'", "is not at xi"}, {}});
  v.push_back({"xi_step missing", copy_then([](H5Edit& e) { e.remove_attr("/family", "xi_step"); }),
               {"missing attribute 'xi_step' on '/family'"}, {}});
  v.push_back({"lambda_1 out of range", copy_then([](H5Edit& e) { e.double_attr("/family", "lambda_1", 70.0); }),
               {"'lambda_1'", "70"}, {}});
  v.push_back({"octave_lo changed", copy_then([](H5Edit& e) { e.int_attr("/family", "octave_lo", -50); }),
               {"'octave_lo'", "-50", "[-60, -60]"}, {}});
  v.push_back({"c_max_over_rho above 10", copy_then([](H5Edit& e) { e.double_attr("/", "c_max_over_rho", 20.0); }),
               {"'c_max_over_rho'"}, {}});
  v.push_back({"c_max_over_rho NaN", copy_then([](H5Edit& e) { e.double_attr("/", "c_max_over_rho", std::nan("")); }),
               {"'c_max_over_rho'"}, {}});
  return v;
}

}  // namespace

TEST_CASE("every corrupt table is rejected as bad_table by open, from_image and the CLI (exit 2)",
          "[reliability][table][corrupt]") {
  TempDir tmp;
  const TableInfo good = TableSet::open(default_table).info();
  const std::vector<Corruption> cs = corruptions(good);
  REQUIRE(cs.size() >= 50);
  int i = 0;
  for (const Corruption& c : cs) {
    const std::string path = tmp / ("corrupt-" + std::to_string(i++) + ".h5");
    INFO("corruption: " << c.name << " (" << path << ")");
    REQUIRE_NOTHROW(c.make(path));
    const std::vector<unsigned char> bytes = read_bytes(path);
    const std::string image_name = "image:" + c.name;
    const auto check_message = [&](const std::string& what, const std::string& source) {
      INFO("message: " << what);
      CHECK_THAT(what, Catch::Matchers::Contains(source));  // names the file (or image)
      for (const std::string& n : c.needles) CHECK_THAT(what, Catch::Matchers::Contains(n));
      if (!c.any_of.empty()) {
        bool found = false;
        for (const std::string& n : c.any_of) found = found || what.find(n) != std::string::npos;
        CHECK(found);
      }
    };
    // Nothing half-loaded: a TableSet that held a good table still holds it after a failed load.
    TableSet t = TableSet::embedded();
    for (int via = 0; via < 2; ++via) {
      INFO((via == 0 ? "TableSet::open" : "TableSet::from_image"));
      bool threw = false;
      try {
        t = via == 0 ? TableSet::open(path) : TableSet::from_image(bytes.data(), bytes.size(), image_name);
      } catch (const adhroll::Error& e) {
        threw = true;
        CHECK(static_cast<int>(e.kind()) == static_cast<int>(ErrorKind::bad_table));
        check_message(e.what(), via == 0 ? path : image_name);
      } catch (const std::exception& e) {
        FAIL_CHECK("not an adhroll::Error: " << e.what());
        threw = true;
      }
      CHECK(threw);
      CHECK(t.info().source == "embedded:default");
    }
    const RunResult r = run_program(cli_exe, {"info", "--table", path});
    INFO("stderr: " << r.err);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK(r.out.empty());
    check_message(r.err, path);
  }
  // No HDF5 object (file, dataset, attribute) was left open by any of the failed loads.
  CHECK(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) == 0);
  // And the library still loads a good table afterwards.
  CHECK(TableSet::open(default_table).info().n_lambda == good.n_lambda);
}

// The error policy asks every message to name the offending value and the valid range (and the loader
// to name the dataset). These corruptions are rejected (above), but their messages say less.
TEST_CASE("corrupt-table messages name the dataset and the offending value", "[reliability][table][corrupt]") {
  TempDir tmp;
  struct Case {
    std::string name;
    std::function<void(H5Edit&)> edit;
    std::vector<std::string> needles;
  };
  const std::vector<Case> cases = {
      {"/grid/gamma_bar negative", [](H5Edit& e) { e.set_element("/grid/gamma_bar", 0, -1.0); }, {"'/grid/gamma_bar'", "-1"}},
      {"/grid/p0_bar zero", [](H5Edit& e) { e.set_element("/grid/p0_bar", 0, 0.0); }, {"'/grid/p0_bar'"}},
      {"xi_step negative", [](H5Edit& e) { e.double_attr("/family", "xi_step", -0.01); }, {"'xi_step'", "-0.01"}},
      {"xi_step 7", [](H5Edit& e) { e.double_attr("/family", "xi_step", 7.0); }, {"'xi_step'", "7", "(0, 2]"}},
      {"c_max_over_rho 20", [](H5Edit& e) { e.double_attr("/", "c_max_over_rho", 20.0); }, {"'c_max_over_rho'", "20"}},
  };
  int i = 0;
  for (const Case& c : cases) {
    INFO("corruption: " << c.name);
    const std::string p = tmp / ("m" + std::to_string(i++) + ".h5");
    fs::copy_file(default_table, p);
    {
      H5Edit e(p);
      c.edit(e);
    }
    check_error([&] { (void)TableSet::open(p); }, ErrorKind::bad_table, c.needles);
  }
}

TEST_CASE("adhroll asperity --table with a corrupt file exits 2", "[reliability][table][corrupt][cli]") {
  TempDir tmp;
  const std::string p = tmp / "truncated.h5";
  std::vector<unsigned char> b = read_bytes(default_table);
  b.resize(b.size() / 3);
  write_bytes(p, b);
  const RunResult r = run_program(cli_exe, {"asperity", "--gamma", "0.01", "--p0", "0.1", "--table", p, "--c", "0.5"});
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matchers::Contains(p));
}

// A flipped byte in a dataset's payload keeps every value finite and the shapes intact: only a checksum
// can see it. Every dataset carries an XXH3-64 checksum of its values, verified at load.
TEST_CASE("a flipped byte in the payload of /family/coefficients is detected", "[reliability][table][corrupt][checksum]") {
  TempDir tmp;
  std::vector<unsigned char> b = read_bytes(default_table);
  const std::size_t at = b.size() / 2;  // inside /family/coefficients, which holds ~99% of the file
  b[at] ^= 0x01;                        // the lowest mantissa bit of some byte: a finite, plausible value
  const std::string p = tmp / "flipped.h5";
  write_bytes(p, b);
  CHECK_THROWS_AS(TableSet::open(p), adhroll::Error);
  CHECK_THROWS_AS(TableSet::from_image(b.data(), b.size(), "image:flipped"), adhroll::Error);
}

namespace {
struct Payload {
  std::string name;
  haddr_t offset;
  hsize_t bytes;
};
herr_t collect_payload(hid_t g, const char* name, const H5L_info_t*, void* out) {
  const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
  if (d < 0) return 0;  // a group
  static_cast<std::vector<Payload>*>(out)->push_back({std::string("/") + name, H5Dget_offset(d), H5Dget_storage_size(d)});
  H5Dclose(d);
  return 0;
}
}  // namespace

TEST_CASE("a flipped bit in any dataset's values is refused by that dataset's checksum", "[reliability][table][corrupt][checksum]") {
  TempDir tmp;
  std::vector<Payload> payloads;
  {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t f = h5_id(H5Fopen(default_table.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open");
    h5_check(H5Lvisit(f, H5_INDEX_NAME, H5_ITER_NATIVE, collect_payload, &payloads), "visit");
    H5Fclose(f);
  }
  REQUIRE(payloads.size() >= 10);
  const std::vector<unsigned char> good = read_bytes(default_table);
  for (const Payload& pl : payloads) {
    INFO("dataset " << pl.name);
    REQUIRE(pl.offset != HADDR_UNDEF);  // contiguous, unfiltered: the values sit at one offset
    REQUIRE(pl.offset + pl.bytes <= good.size());
    std::vector<unsigned char> b = good;
    b[pl.offset + pl.bytes / 2] ^= 0x01;  // one bit of one value in the middle of the dataset
    const std::string p = tmp / "flipped.h5";
    write_bytes(p, b);
    const std::vector<std::string> needles = {"'" + pl.name + "'", "fails its checksum"};
    check_error([&] { (void)TableSet::open(p); }, ErrorKind::bad_table, needles);
    check_error([&] { (void)TableSet::from_image(b.data(), b.size(), "image:flipped"); }, ErrorKind::bad_table, needles);
  }
}

// =====================================================================================================
// 3. An interrupted generator.

namespace {

const std::string generator = ADHROLL_GENERATE;

/// Starts adhroll-generate --out `out`; its stderr goes to a pipe (returned in *err_fd) or /dev/null.
pid_t start_generator(const std::string& out, int* err_fd) {
  int fds[2] = {-1, -1};
  if (err_fd && ::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_RDWR);
    ::dup2(devnull, 0);
    ::dup2(devnull, 1);
    if (err_fd) {
      ::dup2(fds[1], 2);
      ::close(fds[0]);
      ::close(fds[1]);
    } else {
      ::dup2(devnull, 2);
    }
    ::execl(generator.c_str(), generator.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  if (err_fd) {
    ::close(fds[1]);
    *err_fd = fds[0];
  }
  return pid;
}

int wait_status(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("waitpid failed");
  return status;
}

std::vector<std::string> temp_files(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".adhroll-generate.", 0) == 0 && n.size() > 4 && n.compare(n.size() - 4, 4, ".tmp") == 0) v.push_back(n);
  }
  return v;
}

/// Reads the child's stderr until `marker` appears (or EOF); returns true if seen.
bool wait_for_line(int fd, const std::string& marker) {
  std::string buf;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    buf.append(chunk, static_cast<std::size_t>(n));
    if (buf.find(marker) != std::string::npos) return true;
  }
}

}  // namespace

TEST_CASE("a generator killed mid-run leaves no table and keeps the previous one", "[reliability][generator][slow]") {
  if (generator.empty()) {
    WARN("SKIPPED: this build has no adhroll-generate (ADHROLL_BUILD_GENERATOR=OFF)");
    return;
  }
  for (int sig : {SIGINT, SIGKILL}) {
    for (bool previous : {false, true}) {
      const std::string sig_name = sig == SIGINT ? "SIGINT" : "SIGKILL";
      INFO(sig_name << (previous ? ", with a previous good table at --out" : ", no previous file"));
      TempDir dir;
      const std::string out = dir / "table.h5";
      std::vector<unsigned char> before;
      if (previous) {
        fs::copy_file(default_table, out);
        before = read_bytes(out);
      }
      const pid_t pid = start_generator(out, nullptr);
      // The default table takes seconds to compute: 0.5 s is well inside the run.
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
      REQUIRE(::kill(pid, sig) == 0);
      const int status = wait_status(pid);
      CHECK(WIFSIGNALED(status));
      if (WIFSIGNALED(status)) CHECK(WTERMSIG(status) == sig);
      if (previous) {
        REQUIRE(fs::exists(out));
        CHECK(read_bytes(out) == before);  // byte-identical
      } else {
        CHECK_FALSE(fs::exists(out));
      }
      // After SIGINT the generator removes its temporary file; after SIGKILL it cannot (acceptable).
      if (sig == SIGINT) CHECK(temp_files(dir.path()).empty());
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
  int err_fd = -1;
  const pid_t pid = start_generator(out, &err_fd);
  // The summary line ("... spot checks ...") is printed just before the temporary file is created.
  const bool summary = wait_for_line(err_fd, "spot checks");
  bool hit = false;
  const auto t0 = std::chrono::steady_clock::now();
  while (summary && !hit && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20)) {
    hit = !temp_files(dir.path()).empty();
    if (!hit) {
      if (::waitpid(pid, nullptr, WNOHANG) != 0) break;  // it finished before we saw the temp file
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }
  ::kill(pid, sig);
  ::close(err_fd);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(summary);
  CHECK(hit);  // the signal arrived while the temporary file existed (mid-write)
  REQUIRE(fs::exists(out));
  const std::vector<unsigned char> after = read_bytes(out);
  if (hit) {
    CHECK(after == before);  // the rename comes only after the write and a full re-validation
  } else if (after != before) {
    CHECK_NOTHROW(TableSet::open(out));  // it finished first: the new table must be complete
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

// =====================================================================================================
// 4. Fuzz findings, replayed through the fuzz targets' own entry points (fuzz/entry_points.hpp). Each
// file in fuzz/regressions/<target>/ is an input that once crashed or broke the policy; the seeds of
// fuzz/corpus/cli_args/ are replayed too. Run under the asan preset, these catch memory errors again.

namespace {
std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> v;
  if (!fs::is_directory(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string().rfind("README", 0) != 0) v.push_back(e.path().string());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST_CASE("fuzz findings: table images are rejected, or load and evaluate to finite numbers", "[reliability][fuzz][table]") {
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

TEST_CASE("fuzz findings and seeds: argument vectors give JSON or adhroll::Error", "[reliability][fuzz][cli]") {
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
      const std::string out = adhroll::cli::run(static_cast<int>(args.size()), argv.data());
      CHECK(adhroll::fuzz::is_json_object(out));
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
  const BasicCylinder<Asperity> cyl(TableSet::embedded().asperity(0.01, 0.2), geom);
  REQUIRE(cyl.counts(cyl.max_c_over_R()).N_r == 0);
  const LoadSolutions s = cyl.solve_load(1e-4);
  REQUIRE(s.c_over_R.size() == 1);
  // Roots converge to ~2e-15 relative in c (cylinder.hpp); P is smooth there, so 1e-9 relative in P is
  // a loose bound that only a wrong root would miss.
  CHECK(cyl.load_over_EstarR2(s.c_over_R[0]) == Approx(1e-4).epsilon(1e-9));
  const ExactCylinder ecyl(ExactAsperity(Material(0.01, 0.2)), geom);
  CHECK(ecyl.solve_load(1e-4).c_over_R.size() == 1);
}
