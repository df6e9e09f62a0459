// The paper's claims about its Figs. 3-7 (docs/model.md §6-§7), and Fig. 8 (§8), asserted on the numbers that
// `adhroll-figures` plots (paper/figures.hpp) and on the library directly. Tag [paper].
#include <catch2/catch.hpp>

#include <boost/math/constants/constants.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/si.hpp"
#include "adhroll/table.hpp"
#include "adhroll_tools/io_error.hpp"
#include "figures.hpp"  // paper/
#include "output.hpp"   // paper/

using namespace adhroll;

namespace {

using boost::math::double_constants::pi;
using boost::math::double_constants::root_two;
using boost::math::double_constants::root_two_pi;
using boost::math::double_constants::two_pi;

double rel(double a, double b) { return std::fabs(a - b) / std::max(std::fabs(a), std::fabs(b)); }

/// (17/12) pi p0bar b*^4 with b* = 4 p0bar/pi: the loss when the loop lies wholly on the no-contact branch
/// (docs/model.md §4), rho units.
double dw_no_contact(double p0) { return 17.0 / 12.0 * pi * p0 * std::pow(4.0 * p0 / pi, 4); }

/// Standard normal CDF, written here independently of the library.
double Phi(double z) { return 0.5 * std::erfc(-z / root_two); }

/// The loss per cycle from the withdrawal states themselves: dw = -integral of q^l(c) dc over [c^l, c^r]
/// (q^r = 0 there), rho units, by adaptive Gauss-Kronrod on the exact model's states. c = c^l + (c^r - c^l) u^2
/// removes the fold's sqrt(c - c^l), so the integrand is smooth in u. Returns the integral; *error gets the
/// quadrature's own error estimate.
double dw_by_quadrature(double gamma_bar, double p0_bar, double* error) {
  const ExactAsperity e(Material(gamma_bar, p0_bar));
  const double cl = e.c_l(), w = e.c_r() - e.c_l();
  const auto f = [&](double u) { return -e.withdrawal(cl + w * u * u).q_over_Estar_rho2 * 2.0 * w * u; };
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, 0.0, 1.0, 15, 1e-14, error);
}

const paper::Fig4Data& fig4() {
  static const paper::Fig4Data d = paper::fig4_data();
  return d;
}
const paper::Fig5Data& fig5() {
  static const paper::Fig5Data d = paper::fig5_data();
  return d;
}

}  // namespace

TEST_CASE("Fig. 3: the shaded area is the loss, the branches jump where docs/model.md says", "[paper]") {
  const std::vector<paper::Fig3Panel> panels = paper::fig3_data();
  REQUIRE(panels.size() == 2);
  for (const paper::Fig3Panel& f : panels) {
    INFO("gammabar = " << f.gamma_bar << ", lambda = " << f.lambda);
    CHECK(f.c_r == -f.gamma_bar);  // c^r = -gammabar exactly (the gap at the tip reaches h0)
    CHECK(f.c_l < f.c_r);
    // The trapezoids over the plotted q^l on [c^l, c^r] reproduce dw: the grid is clustered as (j/600)^2 at the
    // fold, where q^l - q(c^l) ~ sqrt(c - c^l), so the rule is second order in 1/600 (~3e-6); 1e-5 leaves room.
    CHECK(rel(f.dw_quadrature, f.dw) < 1e-5);
    for (std::size_t i = 0; i < f.c.size(); ++i) {
      const double c = f.c[i];
      if (c < f.c_r) CHECK(f.q_r[i] == 0.0);               // no interaction before the jump-in
      if (c < f.c_l) CHECK(f.q_l[i] == 0.0);               // none after the jump-out
      if (c >= f.c_r) CHECK(f.q_l[i] == f.q_r[i]);         // one state above c^r: both branches coincide
      if (c >= f.c_l && c < f.c_r) CHECK(f.q_l[i] < 0.0);  // the loop: q^l < 0 = q^r
    }
  }
  // (a) The paper's gammabar = 0.01: lambda = 1.13 > 0.938, so the fold and the landing lie on the contact branch.
  CHECK(panels[0].fold.kind == ContactKind::contact);
  CHECK(panels[0].landing.kind == ContactKind::contact);
  // (b) gammabar = 0.1: lambda = 0.52 < 0.655, the whole loop on the no-contact branch, closed forms apply
  // (1e-12: rounding of the Maugis-unit closed forms and their rescaling).
  const paper::Fig3Panel& b = panels[1];
  CHECK(b.fold.kind == ContactKind::no_contact);
  CHECK(b.landing.kind == ContactKind::no_contact);
  CHECK(rel(b.c_l, -b.gamma_bar - 8.0 * b.p0_bar * b.p0_bar / (pi * pi)) < 1e-12);
  CHECK(rel(b.dw, dw_no_contact(b.p0_bar)) < 1e-12);
}

