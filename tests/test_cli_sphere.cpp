// `adhroll sphere`: its JSON carries exactly the library's values (every double is printed in shortest
// round-trip form, so the parsed number equals the C++ result bit for bit) for each motion, Gaussian heights, a
// load and the SI flags; its bad input exits 1 with a message naming the value and the range; its help lists
// every flag. Tags [reliability][cli][sphere].
#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::run_program;
using adhroll::testing::RunResult;
using Json = nlohmann::json;

namespace {

const std::string cli_exe = ADHROLL_CLI;
const std::vector<std::string> kBase = {"sphere",       "--gamma", "0.01",      "--p0", "0.1",
                                        "--rho-over-R", "0.001",   "--density", "1e5"};

std::vector<std::string> args(std::vector<std::string> extra) {
  std::vector<std::string> a = kBase;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

Json cli_json(const std::vector<std::string>& a) {
  const RunResult r = run_program(cli_exe, a);
  INFO("stderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  return Json::parse(r.out);
}

const RoughSphere& table_sphere() {
  static const RoughSphere s(AsperityModel::bind(ModelSource::table, AsperityTable::embedded(), 0.01, 0.1),
                             SphereGeometry{1e-3, 1e5});
  return s;
}

/// A point is exactly {c, P, M, S_r, N, mu_r}, each the library's double (mu_r null where P <= 0).
void check_point(const Json& j, const SphereState& s) {
  REQUIRE(j.is_object());
  std::set<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.insert(k);
  CHECK(keys == std::set<std::string>{"c", "P", "M", "S_r", "N", "mu_r"});
  CHECK(j["c"].get<double>() == s.c_over_R);
  CHECK(j["P"].get<double>() == s.load_over_EstarR2);
  CHECK(j["M"].get<double>() == s.moment_over_EstarR3);
  CHECK(j["S_r"].get<double>() == s.real_area_over_R2);
  CHECK(j["N"].get<double>() == s.N);
  if (s.mu_r)
    CHECK(j["mu_r"].get<double>() == *s.mu_r);
  else
    CHECK(j["mu_r"].is_null());
}

/// Every warning the library gives at these states (each kind's worst, plus the scene's) is listed.
void check_warnings(const Json& list, const RoughSphere& sp, const std::vector<double>& cs, const Motion& m,
                    const Evaluation& e) {
  REQUIRE(list.is_array());
  std::set<SphereWarningKind> kinds;
  for (const SphereWarning& w : sp.scene_warnings()) kinds.insert(w.kind);
  for (double c : cs)
    for (const SphereWarning& w : sp.warnings(c, m, e)) kinds.insert(w.kind);
  CHECK(list.size() == kinds.size());
}

void check_points(const std::vector<std::string>& extra, const std::vector<double>& cs, const Motion& m,
                  const Evaluation& e = {}) {
  INFO("adhroll sphere ... " << [&] {
    std::string s;
    for (const std::string& x : extra) s += x + " ";
    return s;
  }());
  const Json j = cli_json(args(extra));
  REQUIRE(j["points"].size() == cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i) check_point(j["points"][i], table_sphere().state(cs[i], m, e));
  check_warnings(j["warnings"], table_sphere(), cs, m, e);
}

}  // namespace

TEST_CASE("adhroll sphere prints the library's values in each motion, with heights and at a load",
          "[reliability][cli][sphere]") {
  const std::vector<double> cs = {-1e-3, -1e-5, 2e-4, 5e-4, 1e-3};
  const std::string list = "--c=-1e-3,-1e-5,2e-4,5e-4,1e-3";
  check_points({list}, cs, Motion::rolling());
  check_points({list, "--motion", "rolling"}, cs, Motion::rolling());
  check_points({list, "--motion", "approach"}, cs, Motion::approach());
  check_points({list, "--motion", "withdrawal", "--c-max", "1.2e-3"}, cs, Motion::withdrawal(1.2e-3));
  const Evaluation g{Heights::gaussian, 1e-5};
  check_points({list, "--heights", "gaussian", "--sigma-over-R", "1e-5"}, cs, Motion::rolling(), g);
  check_points({list, "--motion", "withdrawal", "--c-max", "1.2e-3", "--heights", "gaussian", "--sigma-over-R", "1e-5"},
               cs, Motion::withdrawal(1.2e-3), g);
  // One --c value is still a list of points (the contract's shape), and mu_r is null where P <= 0.
  const Json one = cli_json(args({"--c=-1e-3"}));
  REQUIRE(one["points"].size() == 1);
  CHECK(one["points"][0]["mu_r"].is_null());

  for (const auto& [flags, m] : std::vector<std::pair<std::vector<std::string>, Motion>>{
           {{}, Motion::rolling()},
           {{"--motion", "approach"}, Motion::approach()},
           {{"--motion", "withdrawal", "--c-max", "1.2e-3"}, Motion::withdrawal(1.2e-3)}})
    for (const std::string& load : std::vector<std::string>{"-1e-6", "0", "1e-5", "1e-4"}) {
      std::vector<std::string> extra = {"--load", load};
      extra.insert(extra.end(), flags.begin(), flags.end());
      const Json j = cli_json(args(extra));
      const LoadSolutions sol = table_sphere().solve_load(std::stod(load), m);
      CHECK(j["load"].get<double>() == std::stod(load));
      CHECK(j["gaps"] == Json::array());
      CHECK(j["zero_without_contact"] == sol.zero_without_contact);
      REQUIRE(j["solutions"].size() == sol.c_over_R.size());
      for (std::size_t i = 0; i < sol.c_over_R.size(); ++i)
        check_point(j["solutions"][i], table_sphere().state(sol.c_over_R[i], m));
      check_warnings(j["warnings"], table_sphere(), sol.c_over_R, m, {});
    }
}

TEST_CASE("adhroll sphere: the exact source and the SI flags give the library's values", "[reliability][cli][sphere]") {
  const RoughSphere exact(AsperityModel::bind(ModelSource::exact, 0.01, 0.1), SphereGeometry{1e-3, 1e5});
  const Json j = cli_json(args({"--c", "5e-4", "--source", "exact"}));
  check_point(j["points"][0], exact.state(5e-4));
  // SI: rho = 1 um, R = 1 mm, eta = 1e11 per m^2: rho/R = 1e-3 and ETA = eta R^2 = 1e5 as the tool forms them.
  const Json si =
      cli_json({"sphere", "--radius", "1e-6", "--modulus", "1e9", "--work-of-adhesion", "1", "--cohesive-stress", "1e8",
                "--sphere-radius", "1e-3", "--asperity-density", "1e11", "--c", "5e-4"});
  const double rho_over_R = 1e-6 / 1e-3, eta = 1e11 * 1e-3 * 1e-3, gamma_bar = 1.0 / (1e8 * 1e-6);
  const RoughSphere s(AsperityModel::bind(ModelSource::table, AsperityTable::embedded(), gamma_bar, 1e8 / 1e9),
                      SphereGeometry{rho_over_R, eta});
  check_point(si["points"][0], s.state(5e-4));
}

TEST_CASE("adhroll sphere: bad input exits 1 naming the value and the range", "[reliability][cli][sphere][input]") {
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"sphere", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.001", "--density", "0", "--c", "0"},
       {"eta R^2 = 0 is outside the valid range (0, inf)"}},
      {{"sphere", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.001", "--density", "-3", "--c", "0"},
       {"eta R^2 = -3"}},
      {{"sphere", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.001", "--density", "inf", "--c", "0"},
       {"--density = 'inf' is not a finite number"}},
      {{"sphere", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.001", "--density", "nan", "--c", "0"},
       {"--density = 'nan' is not a finite number"}},
      {{"sphere", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "1", "--density", "1e5", "--c", "0"},
       {"rho/R = 1 is outside the valid range (0, 1)"}},
      {args({"--c", "5e-4", "--motion", "withdrawal", "--c-max", "1e-4"}),
       {"c_max/R = 1e-04 is below c/R = 5e-04", "c <= c_max"}},
      {args({"--c", "5e-4", "--c-max", "1e-3"}), {"--c-max = 1e-3 is given with --motion rolling", "withdrawal"}},
      {args({"--c", "5e-4", "--motion", "approach", "--c-max", "1e-3"}),
       {"--c-max = 1e-3 is given with --motion approach"}},
      {args({"--c", "5e-4", "--motion", "withdrawal"}), {"--motion withdrawal needs --c-max"}},
      {args({"--c", "5e-4", "--motion", "sliding"}),
       {"--motion = 'sliding' is invalid: use rolling, approach or withdrawal"}},
      {args({"--c", "5e-4", "--sigma-over-R", "1e-5"}), {"--sigma-over-R = 1e-5 needs --heights gaussian"}},
      {args({"--c", "5e-4", "--heights", "gaussian"}), {"--heights gaussian needs --sigma-over-R"}},
      {args({"--c", "5e-4", "--heights", "gaussian", "--sigma-over-R", "-1e-5"}), {"sigma/R = -1e-05"}},
      {args({"--c", "5e-4", "--load", "1e-4"}), {"give exactly one of --c"}},
      {args({"--c", "0.5"}), {"c/R = 0.5 is outside the supported range"}},
  };
  for (const auto& [a, needles] : cases) {
    const RunResult r = run_program(cli_exe, a);
    INFO("stderr: " << r.err);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    for (const std::string& n : needles) CHECK_THAT(r.err, Catch::Matchers::Contains(n));
  }
}

TEST_CASE("adhroll sphere --help lists every flag, the units and an example", "[reliability][cli][sphere]") {
  const RunResult one = run_program(cli_exe, {"sphere", "--help"});
  REQUIRE(one.exit_code == 0);
  for (const char* w : {"--gamma",
                        "--p0",
                        "--rho-over-R",
                        "--density",
                        "--c",
                        "--load",
                        "--motion",
                        "rolling|approach|withdrawal",
                        "--c-max",
                        "--heights",
                        "--sigma-over-R",
                        "--source",
                        "--table",
                        "--sphere-radius",
                        "--asperity-density",
                        "--format",
                        "P/(E* R^2)",
                        "M/(E* R^3)",
                        "mu_r",
                        "Example:\n  adhroll sphere "})
    CHECK_THAT(one.out, Catch::Matchers::Contains(w));
  const RunResult all = run_program(cli_exe, {"--help"});
  CHECK_THAT(all.out, Catch::Matchers::Contains("\n  adhroll sphere "));
  // A table and a CSV of the same points: the csv has one header and one row per point.
  const RunResult csv = run_program(cli_exe, args({"--c", "2e-4,5e-4", "--format", "csv"}));
  REQUIRE(csv.exit_code == 0);
  CHECK(std::count(csv.out.begin(), csv.out.end(), '\n') == 3);
  CHECK_THAT(csv.out, Catch::Matchers::StartsWith("motion,c [R],P [E* R^2],M [E* R^3],S_r [R^2],N,mu_r\n"));
}
