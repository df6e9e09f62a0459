// The exact curve by its contact radius (MaugisCurve::contact_at_radius, ExactAsperity::at_contact_radius,
// si::Sphere::at_contact_radius): it returns the exact model's own parametric points, stable or not, it agrees
// with ContactEngineering/Adhesion's MaugisDugdale load and displacement by contact radius, and it gives the
// stable states back from their radii; and Maugis' parameter in SI units (si::maugis_parameter and its inverse
// si::cohesive_stress). Tags [exact][parametric], [si].
#include <catch2/catch.hpp>

#include <array>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll/exact.hpp"
#include "adhroll/si.hpp"

using namespace adhroll;
using Catch::Matchers::Contains;

namespace {

using boost::math::double_constants::half_pi;
constexpr double eps = std::numeric_limits<double>::epsilon();

// Both sides of each regime switch, the paper's asperity, and the JKR and DMT ends.
const std::vector<double> kLambdas = {0.05, 0.5, 0.65, 0.66, 0.93, 0.95, 1.127, 3.0, 20.0};

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("contact_at_radius returns the curve's own point at its contact radius, stable or not",
          "[exact][parametric]") {
  for (double lambda : kLambdas) {
    const MaugisCurve curve(lambda);
    // theta from next to the onset (pi/2, a -> 0: the unstable part next to it) deep into the Hertz tail.
    for (int i = 1; i < 200; ++i) {
      const double theta = half_pi * std::pow(1e-5, i / 200.0);
      const MaugisPoint p = curve.contact(theta);
      const MaugisPoint q = curve.contact_at_radius(p.A);
      INFO("lambda = " << lambda << ", theta = " << theta << ", A = " << p.A);
      CHECK(q.kind == ContactKind::contact);
      // The root of A(theta) = A is found to the last bits of theta; A(theta) is evaluated with a few ulps of
      // rounding, which moves the root by |dA/dtheta|^-1 of it: 16 ulps of theta and of A cover both.
      CHECK(std::fabs(q.param - theta) <= 16 * eps * theta + 16 * eps * std::fabs(p.A / p.dA));
      const double dtheta = std::fabs(q.param - theta) + eps * theta;
      // Each output moves by its slope times that, plus its own rounding (16 ulps).
      CHECK(std::fabs(q.A - p.A) <= 16 * eps * p.A);
      CHECK(std::fabs(q.delta - p.delta) <= std::fabs(p.ddelta) * dtheta + 16 * eps * (std::fabs(p.delta) + 1));
      CHECK(std::fabs(q.P - p.P) <= std::fabs(p.dP) * dtheta + 16 * eps * (std::fabs(p.P) + 1));
    }
    // A = 0 is the onset, the contact branch's end.
    CHECK(curve.contact_at_radius(0.0).param == half_pi);
  }
}

TEST_CASE("contact_at_radius agrees with ContactEngineering/Adhesion's load and displacement by contact radius",
          "[exact][parametric]") {
  const std::string path = std::string(ADHROLL_TEST_DATA) + "/maugis_contact_branch_reference.csv";
  std::ifstream in(path);
  INFO("reference file " << path);
  REQUIRE(in.good());
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("lambda", 0) == 0) continue;
    std::istringstream ss(line);
    std::vector<double> v;
    for (std::string tok; std::getline(ss, tok, ',');) v.push_back(std::stod(tok));
    REQUIRE(v.size() == 5);
    const double lambda = v[0], m = v[1], A = v[2], P = v[3], delta = v[4];
    const MaugisPoint p = MaugisCurve(lambda).contact_at_radius(A);
    INFO("lambda = " << lambda << ", A = " << A);
    // The peer printed 6 decimals: 1e-6 for that and its own root, plus 1e-12 relative for the largest values.
    // Through A, the printed radius' rounding (5e-7) moves P and delta by their slopes in A, up to 3 A^2 and
    // 2 A for the Hertz tail's P ~ A^3 and delta ~ A^2.
    const double dA = 5e-7;
    CHECK(std::fabs(p.P - P) <= 1e-6 + 1e-12 * std::fabs(P) + 3.0 * A * A * dA);
    CHECK(std::fabs(p.delta - delta) <= 1e-6 + 1e-12 * std::fabs(delta) + 2.0 * A * dA);
    CHECK(std::fabs(p.B / p.A - m) <= 1e-6 * m + dA / A * m);  // m = b/a
    ++rows;
  }
  CHECK(rows == 30);
}

TEST_CASE("ExactAsperity::at_contact_radius gives the stable states back from their contact radii",
          "[exact][parametric]") {
  for (double lambda : kLambdas) {
    // A material with this lambda at p0/E* = 0.1: gammabar = (9/(16 pi)) (2 p0bar^(2/3)/lambda)^3.
    const double p0 = 0.1,
                 g = 9.0 / (16.0 * boost::math::double_constants::pi) * std::pow(2 * std::cbrt(p0 * p0) / lambda, 3);
    const ExactAsperity e(Material(g, p0));
    INFO("lambda = " << lambda << ", gammabar = " << g);
    for (double c : {0.5 * e.c_r(), 0.0, 0.01, 0.1, 1.0, 5.0}) {
      if (c < e.c_contact() + 0.1 * std::fabs(e.c_l())) continue;  // away from the fold's square root
      const AsperityState s = e.approach(c);
      REQUIRE(s.kind == ContactKind::contact);
      const AsperityState r = e.at_contact_radius(s.a_over_rho);
      INFO("c = " << c);
      // The stable solve and the radius solve each land within a few ulps of their roots; c and q then agree
      // to the curve's slope in a, bounded here by 1e-11 of the scales.
      CHECK(std::fabs(r.c_over_rho - c) <= 1e-11 * (std::fabs(c) + std::fabs(e.c_l())));
      CHECK(std::fabs(r.q_over_Estar_rho2 - s.q_over_Estar_rho2) <=
            1e-11 * (std::fabs(s.q_over_Estar_rho2) + std::fabs(e.pull_off())));
      CHECK(std::fabs(r.b_over_rho - s.b_over_rho) <= 1e-11 * s.b_over_rho);
    }
  }
}