TEST_CASE("Fig. 4: adhesive pressure is positive in the middle, negative at both edges, asymmetric", "[paper]") {
  const paper::Fig4Data& d = fig4();
  const paper::Fig4Case& k = d.adhesion;
  REQUIRE_FALSE(k.roots.empty());
  CHECK_FALSE(k.exact_model);  // gammabar = 0.01 lies inside the table
  // The plotted state is a solution: P(c) = target to rounding (roots are converged to ~2e-15 in c; 1e-12 allows
  // for the sum of ~70 terms).
  CHECK(rel(k.state.load_over_EstarR2, d.load) < 1e-12);
  const auto& pr = k.profile;
  REQUIRE(pr.size() == static_cast<std::size_t>(1 + k.state.N_r + k.state.N_l));
  const auto centre = std::find_if(pr.begin(), pr.end(), [](const ProfilePoint& p) { return p.side == Side::center; });
  REQUIRE(centre != pr.end());
  CHECK(centre->q_over_EstarR2 > 0.0);
  CHECK(pr.front().side == Side::left);
  CHECK(pr.front().q_over_EstarR2 < 0.0);  // leaving edge: withdrawal branch, held by adhesion
  CHECK(pr.back().side == Side::right);
  CHECK(pr.back().q_over_EstarR2 < 0.0);  // approaching edge: just jumped in, still pulled
  CHECK(k.state.N_l > k.state.N_r);       // c^l < c^r: more asperities stick on the leaving side
  CHECK(k.moment > 0.0);
  // The model's counts for the paper's case, for the record: the paper prints N^r = 46, N^l = 53 (docs/model.md
  // §6 says the corrected model does not reproduce them; nothing is tuned to).
  WARN("Fig. 4 (adhesion): c/R = " << k.state.c_over_R << ", N^r = " << k.state.N_r << ", N^l = " << k.state.N_l
                                   << ", roots = " << k.roots.size());
}

