// The paper's figures 3-7 (and two beyond it: Fig. 5 with Gaussian heights, Fig. 8 the phase average) (Goryacheva &
// Makhovskaya 2007; docs/model.md §6-§7): their data, computed with the library's public API. output.hpp writes them
// (`adhroll-figures --out DIR`: CSV, and PNG through the gnuplot scripts paper/fig3.gp..fig8.gp).
//
// Units as in the paper: one asperity in rho units (c/rho, q/(E* rho^2)); the cylinder in R units per row
// (x/R, c/R, P/(E* R^2), S/R^2, M/(E* R^3)). The data functions are exposed so that the tests assert the
// paper's claims on exactly the numbers that are plotted (tests/test_paper.cpp).
#pragma once
#include <string>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/exact.hpp"

namespace adhroll::paper {

/// The model every figure plots: the table where it covers the material, else the exact model
/// (ModelSource::table_or_exact).
TableAsperity bind(double gamma_bar, double p0_bar);

// ---- Fig. 3: q(c) of one asperity -------------------------------------------------------------------
struct CurvePoint {
  AsperityState state;  ///< rho units
  bool stable = false;  ///< d c/ds > 0 along the curve
};
struct Fig3Panel {
  double gamma_bar = 0, p0_bar = 0, lambda = 0;
  double c_r = 0, c_l = 0, c_contact = 0, dw = 0, pull_off = 0;  ///< rho units (exact model)
  AsperityState landing, fold, onset;  ///< after the jump-in; at the jump-out; where a > 0 begins (alpha = 0)
  double c_min = 0, c_max = 0;         ///< plotted range of c/rho
  std::vector<CurvePoint> curve;       ///< the whole equilibrium curve (exact), in the order of its parameter s
  std::vector<double> c;               ///< grid for the branches (contains c^l, c^r and the double below c^r)
  std::vector<double> q_r, q_l;        ///< approach / withdrawal branches on the grid (table model)
  double dw_quadrature = 0;            ///< -integral of the plotted q^l over [c^l, c^r] (trapezoids)
};
/// Panel (a): the paper's gammabar = 0.01, p0bar = 0.1 (lambda = 1.13: fold and landing on the contact
/// branch, so the no-contact part is all unstable). Panel (b): gammabar = 0.1, p0bar = 0.1 (Fig. 6's case,
/// lambda = 0.52: the whole loop lies on the no-contact branch).
std::vector<Fig3Panel> fig3_data();

// ---- Fig. 4: mean pressure per asperity -------------------------------------------------------------
struct Fig4Case {
  double gamma_bar = 0, p0_bar = 0;
  std::vector<double> roots;          ///< every c/R with P(c) = target (solve_load); the first is plotted
  CylinderState state;                ///< at roots.front()
  double moment = 0;                  ///< single-level M/(E* R^3) at roots.front()
  std::vector<ProfilePoint> profile;  ///< by increasing x
  bool exact_model = false;           ///< bound with ModelSource::table_or_exact (outside the table's domain)
};
struct Fig4Data {
  double rho_over_R = 0, load = 0, pitch = 0;  ///< pitch = l/R = 2 pi/N
  long long N = 0;
  Fig4Case adhesion, no_adhesion;  ///< gammabar = 0.01 and 1e-9 (exact model), p0bar = 0.1
};
Fig4Data fig4_data();

// ---- Fig. 5: contact areas against the load --------------------------------------------------------
struct Fig5Point {
  double c = 0, P = 0, S_n = 0, S_r = 0;
  long long N_r = 0, N_l = 0;
  long long piece = 0;  ///< index of the interval between breakpoints of P(c) (fixed set of asperities)
};
struct Fig5Curve {
  double gamma_bar = 0, p0_bar = 0, c_r = 0, c_l = 0;
  bool exact_model = false;
  std::vector<Fig5Point> points;  ///< ascending c, from just below c^r; pieces sampled end to end
  double P_min = 0;               ///< least P of the samples with contact (< 0 with adhesion)
};
struct Fig5Data {
  double rho_over_R = 0, P_max = 0;
  long long N = 0;
  Fig5Curve adhesion, no_adhesion;
};
Fig5Data fig5_data();

// ---- Fig. 5 with Gaussian heights (beyond the paper; docs/model.md §8) -------------------------------
struct Fig5GaussPoint {
  double c = 0, P = 0, S_n = 0, S_r = 0, N_r = 0, N_l = 0;  ///< expectations over the heights (real counts)
};
struct Fig5Gaussian {
  double gamma_bar = 0, p0_bar = 0, rho_over_R = 0, sigma_over_R = 0;
  long long N = 0;
  std::vector<Fig5GaussPoint> points;  ///< ascending c, from c^r - 8 sigma until P passes Fig5Data::P_max
  double P_min = 0;                    ///< least expected P of the samples with S_r > 0
  double max_load_error = 0;           ///< the largest quadrature error estimate of P over the samples
};
/// Fig. 5's adhesive case (gammabar = 0.01, p0bar = 0.1, rho/R = 0.01, N = 1e4) with independent Gaussian
/// heights of sigma/R = 2e-5: the expected P(c) is smooth, so the areas are single curves in c.
Fig5Gaussian fig5_gaussian_data();

// ---- Fig. 6: moment against d = -c ------------------------------------------------------------------
struct Fig6Point {
  double d = 0, M_single = 0, M_gauss = 0;
};
struct Fig6Data {
  double gamma_bar = 0, p0_bar = 0, rho_over_R = 0, sigma_over_R = 0;
  long long N = 0;
  double c_r = 0, M_saturation = 0;  ///< c^r/R; N dw/(2 pi)
  std::vector<Fig6Point> points;     ///< ascending d (includes d = -c^r and the double above it)
};
Fig6Data fig6_data();

// ---- Fig. 7: moment against the work of adhesion ----------------------------------------------------
struct Fig7Point {
  double x = 0;                                     ///< gamma/(p0 R)
  double gamma_bar = 0, lambda = 0, dw = 0, M = 0;  ///< dw in rho units, M/(E* R^3)
};
struct Fig7Curve {
  double rho_over_R = 0;
  double x_saturation = 0;  ///< gamma/(p0 R) at lambda = lambda_landing_switch() (gammabar = 16 p0bar^2/pi)
  double M_saturation = 0;  ///< N (17/12) pi p0bar b*^4 rho^3/(2 pi), the closed form
  std::vector<Fig7Point> points;
};
struct Fig7Data {
  double p0_bar = 0, c_over_R = 0;  ///< penetration used (>= c^r for every point)
  long long N = 0;
  std::vector<Fig7Curve> curves;  ///< rho/R = 0.01 and 0.012
};
Fig7Data fig7_data();

// ---- Fig. 8 (beyond the paper): the load averaged over the lattice phase --------------------------------
struct Fig8Point {
  double c = 0;
  double P_average = 0;          ///< the continuum integral over the contact arc (BasicCylinder::phase_average)
  double P_low = 0, P_high = 0;  ///< the least and the largest P(c, phi) over the sampled phases
  double P_phase0 = 0;           ///< the paper's lattice (phi = 0)
  double P_sampled_mean = 0;     ///< the mean over the sampled phases (a check on the integral)
};
struct Fig8Data {
  double gamma_bar = 0, p0_bar = 0, rho_over_R = 0, c_r = 0;
  long long N = 0;
  int phases = 0;                 ///< phi = j/phases, j = 0..phases-1
  std::vector<Fig8Point> points;  ///< ascending c, from c^r
  std::vector<Fig8Point> zoom;    ///< ascending c, 1e-4 R either side of average_root, dense
  double load = 0;                ///< the paper's load, where the cylinder's bobbing is reported
  PhaseRange bobbing;             ///< the range of the roots of P(c) = load over the phase
  double average_root = 0;        ///< the root of the averaged P(c) = load
};
/// Fig. 4's cylinder (gammabar = 0.01, p0bar = 0.1, rho/R = 0.01, N = 5000): P averaged over the lattice
/// phase, with the band between its least and largest value over 64 phases (sampled: the band's edges are
/// within one phase step of the true extremes).
Fig8Data fig8_data();

// ---- Fig. 9 (beyond the paper): the rolling resistance against the load ------------------------------
struct Fig9Point {
  double c = 0, P = 0, M = 0;  ///< c/R, P/(E* R^2), M/(E* R^3)
  double mu_r = 0;             ///< M/(P R) = M/P in these units; NaN where P <= 0
};
struct Fig9Curve {
  std::string name;               ///< the CSV's case
  double gamma_bar = 0;           ///< gamma/(p0 rho)
  double sigma_over_R = 0;        ///< 0: single-level heights; > 0: Gaussian heights (P and M expectations)
  std::vector<Fig9Point> points;  ///< ascending c, from just below c^r until P passes Fig9Data::P_max
};
struct Fig9Data {
  double p0_bar = 0, rho_over_R = 0, P_max = 0;
  long long N = 0;
  std::vector<Fig9Curve> curves;  ///< adhesion (gammabar 0.01), Gaussian heights, weaker adhesion (gammabar 1e-3)
  double load = 0;                ///< the paper's load
  double mu_r_at_load = 0;        ///< single-level mu_r there (gammabar 0.01, the first root)
};
/// Fig. 4's cylinder (p0bar = 0.1, rho/R = 0.01, N = 5000): mu_r = M/(P R) along every branch of P(c) > 0, for
/// gammabar = 0.01 with single-level and with Gaussian heights (sigma/R = 5e-4), and for gammabar = 1e-3.
Fig9Data fig9_data();

}  // namespace adhroll::paper
