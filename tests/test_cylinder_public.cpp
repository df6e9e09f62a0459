// The public adhroll::Cylinder and adhroll::Evaluation: validate() holds every rule of the evaluation choice
// with one message each, and every Evaluation reaches the engine call it names, bit for bit. Tags [cylinder].
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_impl.hpp"
#include "adhroll/evaluation.hpp"
#include "adhroll/model.hpp"

using namespace adhroll;
using Catch::Matchers::Contains;

namespace {

std::string message_of(const Evaluation& e) {
  try {
    validate(e);
  } catch (const Error& err) {
    CHECK(err.kind() == ErrorKind::bad_argument);
    return err.what();
  }
  return "";
}

Evaluation gaussian(double sigma) {
  Evaluation e;
  e.heights = Heights::gaussian;
  e.sigma_over_R = sigma;
  return e;
}

// Equal as doubles, bit for bit: the public class adds no arithmetic.
void check_same(const CylinderState& a, const CylinderState& b) {
  CHECK(a.c_over_R == b.c_over_R);
  CHECK(a.load_over_EstarR2 == b.load_over_EstarR2);
  CHECK(a.N_r == b.N_r);
  CHECK(a.N_l == b.N_l);
  CHECK(a.real_area_over_R2 == b.real_area_over_R2);
  CHECK(a.nominal_area_over_R2 == b.nominal_area_over_R2);
  CHECK(a.load_error_over_EstarR2 == b.load_error_over_EstarR2);
}

void check_same(const LoadSolutions& a, const LoadSolutions& b) {
  CHECK(a.c_over_R == b.c_over_R);
  REQUIRE(a.gaps.size() == b.gaps.size());
  for (std::size_t i = 0; i < a.gaps.size(); ++i) {
    CHECK(a.gaps[i].c_over_R == b.gaps[i].c_over_R);
    CHECK(a.gaps[i].load_below_over_EstarR2 == b.gaps[i].load_below_over_EstarR2);
  }
}

}  // namespace

TEST_CASE("validate(Evaluation) accepts every meaningful choice and names the value it refuses", "[cylinder]") {
  Evaluation e;
  CHECK(message_of(e).empty());
  CHECK(e.single_level());
  e.sigma_over_R = 1e-4;  // the paper's mixed model: single-level load, Gaussian moment
  CHECK((message_of(e).empty() && e.single_level() && e.gaussian_moment()));
  CHECK(message_of(gaussian(1e-5)).empty());
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (double bad : {-1e-5, nan, inf}) {
    Evaluation b;
    b.sigma_over_R = bad;
    CHECK_THAT(message_of(b), Contains("sigma/R = ") && Contains("finite and >= 0"));
  }
  CHECK_THAT(message_of(gaussian(0.0)), Contains("Gaussian heights") && Contains("sigma/R = 0"));
  Evaluation paper;
  paper.n1 = GaussianN1::paper;
  CHECK_THAT(message_of(paper), Contains("N Phi(c/sigma)") && Contains("sigma/R = 0"));
  for (double bad : {-0.25, 1.0, nan}) {
    Evaluation b;
    b.phase = bad;
    CHECK_THAT(message_of(b), Contains("lattice phase = ") && Contains("[0, 1)"));
  }
  Evaluation avg;
  avg.phase_average = true;
  CHECK(message_of(avg).empty());
  CHECK_FALSE(avg.single_level());
  avg.phase = 0.5;
  CHECK_THAT(message_of(avg), Contains("phase average") && Contains("lattice phase = 0.5"));
}

