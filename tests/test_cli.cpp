// The command-line tools: `adhroll` rejects bad input with exit 1 (usage errors end with a hint to --help)
// and bad table files with exit 2, on stderr only; its JSON carries exactly the library's values; every
// help and version call of adhroll, adhroll-generate and adhroll-report answers on stdout with exit 0 and
// lists every command and flag. Tags [reliability][cli].
//
// Paths come from CMake: ADHROLL_CLI, ADHROLL_GENERATE, ADHROLL_REPORT (the built programs; "" if not
// built), ADHROLL_DEFAULT_TABLE_PATH (tables/default.h5).
#include <catch2/catch.hpp>

#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "adhroll/version.hpp"
#include "commands.hpp"  // runtime/cli: adhroll::cli::run
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::run_program;
using adhroll::testing::RunResult;
using adhroll::testing::TempDir;
using Json = nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string cli_exe = ADHROLL_CLI;
const std::string default_table = ADHROLL_DEFAULT_TABLE_PATH;

std::string strip_spaces(const std::string& s) {
  std::string o;
  for (char ch : s)
    if (ch != ' ' && ch != '\n' && ch != '\t' && ch != '\r') o += ch;
  return o;
}

}  // namespace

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
  cases.push_back({"--p0 -0.1 (exact)", with(asp_exact, "--p0", "-0.1"), 1, {"p0/E* = -0.1 "}});
  // c above the supported max (10 rho), alone or in a list.
  cases.push_back({"--c 10.5", with(asp, "--c", "10.5"), 1, {"c/rho = 10.5", "10]"}});
  cases.push_back({"--c 1e6 (exact)", with(asp_exact, "--c", "1e6"), 1, {"c/rho = 1e+06 "}});
  cases.push_back({"--c list with 11", with(asp, "--c", "0.1,0.2,11"), 1, {"c/rho = 11"}});
  cases.push_back({"--c list with nan", with(asp, "--c", "0.1,nan"), 1, {"'nan'"}});
  cases.push_back({"--c list with an empty item", with(asp, "--c", "0.1,,0.2"), 1, {"--c", "empty value"}});
  cases.push_back({"--c list with a trailing comma", with(asp, "--c", "0.1,"), 1, {"--c", "empty value"}});
  cases.push_back({"--c=nan inline", {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c=nan"}, 1, {"--c", "'nan'"}});
  // Outside the table's domain: bad input (1), with the domain named.
  cases.push_back({"gamma below the table", with(asp, "--gamma", "1e-9"), 1, {"outside the table's domain"}});
  // Usage errors.
  cases.push_back({"missing --gamma", without(asp, "--gamma"), 1, {"--gamma is missing"}});
  cases.push_back({"missing --p0", without(asp, "--p0"), 1, {"--p0 is missing"}});
  cases.push_back({"missing --c", without(asp, "--c"), 1, {"--c is missing"}});
  cases.push_back({"missing value at the end",
                   {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c"},
                   1,
                   {"--c needs a value (--c C1[,C2,...]) and none follows it"}});
  cases.push_back({"unknown flag", with(asp, "--bogus", "1"), 1, {"unknown flag '--bogus'; its flags are --help"}});
  cases.push_back({"unknown switch",
                   {"asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "0.5", "--profile"},
                   1,
                   {"'--profile'"}});
  cases.push_back({"a single-dash flag",
                   {"asperity", "-gamma", "0.01", "--p0", "0.1", "--c", "0.5"},
                   1,
                   {"unknown flag '-gamma' (did you mean --gamma?)"}});
  cases.push_back({"a single-dash extra", with(asp, "-x", "1"), 1, {"unknown flag '-x'"}});
  cases.push_back({"a stray positional",
                   {"asperity", "stray", "--gamma", "0.01", "--p0", "0.1", "--c", "0.5"},
                   1,
                   {"unexpected argument 'stray': every value follows its flag"}});
  cases.push_back({"a repeated flag",
                   {"asperity", "--gamma", "0.01", "--gamma", "0.02", "--p0", "0.1", "--c", "0.5"},
                   1,
                   {"--gamma (or --gamma-bar) was given twice: give each flag once"}});
  cases.push_back({"--source bogus", with(asp, "--source", "bogus"), 1, {"'bogus'"}});
  cases.push_back({"--table with --source exact", with(asp_exact, "--table", default_table), 1, {"--table"}});
  cases.push_back({"unknown command", {"frobnicate"}, 1, {"unknown command 'frobnicate'"}});
  cases.push_back({"empty command", {""}, 1, {"unknown command ''"}});
  cases.push_back({"no command", {}, 1, {"usage"}});
  cases.push_back({"info: unknown flag", {"info", "--gamma", "1"}, 1, {"unknown flag '--gamma'"}});
  cases.push_back(
      {"info: --table without a value", {"info", "--table"}, 1, {"--table needs a value (--table FILE) and none"}});
  // Bad table paths: exit 2, the path named.
  const std::string missing = tmp / "no-such-table.h5";
  fs::create_directory(tmp / "a-directory.h5");
  cases.push_back({"info --table missing", {"info", "--table", missing}, 2, {missing, "does not exist"}});
  cases.push_back({"asperity --table missing", with(asp, "--table", missing), 2, {missing, "does not exist"}});
  cases.push_back(
      {"info --table directory", {"info", "--table", tmp / "a-directory.h5"}, 2, {"a-directory.h5", "is a directory"}});
  cases.push_back({"asperity --table directory", with(asp, "--table", tmp / "a-directory.h5"), 2, {"is a directory"}});
  cases.push_back({"info --table empty path", {"info", "--table", ""}, 2, {"does not exist"}});
  REQUIRE(cases.size() >= 50);
  run_cli_cases(cases);

  // And the valid form of the same command succeeds (so that the cases above fail for their one reason).
  const RunResult ok = run_program(cli_exe, asp);
  CHECK(ok.exit_code == 0);
  CHECK(ok.err.empty());
  CHECK_THAT(ok.out, Catch::Matchers::StartsWith("{\"lambda\""));  // its values: "... same values as the library"
}

TEST_CASE("adhroll cylinder: bad input exits 1, an unreachable load is no solution",
          "[reliability][input][cli][cylinder]") {
  const std::vector<std::string> cyl = {"cylinder", "--gamma", "0.01", "--p0", "0.1",  "--rho-over-R",
                                        "0.01",     "--N",     "1000", "--c",  "0.001"};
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
  cases.push_back(
      {"--c with --source exact above 10 rho", with(with(cyl, "--source", "exact"), "--c", "0.5"), 1, {"0.5"}});
  // Usage.
  cases.push_back({"both --c and --load", with(cyl, "--load", "0.001"), 1, {"--load"}});
  cases.push_back({"neither --c nor --load", without(cyl, "--c"), 1, {"--c"}});
  cases.push_back({"missing --N", without(cyl, "--N"), 1, {"--N"}});
  cases.push_back({"missing --rho-over-R", without(cyl, "--rho-over-R"), 1, {"--rho-over-R"}});
  cases.push_back({"missing --gamma", without(cyl, "--gamma"), 1, {"--gamma"}});
  cases.push_back({"unknown flag", with(cyl, "--bogus", "1"), 1, {"--bogus"}});
  cases.push_back({"--profile with a value",
                   [&] {
                     auto v = cyl;
                     v.push_back("--profile=yes");
                     return v;
                   }(),
                   1,
                   {"profile"}});
  cases.push_back({"--source bogus", with(cyl, "--source", "bogus"), 1, {"bogus"}});
  cases.push_back({"--N without a value",
                   [&] {
                     auto v = without(cyl, "--N");
                     v.push_back("--N");
                     return v;
                   }(),
                   1,
                   {"--N"}});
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
// A table the process cannot read. Root reads a mode-000 file anyway (and CI runs as root), so the check
// runs in a child that first drops to the unprivileged user nobody (uid and gid 65534).

namespace {

struct ChildResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

/// Runs `body` in a forked child, as nobody if this process is root; returns its exit code and output.
ChildResult unprivileged(const std::function<int()>& body) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    if (::geteuid() == 0 && (::setgroups(0, nullptr) != 0 || ::setgid(65534) != 0 || ::setuid(65534) != 0)) {
      const char msg[] = "cannot drop privileges to uid 65534\n";
      (void)!::write(2, msg, sizeof msg - 1);
      ::_exit(99);
    }
    ::_exit(body());
  }
  ::close(fds[1]);
  ChildResult r;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;)
    if (n > 0)
      r.output.append(buf, static_cast<std::size_t>(n));
    else if (errno != EINTR)
      break;
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace

TEST_CASE("adhroll: an unreadable table exits 2, and the library raises bad_table", "[reliability][input][cli]") {
  TempDir tmp;
  fs::permissions(tmp.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);  // nobody may enter it
  const std::string f = tmp / "unreadable.h5", exe = tmp / "adhroll";
  fs::copy_file(default_table, f);
  fs::permissions(f, fs::perms::none);
  fs::copy_file(cli_exe, exe);  // a copy nobody may run, wherever the build tree is
  fs::permissions(exe, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec | fs::perms::others_read |
                           fs::perms::others_exec);

  const ChildResult lib = unprivileged([&] {
    if (::access(f.c_str(), R_OK) == 0) return 3;  // still readable: the test would prove nothing
    try {
      (void)AsperityTable::open(f);
      return 4;
    } catch (const Error& e) {
      const std::string what = e.what();
      (void)!::write(1, what.data(), what.size());
      return e.kind() == ErrorKind::bad_table ? 0 : 5;
    }
  });
  INFO("library: " << lib.output);
  CHECK(lib.exit_code == 0);
  CHECK_THAT(lib.output, Catch::Matchers::Contains(f) && Catch::Matchers::Contains("is not readable"));

  const ChildResult cli = unprivileged([&] {
    ::execl(exe.c_str(), exe.c_str(), "info", "--table", f.c_str(), static_cast<char*>(nullptr));
    return 127;
  });
  INFO("adhroll info --table: " << cli.output);
  CHECK(cli.exit_code == 2);
  CHECK_THAT(cli.output,
             Catch::Matchers::StartsWith("adhroll: error: ") && Catch::Matchers::Contains("is not readable"));
}

// =====================================================================================================
// Successful output: the JSON parses, has exactly the contract's keys, and every value is the library's
// own, as the same double (the JSON writer prints the shortest text that reads back to it).

namespace {

/// Runs adhroll with `args`; it must succeed with nothing on stderr. Returns the parsed stdout.
Json cli_json(const std::vector<std::string>& args) {
  const RunResult r = run_program(cli_exe, args);
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  return Json::parse(r.out);
}

/// `j` is an object with exactly these keys; each number equals the expected double exactly.
void check_numbers(const Json& j, const std::vector<std::pair<std::string, double>>& expected,
                   const std::set<std::string>& other_keys = {}) {
  REQUIRE(j.is_object());
  std::set<std::string> keys = other_keys;
  for (const auto& kv : expected) keys.insert(kv.first);
  std::set<std::string> got;
  for (const auto& kv : j.items()) got.insert(kv.key());
  CHECK(got == keys);
  for (const auto& [key, value] : expected) {
    INFO("key " << key);
    REQUIRE(j.contains(key));
    REQUIRE(j[key].is_number());
    CHECK(j[key].get<double>() == value);
  }
}

template <class Model>
void check_asperity_json(const Json& j, const Model& m, const std::vector<double>& cs) {
  check_numbers(
      j, {{"lambda", m.lambda()}, {"c_r", m.c_r()}, {"c_l", m.c_l()}, {"dw", m.dw()}, {"pull_off", m.pull_off()}},
      {"points"});
  REQUIRE(j["points"].size() == cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const AsperityState r = m.approach(cs[i]), l = m.withdrawal(cs[i]);
    check_numbers(j["points"][i], {{"c", cs[i]},
                                   {"q_r", r.q_over_Estar_rho2},
                                   {"a_r", r.a_over_rho},
                                   {"q_l", l.q_over_Estar_rho2},
                                   {"a_l", l.a_over_rho}});
  }
}

/// "warnings" is the library's list of messages, in its order.
void check_warnings(const Json& j, const std::vector<Warning>& w) {
  REQUIRE(j.is_array());
  REQUIRE(j.size() == w.size());
  for (std::size_t i = 0; i < w.size(); ++i) CHECK(j[i] == w[i].message);
}

template <class Model>
void check_cylinder_state(const Json& j, const BasicCylinder<Model>& cyl, double c, const GaussianHeights* h,
                          bool profile) {
  const CylinderState st = cyl.state(c);
  const double M = h ? cyl.moment_over_EstarR3(c, *h) : cyl.moment_over_EstarR3(c);
  check_numbers(j,
                {{"c", c},
                 {"P", st.load_over_EstarR2},
                 {"N_r", static_cast<double>(st.N_r)},
                 {"N_l", static_cast<double>(st.N_l)},
                 {"S_r", st.real_area_over_R2},
                 {"S_n", st.nominal_area_over_R2},
                 {"M", M}},
                profile ? std::set<std::string>{"asperities", "warnings"} : std::set<std::string>{"warnings"});
  check_warnings(j["warnings"], cyl.warnings(c));
  if (!profile) return;
  const std::vector<ProfilePoint> pr = cyl.profile(c);
  REQUIRE(j["asperities"].size() == pr.size());
  for (std::size_t i = 0; i < pr.size(); ++i) {
    const Json& a = j["asperities"][i];
    check_numbers(a, {{"x", pr[i].x_over_R}, {"c", pr[i].c_over_R}, {"q", pr[i].q_over_EstarR2}, {"a", pr[i].a_over_R}},
                  {"branch", "state"});
    CHECK(a["branch"] == (pr[i].side == Side::right ? "approach" : pr[i].side == Side::left ? "withdrawal" : "center"));
    CHECK(a["state"] == to_string(pr[i].kind));
  }
}

/// The expected (Gaussian heights) or phase-averaged state: the counts are real numbers.
void check_mean_state(const Json& j, const CylinderState& st, double M, const std::vector<Warning>& w) {
  check_numbers(j,
                {{"c", st.c_over_R},
                 {"P", st.load_over_EstarR2},
                 {"N_r", st.N_r},
                 {"N_l", st.N_l},
                 {"S_r", st.real_area_over_R2},
                 {"S_n", st.nominal_area_over_R2},
                 {"M", M}},
                {"warnings"});
  check_warnings(j["warnings"], w);
}

template <class Model>
void check_load_json(const Json& j, const BasicCylinder<Model>& cyl, double load, bool profile) {
  const LoadSolutions sol = cyl.solve_load(load);
  check_numbers(j, {{"load", sol.load_over_EstarR2}}, {"solutions", "gaps", "zero_without_contact", "warnings"});
  REQUIRE(j["solutions"].size() == sol.c_over_R.size());
  for (std::size_t i = 0; i < sol.c_over_R.size(); ++i)
    check_cylinder_state(j["solutions"][i], cyl, sol.c_over_R[i], nullptr, profile);
  REQUIRE(j["gaps"].size() == sol.gaps.size());
  for (std::size_t i = 0; i < sol.gaps.size(); ++i)
    check_numbers(j["gaps"][i], {{"c", sol.gaps[i].c_over_R},
                                 {"P_below", sol.gaps[i].load_below_over_EstarR2},
                                 {"P_above", sol.gaps[i].load_above_over_EstarR2}});
  CHECK(j["zero_without_contact"] == sol.zero_without_contact);
}

}  // namespace

TEST_CASE("adhroll asperity prints the library's values, table and exact", "[reliability][cli]") {
  const std::vector<double> cs = {-0.017, -0.015, -0.01, -0.005, 0, 0.01, 0.05, 0.1};
  const std::vector<std::string> args = {"asperity", "--gamma", "0.01",
                                         "--p0",     "0.1",     "--c=-0.017,-0.015,-0.01,-0.005,0,0.01,0.05,0.1"};
  check_asperity_json(cli_json(args), AsperityTable::embedded().asperity(0.01, 0.1), cs);
  std::vector<std::string> exact = args;
  exact.insert(exact.end(), {"--source", "exact"});
  check_asperity_json(cli_json(exact), ExactAsperity(Material(0.01, 0.1)), cs);
  // Tiny penetrations that strtod flags as underflow (ERANGE) are still the numbers written: accepted.
  check_asperity_json(cli_json({"asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "1e-320,-4.9e-324"}),
                      AsperityTable::embedded().asperity(0.01, 0.1), {1e-320, -4.9e-324});
  // A value that starts with '-', given as the next argument; and an explicit --table.
  check_asperity_json(
      cli_json({"asperity", "--gamma", "0.1", "--p0", "0.1", "--c", "-0.105", "--table", default_table}),
      AsperityTable::open(default_table).asperity(0.1, 0.1), {-0.105});
}

TEST_CASE("adhroll cylinder prints the library's values: a penetration, a load, a profile, Gaussian heights",
          "[reliability][cli][cylinder]") {
  const std::vector<std::string> geo = {"--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.01", "--N", "5000"};
  const auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = {"cylinder"};
    a.insert(a.end(), geo.begin(), geo.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const Geometry g{0.01, 5000};
  const BasicCylinder<TableAsperity> table(AsperityTable::embedded().asperity(0.01, 0.1), g);
  const ExactCylinder exact(ExactAsperity(Material(0.01, 0.1)), g);
  check_cylinder_state(cli_json(with({"--c", "9e-4"})), table, 9e-4, nullptr, false);
  check_cylinder_state(cli_json(with({"--c", "9e-4", "--profile"})), table, 9e-4, nullptr, true);
  GaussianHeights h;
  h.sigma_over_R = 0.01;
  check_cylinder_state(cli_json(with({"--c", "9e-4", "--sigma-over-R", "0.01"})), table, 9e-4, &h, false);
  h.n1 = GaussianN1::paper;
  check_cylinder_state(cli_json(with({"--c", "9e-4", "--sigma-over-R", "0.01", "--paper-gaussian"})), table, 9e-4, &h,
                       false);
  check_load_json(cli_json(with({"--load", "1.25e-4"})), table, 1.25e-4, false);
  check_load_json(cli_json(with({"--load", "1.25e-4", "--profile"})), table, 1.25e-4, true);
  check_load_json(cli_json(with({"--load", "1.25e-4", "--source", "exact"})), exact, 1.25e-4, false);
  check_load_json(cli_json(with({"--load", "-1e-5"})), table, -1e-5, false);  // a load carried at P < 0 (or a gap)
}

TEST_CASE("adhroll cylinder: Gaussian heights, the lattice phase, the phase average and warnings (docs/model.md §8-§9)",
          "[reliability][cli][cylinder]") {
  const auto with = [](const std::string& N, std::vector<std::string> extra) {
    std::vector<std::string> a = {"cylinder", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.01", "--N", N};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  const BasicCylinder<TableAsperity> table(AsperityTable::embedded().asperity(0.01, 0.1), Geometry{0.01, 5000});
  const GaussianHeights h{1e-5};
  // --heights gaussian: expectations over the heights; M uses them too.
  check_mean_state(cli_json(with("5000", {"--c", "9e-4", "--heights", "gaussian", "--sigma-over-R", "1e-5"})),
                   table.state(9e-4, h), table.moment_over_EstarR3(9e-4, h), table.warnings(9e-4, h));
  // --phase: the shifted lattice, integer counts.
  const BasicCylinder<TableAsperity> shifted = table.with_phase(0.25);
  check_cylinder_state(cli_json(with("5000", {"--c", "9e-4", "--phase", "0.25"})), shifted, 9e-4, nullptr, false);
  check_cylinder_state(cli_json(with("5000", {"--c", "9e-4", "--phase", "0.25", "--profile"})), shifted, 9e-4, nullptr,
                       true);
  // --phase-average, alone and with heights.
  check_mean_state(cli_json(with("5000", {"--c", "9e-4", "--phase-average"})), table.phase_average(9e-4),
                   table.moment_over_EstarR3(9e-4), table.warnings(9e-4));
  check_mean_state(
      cli_json(with("5000", {"--c", "9e-4", "--phase-average", "--heights", "gaussian", "--sigma-over-R", "1e-5"})),
      table.phase_average(9e-4, h), table.moment_over_EstarR3(9e-4, h), table.warnings(9e-4, h));
  // --load with them: the roots of the expected or averaged load, no gaps.
  for (const auto& [extra, sol] : std::vector<std::pair<std::vector<std::string>, LoadSolutions>>{
           {{"--heights", "gaussian", "--sigma-over-R", "1e-5"}, table.solve_load(1.25e-4, h)},
           {{"--phase-average"}, table.solve_load_phase_average(1.25e-4)}}) {
    const Json j = cli_json(with("5000", [&] {
      std::vector<std::string> e = {"--load", "1.25e-4"};
      e.insert(e.end(), extra.begin(), extra.end());
      return e;
    }()));
    check_numbers(j, {{"load", 1.25e-4}}, {"solutions", "gaps", "zero_without_contact", "warnings"});
    REQUIRE(j["solutions"].size() == sol.c_over_R.size());
    REQUIRE(!sol.c_over_R.empty());
    CHECK(j["solutions"][0]["c"].get<double>() == sol.c_over_R[0]);
    CHECK(j["gaps"].empty());
    CHECK(j["warnings"].size() == 2);  // Fig. 4's spots overlap and are large against rho
  }
  // A scene that stretches nothing prints an empty list.
  const Json quiet = cli_json(with("500", {"--c", "1e-5"}));
  REQUIRE(quiet["warnings"].is_array());
  CHECK(quiet["warnings"].empty());
  // Bad combinations and values are usage errors or bad input (exit 1), with a message.
  for (const std::vector<std::string>& bad :
       {with("500", {"--c", "1e-5", "--heights", "gaussian"}),
        with("500", {"--c", "1e-5", "--heights", "tall", "--sigma-over-R", "1e-5"}),
        with("500", {"--c", "1e-5", "--phase", "1"}), with("500", {"--c", "1e-5", "--phase", "-0.1"}),
        with("500", {"--c", "1e-5", "--phase", "0.5", "--phase-average"}),
        with("500", {"--c", "1e-5", "--phase-average", "--profile"}),
        with("500", {"--c", "0.095", "--heights", "gaussian", "--sigma-over-R", "1e-3"})}) {
    const RunResult r = run_program(cli_exe, bad);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::StartsWith("adhroll: error: "));
  }
}

TEST_CASE("adhroll info prints the table's metadata and domain", "[reliability][cli]") {
  const Json j = cli_json({"info", "--table", default_table});
  const AsperityTable t = AsperityTable::open(default_table);
  const TableInfo& i = t.info();
  const TableDomain& d = t.domain();
  check_numbers(
      j, {{"format_version", static_cast<double>(i.format_version)}},
      {"source", "format", "model", "library_version", "created", "spec_hash", "spec", "grid", "family", "domain"});
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, std::string>>{{"source", i.source},
                                                        {"format", i.format},
                                                        {"model", i.model},
                                                        {"library_version", i.library_version},
                                                        {"created", i.created},
                                                        {"spec_hash", i.spec_hash},
                                                        {"spec", i.spec}})
    CHECK(j[key] == value);
  check_numbers(j["grid"], {{"n_gamma", static_cast<double>(i.n_gamma)}, {"n_p0", static_cast<double>(i.n_p0)}});
  check_numbers(j["family"], {{"n_lambda", static_cast<double>(i.n_lambda)},
                              {"n_x", static_cast<double>(i.n_x)},
                              {"bytes", static_cast<double>(i.bytes)}});
  check_numbers(j["domain"], {{"gamma_min", d.gamma_bar_min},
                              {"gamma_max", d.gamma_bar_max},
                              {"p0_min", d.p0_bar_min},
                              {"p0_max", d.p0_bar_max},
                              {"lambda_min", d.lambda_min},
                              {"lambda_max", d.lambda_max},
                              {"c_max", d.c_max_over_rho}});
}

TEST_CASE("one adhroll::cli::Tool runs many argument vectors, each as a fresh one would", "[reliability][cli]") {
  cli::Tool tool;
  const auto run = [&](std::vector<const char*> argv) { return tool.run(static_cast<int>(argv.size()), argv.data()); };
  const auto fresh = [](std::vector<const char*> argv) { return cli::run(static_cast<int>(argv.size()), argv.data()); };
  const std::vector<const char*> ok = {"adhroll", "asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "0.05"};
  const std::vector<const char*> exact = {"adhroll", "asperity", "--gamma", "0.01",     "--p0",
                                          "0.1",     "--c",      "0.05",    "--source", "exact"};
  const std::vector<const char*> repeated = {"adhroll", "asperity", "--gamma", "0.01", "--gamma",
                                             "0.1",     "--p0",     "0.1",     "--c",  "0"};
  const std::vector<const char*> help_one = {"adhroll", "help", "info"}, help_all = {"adhroll", "help"};
  for (int pass = 0; pass < 2; ++pass) {
    CHECK(run(exact).text == fresh(exact).text);
    CHECK(run(ok).text == fresh(ok).text);  // --source from the run before is not remembered
    CHECK_THROWS_AS(run(repeated), Error);  // a failed parse, then a good one
    CHECK(run(ok).text == fresh(ok).text);
    CHECK(run(help_one).text == fresh(help_one).text);
    CHECK(run(help_all).text == fresh(help_all).text);  // the topic from the run before is not remembered
  }
}

TEST_CASE("adhroll::cli::run in-process prints what the tool prints", "[reliability][cli]") {
  const std::vector<std::string> args = {"adhroll", "asperity", "--gamma", "0.01",
                                         "--p0",    "0.1",      "--c",     "-0.015,0,0.05"};
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  const cli::Output out = cli::run(static_cast<int>(argv.size()), argv.data());
  CHECK(out.json);
  const RunResult r = run_program(cli_exe, std::vector<std::string>(args.begin() + 1, args.end()));
  CHECK(r.out == out.text + "\n");
}

// =====================================================================================================
// Help and version.

namespace {

/// The contract's commands and their flags (docs/design.md, "The adhroll command line").
const std::vector<std::pair<std::string, std::vector<std::string>>> kCommands = {
    {"asperity", {"--gamma", "--p0", "--c", "--source", "--table"}},
    {"cylinder",
     {"--gamma", "--p0", "--rho-over-R", "--N", "--c", "--load", "--sigma-over-R", "--heights", "--phase",
      "--phase-average", "--paper-gaussian", "--profile", "--source", "--table"}},
    {"info", {"--table"}},
};

/// Runs `exe args`; it must exit 0 with text on stdout and nothing on stderr. Returns stdout.
std::string help_of(const std::string& exe, const std::vector<std::string>& args) {
  const RunResult r = run_program(exe, args);
  std::string line = fs::path(exe).filename().string();
  for (const std::string& a : args) line += " " + a;
  INFO(line << "\nstderr: " << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_FALSE(r.out.empty());
  return r.out;
}

void check_lists(const std::string& text, const std::vector<std::string>& words) {
  for (const std::string& w : words) CHECK_THAT(text, Catch::Matchers::Contains(w));
}

}  // namespace

TEST_CASE("adhroll --help, help, help CMD, CMD --help and --version answer on stdout with exit 0",
          "[reliability][cli]") {
  const std::string all = help_of(cli_exe, {"--help"});
  CHECK(help_of(cli_exe, {"help"}) == all);
  CHECK(help_of(cli_exe, {"-h"}) == all);
  check_lists(all, {"rho units", "R units", "exit code 1", "2 for a bad table file"});
  for (const auto& [cmd, flags] : kCommands) {
    INFO("command " << cmd);
    // The whole help lists every command, every flag, and an example of each command.
    check_lists(all, {cmd, "\n  adhroll " + cmd + " "});
    check_lists(all, flags);
    const std::string one = help_of(cli_exe, {cmd, "--help"});
    CHECK(help_of(cli_exe, {"help", cmd}) == one);
    check_lists(one, flags);
    check_lists(one, {"Usage: adhroll " + cmd, "Example:\n  adhroll " + cmd + " "});
  }
  // Defaults and units are stated.
  const std::string cyl = help_of(cli_exe, {"cylinder", "--help"});
  check_lists(cyl, {"table (default)", "default: the default table", "default: single-level", "P/(E* R^2)", "c/R",
                    "M/(E* R^3)"});
  check_lists(help_of(cli_exe, {"asperity", "--help"}), {"c/rho", "q/(E* rho^2)", "gamma/(p0 rho)", "p0/E*"});
  CHECK(help_of(cli_exe, {"--version"}) == "adhroll " ADHROLL_VERSION_STRING "\n");
  // In-process (the tests', the fuzzer's), help is text, not JSON, and lists the query commands; the figures
  // are a program of their own (adhroll-figures).
  const char* argv[] = {"adhroll", "--help"};
  const cli::Output out = cli::run(2, argv);
  CHECK_FALSE(out.json);
  check_lists(out.text, {"asperity", "cylinder", "info"});
  CHECK(out.text.find("figures") == std::string::npos);
}

TEST_CASE("adhroll: a usage error ends with the hint to --help", "[reliability][cli]") {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{}, "adhroll"},
      {{"frobnicate"}, "adhroll"},
      {{"--bogus"}, "adhroll"},
      {{"help", "bogus"}, "adhroll help"},
      {{"asperity", "--p0", "0.1", "--c", "0"}, "adhroll asperity"},
      {{"asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "0", "--bogus", "1"}, "adhroll asperity"},
      {{"asperity", "--gamma", "x", "--p0", "0.1", "--c", "0"}, "adhroll asperity"},
      {{"asperity", "--gamma", "0.01", "--p0", "0.1", "--c", "0", "--source", "bogus"}, "adhroll asperity"},
      {{"cylinder", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.01", "--N", "10"}, "adhroll cylinder"},
      {{"info", "--table"}, "adhroll info"},
  };
  for (const auto& [args, who] : cases) {
    const RunResult r = run_program(cli_exe, args);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Catch::Matchers::StartsWith("adhroll: error: " + who + ": ") &&
                          Catch::Matchers::EndsWith("\nRun '" + who + " --help' for usage.\n"));
  }
}

TEST_CASE(
    "adhroll-generate, adhroll-report, adhroll-figures: --help and --version answer; a usage error ends with the hint",
    "[reliability][cli]") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> tools = {
      {ADHROLL_GENERATE,
       {"--spec", "--out", "--threads", "--print-spec", "--version", "--help", "Examples:", "default"}},
      {ADHROLL_REPORT,
       {"--out", "--quick", "--no-plot", "--seed", "--reps", "--generator", "--version", "--help",
        "Examples:", "default"}},
      {ADHROLL_FIGURES, {"--out", "--version", "--help", "Example:", "gnuplot"}},
  };
  for (const auto& [exe, words] : tools) {
    if (exe.empty()) continue;  // not built in this configuration
    const std::string name = fs::path(exe).filename().string();
    INFO(name);
    const std::string help = help_of(exe, {"--help"});
    check_lists(help, words);
    check_lists(help, {"Usage: " + name, "\n  " + name + " --"});
    CHECK(help_of(exe, {"-h"}) == help);
    CHECK(help_of(exe, {"--version"}) == name + " " ADHROLL_VERSION_STRING "\n");
    for (const std::vector<std::string>& bad :
         {std::vector<std::string>{"--bogus"}, std::vector<std::string>{"--out"}, std::vector<std::string>{}}) {
      const RunResult r = run_program(exe, bad);
      INFO("stderr: " << r.err);
      CHECK(r.exit_code == 1);
      CHECK(r.out.empty());
      CHECK_THAT(r.err, Catch::Matchers::StartsWith(name + ": error: ") &&
                            Catch::Matchers::EndsWith("\nRun '" + name + " --help' for usage.\n"));
    }
  }
}