TEST_CASE("Fig. 4: without adhesion the pressure is symmetric and positive, and M vanishes", "[paper]") {
  const paper::Fig4Data& d = fig4();
  const paper::Fig4Case& n = d.no_adhesion;
  REQUIRE_FALSE(n.roots.empty());
  CHECK(n.exact_model);  // gammabar = 1e-9 is below the table's 1e-5: the exact model is bound
  CHECK(rel(n.state.load_over_EstarR2, d.load) < 1e-12);
  CHECK(n.state.N_l == n.state.N_r);
  // q_i(x) = q_i(-x): both sides' asperities sit at c_i >= c^r, where q^l and q^r are the same stable state of
  // the exact model (one solver, same c_i); 1e-13 relative only allows for the solver's last bits.
  std::vector<const ProfilePoint*> left(static_cast<std::size_t>(n.state.N_l) + 1), right(left.size());
  for (const ProfilePoint& p : n.profile) {
    CHECK(p.q_over_EstarR2 > 0.0);  // positive everywhere (the weakest asperity still carries ~1e-9 E* R^2)
    if (p.side == Side::left) left[static_cast<std::size_t>(p.index)] = &p;
    if (p.side == Side::right) right[static_cast<std::size_t>(p.index)] = &p;
  }
  for (std::size_t i = 1; i < left.size(); ++i) {
    REQUIRE(left[i]);
    REQUIRE(right[i]);
    CHECK(left[i]->x_over_R == -right[i]->x_over_R);
    CHECK(rel(left[i]->q_over_EstarR2, right[i]->q_over_EstarR2) < 1e-13);
  }
  // The Hertz limit q = (4/3) sqrt(rho) c^(3/2) (R units: (4/3)(c/rho)^(3/2) rho^2) at the centre. The JKR correction
  // is ~ sqrt(6 pi w a^3 K)/q_H ~ sqrt(gammabar p0bar / (c/rho)) ~ 1e-4 at c/rho = 0.084 (gammabar p0bar = 1e-10);
  // 1e-3 keeps a margin.
  const double rho = d.rho_over_R, c0 = n.state.c_over_R / rho;
  const auto centre =
      std::find_if(n.profile.begin(), n.profile.end(), [](const ProfilePoint& p) { return p.side == Side::center; });
  CHECK(rel(centre->q_over_EstarR2, 4.0 / 3.0 * std::pow(c0, 1.5) * rho * rho) < 1e-3);
  // No rolling resistance: M = N dw/(2 pi) with dw -> 0 as gammabar -> 0. At large lambda dw/(F D) -> 1.27 with
  // F D ~ gammabar^(5/3), so against gammabar = 0.01 the ratio is ~ (1e-7)^(5/3) ~ 2e-12; 1e-10 bounds it.
  CHECK(n.moment >= 0.0);
  CHECK(n.moment < 1e-10 * d.adhesion.moment);
}

