// Tests of the exact self-consistent Lennard-Jones model (docs/model.md §15). Tags [lj].
// The model's own proofs: the ring kernel against closed forms, the rigid far field, convergence in the mesh, the
// domain and the step, the limits of the pull-off, the critical mu, the loss two ways; then loose cross-checks
// against the Maugis-Dugdale model at the matched lambda, and the displacement-controlled paths.
#include <gsl/gsl_sf_ellint.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "adhroll/detail/lj_solver.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/lennard_jones.hpp"

using namespace adhroll;

namespace {

using boost::math::double_constants::pi;
const double qnan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

// Maugis' lambda of Tabor's mu: lambda^3/mu^3 = (9/(2 pi)) (16/(9 sqrt 3))^3 (docs/model.md §15).
double lambda_of_mu(double mu) { return mu * std::cbrt(9.0 / (2.0 * pi) * std::pow(16.0 / (9.0 * std::sqrt(3.0)), 3)); }
// gammabar giving mu at p0bar: mu^3 = p0bar^2 (9 sqrt3/16)^3 / gammabar.
double gamma_for_mu(double mu, double p0) {
  return p0 * p0 * std::pow(9.0 * std::sqrt(3.0) / 16.0, 3) / (mu * mu * mu);
}

double rel(double x, double ref) { return std::fabs(x - ref) / std::max(1.0, std::fabs(ref)); }

/// d delta/d sigma at n rising curve parameters on [lo, hi]: its least value marks a turning point when < 0.
double least_slope(const LennardJonesCurve& c, double lo, double hi, int n) {
  std::vector<double> s;
  for (int i = 0; i < n; ++i) s.push_back(lo + (hi - lo) * i / (n - 1));
  double m = HUGE_VAL;
  for (const LJPoint& p : c.at_parameters(s)) m = std::min(m, p.slope);
  return m;
}

}  // namespace

TEST_CASE("Lennard-Jones: bad input names the value and the valid range", "[lj]") {
  const auto throws_with = [](auto f, const std::string& text) {
    try {
      f();
    } catch (const Error& e) {
      INFO(e.what());
      CHECK(e.kind() == ErrorKind::bad_argument);
      CHECK(std::string(e.what()).find(text) != std::string::npos);
      return;
    }
    FAIL("no adhroll::Error for " << text);
  };
  for (const double mu : {0.0, -1.0, 0.01, 25.0, qnan, inf}) throws_with([&] { LennardJonesCurve c(mu); }, "mu = ");
  throws_with([] { LennardJonesCurve c(1.0, qnan); }, "c_max/eps");
  throws_with([] { LennardJonesCurve c(1.0, 0.5); }, "c_max/eps = 0.5 is outside the valid range [1, 4194304]");
  LennardJonesNumerics bad;
  bad.panel_order = 10;
  throws_with([&] { LennardJonesCurve c(1.0, 10, bad); }, "panel_order = 10");
  bad = {};
  bad.grading = 3;
  throws_with([&] { LennardJonesCurve c(1.0, 10, bad); }, "grading = 3");
  // A material whose mu is outside the model's range: gammabar 1e-6, p0bar 1 gives mu ~ 80.
  throws_with([] { ExactLJAsperity a(Material(1e-6, 1.0)); }, "outside the Lennard-Jones model's range [0.02, 20]");
  throws_with([] { ExactLJAsperity a(Material(0.01, 0.1), 20.0); }, "c_max/rho = 20");
  const ExactLJAsperity a(Material(0.01, 0.1), 0.05);
  for (const double c : {qnan, inf, 0.06}) throws_with([&] { (void)a.approach(c); }, "c/rho = ");
  throws_with([&] { (void)a.curve().at_parameter(1e9); }, "sigma = ");
}

