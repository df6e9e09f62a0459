// The `adhroll` tool for people: --format table and csv carry exactly the JSON's values (aligned, with units;
// in round-trip form), the SI material and cylinder flags give the dimensionless run's output byte for byte,
// --gamma-bar and --p0-bar are --gamma and --p0, `cylinder --c` takes a list, -V is --version, and every bad
// command line gets the tool's own words: exact messages for a list of them, and none of CLI11's phrases for
// any. Tags [reliability][cli].
#include <catch2/catch.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "adhroll/version.hpp"
#include "reliability_util.hpp"

using adhroll::testing::run_program;
using adhroll::testing::RunResult;
using Json = nlohmann::json;

namespace {

const std::string cli_exe = ADHROLL_CLI;

std::vector<std::string> args_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

/// stdout of a successful run.
std::string ok(const std::string& line) {
  const RunResult r = run_program(cli_exe, args_of(line));
  INFO("adhroll " << line << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  return r.out;
}

/// The shortest text that reads back as v (what the tool's JSON writes).
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

/// A table line's cells: the text between runs of two or more spaces.
std::vector<std::string> columns(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = line.find_first_not_of(' ');
  while (i != std::string::npos) {
    const std::size_t end = line.find("  ", i);
    out.push_back(line.substr(i, end == std::string::npos ? std::string::npos : end - i));
    i = end == std::string::npos ? end : line.find_first_not_of(' ', end);
  }
  return out;
}

const std::string kAsp = "asperity --gamma 0.01 --p0 0.1 --c=-0.017,-0.01,0,0.05,0.3";
const std::string kCyl = "cylinder --gamma 0.01 --p0 0.1 --rho-over-R 0.01 --N 5000";

}  // namespace

TEST_CASE("the json format is the default's bytes, and the table and csv formats carry the same values",
          "[reliability][cli]") {
  CHECK(ok(kAsp + " --format json") == ok(kAsp));
  const Json j = Json::parse(ok(kAsp));

  // table: the scalars, then one aligned table whose header names each column with its unit.
  const std::vector<std::string> t = lines_of(ok(kAsp + " --format table"));
  REQUIRE(t.size() == 5 + 1 + 1 + 5);  // 5 scalars, a blank line, the header, 5 points
  CHECK(t[0].rfind("lambda ", 0) == 0);
  CHECK(t[1].rfind("c_r [rho] ", 0) == 0);
  CHECK(columns(t[6]) ==
        std::vector<std::string>{"c [rho]", "q_r [E* rho^2]", "a_r [rho]", "q_l [E* rho^2]", "a_l [rho]"});
  for (std::size_t i = 6; i < t.size(); ++i) CHECK(t[i].size() == t[6].size());  // right-aligned under the header
  for (std::size_t i = 0; i < 5; ++i) {
    std::istringstream row(t[7 + i]);
    const Json& p = j["points"][i];
    for (const char* key : {"c", "q_r", "a_r", "q_l", "a_l"}) {
      double v = 0;
      row >> v;
      // 7 significant digits for people: half a unit of the 7th is 5e-7 relative.
      CHECK(std::fabs(v - p[key].get<double>()) <= 5e-7 * std::fabs(p[key].get<double>()));
    }
  }

  // csv: the scalars as leading columns, every number in its round-trip form.
  const std::vector<std::string> c = lines_of(ok(kAsp + " --format csv"));
  REQUIRE(c.size() == 6);
  CHECK(c[0] ==
        "lambda,c_r [rho],c_l [rho],dw [E* rho^3],pull_off [E* rho^2],c [rho],q_r [E* rho^2],a_r [rho],"
        "q_l [E* rho^2],a_l [rho]");
  for (std::size_t i = 0; i < 5; ++i) {
    const std::vector<std::string> cells = split(c[1 + i], ',');
    REQUIRE(cells.size() == 10);
    CHECK(cells[0] == shortest(j["lambda"].get<double>()));
    CHECK(cells[4] == shortest(j["pull_off"].get<double>()));
    CHECK(std::stod(cells[6]) == j["points"][i]["q_r"].get<double>());
    CHECK(std::stod(cells[9]) == j["points"][i]["a_l"].get<double>());
  }
}

TEST_CASE("the cylinder's formats: states, the load's solutions and gaps, warnings", "[reliability][cli]") {
  const std::vector<std::string> t = lines_of(ok(kCyl + " --c 9e-4 --format table"));
  REQUIRE(t.size() >= 3);
  CHECK(columns(t[0]) ==
        std::vector<std::string>{"c [R]", "P [E* R^2]", "N_r", "N_l", "S_r [R^2]", "S_n [R^2]", "M [E* R^3]"});
  CHECK(t[1].size() == t[0].size());
  CHECK(t[2].rfind("warning (row 1): contact spots wider than half the pitch", 0) == 0);
  const std::vector<std::string> l = lines_of(ok(kCyl + " --load 1.25e-4 --format table"));
  CHECK(l[0].rfind("load [E* R^2]", 0) == 0);
  CHECK(std::find(l.begin(), l.end(), "every state that carries the load:") != l.end());
  CHECK(std::find(l.begin(), l.end(), "jumps of P(c) over the load:") != l.end());
  CHECK(l.back().rfind("warning: ", 0) == 0);
  // csv: one row per state, its warnings in the last column.
  const Json j = Json::parse(ok(kCyl + " --c 9e-4"));
  const std::vector<std::string> c = lines_of(ok(kCyl + " --c 9e-4 --format csv"));
  REQUIRE(c.size() == 2);
  CHECK(c[0] == "c [R],P [E* R^2],N_r,N_l,S_r [R^2],S_n [R^2],M [E* R^3],warnings");
  CHECK(c[1].rfind(shortest(9e-4) + "," + shortest(j["P"].get<double>()) + ",35,36,", 0) == 0);
  CHECK(c[1].find(",contact spots wider than half the pitch") != std::string::npos);
  // With --profile, the table format adds each state's asperities.
  CHECK(ok(kCyl + " --c 9e-4 --profile --format table").find("the interacting asperities at c = 0.0009 R:") !=
        std::string::npos);
}

TEST_CASE("the SI material and cylinder give the dimensionless run's output", "[reliability][cli]") {
  const double rho = 1e-6, E = 1e9, w = 0.01, p0 = 1e8, R = 1e-4;
  const std::string si = "--radius 1e-6 --modulus 1e9 --work-of-adhesion 0.01 --cohesive-stress 1e8";
  // The model's parameters from the SI ones (docs/model.md §2), as the tool forms them.
  const std::string dimensionless = "--gamma " + shortest(w / (p0 * rho)) + " --p0 " + shortest(p0 / E);
  CHECK(ok("asperity " + si + " --c=-0.1,0,0.05") == ok("asperity " + dimensionless + " --c=-0.1,0,0.05"));
  CHECK(ok("cylinder " + si + " --cylinder-radius 1e-4 --N 5000 --c 1e-3") ==
        ok("cylinder " + dimensionless + " --rho-over-R " + shortest(rho / R) + " --N 5000 --c 1e-3"));
  CHECK(ok("cylinder " + si + " --rho-over-R 0.01 --N 5000 --load 1e-4 --source exact") ==
        ok("cylinder " + dimensionless + " --rho-over-R 0.01 --N 5000 --load 1e-4 --source exact"));
  // The aliases say the same thing.
  CHECK(ok("asperity --gamma-bar 0.01 --p0-bar 0.1 --c 0") == ok("asperity --gamma 0.01 --p0 0.1 --c 0"));
}

TEST_CASE("cylinder --c takes a list: one value prints today's object, several {\"points\":[...]}",
          "[reliability][cli]") {
  const Json one = Json::parse(ok(kCyl + " --c 9e-4"));
  CHECK(one.contains("P"));
  CHECK_FALSE(one.contains("points"));
  const Json many = Json::parse(ok(kCyl + " --c 9e-4,1e-3,-1e-5"));
  REQUIRE(many.size() == 1);
  REQUIRE(many["points"].size() == 3);
  CHECK(many["points"][0] == one);
  CHECK(many["points"][1] == Json::parse(ok(kCyl + " --c 1e-3")));
  CHECK(many["points"][2] == Json::parse(ok(kCyl + " --c=-1e-5")));
}

TEST_CASE("the short version flag is the long one, and the help names the aliases, the SI flags and the formats",
          "[reliability][cli]") {
  CHECK(ok("-V") == "adhroll " ADHROLL_VERSION_STRING "\n");
  CHECK(ok("-V") == ok("--version"));
  const std::string help = ok("asperity --help");
  for (const char* word : {"--gamma-bar", "--p0-bar", "Not the work of adhesion", "--work-of-adhesion", "J/m^2",
                           "--radius", "--modulus", "--cohesive-stress", "--format", "json|table|csv"})
    CHECK_THAT(help, Catch::Matchers::Contains(word));
  CHECK_THAT(ok("cylinder --help"), Catch::Matchers::Contains("--cylinder-radius"));
}

TEST_CASE("bad command lines are refused in the tool's own words, exactly", "[reliability][cli][input]") {
  const std::string flags =
      "--help, --gamma, --gamma-bar, --p0, --p0-bar, --radius, --modulus, --work-of-adhesion, --cohesive-stress, "
      "--c, --law, --source, --table, --format";
  const std::string si = " --radius 1e-6 --modulus 1e9 --work-of-adhesion 0.01 --cohesive-stress 1e8";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"asperity --gama 0.01 --p0 0.1 --c 0",
       "adhroll asperity: unknown flag '--gama' (did you mean --gamma?); its flags are " + flags},
      {"asperity --gamma 0.01 --gamma 0.02 --p0 0.1 --c 0",
       "adhroll asperity: --gamma (or --gamma-bar) was given twice: give each flag once"},
      {"asperity --gamma 0.01 --gamma-bar 0.02 --p0 0.1 --c 0",
       "adhroll asperity: --gamma (or --gamma-bar) was given twice: give each flag once"},
      {"asperity --gamma 0.01 --p0 0.1 --c",
       "adhroll asperity: --c needs a value (--c C1[,C2,...]) and none follows it"},
      {"asperity --gamma --p0 0.1 --c 0",
       "adhroll asperity: --gamma needs a value (--gamma G), but '--p0' follows it (a value that starts with '-' is "
       "written --gamma=VALUE)"},
      {kCyl + " --c 0 --profile=yes",
       "adhroll cylinder: --profile is a switch: it takes no value (write just --profile)"},
      {kCyl + " --c 0 --profile --profile", "adhroll cylinder: --profile was given twice: give each flag once"},
      {kCyl + " --c 0 --sigma 1e-5",
       "adhroll cylinder: unknown flag '--sigma' (did you mean --sigma-over-R?); its flags are --help, --gamma, "
       "--gamma-bar, --p0, --p0-bar, --radius, --modulus, --work-of-adhesion, --cohesive-stress, --rho-over-R, "
       "--cylinder-radius, --N, --c, --load, --sigma-over-R, --heights, --phase, --phase-average, --paper-gaussian, "
       "--profile, --law, --source, --table, --format"},
      {"asperity --gamma 0.01 --p0 0.1 --c 0 --law dmt", "adhroll asperity: --law = 'dmt' is invalid: use md or lj"},
      {"asperity stray --gamma 0.01 --p0 0.1 --c 0",
       "adhroll asperity: unexpected argument 'stray': every value follows its flag (e.g. --c 0.5)"},
      {"asperity --gamma 0.01 --p0 0.1 --radius 1e-6 --c 0",
       "adhroll asperity: give the material either as --gamma and --p0 (dimensionless) or as --radius, --modulus, "
       "--work-of-adhesion and --cohesive-stress (SI), not both: --gamma and --radius were given"},
      {"asperity --radius 1e-6 --modulus 1e9 --c 0",
       "adhroll asperity: --work-of-adhesion and --cohesive-stress are missing: the SI material needs --radius, "
       "--modulus, --work-of-adhesion and --cohesive-stress"},
      {"asperity --c 0",
       "adhroll asperity: give the material: --gamma G --p0 P0 (dimensionless), or --radius, --modulus, "
       "--work-of-adhesion and --cohesive-stress (SI)"},
      {"asperity --gamma 0.01 --c 0",
       "adhroll asperity: --p0 is missing: the material needs --gamma and --p0 (gamma/(p0 rho) and p0/E*)"},
      {"asperity --radius -1e-6 --modulus 1e9 --work-of-adhesion 0.01 --cohesive-stress 1e8 --c 0",
       "adhroll asperity: --radius = -1e-6 is invalid: it must be a length > 0, in m"},
      {"asperity" + si.substr(0, si.size() - 3) + "abc --c 0",
       "adhroll asperity: --cohesive-stress = 'abc' is not a number"},
      {"asperity --gamma 0.01 --p0 0.1 --c 0 --format xml",
       "adhroll asperity: --format = 'xml' is invalid: use json, table or csv"},
      {"cylinder" + si + " --rho-over-R 0.01 --cylinder-radius 1e-4 --N 10 --c 0",
       "adhroll cylinder: give --rho-over-R or --cylinder-radius, not both"},
      {"cylinder --gamma 0.01 --p0 0.1 --cylinder-radius 1e-4 --N 10 --c 0",
       "adhroll cylinder: --cylinder-radius needs the SI material (--radius, --modulus, --work-of-adhesion, "
       "--cohesive-stress); with --gamma and --p0 give --rho-over-R"},
      {"cylinder --gamma 0.01 --p0 0.1 --N 10 --c 0",
       "adhroll cylinder: give the cylinder's size: --rho-over-R X (or, with the SI material, --cylinder-radius R in "
       "m)"},
      {kCyl + " --c 0 --profile --format csv",
       "adhroll cylinder: --profile lists each state's asperities, which a CSV table cannot hold: use --format json "
       "or table"},
      {"cylindre",
       "adhroll: unknown command 'cylindre' (did you mean cylinder?); commands: asperity, cylinder, sphere, "
       "info, help"},
      {"--versoin",
       "adhroll: unknown flag '--versoin' (did you mean --version?); give a command first: asperity, "
       "cylinder, sphere, info, help"},
  };
  for (const auto& [line, message] : cases) {
    const RunResult r = run_program(cli_exe, args_of(line));
    INFO("adhroll " << line);
    CHECK(r.exit_code == 1);
    CHECK(r.out.empty());
    const std::string who = message.substr(0, message.find(':'));
    CHECK(r.err == "adhroll: error: " + message + "\nRun '" + who + " --help' for usage.\n");
  }
}