TEST_CASE("si::Sphere::at_contact_radius scales the rho-unit curve, and bad radii are refused", "[si][parametric]") {
  const double rho = 2e-6, E = 2e9, w = 0.5, p0 = 2.5e8;
  const si::Sphere s(rho, E, w, p0);
  const ExactAsperity e(Material(w / (p0 * rho), p0 / E));
  const std::vector<double> a = {1e-9, 1e-8, 1e-7, 4e-7};
  std::vector<double> pen(a.size()), force(a.size());
  s.at_contact_radius(a.data(), a.size(), pen.data(), force.data());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const AsperityState r = e.at_contact_radius(a[i] / rho);
    // One multiplication by rho (or E* rho^2, itself two roundings) away: 4 ulps.
    CHECK(std::fabs(pen[i] - r.c_over_rho * rho) <= 4 * eps * std::fabs(pen[i]));
    CHECK(std::fabs(force[i] - r.q_over_Estar_rho2 * E * rho * rho) <= 4 * eps * std::fabs(force[i]));
    const si::SphereState one = s.at_contact_radius(a[i]);
    CHECK(one.penetration == pen[i]);  // the scalar call is the batch call of one
    CHECK(one.force == force[i]);
    CHECK(one.contact_radius == a[i]);
  }
  // A table-bound sphere and an exact one share the curve: the same numbers.
  CHECK(si::Sphere(rho, E, w, p0, ModelSource::exact).at_contact_radius(1e-7).force == s.at_contact_radius(1e-7).force);
  for (double bad : {-1e-9, std::nan(""), std::numeric_limits<double>::infinity()}) {
    const std::string what = message_of([&] { (void)s.at_contact_radius(bad); });
    CHECK_THAT(what, Contains("contact_radius = ") && Contains("must be finite and >= 0"));
  }
  std::vector<double> partly = {1e-8, -1.0};
  std::vector<double> out = {7.0, 7.0};
  CHECK_THROWS_AS(s.at_contact_radius(partly.data(), 2, out.data(), nullptr), Error);
  CHECK(out == std::vector<double>{7.0, 7.0});  // validated before anything is written
  CHECK_THAT(message_of([] { (void)MaugisCurve(1.0).contact_at_radius(-1.0); }), Contains("a/L = -1 is invalid"));
  CHECK_THAT(message_of([&] { (void)e.at_contact_radius(std::nan("")); }), Contains("a/rho = nan is invalid"));
}

TEST_CASE("si::maugis_parameter is the sphere's lambda and si::cohesive_stress inverts it", "[si][parametric]") {
  for (const auto& [rho, E, w, p0] : std::vector<std::array<double, 4>>{
           {2e-6, 2e9, 0.5, 2.5e8}, {1e-6, 1e9, 0.01, 1e8}, {1e-3, 1e6, 0.05, 1e4}, {5e-9, 1e11, 1.0, 1e10}}) {
    INFO("rho = " << rho << ", E* = " << E << ", w = " << w << ", p0 = " << p0);
    const double lambda = si::maugis_parameter(rho, E, w, p0);
    CHECK(lambda == Material(w / (p0 * rho), p0 / E).lambda());
    // Maugis (1992): lambda = 2 p0 / (pi w K^2/rho)^(1/3), K = 4 E*/3; a dozen roundings apart.
    const double K = 4.0 * E / 3.0;
    CHECK(std::fabs(lambda - 2.0 * p0 / std::cbrt(boost::math::double_constants::pi * w * K * K / rho)) <=
          32 * eps * lambda);
    // The inverse: cube roots and products, a dozen roundings each way.
    CHECK(std::fabs(si::cohesive_stress(lambda, rho, E, w) - p0) <= 32 * eps * p0);
  }
  CHECK_THAT(message_of([] { (void)si::maugis_parameter(-1.0, 1e9, 0.01, 1e8); }),
             Contains("radius = -1 m is invalid: it must be finite and > 0"));
  CHECK_THAT(message_of([] { (void)si::maugis_parameter(1e-6, 1e9, std::nan(""), 1e8); }),
             Contains("work_of_adhesion = nan J/m^2 is invalid"));
  CHECK_THAT(message_of([] { (void)si::cohesive_stress(0.0, 1e-6, 1e9, 0.01); }),
             Contains("maugis_parameter = 0 is invalid"));
  CHECK_THAT(message_of([] { (void)si::cohesive_stress(1.0, 1e-6, 0.0, 0.01); }),
             Contains("elastic_modulus = 0 Pa is invalid"));
  CHECK_THAT(message_of([] { (void)si::cohesive_stress(1e300, 1e-300, 1e300, 1e300); }),
             Contains("cohesive_stress = inf is not a normal double"));
}