TEST_CASE("Lennard-Jones: the ring kernel is exact for ring-wise constant pressure", "[lj]") {
  // A unit pressure on the disc xi < 1 (the first 8 panels of the centre design) displaces the surface by
  // (4/pi) E(xi) inside and (4/pi) xi [E(1/xi) - (1 - 1/xi^2) K(1/xi)] outside (Johnson 1985, eqs. 3.39-3.40,
  // with E* and a = 1). The kernel matrix summed over those panels must give it to the quadrature's ~1e-13; GSL's
  // complete integrals (its own algorithm) are the reference, to their 1e-15, where the outer form does not cancel
  // (E - (1 - k^2) K ~ pi k^2/4 loses eps/k^2: nodes up to xi = 32 keep that below 1e-13).
  const detail::lj::Numerics n;
  const auto d = detail::lj::design(n, 0, 3, 10);
  const int inside = 8 * n.order;  // nodes of the 8 panels on [0, 1]
  double worst = 0.0;
  for (int i = 0; i < d->size() && d->xi[i] < 32; ++i) {
    double u = 0.0;
    for (int j = 0; j < inside; ++j) u += d->W(i, j);
    const double x = d->xi[i];
    const double ref = x < 1 ? 4.0 / pi * gsl_sf_ellint_Ecomp(x, GSL_PREC_DOUBLE)
                             : 4.0 / pi * x *
                                   (gsl_sf_ellint_Ecomp(1.0 / x, GSL_PREC_DOUBLE) -
                                    (1.0 - 1.0 / (x * x)) * gsl_sf_ellint_Kcomp(1.0 / x, GSL_PREC_DOUBLE));
    worst = std::max(worst, std::fabs(u - ref) / std::fabs(ref));
  }
  INFO("worst relative error " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("Lennard-Jones: far away the force is the rigid Derjaguin force", "[lj]") {
  // At centre gap g >> 1 the surface hardly moves: q = 2 pi rho integral_g^inf p dh = (2/3)(g^-8 - 4 g^-2) pi w rho
  // at the rigid gap g = 1 - delta. The attraction lifts the centre by w0 = 2 m integral P ds = pi sqrt2 m g^-2.5
  // (the rigid pressure's), so the force grows by less than 2 w0/g = 8.9 m g^-3.5 relative: the bound checked.
  const double mu = 1.0, m = std::pow(mu, 1.5);
  const LennardJonesCurve c(mu, 1.0);
  for (const double delta : {-300.0, -100.0}) {
    const LJPoint p = c.approach(delta);
    const double g = 1.0 - delta, rigid = (2.0 / 3.0) * (std::pow(g, -8) - 4.0 / (g * g));
    const double bound = 8.9 * m * std::pow(g, -3.5);
    INFO("delta = " << delta << ", P = " << p.P << ", rigid " << rigid << ", bound " << bound);
    CHECK(p.P / rigid - 1.0 > 0.0);
    CHECK(p.P / rigid - 1.0 < bound);
    // The lift itself is w0 up to its own self-consistent correction, of relative order 8.9 m g^-3.5 < 1e-6.
    CHECK((g - p.H0) / (pi * std::sqrt(2.0) * m * std::pow(g, -2.5)) == Approx(1.0).epsilon(1e-6));
  }
  // The cut: below delta_cut the state is free; just above it |P| is the tolerance.
  CHECK(c.approach(c.delta_cut() - 1.0).P == 0.0);
  CHECK(std::fabs(-c.approach(c.delta_cut()).P / LennardJonesCurve::tail_tolerance - 1.0) < 1e-6);
}

TEST_CASE("Lennard-Jones: convergence in mesh, domain and continuation step", "[lj]") {
  // docs/model.md §15's convergence table, at mu = 2 (a loop, contact at jump-in). Each refinement changes the
  // jumps, the pull-off, the loss and two states by less than 1e-10 (the solver's Newton tolerance is 1e-12 and
  // the discretisation error of the default numerics is ~1e-12); a coarse edge cell must differ by more
  // than the default does from the refined one, so that the check can see a change.
  const double mu = 2.0, dmax = 8.0;
  const LennardJonesCurve base(mu, dmax);
  struct Case {
    const char* what;
    LennardJonesNumerics n;
  };
  LennardJonesNumerics order20, edge, grading, reach, step;
  order20.panel_order = 20;
  edge.edge_cell = 0.05;
  grading.grading = 1.3;
  reach.reach = 400;
  step.max_step = 0.1;
  const auto compare = [&](const LennardJonesCurve& c) {
    double d = 0.0;
    d = std::max(d, rel(*c.delta_r(), *base.delta_r()));
    d = std::max(d, rel(*c.delta_l(), *base.delta_l()));
    d = std::max(d, rel(c.pull_off(), base.pull_off()));
    d = std::max(d, rel(c.dw(), base.dw()));
    for (const double delta : {-3.0, 2.0}) {
      d = std::max(d, rel(c.approach(delta).P, base.approach(delta).P));
      d = std::max(d, rel(c.withdrawal(delta).P, base.withdrawal(delta).P));
    }
    return d;
  };
  double refined = 0.0;
  for (const Case& k : {Case{"order 20", order20}, Case{"edge cell 0.05", edge}, Case{"grading 1.3", grading},
                        Case{"reach 400", reach}, Case{"step 0.1", step}}) {
    const double d = compare(LennardJonesCurve(mu, dmax, k.n));
    INFO(k.what << ": largest change " << d);
    CHECK(d < 1e-10);
    refined = std::max(refined, d);
  }
  // Order 12 already agrees to ~1e-14 (the quadrature is converged); a coarse edge cell (1 instead of 0.1 of the
  // attraction zone's width) is what the discretisation is sensitive to.
  LennardJonesNumerics coarse;
  coarse.edge_cell = 1.0;
  const double dc = compare(LennardJonesCurve(mu, dmax, coarse));
  WARN("convergence at mu = 2: refinements change the scalars by at most " << refined << "; edge cell 1: " << dc);
  INFO("edge cell 1: " << dc << ", refinements at most " << refined);
  CHECK(dc > refined);
}

TEST_CASE("Lennard-Jones: the pull-off tends to 2 pi w rho (mu -> 0) and 1.5 pi w rho (mu -> infinity)", "[lj]") {
  // DMT and JKR limits (docs/model.md §15). The approach is monotone; at the range's ends the measured distances
  // are 0.0061 (mu = 0.02, about 1.2 mu^(2/3)... ) and 0.0073 (mu = 20); the bounds allow 50% more.
  const double p002 = LennardJonesCurve(0.02, 4.0).pull_off(), p005 = LennardJonesCurve(0.05, 4.0).pull_off();
  const double p10 = LennardJonesCurve(10.0, 40.0).pull_off(), p20 = LennardJonesCurve(20.0, 40.0).pull_off();
  INFO("pull-off/(pi w rho): mu 0.02 " << p002 << ", 0.05 " << p005 << ", 10 " << p10 << ", 20 " << p20);
  CHECK(p002 < p005);  // closer to -2
  CHECK(p20 > p10);    // rising to -1.5 from below
  CHECK(std::fabs(p002 + 2.0) < 0.01);
  CHECK(std::fabs(p20 + 1.5) < 0.011);
  CHECK(std::fabs(p20 + 1.5) < std::fabs(p10 + 1.5));
}

TEST_CASE("Lennard-Jones: the critical mu where the first turning point appears", "[lj]") {
  // Bisection on the existence of a turning point: the least d delta/d sigma over the region where the folds are
  // born (the no-contact part, sigma in [-3, 0.5]) is < 0 above the critical mu and > 0 below. 9 halvings of
  // [0.6, 0.8] leave an interval of 4e-4. Independent solvers report ~0.70; docs/model.md §15 quotes ours.
  double lo = 0.6, hi = 0.8;
  const auto has_fold = [](double mu) { return least_slope(LennardJonesCurve(mu, 1.0), -3.0, 0.5, 141) < 0; };
  REQUIRE(!has_fold(lo));
  REQUIRE(has_fold(hi));
  for (int i = 0; i < 9; ++i) {
    const double mid = 0.5 * (lo + hi);
    (has_fold(mid) ? hi : lo) = mid;
  }
  const double mu_c = 0.5 * (lo + hi);
  WARN("critical mu = " << mu_c << " +- " << 0.5 * (hi - lo));
  CHECK(std::fabs(mu_c - 0.697) < 0.01);
  // Either side of it, the traced curve agrees: no turning point below, a pair above.
  CHECK(LennardJonesCurve(mu_c - 0.01, 1.0).single_valued());
  CHECK(LennardJonesCurve(mu_c + 0.01, 1.0).turning_points().size() == 2);
}

TEST_CASE("Lennard-Jones: the loss two ways, energy released by the jumps and the closed integral", "[lj]") {
  // dw() sums the potential-energy drops of the jumps; here the loss is the area between the approach and the
  // withdrawal branches, integral (P_r - P_l) d delta, over the span of the jumps by Gauss-Legendre in theta with
  // delta = lo + (hi - lo)(1 - cos theta)/2, which smooths the square-root ends at the turning points. 48 points:
  // ~1e-9 relative (the rate measured on halving); the two ways agree to 1e-7.
  for (const double mu : {2.0, 5.0}) {
    const LennardJonesCurve c(mu, 2.0);
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const auto& j : c.jumps()) {
      lo = std::min(lo, j.first.delta);
      hi = std::max(hi, j.first.delta);
    }
    using G = boost::math::quadrature::gauss<double, 48>;
    const double area = G::integrate(
        [&](double t) {
          const double th = 0.5 * pi * (t + 1.0), d = lo + 0.5 * (hi - lo) * (1.0 - std::cos(th));
          return (c.approach(d).P - c.withdrawal(d).P) * 0.5 * (hi - lo) * std::sin(th) * 0.5 * pi;
        },
        -1.0, 1.0);
    INFO("mu = " << mu << ": dw = " << c.dw() << ", area = " << area);
    CHECK(c.dw() > 0);
    CHECK(std::fabs(area - c.dw()) < 1e-7 * c.dw());
  }
}

TEST_CASE("Lennard-Jones: below the critical mu there is no loop and no loss", "[lj]") {
  const LennardJonesCurve c(0.5, 2.0);
  CHECK(c.single_valued());
  CHECK(!c.delta_r().has_value());
  CHECK(!c.delta_l().has_value());
  CHECK(!c.jump_in_state().has_value());
  CHECK(c.dw() == 0.0);
  for (const double d : {-5.0, -1.0, 0.0, 1.5}) CHECK(c.approach(d).P == c.withdrawal(d).P);
}

TEST_CASE("Lennard-Jones: the paths follow the jumps", "[lj]") {
  // At mu = 5 (two folds on the unstable part, hidden from both paths, and the main pair): approach and withdrawal
  // agree outside [c_l, c_r], differ inside, and meet the jump states there.
  const LennardJonesCurve c(5.0, 4.0);
  REQUIRE(c.turning_points().size() == 4);
  const double r = *c.delta_r(), l = *c.delta_l();
  CHECK(l < r);
  CHECK(c.jumps().size() == 2);  // one each way
  for (const double d : {l - 1.0, r + 0.5})
    CHECK(std::fabs(c.approach(d).P - c.withdrawal(d).P) < 1e-12 * std::max(1.0, std::fabs(c.approach(d).P)));
  const double mid = 0.5 * (l + r);
  CHECK(c.approach(mid).P > c.withdrawal(mid).P);  // far branch (weak pull) over the contact branch
  CHECK(c.approach(mid).A == 0.0);
  // The approach just above c_r is the landing state; the withdrawal at c_l is the jump-out state.
  const LJPoint land = *c.jump_in_state(), out = *c.jump_out_state();
  CHECK(land.delta == r);
  CHECK(std::fabs(c.approach(r).P - land.P) < 1e-10);
  CHECK(std::fabs(c.withdrawal(l).P - out.P) < 1e-6);  // q - q_l ~ sqrt(c - c_l): the fold floor, ~sqrt(1e-13)
  CHECK(out.slope == Approx(0.0).margin(1e-8));
  // pull-off: the least P of the whole curve (load control), below both paths' values at c_l and c_r.
  CHECK(c.pull_off() <= land.P);
  CHECK(c.pull_off() <= out.P);
}

TEST_CASE("Lennard-Jones: batch solves next to sigma = 0 at large mu are the single solves", "[lj]") {
  // At mu = 16.6 one trace step spans sigma in (-0.1, 0), where the curve's features sit (they move like mu^-3),
  // so no traced state is near these samples: each must be reached by continuation from its neighbour, and a
  // diverging chord iteration must not pass for a stalled one (both once made the table's node there garbage).
  const LennardJonesCurve c(16.5566, 20.0);
  std::vector<double> s;
  for (double u = 0.25; u > 5e-4; u *= 0.7) s.push_back(-u);
  const std::vector<LJPoint> batch = c.at_parameters(s);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const LJPoint one = c.at_parameter(s[i]);
    // Both converge to ~1e-12 (the solver's tolerance): agreement to 1e-10 leaves a factor 100 for rounding.
    CHECK(rel(batch[i].delta, one.delta) < 1e-10);
    CHECK(rel(batch[i].P, one.P) < 1e-10);
    // Past the centre gap 1.5 eps the tip is still far from the surface: c/eps within [-10, -1], a weak pull.
    CHECK(batch[i].delta > -10.0);
    CHECK(batch[i].delta < -1.0);
    CHECK(batch[i].P < 0.0);
    CHECK(batch[i].P > -0.2);
  }
}