TEST_CASE("Fig. 5: with adhesion the areas are non-unique in P, and contact persists at negative P", "[paper]") {
  const paper::Fig5Data& d = fig5();
  const BasicCylinder<TableAsperity> adh(AsperityTable::embedded().asperity(0.01, 0.1), Geometry{d.rho_over_R, d.N});
  const BasicCylinder<TableAsperity> dry(AsperityTable::embedded().asperity(1e-9, 0.1, ModelSource::table_or_exact),
                                         Geometry{d.rho_over_R, d.N});

  // Non-unique: over loads across the plotted range, some P is reached at two c with different areas.
  int multi = 0;
  bool found = false;
  for (int k = 0; k <= 60; ++k) {
    const double P = d.adhesion.P_min + (d.P_max - d.adhesion.P_min) * k / 60.0;
    const LoadSolutions s = adh.solve_load(P);
    if (s.c_over_R.size() < 2) continue;
    ++multi;
    const CylinderState a = adh.state(s.c_over_R.front()), b = adh.state(s.c_over_R.back());
    // Both are solutions to rounding (sums of ~100 terms at roots converged to ~2e-15 in c).
    CHECK(std::fabs(a.load_over_EstarR2 - P) <= 1e-12 * std::max(std::fabs(P), 1e-6 * d.P_max));
    CHECK(std::fabs(b.load_over_EstarR2 - P) <= 1e-12 * std::max(std::fabs(P), 1e-6 * d.P_max));
    if (a.nominal_area_over_R2 != b.nominal_area_over_R2 && a.real_area_over_R2 != b.real_area_over_R2) found = true;
  }
  CHECK(found);
  WARN("Fig. 5: " << multi << " of 61 loads in [P_min, 3e-4] have two or more roots");

  // The plotted curve itself turns back: the first state (c = c^r) and a later one share P with different S_n.
  const std::vector<paper::Fig5Point>& pts = d.adhesion.points;
  REQUIRE(pts.size() > 2);
  CHECK(pts[0].S_n == 0.0);  // just below c^r: no contact
  CHECK(pts[1].P < 0.0);     // at c^r the left asperities within [c^l, c^r] pull: contact at P < 0 at once
  CHECK(d.adhesion.P_min < pts[1].P);

  // Contact at negative load.
  const LoadSolutions neg = adh.solve_load(0.5 * d.adhesion.P_min);
  REQUIRE_FALSE(neg.c_over_R.empty());
  for (double c : neg.c_over_R) {
    const CylinderState st = adh.state(c);
    CHECK(st.N_r + st.N_l + 1 >= 1);
    CHECK(st.nominal_area_over_R2 > 0.0);
    CHECK(st.real_area_over_R2 > 0.0);
  }
  // ... down to P_min (the sampled minimum; pieces are convex and sampled 33 times, so the true minimum lies within
  // ~1e-3 of it): a little further nothing is in contact.
  CHECK(adh.solve_load(1.01 * d.adhesion.P_min).c_over_R.empty());
  WARN("Fig. 5: contact for P/(E* R^2) in [" << d.adhesion.P_min << ", 0) with adhesion");
  // Without adhesion the sampled minimum is ~-4e-14 (gammabar = 1e-9 still pulls a little): no contact at
  // P = -1e-12.
  CHECK(d.no_adhesion.P_min > -1e-12);
  CHECK(dry.solve_load(-1e-12).c_over_R.empty());

  // "Ignoring adhesion gives reduced areas": at equal positive load every dry state has less area than every
  // adhesive one.
  for (double P : {2e-5, 5e-5, 1e-4, 2e-4, 3e-4}) {
    const LoadSolutions sa = adh.solve_load(P), sd = dry.solve_load(P);
    REQUIRE_FALSE(sa.c_over_R.empty());
    REQUIRE_FALSE(sd.c_over_R.empty());
    double adh_sn = std::numeric_limits<double>::infinity(), adh_sr = adh_sn, dry_sn = 0, dry_sr = 0;
    for (double c : sa.c_over_R) {
      adh_sn = std::min(adh_sn, adh.state(c).nominal_area_over_R2);
      adh_sr = std::min(adh_sr, adh.state(c).real_area_over_R2);
    }
    for (double c : sd.c_over_R) {
      dry_sn = std::max(dry_sn, dry.state(c).nominal_area_over_R2);
      dry_sr = std::max(dry_sr, dry.state(c).real_area_over_R2);
    }
    CHECK(dry_sn < adh_sn);
    CHECK(dry_sr < adh_sr);
  }
}

