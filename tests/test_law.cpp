// One model, two laws (docs/model.md §15): AsperityModel carries its adhesion law; the Maugis-Dugdale law binds
// the same model as before, bit for bit; the Lennard-Jones law reaches the cylinder, the rough sphere, Gaussian
// heights, the phase average and contact histories. Tags [law].
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/lennard_jones.hpp"
#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"

using namespace adhroll;

namespace {
// gammabar giving Tabor's mu at p0bar: mu^3 = p0bar^2 (9 sqrt3/16)^3 / gammabar (docs/model.md §15).
double gamma_for_mu(double mu, double p0) {
  return p0 * p0 * std::pow(9.0 * std::sqrt(3.0) / 16.0, 3) / (mu * mu * mu);
}

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no adhroll::Error)";
}
}  // namespace

TEST_CASE("Laws: names and the Maugis-Dugdale default, bit for bit", "[law]") {
  CHECK(parse_adhesion_law("md") == AdhesionLaw::maugis_dugdale);
  CHECK(parse_adhesion_law("lj") == AdhesionLaw::lennard_jones);
  CHECK(std::string(to_string(AdhesionLaw::lennard_jones)) == "lj");
  CHECK_THAT(message_of([] { (void)parse_adhesion_law("LJ9"); }),
             Catch::Contains("law = 'LJ9' is invalid: it must be md (Maugis-Dugdale) or lj (Lennard-Jones)"));
  for (const ModelSource s : {ModelSource::table, ModelSource::exact}) {
    const AsperityModel a = AsperityModel::bind(s, 0.01, 0.1);
    const AsperityModel b = AsperityModel::bind(AdhesionLaw::maugis_dugdale, s, 0.01, 0.1);
    CHECK(b.law() == AdhesionLaw::maugis_dugdale);
    CHECK(b.lj_model() == nullptr);
    CHECK(a.c_l() == b.c_l());
    CHECK(a.dw() == b.dw());
    for (const double c : {-0.016, -0.01, 0.0, 0.3}) {
      CHECK(a.withdrawal(c).q_over_Estar_rho2 == b.withdrawal(c).q_over_Estar_rho2);
      CHECK(a.approach(c).a_over_rho == b.approach(c).a_over_rho);
    }
  }
  // mu of a material: lambda = 1.1570 mu for both laws' models (the ratio (9/(2 pi))^(1/3) 16/(9 sqrt3)).
  const AsperityModel m = AsperityModel::bind(ModelSource::exact, 0.01, 0.1);
  CHECK(m.lambda() / m.mu() == Approx(1.1570).epsilon(1e-4));  // the constant to its 5 digits
}

TEST_CASE("Laws: Lennard-Jones below the critical mu, single-valued, on the cylinder and the sphere", "[law]") {
  // mu = 0.5 < 0.70: no loop, no loss. Both thresholds sit at the tail's cut, so the cylinder's load is the plain
  // lattice sum of the one curve, and its moment is 0.
  const double p0 = 0.12, g = gamma_for_mu(0.5, p0);
  const AsperityModel m = AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::exact, g, p0);
  REQUIRE(m.law() == AdhesionLaw::lennard_jones);
  REQUIRE(m.lj_model() != nullptr);
  CHECK(m.lj_model()->single_valued());
  CHECK(!m.lj_model()->jump_in_c().has_value());
  CHECK(m.dw() == 0.0);
  CHECK(m.mu() == Approx(0.5).epsilon(1e-12));  // gamma_for_mu inverts tabor_mu to rounding
  const double rho = 1e-3;
  const long long N = 2000;
  const Cylinder cyl(m, Geometry{rho, N});
  const double c = 2.0 * rho;  // pressed in 2 rho: a few asperities in contact, the rest in the tail
  double sum = 0.0;
  const double pi = std::acos(-1.0);
  for (long long i = -N / 2; i < N / 2; ++i) {
    const double s = std::sin(pi * static_cast<double>(i) / static_cast<double>(N));
    const double ci = (c - 2.0 * s * s) / rho;
    if (ci >= m.c_l()) sum += m.withdrawal(ci).q_over_Estar_rho2 * rho * rho;
  }
  const CylinderState st = cyl.state(c);
  INFO("P = " << st.load_over_EstarR2 << ", lattice sum " << sum);
  // The engine sums the same states in another order (and its approach side starts at c_r, 1e-9 |c_cut| above
  // c_l, where the tail is 1e-5 pi w rho): 1e-12 relative covers rounding over ~100 terms.
  CHECK(std::fabs(st.load_over_EstarR2 - sum) <= 1e-12 * std::fabs(sum));
  CHECK(st.moment_over_EstarR3 == 0.0);
  Evaluation gauss;
  gauss.heights = Heights::gaussian;
  gauss.sigma_over_R = 1e-5;
  CHECK(cyl.state(c, gauss).moment_over_EstarR3 == 0.0);
  Evaluation avg;
  avg.phase_average = true;
  const double Pavg = cyl.state(c, avg).load_over_EstarR2;
  CHECK(std::fabs(Pavg - sum) < 0.05 * std::fabs(sum));  // the average over the phase, near one phase's sum
  const RoughSphere sphere(m, SphereGeometry{0.01, 1e5});
  const SphereState ss = sphere.state(0.02 * 0.01);
  CHECK(std::isfinite(ss.load_over_EstarR2));
  CHECK(ss.moment_over_EstarR3 == 0.0);  // no loop: no loss, no rolling resistance
}