TEST_CASE("Lennard-Jones: loose cross-checks against the Maugis-Dugdale model at lambda = 1.157 mu", "[lj]") {
  // Reported by an independent Lennard-Jones solver (converged to ~1e-5, its figures rounded to two digits): the
  // loss is 0.07, 0.28 and 0.52 of the Maugis-Dugdale loss at mu = 1, 2, 5; the jump-out c^l agrees to 0.6-2.5%;
  // the pull-off is 1.4-6% larger. Loose bounds (the ratios +-0.03, the percentages +-1) test the physics, not the
  // digits: the laws differ, so nothing tighter follows from either model.
  const double p0 = 0.1;
  struct Row {
    double mu, ratio;
  };
  for (const Row r : {Row{1.0, 0.07}, Row{2.0, 0.28}, Row{5.0, 0.52}}) {
    const Material m(gamma_for_mu(r.mu, p0), p0);
    const ExactLJAsperity lj(m, 0.1);
    const ExactAsperity md(m);
    REQUIRE(std::fabs(md.lambda() / lambda_of_mu(r.mu) - 1.0) < 1e-12);
    const double ratio = lj.dw() / md.dw(), out = std::fabs(*lj.c_l() / md.c_l() - 1.0);
    const double pull = lj.pull_off() / md.pull_off() - 1.0;
    INFO("mu = " << r.mu << ": dw ratio " << ratio << ", jump-out off by " << out << ", pull-off " << pull);
    CHECK(std::fabs(ratio - r.ratio) < 0.03);
    CHECK(out < 0.035);
    CHECK(pull > 0.004);
    CHECK(pull < 0.07);
  }
}

