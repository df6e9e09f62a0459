// Bad input through the library: every public entry point rejects a bad parameter with adhroll::Error naming
// the value (and the valid range), writes nothing when it rejects, and treats an unreachable load as no
// solution. Tags [reliability][input].
#include <catch2/catch.hpp>

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/material.hpp"
#include "adhroll/model.hpp"
#include "adhroll/table.hpp"
#include "reliability_util.hpp"

using namespace adhroll;
using adhroll::testing::check_error;

namespace {
const double nan_ = std::numeric_limits<double>::quiet_NaN();
const double inf_ = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("every bad parameter raises adhroll::Error naming the value", "[reliability][input]") {
  const Material good(0.01, 0.1);
  const ExactAsperity ex(good);
  const TableAsperity tab = AsperityTable::embedded().asperity(0.01, 0.1);
  const Geometry geom{0.01, 1000};
  const ExactCylinder ecyl(ex, geom);
  const BasicCylinder<TableAsperity> tcyl(tab, geom);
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
    cases.push_back({"ExactAsperity gamma = " + text,
                     [v = v] { ExactAsperity(Material(v, 0.1)); },
                     arg,
                     {"gamma/(p0 rho) = " + text}});
    cases.push_back({"AsperityTable::asperity gamma = " + text,
                     [v = v] { (void)AsperityTable::embedded().asperity(v, 0.1); },
                     arg,
                     {"gamma/(p0 rho) = " + text}});
    cases.push_back({"AsperityTable::asperity p0 = " + text,
                     [v = v] { (void)AsperityTable::embedded().asperity(0.01, v); },
                     arg,
                     {"p0/E* = " + text}});
    cases.push_back({"AsperityTable::asperity (exact fallback) p0 = " + text,
                     [v = v] { (void)AsperityTable::embedded().asperity(0.01, v, ModelSource::table_or_exact); },
                     arg,
                     {"p0/E* = " + text}});
    cases.push_back({"Gaussian sigma/R = " + text,
                     [&ecyl, v = v] { (void)ecyl.moment_over_EstarR3(0.0, GaussianHeights{v}); },
                     arg,
                     {"sigma/R = " + text}});
    cases.push_back({"MaugisCurve lambda = " + text, [v = v] { MaugisCurve c(v); }, arg, {"lambda = " + text}});
  }
  // Outside the model's range (docs/model.md §14): p0/E* in [1e-9, 1], lambda in [1e-4, 1e4].
  cases.push_back({"Material p0 above the model's range",
                   [] { Material(0.01, 1e300); },
                   arg,
                   {"p0/E* = 1e+300", "model's range [1e-09, 1]"}});
  cases.push_back({"Material p0 below the model's range",
                   [] { Material(1e-20, 1e-10); },
                   arg,
                   {"p0/E* = 1e-10", "model's range [1e-09, 1]"}});
  cases.push_back({"Material lambda above the model's range",
                   [] { Material(1e-300, 0.1); },
                   arg,
                   {"gamma/(p0 rho) = 1e-300", "lambda = 2.4", "[1e-04, 10000]"}});
  cases.push_back({"ExactAsperity lambda below the model's range",
                   [] { ExactAsperity(Material(1e300, 0.1)); },
                   arg,
                   {"gamma/(p0 rho) = 1e+300", "lambda = ", "[1e-04, 10000]"}});
  cases.push_back({"AsperityTable::asperity (exact fallback) p0 above the model's range",
                   [] { (void)AsperityTable::embedded().asperity(0.01, 1000.0, ModelSource::table_or_exact); },
                   arg,
                   {"p0/E* = 1000", "model's range [1e-09, 1]"}});
  // Outside the table's domain (no fallback): out_of_domain, naming the value and the domain.
  cases.push_back({"table gamma below the domain",
                   [] { (void)AsperityTable::embedded().asperity(1e-9, 0.1); },
                   ErrorKind::out_of_domain,
                   {"gamma/(p0 rho) = 1e-09,", "outside the table's domain"}});
  cases.push_back({"table p0 above the domain",
                   [] { (void)AsperityTable::embedded().asperity(0.01, 2.0); },
                   ErrorKind::out_of_domain,
                   {"p0/E* = 2", "outside the table's domain", "the exact model cannot serve it either"}});
  cases.push_back({"table p0 below the domain",
                   [] { (void)AsperityTable::embedded().asperity(0.01, 1e-4); },
                   ErrorKind::out_of_domain,
                   {"p0/E* = 1e-04", "outside the table's domain"}});
  // Penetrations: finite and <= 10 rho (the supported max).
  const std::vector<std::pair<double, std::string>> bad_c = {
      {nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}, {10.5, "10.5"}, {1e300, "1e+300"}};
  for (const auto& [v, text] : bad_c) {
    cases.push_back({"ExactAsperity::approach c = " + text,
                     [&ex, v = v] { (void)ex.approach(v); },
                     arg,
                     {"c/rho = " + text, "10]"}});
    cases.push_back(
        {"ExactAsperity::withdrawal c = " + text, [&ex, v = v] { (void)ex.withdrawal(v); }, arg, {"c/rho = " + text}});
    cases.push_back({"TableAsperity::approach c = " + text,
                     [&tab, v = v] { (void)tab.approach(v); },
                     arg,
                     {"c/rho = " + text, "10]"}});
    cases.push_back({"TableAsperity::withdrawal c = " + text,
                     [&tab, v = v] { (void)tab.withdrawal(v); },
                     arg,
                     {"c/rho = " + text}});
    cases.push_back({"TableAsperity::q_l c = " + text, [&tab, v = v] { (void)tab.q_l(v); }, arg, {"c/rho = " + text}});
  }
  cases.push_back({"Asperity just above 10 rho",
                   [&tab] { (void)tab.approach(std::nextafter(10.0, 11.0)); },
                   arg,
                   {"c/rho = 10.000000000000002"}});
  cases.push_back(
      {"ExactAsperity::pressure r = nan", [&ex] { (void)ex.pressure(ex.approach(0.1), nan_); }, arg, {"r/rho = nan"}});
  cases.push_back({"MaugisCurve::stable delta = nan", [&curve] { (void)curve.stable(nan_); }, arg, {"c/D = nan"}});
  cases.push_back({"MaugisCurve::stable below the fold",
                   [&curve] { (void)curve.stable(curve.delta_l() - 1.0); },
                   arg,
                   {"below the jump-out"}});
  cases.push_back({"Asperity batch with a nan",
                   [&tab] {
                     const double c[4] = {0.1, 0.2, nan_, 0.3};
                     double q[4], a[4];
                     tab.approach(c, 4, q, a);
                   },
                   arg,
                   {"c/rho = nan"}});
  cases.push_back({"Asperity batch with a null input",
                   [&tab] {
                     double q[3];
                     tab.withdrawal(nullptr, 3, q, nullptr);
                   },
                   arg,
                   {"null"}});
  // Geometry: 0 < rho/R < 1, 1 <= N <= max_N.
  const std::vector<std::pair<double, std::string>> bad_rho = {
      {nan_, "nan"},    {inf_, "inf"},         {-inf_, "-inf"}, {0.0, "0 is outside"},
      {-0.01, "-0.01"}, {1.0, "1 is outside"}, {1.5, "1.5"}};
  for (const auto& [v, text] : bad_rho) {
    cases.push_back({"Geometry rho/R = " + text,
                     [v = v] {
                       validate(Geometry{v, 100});
                     },
                     arg,
                     {"rho/R = " + text, "(0, 1)"}});
    cases.push_back({"ExactCylinder rho/R = " + text,
                     [&ex, v = v] {
                       ExactCylinder c(ex, Geometry{v, 100});
                     },
                     arg,
                     {"rho/R = " + text}});
  }
  for (long long n : {0LL, -5LL, Geometry::max_N + 1}) {
    const std::string text = std::to_string(n);
    cases.push_back({"Geometry N = " + text,
                     [n] {
                       validate(Geometry{0.01, n});
                     },
                     arg,
                     {"N = " + text, "[1, 10000000]"}});
    cases.push_back({"table cylinder N = " + text,
                     [&tab, n] {
                       BasicCylinder<TableAsperity> c(tab, Geometry{0.01, n});
                     },
                     arg,
                     {"N = " + text}});
  }
  // Cylinder queries: c/R finite and <= max_c_over_R; loads finite.
  const std::vector<std::pair<double, std::string>> bad_cR = {
      {nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}, {2.0 * c_max, detail::format_double(2.0 * c_max)}};
  for (const auto& [v, text] : bad_cR) {
    cases.push_back({"ExactCylinder::load c/R = " + text,
                     [&ecyl, v = v] { (void)ecyl.load_over_EstarR2(v); },
                     arg,
                     {"c/R = " + text}});
    cases.push_back(
        {"table cylinder state c/R = " + text, [&tcyl, v = v] { (void)tcyl.state(v); }, arg, {"c/R = " + text}});
    cases.push_back({"ExactCylinder::moment c/R = " + text,
                     [&ecyl, v = v] { (void)ecyl.moment_over_EstarR3(v); },
                     arg,
                     {"c/R = " + text}});
  }
  cases.push_back({"table cylinder profile c/R = nan", [&tcyl] { (void)tcyl.profile(nan_); }, arg, {"c/R = nan"}});
  cases.push_back({"table cylinder counts c/R = inf", [&tcyl] { (void)tcyl.counts(inf_); }, arg, {"c/R = inf"}});
  for (const auto& [v, text] :
       std::vector<std::pair<double, std::string>>{{nan_, "nan"}, {inf_, "inf"}, {-inf_, "-inf"}}) {
    cases.push_back({"ExactCylinder::solve_load P = " + text,
                     [&ecyl, v = v] { (void)ecyl.solve_load(v); },
                     arg,
                     {"P/(E* R^2) = " + text}});
    cases.push_back({"table cylinder solve_load P = " + text,
                     [&tcyl, v = v] { (void)tcyl.solve_load(v); },
                     arg,
                     {"P/(E* R^2) = " + text}});
  }
  // Files.
  cases.push_back({"AsperityTable::open of a missing file",
                   [] { (void)AsperityTable::open("/nonexistent/adhroll/table.h5"); },
                   ErrorKind::bad_table,
                   {"/nonexistent/adhroll/table.h5", "does not exist"}});
  cases.push_back({"AsperityTable::open of a directory",
                   [] { (void)AsperityTable::open("/"); },
                   ErrorKind::bad_table,
                   {"is a directory"}});
  cases.push_back({"AsperityTable::from_image of nothing",
                   [] { (void)AsperityTable::from_image(nullptr, 0, "img:empty"); },
                   ErrorKind::bad_table,
                   {"img:empty", "empty file image"}});