TEST_CASE("Fig. 6: single-level M jumps at d = -c^r, Gaussian M rises smoothly, both level off", "[paper]") {
  const paper::Fig6Data d = paper::fig6_data();
  const BasicCylinder<TableAsperity> cyl(AsperityTable::embedded().asperity(d.gamma_bar, d.p0_bar),
                                         Geometry{d.rho_over_R, d.N});
  const double cr = cyl.c_r_over_R();
  CHECK(cr == d.c_r);
  // The level: N dw/(2 pi), and dw is the no-contact closed form here (lambda = 0.52 <= 0.655; 1e-12: rounding).
  const double level = static_cast<double>(d.N) * cyl.dw_over_EstarR3() / two_pi;
  CHECK(rel(d.M_saturation, level) < 1e-15);
  CHECK(rel(cyl.dw_over_EstarR3(), dw_no_contact(d.p0_bar) * std::pow(d.rho_over_R, 3)) < 1e-12);
  // The jump: 0 for c < c^r (the double below), the full level from c^r on.
  CHECK(cyl.moment_over_EstarR3(std::nextafter(cr, -1.0)) == 0.0);
  CHECK(cyl.moment_over_EstarR3(cr) == level);
  for (const paper::Fig6Point& p : d.points) CHECK(p.M_single == (-p.d >= cr ? level : 0.0));

  GaussianHeights h;
  h.sigma_over_R = d.sigma_over_R;
  // Gaussian: continuous and monotone in c. d is ascending, so M falls; its steepest slope is level phi(0)/sigma,
  // which bounds every step between neighbours (plus 4 ulp of the level: the pair at c^r and the double below it is
  // 2e-19 apart, far below M's own rounding).
  const double slope = level / (root_two_pi * d.sigma_over_R);
  for (std::size_t i = 1; i < d.points.size(); ++i) {
    const paper::Fig6Point &a = d.points[i - 1], &b = d.points[i];
    CHECK(b.M_gauss <= a.M_gauss);
    CHECK(a.M_gauss - b.M_gauss <= slope * (b.d - a.d) + 4.0 * std::numeric_limits<double>::epsilon() * level);
  }
  // Both level off at N dw/(2 pi): at c = c^r + 6 sigma the Gaussian has N1/N = Phi(6), i.e. 1 - 9.87e-10 of the level.
  const double c6 = cr + 6.0 * d.sigma_over_R;
  const double Mg = cyl.moment_over_EstarR3(c6, h);
  CHECK(std::fabs(Mg / level - Phi(6.0)) < 1e-14);
  CHECK(1.0 - Mg / level <= 1e-9);  // 1 - Phi(6) = 9.87e-10
  CHECK(cyl.moment_over_EstarR3(c6) == level);
  // At the jump the Gaussian is at half the level (N1 = N Phi(0)).
  CHECK(rel(cyl.moment_over_EstarR3(cr, h), 0.5 * level) < 1e-15);
}

TEST_CASE("Fig. 7: M grows with gamma, saturates for lambda <= 0.65519, and is larger for the larger rho", "[paper]") {
  const paper::Fig7Data d = paper::fig7_data();
  REQUIRE(d.curves.size() == 2);
  for (const paper::Fig7Curve& k : d.curves) {
    INFO("rho/R = " << k.rho_over_R);
    const double rho3 = std::pow(k.rho_over_R, 3), N = static_cast<double>(d.N);
    // The closed-form level (docs/model.md), for the rising part below it.
    const double level = N * dw_no_contact(d.p0_bar) * rho3 / two_pi;
    CHECK(rel(k.M_saturation, level) < 1e-14);
    int saturated = 0, rising = 0;
    for (std::size_t i = 0; i < k.points.size(); ++i) {
      const paper::Fig7Point& p = k.points[i];
      if (p.lambda <= lambda_landing_switch() * (1 - 1e-9)) {
        // Saturated: the loop lies wholly on the no-contact branch. Against the loss integrated from this
        // material's own withdrawal states (M = N dw/(2 pi), GM2007 (4.2)-(4.3)): the quadrature converges to its
        // 1e-14 target (its estimate is checked), the exact states are solved to ~1e-14, and over gammabar <= 1
        // the two agree to 2e-13 (measured); 1e-11 leaves a margin of 50.
        double error = 0;
        const double dw = dw_by_quadrature(p.gamma_bar, d.p0_bar, &error);
        CHECK(error <= 1e-13 * dw);
        CHECK(rel(p.M, N * dw * rho3 / two_pi) < 1e-11);
        ++saturated;
      } else if (p.lambda > lambda_landing_switch() * (1 + 1e-9) && i + 1 < k.points.size()) {
        CHECK(k.points[i + 1].M > p.M);  // strictly rising with gamma below saturation
        CHECK(p.M < level);
        ++rising;
      }
    }
    CHECK(saturated > 50);
    CHECK(rising > 50);
    CHECK(rel(k.x_saturation / k.rho_over_R, 16.0 * d.p0_bar * d.p0_bar / pi) < 1e-15);
  }
  // Larger rho, larger M at equal gamma/(p0 R) (over the whole plotted range).
  int compared = 0;
  for (const paper::Fig7Point& a : d.curves[0].points)
    for (const paper::Fig7Point& b : d.curves[1].points)
      if (a.x == b.x) {
        CHECK(b.M > a.M);
        ++compared;
      }
  CHECK(compared > 200);
  // Saturated, the ratio is exactly (rho2/rho1)^3 = 1.728.
  CHECK(rel(d.curves[1].M_saturation / d.curves[0].M_saturation, std::pow(0.012 / 0.01, 3)) < 1e-14);
}