TEST_CASE("Lennard-Jones: rho units of a material", "[lj]") {
  // eps/rho = 16 gammabar/(9 sqrt 3); q = P pi gammabar p0bar; a = A sqrt(eps/rho); dw in pi w rho eps.
  const Material m(0.01, 0.1);
  const ExactLJAsperity a(m, 0.2);
  const double eps = 16.0 * 0.01 / (9.0 * std::sqrt(3.0)), F = pi * 0.01 * 0.1;
  CHECK(a.mu() == Approx(tabor_mu(0.01, 0.1)).epsilon(1e-15));
  CHECK(lj_range_over_rho(0.01) == Approx(eps).epsilon(1e-15));
  CHECK(a.dw() == Approx(a.curve().dw() * F * eps).epsilon(1e-14));
  CHECK(a.pull_off() == Approx(a.curve().pull_off() * F).epsilon(1e-14));
  CHECK(a.c_cut() == Approx(a.curve().delta_cut() * eps).epsilon(1e-14));
  const double c = 0.05;
  const AsperityState s = a.approach(c);
  const LJPoint p = a.curve().approach(c / eps);
  CHECK(s.c_over_rho == c);
  CHECK(s.q_over_Estar_rho2 == Approx(p.P * F).epsilon(1e-12));
  CHECK(s.a_over_rho == Approx(p.A * std::sqrt(eps)).epsilon(1e-12));
  CHECK(s.kind == ContactKind::contact);
  CHECK(a.approach(a.c_cut() * 1.01).kind == ContactKind::none);
  // Single-valued at mu = 0.97? No: mu = tabor_mu(0.01, 0.1) = 0.973 > 0.70, so it jumps.
  CHECK(a.c_r().has_value());
  CHECK(*a.c_r() > *a.c_l());
}