  REQUIRE(cases.size() >= 50);
  for (const Case& c : cases) {
    INFO("case: " << c.name);
    check_error(c.call, c.kind, c.needles);
  }
}

TEST_CASE("a rejected batch writes nothing", "[reliability][input]") {
  const TableAsperity tab = AsperityTable::embedded().asperity(0.01, 0.1);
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
  const BasicCylinder<TableAsperity> tcyl(AsperityTable::embedded().asperity(0.01, 0.1), geom);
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

// ---------------------------------------------------------------------------------------------------
// The model's range (docs/model.md §14), fuzzed: outside it every constructor refuses with bad_argument naming the
// value; inside it every evaluation answers or refuses the query as bad input, and nothing internal escapes.
// ---------------------------------------------------------------------------------------------------

namespace {

// The values a fuzzer tries first: signed zeros, denormals, the range's edges and their neighbours, extremes.
std::vector<double> edge_values() {
  const double dmin = std::numeric_limits<double>::denorm_min(), dmax = std::numeric_limits<double>::max();
  std::vector<double> v = {0.0,   -0.0,  dmin, 1e-310, 1e-300, 1e-100, 1e-30, 1e-20, 1e-12, 1e-10, 1e-9,
                           1e-6,  1e-4,  1e-3, 0.01,   0.1,    0.5,    1.0,   2.0,   10.0,  1e4,   1e6,
                           1e100, 1e300, dmax, inf_,   -inf_,  nan_,   -1e-3, -1.0,  -1e300};
  for (const double x : {1e-9, 1.0, 1e-4, 1e4}) {
    v.push_back(std::nextafter(x, 0.0));
    v.push_back(std::nextafter(x, inf_));
  }
  return v;
}

// What one call may do: answer, or throw adhroll::Error of a kind other than internal (anything else fails).
template <class F>
void no_internal_error(const std::string& what, F&& call) {
  try {
    call();
  } catch (const adhroll::Error& e) {
    if (e.kind() == ErrorKind::internal) FAIL_CHECK(what << ": internal error: " << e.what());
  } catch (const std::exception& e) {
    FAIL_CHECK(what << ": not an adhroll::Error: " << e.what());
  }
}

// Every evaluation of one model at c on both branches (scalar and batch), its pressure and a contact step.
template <class M>
void evaluate_everything(const std::string& name, const M& m, double c) {
  for (const Branch b : {Branch::approach, Branch::withdrawal}) {
    const std::string what = name + " at c/rho = " + detail::format_double(c) + " (" + to_string(b) + ")";
    no_internal_error(what, [&] {
      const AsperityState s = b == Branch::approach ? m.approach(c) : m.withdrawal(c);
      if (!(std::isfinite(s.q_over_Estar_rho2) && std::isfinite(s.a_over_rho) && s.a_over_rho >= 0.0))
        FAIL_CHECK(what << ": q = " << s.q_over_Estar_rho2 << ", a = " << s.a_over_rho);
    });
  }
}

}  // namespace

TEST_CASE("the model's range is refused outside and solved inside: no internal error escapes (fuzzed, seeded)",
          "[reliability][input][domain]") {
  std::mt19937_64 rng(0xD0'3A1'F022);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::vector<double> edges = edge_values();
  std::vector<std::pair<double, double>> materials;
  for (const double g : edges)
    for (const double p : edges) materials.emplace_back(g, p);
  // Random pairs over every exponent, either sign, and pairs inside the range by lambda and p0bar (edges included).
  for (int i = 0; i < 300; ++i) {
    const double g = (u(rng) < 0.1 ? -1.0 : 1.0) * std::pow(10.0, -320.0 + 628.0 * u(rng));
    const double p = std::pow(10.0, -320.0 + 628.0 * u(rng));
    materials.emplace_back(g, p);
    const double lambda = std::pow(10.0, -4.0 + 8.0 * u(rng)), p0 = std::pow(10.0, -9.0 * u(rng));
    materials.emplace_back(9.0 * p0 * p0 / (2.0 * boost::math::double_constants::pi * lambda * lambda * lambda), p0);
  }
  const AsperityTable table = AsperityTable::embedded();
  int inside = 0;
  for (const auto& [g, p] : materials) {
    const std::string name = "gamma/(p0 rho) = " + detail::format_double(g) + ", p0/E* = " + detail::format_double(p);
    INFO(name);
    if (!ModelDomain::contains(g, p)) {
      // Outside: refused at construction, as bad input, naming the value.
      try {
        const ExactAsperity e{Material(g, p)};
        FAIL_CHECK(name << ": constructed outside the model's range (lambda = " << e.lambda() << ")");
      } catch (const adhroll::Error& e) {
        CHECK(e.kind() == ErrorKind::bad_argument);
      }
      for (const ModelSource s : {ModelSource::exact, ModelSource::table, ModelSource::table_or_exact})
        no_internal_error(name + " bind (" + to_string(s) + ")", [&] { (void)AsperityModel::bind(s, g, p); });
      continue;
    }
    ++inside;
    ExactAsperity ex{Material(0.01, 0.1)};
    REQUIRE_NOTHROW(ex = ExactAsperity{Material(g, p)});
    std::vector<double> cs = edges;
    for (const double c0 : {ex.c_l(), ex.c_r(), ex.c_contact()})
      for (const double c : {c0, std::nextafter(c0, -inf_), std::nextafter(c0, inf_), c0 + 1e-9 * std::fabs(c0)})
        cs.push_back(c);
    for (int k = 0; k < 4; ++k) cs.push_back(ex.c_l() + (10.0 - ex.c_l()) * std::pow(u(rng), 4));
    for (const double c : cs) {
      evaluate_everything("exact, " + name, ex, c);
      no_internal_error("table, " + name + " without binding", [&] {
        (void)table.approach(g, p, c, ModelSource::table_or_exact);
        (void)table.withdrawal(g, p, c, ModelSource::table_or_exact);
      });
    }
    const AsperityModel model = AsperityModel::bind(ModelSource::table_or_exact, table, g, p);
    no_internal_error(name + " batch and steps", [&] {
      std::vector<double> q(cs.size()), a(cs.size());
      (void)ex.pressure(ex.approach(ex.c_r()), 0.5 * ex.approach(ex.c_r()).b_over_rho);
      ContactHistory h;
      for (const double c : cs)
        if (std::isfinite(c) && c <= 10.0) (void)model.step(h, c);
      model.evaluate(Branch::withdrawal, cs.data(), cs.size(), q.data(), a.data());  // bad c: bad_argument
    });
  }
  CHECK(inside > 300);  // the random pairs inside the range, at least
}