namespace {

/// Runs `call`, which must throw adhroll::Error of `kind`; returns its message.
std::string error_of(const std::function<void()>& call, ErrorKind kind) {
  try {
    call();
  } catch (const Error& e) {
    CHECK(static_cast<int>(e.kind()) == static_cast<int>(kind));
    return e.what();
  }
  FAIL_CHECK("no adhroll::Error");
  return "";
}

/// Runs `call`, which must throw the programs' tools::IoError; returns its message.
std::string io_error_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const adhroll::tools::IoError& e) {
    return e.what();
  }
  FAIL_CHECK("no tools::IoError");
  return "";
}

}  // namespace

TEST_CASE("Fig. 5 with Gaussian heights: single smooth curves, real counts, contact at negative P", "[paper]") {
  const paper::Fig5Gaussian g = paper::fig5_gaussian_data();
  const paper::Fig5Data& d = fig5();
  REQUIRE(g.points.size() > 100);
  const double pitch = two_pi / static_cast<double>(g.N);
  bool fractional = false;
  for (std::size_t k = 0; k < g.points.size(); ++k) {
    const paper::Fig5GaussPoint& p = g.points[k];
    INFO("c/R = " << p.c);
    // The expected number of interacting asperities grows with c (each one's probability Phi does): S_n is a
    // single increasing curve in c, where single level jumps.
    if (k > 0) CHECK(p.S_n >= g.points[k - 1].S_n);
    if (k > 0) CHECK(p.S_r >= g.points[k - 1].S_r);
    // S_n counts the centre's probability (in [0, 1]) beside N^r and N^l: summed in another order, so equal to
    // rounding at the ends (1e-13 of ~100 terms).
    CHECK(p.S_n >= pitch * pitch * (p.N_r + p.N_l) * (1 - 1e-13));
    CHECK(p.S_n <= pitch * pitch * (p.N_r + p.N_l + 1.0) * (1 + 1e-13));
    fractional = fractional || std::fabs(p.N_r - std::round(p.N_r)) > 1e-3;
  }
  CHECK(fractional);  // the counts are real numbers
  // Contact at negative load survives the heights, within 5 % of single level's least load (sigma = 0.2 |c^r|
  // moves each asperity by far less than the load's own scale of c).
  CHECK(g.P_min < 0.0);
  CHECK(std::fabs(g.P_min - d.adhesion.P_min) <= 0.05 * std::fabs(d.adhesion.P_min));
  // The quadrature error is far below the plotted scale.
  CHECK(g.max_load_error <= 1e-9 * d.P_max);
  // docs/model.md §8 quotes the lowest expected load with contact as -2.62e-5 (half a unit of its last digit).
  CHECK(std::fabs(g.P_min - (-2.62e-5)) <= 0.005e-5);
}