TEST_CASE("no bad command line shows CLI11's own phrases", "[reliability][cli][input]") {
  const std::vector<std::string> lines = {
      "asperity --gamma 0.01 --p0 0.1",
      "asperity --gamma 0.01 --p0 0.1 --c 0 --c 1",
      "asperity --gamma 0.01 --p0 0.1 --c --c",
      "asperity --gamma=0.01 --gamma=0.02 --p0 0.1 --c 0",
      "asperity -- --gamma 0.01",
      "asperity --gamma 0.01 --p0 0.1 --c 0 -x",
      "info --table",
      "info --table a --table b",
      "info extra",
      kCyl,
      kCyl + " --c 0 --load 1",
      kCyl + " --c 0 --phase-average=1",
      "cylinder --N",
      "help asperity extra",
      "asperity --help=1",
      "asperity --format",
      "asperity --gamma 0.01 --p0 0.1 --c 0 --format table --format csv",
  };
  const std::vector<std::string> raw = {"At Most",     "At least",         "required but received",
                                        "is required", "not expected",     "Could not convert",
                                        "Expected",    "ArgumentMismatch", "Run with --help for more information",
                                        "INVALID"};
  for (const std::string& line : lines) {
    const RunResult r = run_program(cli_exe, args_of(line));
    INFO("adhroll " << line << "\nstderr: " << r.err);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Matchers::StartsWith("adhroll: error: adhroll"));
    for (const std::string& phrase : raw) CHECK_THAT(r.err, !Catch::Matchers::Contains(phrase));
  }
}