TEST_CASE("Laws: Lennard-Jones with a loop on the cylinder: the law's own loss gives the moment", "[law]") {
  const double p0 = 0.3, g = gamma_for_mu(2.0, p0);
  const AsperityModel m = AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::exact, g, p0);
  const LJAsperity& l = *m.lj_model();
  REQUIRE(!l.single_valued());
  CHECK(m.c_r() == *l.jump_in_c());
  CHECK(m.c_l() == *l.jump_out_c());
  CHECK(m.dw() > 0.0);
  CHECK(m.dw() == l.exact_model()->dw());
  // On and above c_r the two paths are one state, bit for bit (the rule the cylinder relies on).
  for (const double dc : {0.0, 0.01, 1.0}) {
    const double c = m.c_r() + dc;
    CHECK(m.approach(c).q_over_Estar_rho2 == m.withdrawal(c).q_over_Estar_rho2);
  }
  const double rho = 1e-3;
  const Cylinder cyl(m, Geometry{rho, 2000});
  const double c = 2.0 * rho, pi = std::acos(-1.0);
  // GM2007 (4.2): M = N dw/(2 pi) once asperities jump in, with dw the Lennard-Jones loop's.
  CHECK(cyl.state(c).moment_over_EstarR3 == Approx(2000 * m.dw() * rho * rho * rho / (2 * pi)).epsilon(1e-14));
  // A contact history: attached from c_r, released below c_l onto the far-field path, one loop counted.
  ContactHistory h;
  (void)m.step(h, m.c_r() + 0.01);
  CHECK(attached(h));
  const double below = *l.jump_out_c() - 0.01;
  const AsperityState s = m.step(h, below);
  CHECK(!attached(h));
  CHECK(h.detachments == 1.0);
  CHECK(s.q_over_Estar_rho2 == m.approach(below).q_over_Estar_rho2);
  CHECK(s.q_over_Estar_rho2 < 0.0);  // still attracted: the tail acts after the jump-out
}

TEST_CASE("Laws: Lennard-Jones bad input names the value and the range", "[law]") {
  // mu = 80, beyond the exact model's [0.02, 20].
  CHECK_THAT(message_of([] { (void)AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::exact, 1e-6, 1.0); }),
             Catch::Contains("outside the Lennard-Jones model's range [0.02, 20]"));
  // The table source needs the table's domain; without an embedded table, ModelSource::table says so and
  // table_or_exact uses the exact model.
  const double p0 = 0.12, g = gamma_for_mu(0.5, p0);
  bool embedded = true;
  try {
    (void)LJTable::embedded();
  } catch (const Error&) {
    embedded = false;
  }
  if (!embedded) {
    CHECK_THAT(message_of([&] { (void)AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::table, g, p0); }),
               Catch::Contains("embeds no Lennard-Jones table"));
    const AsperityModel m = AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::table_or_exact, g, p0);
    CHECK(m.evaluates_exactly());
    CHECK(m.source() == ModelSource::table_or_exact);
  } else {
    const double gbig = gamma_for_mu(0.03, 0.01);  // mu = 0.03, below the table's 0.05
    CHECK_THAT(
        message_of([&] { (void)AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::table, gbig, 0.01); }),
        Catch::Contains("outside the Lennard-Jones table's domain [0.05, 10]"));
  }
  CHECK_THAT(message_of([] { (void)AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::exact, -1.0, 0.1); }),
             Catch::Contains("-1"));
}

TEST_CASE("Laws: a warning where the Maugis-Dugdale loss is the step law's", "[law]") {
  // gammabar 0.2, p0bar 0.05 (lambda ~ 0.3): below 0.8 the cylinder warns, naming lambda, the
  // loss and what the Lennard-Jones law gives; at the paper's lambda = 1.13 it does not; never under Lennard-Jones.
  const double g = 0.2, p = 0.05;
  const AsperityModel md = AsperityModel::bind(ModelSource::exact, g, p);
  REQUIRE(md.lambda() < WarningLimits::min_maugis_dugdale_lambda);
  const Cylinder cyl(md, Geometry{1e-3, 2000});
  const auto has = [](const std::vector<Warning>& w) {
    for (const Warning& x : w)
      if (x.kind == WarningKind::step_law_loss) return x.message;
    return std::string();
  };
  const std::string msg = has(cyl.scene_warnings());
  CHECK_THAT(msg, Catch::Contains("lambda = " + detail::format_double(md.lambda()) + " < 0.8"));
  CHECK_THAT(msg, Catch::Contains("Lennard-Jones law (mu = " + detail::format_double(md.mu())));
  CHECK_THAT(msg, Catch::Contains("dw = 0"));
  CHECK(!has(cyl.warnings(0.0)).empty());
  const Cylinder paper(AsperityModel::bind(ModelSource::exact, 0.01, 0.1), Geometry{1e-3, 2000});
  CHECK(has(paper.scene_warnings()).empty());
  const AsperityModel lj = AsperityModel::bind(AdhesionLaw::lennard_jones, ModelSource::exact, 0.5, 0.2);
  CHECK(has(Cylinder(lj, Geometry{1e-3, 2000}).scene_warnings()).empty());
}