TEST_CASE("every Evaluation reaches the engine call it names, bit for bit", "[cylinder]") {
  const AsperityModel model = AsperityModel::bind(ModelSource::table, 0.01, 0.1);
  const Geometry g{0.01, 5000};
  const Cylinder cyl(model, g);
  const TableCylinder engine(*model.table_model(), g);
  const double sigma = 2e-5;
  const GaussianHeights h{sigma};
  for (double c : {-2e-4, -5e-5, 3e-4, 9.27e-4, 1.5e-3}) {
    INFO("c/R = " << c);
    // One level at phase 0, and the paper's mixed model (its moment alone over the heights).
    Evaluation e;
    check_same(cyl.state(c, e), engine.state(c));
    CHECK(cyl.state(c, e).moment_over_EstarR3 == engine.moment_over_EstarR3(c));
    CHECK(cyl.load_over_EstarR2(c, e) == engine.load_over_EstarR2(c));
    e.sigma_over_R = sigma;
    check_same(cyl.state(c, e), engine.state(c));
    CHECK(cyl.moment_over_EstarR3(c, e) == engine.moment_over_EstarR3(c, h));
    CHECK(cyl.warnings(c, e).size() == engine.warnings(c).size());
    // Gaussian heights, at phase 0 and at another phase.
    const Evaluation gs = gaussian(sigma);
    check_same(cyl.state(c, gs), engine.state(c, h));
    CHECK(cyl.load_over_EstarR2(c, gs) == engine.load_over_EstarR2(c, h));
    CHECK(cyl.state(c, gs).moment_over_EstarR3 == engine.moment_over_EstarR3(c, h));
    Evaluation gp = gs;
    gp.phase = 0.3;
    check_same(cyl.state(c, gp), engine.with_phase(0.3).state(c, h));
    // One level at another phase, and the phase average with and without heights.
    Evaluation p;
    p.phase = 0.3;
    check_same(cyl.state(c, p), engine.with_phase(0.3).state(c));
    CHECK(cyl.load_over_EstarR2(c, p) == engine.with_phase(0.3).load_over_EstarR2(c));
    Evaluation avg;
    avg.phase_average = true;
    check_same(cyl.state(c, avg), engine.phase_average(c));
    CHECK(cyl.load_over_EstarR2(c, avg) == engine.phase_average_load_over_EstarR2(c));
    Evaluation ag = gs;
    ag.phase_average = true;
    check_same(cyl.state(c, ag), engine.phase_average(c, h));
  }
  check_same(cyl.solve_load(1.25e-4), engine.solve_load(1.25e-4));
  check_same(cyl.solve_load(1.25e-4, gaussian(1e-5)), engine.solve_load(1.25e-4, GaussianHeights{1e-5}));
  Evaluation avg;
  avg.phase_average = true;
  check_same(cyl.solve_load(1.25e-4, avg), engine.solve_load_phase_average(1.25e-4));
  Evaluation p;
  p.phase = 0.75;
  check_same(cyl.solve_load(1.25e-4, p), engine.with_phase(0.75).solve_load(1.25e-4));
  CHECK(cyl.profile(9.27e-4).size() == engine.profile(9.27e-4).size());
  REQUIRE_THROWS_AS(cyl.profile(9.27e-4, gaussian(sigma)), Error);
  REQUIRE_THROWS_AS(cyl.profile(9.27e-4, avg), Error);
  REQUIRE_THROWS_AS(cyl.state(9.27e-4, gaussian(0.0)), Error);
  CHECK(cyl.phase_range(1.25e-4).c_min_over_R == engine.phase_range(1.25e-4).c_min_over_R);
}

TEST_CASE("the public Cylinder on the exact model and on a fallback model", "[cylinder]") {
  const AsperityModel exact = AsperityModel::bind(ModelSource::exact, 0.01, 0.1);
  CHECK(exact.source() == ModelSource::exact);
  const Geometry g{0.01, 5000};
  const Cylinder cyl(exact, g);
  const ExactCylinder engine(*exact.exact_model(), g);
  check_same(cyl.state(9.27e-4), engine.state(9.27e-4));
  // Outside the table: table refuses (out_of_domain, no hint in the core's message), table_or_exact serves it.
  try {
    (void)AsperityModel::bind(ModelSource::table, 2.0, 0.1);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::out_of_domain);
    CHECK_THAT(e.what(), Contains("gamma/(p0 rho) = 2") && Contains("outside the table's domain"));
    CHECK_THAT(with_hint(e, "pass X").what(), Contains("] (pass X)"));
  }
  const AsperityModel fallback = AsperityModel::bind(ModelSource::table_or_exact, 2.0, 0.1);
  CHECK((fallback.source() == ModelSource::table_or_exact && fallback.evaluates_exactly()));
  const ExactAsperity e2(Material(2.0, 0.1));
  CHECK(fallback.withdrawal(0.1).q_over_Estar_rho2 == e2.withdrawal(0.1).q_over_Estar_rho2);
}