TEST_CASE("Fig. 8: the phase average is the sampled phases' mean, inside their band; the cylinder bobs", "[paper]") {
  const paper::Fig8Data d = paper::fig8_data();
  const TableAsperity a = AsperityTable::embedded().asperity(d.gamma_bar, d.p0_bar);
  // The rectangle rule over 64 phases errs by at most the jumps (an asperity enters once per side per
  // period, by its threshold force) over 64, twice for margin; the continuum integral is far more accurate.
  const double jumps = (std::fabs(a.landing().q_over_Estar_rho2) + std::fabs(a.withdrawal(a.c_l()).q_over_Estar_rho2)) *
                       d.rho_over_R * d.rho_over_R;
  for (const auto* set : {&d.points, &d.zoom})
    for (const paper::Fig8Point& p : *set) {
      INFO("c/R = " << p.c);
      CHECK(std::fabs(p.P_average - p.P_sampled_mean) <= 2.0 * jumps / d.phases);
      CHECK(p.P_low <= p.P_phase0);
      CHECK(p.P_phase0 <= p.P_high);
      CHECK(p.P_low - 2.0 * jumps / d.phases <= p.P_average);
      CHECK(p.P_average <= p.P_high + 2.0 * jumps / d.phases);
    }
  // The ripple is a few threshold forces wide; the cylinder under the paper's load bobs over a range of c/R
  // that holds the root of the averaged load.
  CHECK(d.bobbing.reached);
  CHECK(d.bobbing.c_min_over_R < d.average_root);
  CHECK(d.average_root < d.bobbing.c_max_over_R);
  // The numbers README ("Fig. 8") and docs/model.md §8 quote, each to half a unit of its last quoted digit:
  // c/R in [9.2540e-4, 9.2691e-4], the averaged load's root 9.2599e-4, a band at most 4.9e-7 wide.
  CHECK(std::fabs(d.bobbing.c_min_over_R - 9.2540e-4) <= 0.00005e-4);
  CHECK(std::fabs(d.bobbing.c_max_over_R - 9.2691e-4) <= 0.00005e-4);
  CHECK(std::fabs(d.average_root - 9.2599e-4) <= 0.00005e-4);
  double band = 0;
  for (const auto* set : {&d.points, &d.zoom})
    for (const paper::Fig8Point& p : *set) band = std::max(band, p.P_high - p.P_low);
  CHECK(std::fabs(band - 4.9e-7) <= 0.05e-7);
  CHECK(band < 0.004 * d.load);  // "under 0.4 % of the paper's load"
  WARN("Fig. 8: at P/(E* R^2) = " << d.load << " c/R bobs over [" << d.bobbing.c_min_over_R << ", "
                                  << d.bobbing.c_max_over_R << "]; the averaged load's root is " << d.average_root);
}

TEST_CASE("Fig. 9: mu_r = M/(P R) falls as 1/P once M saturates, less with Gaussian heights and weaker adhesion",
          "[paper]") {
  const paper::Fig9Data d = paper::fig9_data();
  REQUIRE(d.curves.size() == 3);
  const auto saturation = [&](double g) {
    const BasicCylinder<TableAsperity> cyl(paper::bind(g, d.p0_bar), Geometry{d.rho_over_R, d.N});
    return static_cast<double>(d.N) * cyl.dw_over_EstarR3() / two_pi;  // N dw/(2 pi), docs/model.md §7
  };
  const double sat = saturation(0.01), weak = saturation(1e-3);
  for (const paper::Fig9Curve& k : d.curves) {
    INFO(k.name);
    REQUIRE(k.points.size() > 100);
    CHECK(k.points.back().P > d.P_max);
    const double level = k.gamma_bar == 0.01 ? sat : weak;
    for (const paper::Fig9Point& p : k.points) {
      // Never more than every asperity on the arc cycling (4 ulps: the Gaussian sum's rounding).
      CHECK(p.M <= level * (1 + 4 * std::numeric_limits<double>::epsilon()));
      CHECK(std::isnan(p.mu_r) == !(p.P > 0));
      if (k.sigma_over_R == 0 && p.c >= d.curves[0].points.front().c + 1e-5 && p.P > 0)
        CHECK(p.M == level);  // single-level heights: saturated from just above c^r on, so mu_r P is constant
    }
  }
  CHECK(weak < sat);  // weaker adhesion loses less per cycle
  // The paper's load: the same mu_r as adhroll::si::Cylinder::rolling_resistance on the SI cylinder with these
  // dimensionless parameters (rho = 1 um, E* = 1 GPa: w = gammabar p0 rho, p0 = p0bar E*; R = rho/(rho/R)),
  // another surface over the same core; a few roundings from the SI scaling (1e-13).
  const double rho = 1e-6, E = 1e9, p0 = d.p0_bar * E, w = 0.01 * p0 * rho, R = rho / d.rho_over_R;
  const si::Cylinder scyl(si::Sphere(rho, E, w, p0), R, d.N);
  const double W = d.load * E * R * R / scyl.ring_length();  // P per ring over the ring's length
  CHECK(rel(scyl.rolling_resistance(W), d.mu_r_at_load) < 1e-13);
}

