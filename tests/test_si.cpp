// SI units (adhroll/si.hpp): the sphere and the rough cylinder against the dimensionless models they scale,
// the pull-off between the DMT and JKR limits, the root rule of the cylinder under a load, and every refusal.
// Tags [si].
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/si.hpp"
#include "adhroll/table.hpp"

using namespace adhroll;
using Catch::Matchers::Contains;

namespace {

using boost::math::double_constants::pi;

// rho = 2 um, E* = 2 GPa, w = 0.5 J/m^2, p0 = 250 MPa: gamma/(p0 rho) = 1e-3, p0/E* = 0.125.
constexpr double kRho = 2e-6, kE = 2e9, kW = 0.5, kP0 = 2.5e8;

/// Single-level heights, sigma [m] for the moment alone.
si::Evaluation single(double sigma) { return si::Evaluation{Heights::single, sigma}; }
/// Gaussian heights of r.m.s. sigma [m] (single level for sigma = 0), optionally averaged over the phase.
si::Evaluation expected(double sigma, bool phase_average = false) {
  return si::Evaluation{sigma > 0.0 ? Heights::gaussian : Heights::single, sigma, GaussianN1::shifted_by_c_r,
                        phase_average};
}

/// |x - ref| <= rel |ref|
bool close(double x, double ref, double rel) { return std::fabs(x - ref) <= rel * std::fabs(ref); }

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

TEST_CASE("si::Sphere: the rho-unit asperity times E* rho^2, rho and E* rho^3", "[si]") {
  const si::Sphere s(kRho, kE, kW, kP0);
  // The derived parameters: w/(p0 rho) and p0/E*, each one division away from the inputs (1 ulp each).
  CHECK(close(s.gamma_over_p0rho(), 1e-3, 4e-16));
  CHECK(close(s.p0_over_Estar(), 0.125, 0.0));
  const TableAsperity a = AsperityTable::embedded().asperity(s.gamma_over_p0rho(), s.p0_over_Estar());
  CHECK(s.lambda() == a.lambda());
  CHECK_FALSE(s.evaluates_exactly());
  // Scales of docs/model.md §2; products of three doubles: a few ulps.
  const double ulps = 8 * std::numeric_limits<double>::epsilon();
  CHECK(close(s.jump_in_penetration(), -kW / kP0, ulps));  // c^r = -h0 = -w/p0
  CHECK(close(s.jump_out_penetration(), a.c_l() * kRho, ulps));
  CHECK(close(s.pull_off_force(), a.pull_off() * kE * kRho * kRho, ulps));
  CHECK(close(s.loss_per_cycle(), a.dw() * kE * kRho * kRho * kRho, ulps));
  std::vector<double> pen, f(600), r(600);
  for (int i = 0; i < 600; ++i) pen.push_back(s.jump_out_penetration() * 1.2 + 0.3 * kRho * i / 599.0);
  for (Branch d : {Branch::approach, Branch::withdrawal}) {
    s.evaluate(d, pen.data(), pen.size(), f.data(), r.data());  // 600 > one 256-point chunk
    for (std::size_t i = 0; i < pen.size(); ++i) {
      const AsperityState st = d == Branch::approach ? a.approach(pen[i] / kRho) : a.withdrawal(pen[i] / kRho);
      CHECK(f[i] == s.force(pen[i], d));
      CHECK(r[i] == s.contact_radius(pen[i], d));
      CHECK(close(f[i], st.q_over_Estar_rho2 * kE * kRho * kRho, ulps));
      CHECK(close(r[i], st.a_over_rho * kRho, ulps));
    }
  }
}

TEST_CASE("si::Sphere: the pull-off force lies between JKR's 1.5 pi w rho and DMT's 2 pi w rho", "[si]") {
  // Maugis (1992): the load-controlled pull-off falls from 2 pi w R (DMT, lambda -> 0) to 1.5 pi w R (JKR):
  // an SI check with nothing of the library's scaling in it.
  for (double p0 : {3e6, 3e7, 3e8, 1e9})
    for (double rho : {1e-7, 1e-6, 1e-5}) {
      const double w = 0.05, E = 1e10;
      const si::Sphere s(rho, E, w, p0);
      INFO("rho = " << rho << ", p0 = " << p0 << ", lambda = " << s.lambda());
      CHECK(-s.pull_off_force() >= 1.5 * pi * w * rho * (1 - 1e-9));
      CHECK(-s.pull_off_force() <= 2.0 * pi * w * rho * (1 + 1e-9));
      CHECK(s.loss_per_cycle() > 0.0);
    }
}

TEST_CASE("si::Sphere: sources, steps, and every refusal names the value", "[si]") {
  const si::Sphere exact(kRho, kE, kW, kP0, ModelSource::exact);
  CHECK(exact.evaluates_exactly());
  const ExactAsperity e(Material(exact.gamma_over_p0rho(), exact.p0_over_Estar()));
  CHECK(exact.force(1e-8) == e.approach(1e-8 / kRho).q_over_Estar_rho2 * kE * kRho * kRho);
  // Outside the table (gamma/(p0 rho) = 2): automatic serves it exactly, table refuses it.
  CHECK(si::Sphere(kRho, kE, 1000.0, kP0).evaluates_exactly());
  try {
    si::Sphere(kRho, kE, 1000.0, kP0, ModelSource::table);
    FAIL("no error");
  } catch (const Error& err) {
    CHECK(err.kind() == ErrorKind::out_of_domain);
    CHECK_THAT(err.what(), Contains("work_of_adhesion = 1000 J/m^2") && Contains("gamma/(p0 rho) = 2"));
  }
  // Steps: the rho-unit history rule, scaled.
  const si::Sphere s(kRho, kE, kW, kP0);
  ContactHistory h;
  CHECK(s.step(h, 0.5 * s.jump_in_penetration()).force < 0.0);
  CHECK(attached(h));
  CHECK(s.step(h, 1.01 * s.jump_out_penetration()).force == 0.0);
  CHECK(h.detachments == 1.0);

  CHECK_THAT(message_of([] { si::Sphere(-1.0, kE, kW, kP0); }), Contains("radius = -1 m"));
  CHECK_THAT(message_of([] { si::Sphere(kRho, 0.0, kW, kP0); }), Contains("elastic_modulus = 0 Pa"));
  CHECK_THAT(message_of([] { si::Sphere(kRho, kE, std::nan(""), kP0); }), Contains("work_of_adhesion = nan"));
  CHECK_THAT(message_of([] { si::Sphere(kRho, kE, kW, INFINITY); }), Contains("cohesive_stress = inf Pa"));
  CHECK_THAT(message_of([] { si::Sphere(1e110, 1e100, 1.0, 1.0); }), Contains("E* rho^3"));  // overflows
  CHECK_THAT(message_of([&] { s.force(std::nan("")); }), Contains("penetration = nan m"));
  CHECK_THAT(message_of([&] { s.force(11 * kRho); }), Contains("penetration = 2.2"));
  CHECK(s.force(s.max_penetration()) > 0.0);  // the largest penetration accepted is evaluated
  std::vector<double> bad = {0.0, std::nan("")}, out = {7.0, 7.0};
  REQUIRE_THROWS_AS(s.evaluate(Branch::approach, bad.data(), 2, out.data(), out.data()), Error);
  CHECK(out == std::vector<double>{7.0, 7.0});
  CHECK(h.detachments == 1.0);
  REQUIRE_THROWS_AS(s.step(h, std::nan("")), Error);
  CHECK(h.detachments == 1.0);
}

TEST_CASE("si::Cylinder: the R-unit cylinder per ring and per length", "[si]") {
  // Fig. 4's cylinder in SI: rho = 1 um, R = 100 um (rho/R = 0.01), N = 5000, gamma/(p0 rho) = 0.01, p0/E* = 0.1.
  const double rho = 1e-6, R = 1e-4, E = 1e9;
  const si::Sphere s(rho, E, 1.0, 1e8);
  const si::Cylinder cyl(s, R, 5000);
  const TableAsperity a = AsperityTable::embedded().asperity(s.gamma_over_p0rho(), s.p0_over_Estar());
  const BasicCylinder<TableAsperity> ref(a, Geometry{rho / R, 5000});
  const double l = 2 * pi * R / 5000, ulps = 8 * std::numeric_limits<double>::epsilon();
  CHECK(close(cyl.ring_length(), l, ulps));
  for (double c_over_R :
       {-0.9e-4, 5e-4, 9e-4, 2e-3}) {  // not at a threshold (c^r/R = -1e-4), where SI rounding decides
    const si::CylinderState st = cyl.state(c_over_R * R, single(1e-6));
    const CylinderState r = ref.state(c_over_R);
    INFO("c/R = " << c_over_R);
    CHECK(st.N_r == r.N_r);
    CHECK(st.N_l == r.N_l);
    CHECK(close(st.load_per_ring, r.load_over_EstarR2 * E * R * R, ulps));
    CHECK(close(st.load_per_length, st.load_per_ring / l, ulps));
    CHECK(
        close(st.moment_per_ring, ref.moment_over_EstarR3(c_over_R, GaussianHeights{1e-6 / R}) * E * R * R * R, ulps));
    CHECK(close(st.real_area_per_ring, r.real_area_over_R2 * R * R, ulps));
    CHECK(close(st.nominal_area_per_ring, r.nominal_area_over_R2 * R * R, ulps));
  }
}

TEST_CASE("si::Cylinder: under a load, the smallest root unless P(c) first jumps over the load", "[si]") {
  // N = 1e4 (Fig. 5): P(c) is non-monotone and loads have several roots. Loads from near zero to past the
  // largest reachable: each must give the documented choice, and some must have several roots.
  const double rho = 1e-6, R = 1e-4, E = 1e9;
  const si::Sphere s(rho, E, 1.0, 1e8);
  const si::Cylinder cyl(s, R, 10000);
  const BasicCylinder<TableAsperity> ref(AsperityTable::embedded().asperity(s.gamma_over_p0rho(), s.p0_over_Estar()),
                                         Geometry{rho / R, 10000});
  const double l = cyl.ring_length();
  int several = 0, first_gap = 0, roots_used = 0;
  for (double P = 2e-7; P < 2e-3; P *= 1.7) {
    const LoadSolutions sol = ref.solve_load(P);
    const double W = P * E * R * R / l;  // the same load per length
    INFO("P/(E* R^2) = " << P);
    if (sol.c_over_R.empty() || (!sol.gaps.empty() && sol.gaps.front().c_over_R < sol.c_over_R.front())) {
      const std::string m = message_of([&] { cyl.at_load(W); });
      CHECK_THAT(m, Contains("load_per_length = "));
      CHECK_THAT(m, Contains(sol.c_over_R.empty() ? "never reached" : "jumps over it"));
      if (!sol.c_over_R.empty()) ++first_gap;
      continue;
    }
    ++roots_used;
    several += sol.c_over_R.size() > 1;
    const si::CylinderState st = cyl.at_load(W);
    // The SI load converts back to P to a few ulps, so the solver may return the root a few ulps away.
    CHECK(close(st.penetration, sol.c_over_R.front() * R, 1e-13));
    CHECK(close(st.load_per_length, W, 1e-12));
    const double mu = cyl.rolling_resistance(W);
    CHECK(close(mu, st.moment_per_ring / (st.load_per_ring * R), 1e-15));
    CHECK(mu > 0.0);
  }
  CHECK(roots_used > 5);
  CHECK(several > 0);
  WARN("loads with several roots: " << several << " of " << roots_used << "; first met at a jump: " << first_gap);
  // Refusals.
  CHECK_THAT(message_of([&] { cyl.at_load(0.0); }), Contains("load_per_length = 0 N/m"));
  CHECK_THAT(message_of([&] { cyl.at_load(-1.0); }), Contains("load_per_length = -1 N/m"));
  CHECK_THAT(message_of([&] { cyl.at_load(1e9); }), Contains("never reached"));
  CHECK_THAT(message_of([&] { cyl.rolling_resistance(1.0, single(-1.0)); }), Contains("sigma = -1 m"));
  CHECK_THAT(message_of([&] { cyl.state(1.0); }), Contains("penetration = 1 m"));
  CHECK_THAT(message_of([&] { si::Cylinder(s, 0.5 * rho, 100); }), Contains("rho/R = 2"));
  CHECK_THAT(message_of([&] { si::Cylinder(s, R, 0); }), Contains("N = 0"));
  CHECK_THAT(message_of([&] { si::Cylinder(s, std::nan(""), 10); }), Contains("radius = nan m"));
}

TEST_CASE("si::Cylinder: the lattice phase, expected states, warnings and the phase range scale the R-unit calls",
          "[si]") {
  const double rho = 1e-6, R = 1e-4, E = 1e9, sigma = 1e-8;  // sigma/R = 1e-4
  const si::Sphere s(rho, E, 1.0, 1e8);
  const si::Cylinder cyl(s, R, 5000), shifted(s, R, 5000, 0.5);
  const TableAsperity a = AsperityTable::embedded().asperity(s.gamma_over_p0rho(), s.p0_over_Estar());
  const BasicCylinder<TableAsperity> ref(a, Geometry{rho / R, 5000});
  const GaussianHeights h{sigma / R};
  // Each SI value is an R-unit one times its scale: a few roundings (the same budget as the test above).
  const double ulps = 8 * std::numeric_limits<double>::epsilon(), pen = 9e-8, c = pen / R;
  CHECK((cyl.phase() == 0.0 && shifted.phase() == 0.5));

  // sigma 0, no average: at_penetration's numbers, to the bit.
  const si::CylinderState st = cyl.state(pen);
  const si::CylinderState e0 = cyl.state(pen, expected(0.0));
  CHECK((e0.load_per_ring == st.load_per_ring && e0.N_r == static_cast<double>(st.N_r) &&
         e0.N_l == static_cast<double>(st.N_l) && e0.real_area_per_ring == st.real_area_per_ring &&
         e0.nominal_area_per_ring == st.nominal_area_per_ring && e0.moment_per_ring == st.moment_per_ring));
  const auto matches = [&](const si::CylinderState& x, const CylinderState& r) {
    return close(x.load_per_ring, r.load_over_EstarR2 * E * R * R, ulps) &&
           close(x.load_per_length, x.load_per_ring / cyl.ring_length(), ulps) && x.N_r == r.N_r && x.N_l == r.N_l &&
           close(x.real_area_per_ring, r.real_area_over_R2 * R * R, ulps) &&
           close(x.nominal_area_per_ring, r.nominal_area_over_R2 * R * R, ulps);
  };
  const si::CylinderState g = cyl.state(pen, expected(sigma));
  CHECK(matches(g, ref.state(c, h)));
  CHECK(close(g.moment_per_ring, ref.moment_over_EstarR3(c, h) * E * R * R * R, ulps));
  CHECK(matches(cyl.state(pen, expected(0.0, true)), ref.phase_average(c)));
  CHECK(matches(cyl.state(pen, expected(sigma, true)), ref.phase_average(c, h)));
  CHECK(close(shifted.state(pen).load_per_ring, ref.with_phase(0.5).state(c).load_over_EstarR2 * E * R * R, ulps));

  // The warnings are the R-unit ones (dimensionless), single-level and Gaussian.
  const auto same = [](const std::vector<Warning>& x, const std::vector<Warning>& y) {
    if (x.size() != y.size()) return false;
    for (std::size_t i = 0; i < x.size(); ++i)
      if (x[i].message != y[i].message) return false;
    return true;
  };
  CHECK((!cyl.warnings(pen).empty() && same(cyl.warnings(pen), ref.warnings(c))));
  CHECK(same(cyl.warnings(pen, expected(sigma)), ref.warnings(c, h)));
  CHECK(si::Cylinder(s, R, 1000).warnings(1e-8).empty());  // N = 1000, c = 1e-4 R: small spots, far apart

  // The phase range: the R-unit range times R, under the same load per length.
  const double W = 1e4, P = W * cyl.ring_length() / (E * R * R);
  const si::PhaseRange r = cyl.phase_range(W);
  const PhaseRange rr = ref.phase_range(P);
  CHECK(
      (r.reached && r.load_per_length == W && r.phase_at_min == rr.phase_at_min && r.phase_at_max == rr.phase_at_max));
  CHECK((close(r.penetration_min, rr.c_min_over_R * R, ulps) && close(r.penetration_max, rr.c_max_over_R * R, ulps)));
  CHECK((r.penetration_min <= cyl.at_load(W).penetration && cyl.at_load(W).penetration <= r.penetration_max));
  CHECK(!cyl.phase_range(1e12).reached);

  // Refusals name the SI value.
  CHECK_THAT(message_of([&] { si::Cylinder(s, R, 5000, 1.0); }), Contains("lattice phase = 1"));
  CHECK_THAT(message_of([&] { si::Cylinder(s, R, 5000, std::nan("")); }), Contains("phase = nan"));
  CHECK_THAT(message_of([&] { cyl.state(pen, expected(-sigma)); }), Contains("sigma = -1e-08 m"));
  CHECK_THAT(message_of([&] { cyl.state(std::nan(""), expected(sigma)); }), Contains("penetration = nan m"));
  CHECK_THAT(message_of([&] { cyl.state(9e-6, expected(1e-6)); }),
             Contains("penetration = 9e-06 m, sigma = 1e-06 m") && Contains("8 sigma/R"));
  CHECK_THAT(message_of([&] { shifted.state(pen, expected(0.0, true)); }), Contains("phase = 0.5"));
  CHECK_THAT(message_of([&] { cyl.warnings(std::nan("")); }), Contains("penetration = nan m"));
  CHECK_THAT(message_of([&] { cyl.warnings(pen, expected(std::nan(""))); }), Contains("sigma = nan m"));
  CHECK_THAT(message_of([&] { cyl.phase_range(std::nan("")); }), Contains("load_per_length = nan N/m"));
}