TEST_CASE("adhroll-figures writes the PNGs and CSVs of Figs. 3-9 and sums them up in JSON", "[paper]") {
  REQUIRE(std::system("command -v gnuplot >/dev/null 2>&1") == 0);  // scripts/install-deps.sh installs gnuplot-nox
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() /
      ("adhroll-test-figures-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  const nlohmann::json j = nlohmann::json::parse(paper::write_figures((dir / "sub").string()));  // creates parents too
  std::vector<std::string> files;
  for (int k = 3; k <= 9; ++k)
    for (const char* ext : {".png", ".csv"}) {
      const fs::path f = dir / "sub" / ("fig" + std::to_string(k) + ext);
      INFO(f.string());
      REQUIRE(fs::exists(f));
      CHECK(fs::file_size(f) > 0);
      files.push_back(f.filename().string());
    }
  REQUIRE(fs::file_size(dir / "sub" / "fig5_gaussian.csv") > 0);
  files.push_back("fig5_gaussian.csv");
  CHECK(j["files"] == files);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir / "sub")) entries += e.is_regular_file() ? 1 : 0;
  CHECK(entries == files.size());  // nothing else: the scripts live in paper/, no logs or probes are left
  // Each CSV starts with its header line.
  std::ifstream csv(dir / "sub" / "fig4.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header.rfind("case,gamma_over_p0rho,index,side,x_over_R", 0) == 0);
  // The summary carries the plotted numbers at full precision.
  CHECK(j["fig4"]["adhesion"]["c_over_R"].get<double>() == fig4().adhesion.state.c_over_R);
  CHECK(j["fig4"]["adhesion"]["N_l"].get<long long>() == fig4().adhesion.state.N_l);
  CHECK(j["fig5"]["adhesion"]["P_min_with_contact"].get<double>() == fig5().adhesion.P_min);
  CHECK(j["fig6"]["M_saturation"].get<double>() == paper::fig6_data().M_saturation);
  CHECK(j["fig9"]["mu_r_at_load"].get<double>() == paper::fig9_data().mu_r_at_load);
  CHECK(j["fig3"][1]["dw_quadrature"].get<double>() == paper::fig3_data()[1].dw_quadrature);

  // Failures are errors of their kind: an empty --out is bad input; a directory that cannot be created and
  // a missing gnuplot are I/O failures (exit 1 in the tool, like bad input; never bad_table's 2).
  CHECK_THAT(error_of([] { paper::write_figures(""); }, ErrorKind::bad_argument),
             Catch::Matchers::Contains("--out DIR is empty"));
  std::ofstream(dir / "plain-file") << "x";
  CHECK_THAT(io_error_of([&] { paper::write_figures((dir / "plain-file" / "out").string()); }),
             Catch::Matchers::Contains("cannot create the directory"));
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir / "sub").c_str(), 1);  // a PATH without gnuplot
  const std::string no_gnuplot = io_error_of([&] { paper::write_figures((dir / "again").string()); });
  ::setenv("PATH", path.c_str(), 1);
  CHECK_THAT(no_gnuplot, Catch::Matchers::Contains("needs gnuplot on PATH"));
  std::error_code ec;
  fs::remove_all(dir, ec);
}
