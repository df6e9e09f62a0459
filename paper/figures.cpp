// The paper's figures 3-7 and Fig. 8 (the phase average, docs/model.md §8): their data, from the library's
// public API only. See figures.hpp.
#include "figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/asperity.hpp"
#include "adhroll/error.hpp"
#include "adhroll/table.hpp"

namespace adhroll::paper {
namespace {

using boost::math::double_constants::pi;
using boost::math::double_constants::two_pi;
constexpr double inf = std::numeric_limits<double>::infinity();

double below(double x) { return std::nextafter(x, -inf); }

constexpr double fig5_P_max = 3e-4;  // Fig. 5's sweep ends where P passes this

/// 2 sin^2(i pi/N) (GM2007 (2.1) with l/(2R) = pi/N), R units.
double s_of(long long i, long long N) {
  const double t = std::sin(pi * static_cast<double>(i) / static_cast<double>(N));
  return 2.0 * t * t;
}

Fig3Panel fig3_panel(double g, double p0, double c_min, double c_max) {
  Fig3Panel f;
  f.gamma_bar = g;
  f.p0_bar = p0;
  f.c_min = c_min;
  f.c_max = c_max;
  const ExactAsperity e{Material(g, p0)};
  const MaugisCurve& cv = e.curve();
  f.lambda = e.lambda();
  f.c_r = e.c_r();
  f.c_l = e.c_l();
  f.c_contact = e.c_contact();
  f.dw = e.dw();
  f.pull_off = e.pull_off();
  f.landing = e.landing();
  f.fold = e.to_rho_units(cv.fold());
  f.onset = e.to_rho_units(cv.onset());

  // The whole equilibrium curve: the no-contact branch b = 0..b0, then the contact branch theta = pi/2 -> 0
  // until c leaves the plotted range. s increases with beta and decreases with theta.
  const int nb = 400;
  for (int k = 0; k <= nb; ++k) {
    const MaugisPoint p = cv.no_contact(cv.beta0() * k / nb);
    f.curve.push_back(CurvePoint{e.to_rho_units(p), p.ddelta > 0.0});
  }
  const int nt = 6000;
  for (int k = 1; k < nt; ++k) {
    const MaugisPoint p = cv.contact(0.5 * pi * (1.0 - static_cast<double>(k) / nt));
    const CurvePoint cp{e.to_rho_units(p), p.ddelta < 0.0};
    f.curve.push_back(cp);
    if (cp.state.c_over_rho > c_max) break;
  }

  // Branches on a grid: uniform below c^l, clustered at c^l on [c^l, c^r] (q^l - q(c^l) ~ sqrt(c - c^l), so
  // (j/n)^2 spacing makes the trapezoid rule second order in sqrt), the double below c^r, uniform above.
  for (int j = 0; j < 100; ++j) f.c.push_back(c_min + (f.c_l - c_min) * j / 100.0);
  const int nl = 600;
  for (int j = 0; j < nl; ++j) {
    const double t = static_cast<double>(j) / nl;
    f.c.push_back(f.c_l + (f.c_r - f.c_l) * t * t);
  }
  f.c.push_back(below(f.c_r));
  for (int j = 0; j <= 600; ++j) f.c.push_back(f.c_r + (c_max - f.c_r) * j / 600.0);
  const TableAsperity a = bind(g, p0);
  for (double c : f.c) {
    f.q_r.push_back(a.q_r(c));
    f.q_l.push_back(a.q_l(c));
  }
  for (std::size_t j = 0; j + 1 < f.c.size(); ++j) {
    if (f.c[j] < f.c_l || f.c[j + 1] > f.c_r) continue;
    f.dw_quadrature -= 0.5 * (f.q_l[j] + f.q_l[j + 1]) * (f.c[j + 1] - f.c[j]);
  }
  return f;
}

Fig4Case fig4_case(double g, double p0, const Geometry& geo, double load) {
  Fig4Case k;
  k.gamma_bar = g;
  k.p0_bar = p0;
  const TableAsperity a = bind(g, p0);
  k.exact_model = a.uses_exact_fallback();
  const BasicCylinder<TableAsperity> cyl(a, geo);
  const LoadSolutions sol = cyl.solve_load(load);
  k.roots = sol.c_over_R;
  if (k.roots.empty())
    throw Error(ErrorKind::internal, "figure 4: P/(E* R^2) = " + std::to_string(load) +
                                         " has no solution for gamma/(p0 rho) = " + std::to_string(g));
  const double c = k.roots.front();
  k.state = cyl.state(c);
  k.moment = cyl.moment_over_EstarR3(c);
  k.profile = cyl.profile(c);
  return k;
}

Fig5Curve fig5_curve(double g, double p0, const Geometry& geo, double P_max) {
  Fig5Curve f;
  f.gamma_bar = g;
  f.p0_bar = p0;
  const TableAsperity a = bind(g, p0);
  f.exact_model = a.uses_exact_fallback();
  const BasicCylinder<TableAsperity> cyl(a, geo);
  f.c_r = cyl.c_r_over_R();
  f.c_l = cyl.c_l_over_R();
  // Breakpoints of P(c) above c^r: c^r + s_i (right, i >= 1) and c^l + s_i (left, i >= 1). Within each
  // interval the interacting set is fixed; it is sampled from its start with (j/K)^2 spacing, because an
  // entering left asperity makes P move like sqrt(c - c_break), and up to the double below its end.
  const auto push = [&](double c, long long piece) {
    const CylinderState st = cyl.state(c);
    f.points.push_back(Fig5Point{c, st.load_over_EstarR2, st.nominal_area_over_R2, st.real_area_over_R2,
                                 static_cast<long long>(st.N_r), static_cast<long long>(st.N_l), piece});
  };
  push(below(f.c_r), 0);  // just below c^r: no contact, P = S = 0
  long long ir = 1, il = 1;
  while (f.c_l + s_of(il, geo.N) <= f.c_r) ++il;
  double start = f.c_r;
  const int K = 32;
  for (long long piece = 1;; ++piece) {
    const double br = f.c_r + s_of(ir, geo.N), bl = f.c_l + s_of(il, geo.N);
    const double end = std::min(br, bl);
    if (end > cyl.max_c_over_R()) throw Error(ErrorKind::internal, "figure 5: the sweep left the cylinder's domain");
    for (int j = 0; j < K; ++j) {
      const double t = static_cast<double>(j) / K;
      push(start + (end - start) * t * t, piece);
    }
    push(below(end), piece);
    while (f.c_r + s_of(ir, geo.N) <= end) ++ir;
    while (f.c_l + s_of(il, geo.N) <= end) ++il;
    start = end;
    if (f.points.back().P > P_max) break;
  }
  // Piece ids from the library's own counts (a breakpoint computed here may differ from its by an ulp).
  // Piece 0: no contact (c < c^r, S_n = 0).
  long long piece = 0, nr = -1, nl = -1;
  for (Fig5Point& p : f.points) {
    if (p.S_n == 0.0) {
      p.piece = 0;
      continue;
    }
    if (p.N_r != nr || p.N_l != nl) ++piece;
    nr = p.N_r;
    nl = p.N_l;
    p.piece = piece;
  }
  f.P_min = inf;
  for (const Fig5Point& p : f.points)
    if (p.S_n > 0.0) f.P_min = std::min(f.P_min, p.P);
  return f;
}

Fig7Curve fig7_curve(double rho, double p0, long long N, double c, const std::vector<double>& xs) {
  Fig7Curve f;
  f.rho_over_R = rho;
  const double b_star = 4.0 * p0 / pi;
  f.M_saturation = static_cast<double>(N) * (17.0 / 12.0) * pi * p0 * std::pow(b_star, 4) * rho * rho * rho / two_pi;
  f.x_saturation = 16.0 * p0 * p0 / pi * rho;  // gammabar = 16 p0bar^2/pi <=> lambda = 2 (9/256)^(1/3)
  for (double x : xs) {
    const double g = x / rho;
    const TableAsperity a = bind(g, p0);
    const BasicCylinder<TableAsperity> cyl(a, Geometry{rho, N});
    if (c < cyl.c_r_over_R()) throw Error(ErrorKind::internal, "figure 7: the penetration lies below c^r");
    f.points.push_back(Fig7Point{x, g, a.lambda(), a.dw(), cyl.moment_over_EstarR3(c)});
  }
  return f;
}

}  // namespace

TableAsperity bind(double gamma_bar, double p0_bar) {
  return AsperityTable::embedded().asperity(gamma_bar, p0_bar, ModelSource::table_or_exact);
}

std::vector<Fig3Panel> fig3_data() {
  return {fig3_panel(0.01, 0.1, -0.025, 0.015), fig3_panel(0.1, 0.1, -0.116, -0.06)};
}

Fig4Data fig4_data() {
  Fig4Data d;
  d.rho_over_R = 0.01;
  d.N = 5000;
  d.load = 1.25e-4;
  d.pitch = two_pi / static_cast<double>(d.N);
  const Geometry geo{d.rho_over_R, d.N};
  d.adhesion = fig4_case(0.01, 0.1, geo, d.load);
  // No adhesion: gammabar = 1e-9 lies below the table (gammabar >= 1e-5), so this binds the exact model.
  d.no_adhesion = fig4_case(1e-9, 0.1, geo, d.load);
  return d;
}

Fig5Data fig5_data() {
  Fig5Data d;
  d.rho_over_R = 0.01;
  d.N = 10000;
  d.P_max = fig5_P_max;
  const Geometry geo{d.rho_over_R, d.N};
  d.adhesion = fig5_curve(0.01, 0.1, geo, d.P_max);
  d.no_adhesion = fig5_curve(1e-9, 0.1, geo, d.P_max);
  return d;
}

Fig5Gaussian fig5_gaussian_data() {
  Fig5Gaussian f;
  f.gamma_bar = 0.01;
  f.p0_bar = 0.1;
  f.rho_over_R = 0.01;
  f.N = 10000;
  f.sigma_over_R = 2e-5;
  const double P_max = fig5_P_max;
  const BasicCylinder<TableAsperity> cyl(bind(f.gamma_bar, f.p0_bar), Geometry{f.rho_over_R, f.N});
  const GaussianHeights h{f.sigma_over_R};
  // The expected P(c) is smooth on the scale sigma: samples sigma/4 apart from where the first asperity can
  // reach c^r, until P passes P_max.
  f.P_min = inf;
  for (double c = cyl.c_r_over_R() - 8.0 * f.sigma_over_R;; c += 0.25 * f.sigma_over_R) {
    const CylinderState st = cyl.state(c, h);
    f.points.push_back(
        Fig5GaussPoint{c, st.load_over_EstarR2, st.nominal_area_over_R2, st.real_area_over_R2, st.N_r, st.N_l});
    f.max_load_error = std::max(f.max_load_error, st.load_error_over_EstarR2);
    if (st.real_area_over_R2 > 0.0) f.P_min = std::min(f.P_min, st.load_over_EstarR2);
    if (st.load_over_EstarR2 > P_max) break;
  }
  return f;
}

Fig8Data fig8_data() {
  Fig8Data d;
  d.gamma_bar = 0.01;
  d.p0_bar = 0.1;
  d.rho_over_R = 0.01;
  d.N = 5000;
  d.phases = 64;
  d.load = 1.25e-4;
  const BasicCylinder<TableAsperity> cyl(bind(d.gamma_bar, d.p0_bar), Geometry{d.rho_over_R, d.N});
  d.c_r = cyl.c_r_over_R();
  std::vector<BasicCylinder<TableAsperity>> lattices;
  for (int j = 0; j < d.phases; ++j) lattices.push_back(cyl.with_phase(static_cast<double>(j) / d.phases));
  const auto point = [&](double c) {
    Fig8Point p;
    p.c = c;
    p.P_average = cyl.phase_average_load_over_EstarR2(c);
    p.P_low = inf;
    p.P_high = -inf;
    for (const BasicCylinder<TableAsperity>& l : lattices) {
      const double P = l.load_over_EstarR2(c);
      p.P_low = std::min(p.P_low, P);
      p.P_high = std::max(p.P_high, P);
      p.P_sampled_mean += P / d.phases;
    }
    p.P_phase0 = lattices.front().load_over_EstarR2(c);
    return p;
  };
  const int n = 400, m = 1200;
  const double c_top = 1.2e-3;
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    d.points.push_back(point(d.c_r + (c_top - d.c_r) * t * t));  // dense near c^r
  }
  d.bobbing = cyl.phase_range(d.load);
  d.average_root = cyl.solve_load_phase_average(d.load).c_over_R.at(0);
  for (int k = 0; k <= m; ++k) d.zoom.push_back(point(d.average_root + 1e-4 * (2.0 * k / m - 1.0)));
  return d;
}

namespace {
Fig9Curve fig9_curve(const std::string& name, double g, double p0, const Geometry& geo, double sigma, double P_max) {
  Fig9Curve f;
  f.name = name;
  f.gamma_bar = g;
  f.sigma_over_R = sigma;
  const BasicCylinder<TableAsperity> cyl(bind(g, p0), geo);
  GaussianHeights h;
  h.sigma_over_R = sigma;
  // From below c^r (less 4 sigma with Gaussian heights) in steps of 1e-6 R (a hundredth of Fig. 4's
  // penetration; mu_r is smooth in P away from the jumps of P(c)), until P passes P_max.
  const double dc = 1e-6;
  for (double c = below(cyl.c_r_over_R()) - 4.0 * sigma;; c += dc) {
    Fig9Point p;
    p.c = c;
    p.P = sigma > 0 ? cyl.state(c, h).load_over_EstarR2 : cyl.load_over_EstarR2(c);
    p.M = sigma > 0 ? cyl.moment_over_EstarR3(c, h) : cyl.moment_over_EstarR3(c);
    p.mu_r = p.P > 0 ? p.M / p.P : std::numeric_limits<double>::quiet_NaN();
    f.points.push_back(p);
    if (p.P > P_max) break;
  }
  return f;
}
}  // namespace

Fig9Data fig9_data() {
  Fig9Data d;
  d.p0_bar = 0.1;
  d.rho_over_R = 0.01;
  d.N = 5000;
  d.P_max = fig5_P_max;
  d.load = 1.25e-4;
  const Geometry geo{d.rho_over_R, d.N};
  d.curves.push_back(fig9_curve("adhesion", 0.01, d.p0_bar, geo, 0.0, d.P_max));
  d.curves.push_back(fig9_curve("gaussian", 0.01, d.p0_bar, geo, 5e-4, d.P_max));
  d.curves.push_back(fig9_curve("weaker_adhesion", 1e-3, d.p0_bar, geo, 0.0, d.P_max));
  const BasicCylinder<TableAsperity> cyl(bind(0.01, d.p0_bar), geo);
  d.mu_r_at_load = cyl.moment_over_EstarR3(cyl.solve_load(d.load).c_over_R.at(0)) / d.load;
  return d;
}

Fig6Data fig6_data() {
  Fig6Data d;
  d.gamma_bar = 0.1;
  d.p0_bar = 0.1;
  d.rho_over_R = 0.01;
  d.sigma_over_R = 0.01;
  d.N = 10000;
  const BasicCylinder<TableAsperity> cyl(bind(d.gamma_bar, d.p0_bar), Geometry{d.rho_over_R, d.N});
  d.c_r = cyl.c_r_over_R();
  d.M_saturation = static_cast<double>(d.N) * cyl.dw_over_EstarR3() / two_pi;
  std::vector<double> cs;
  for (int j = 0; j <= 800; ++j) cs.push_back(-0.04 + 0.08 * j / 800.0);
  cs.push_back(d.c_r);
  cs.push_back(below(d.c_r));
  std::sort(cs.begin(), cs.end(), [](double x, double y) { return x > y; });  // ascending d = -c
  GaussianHeights h;
  h.sigma_over_R = d.sigma_over_R;
  for (double c : cs) d.points.push_back(Fig6Point{-c, cyl.moment_over_EstarR3(c), cyl.moment_over_EstarR3(c, h)});
  return d;
}

Fig7Data fig7_data() {
  Fig7Data d;
  d.p0_bar = 0.1;
  d.N = 10000;
  d.c_over_R = 0.0;  // above c^r = -gammabar rho for every gammabar
  for (double rho : {0.01, 0.012}) {
    std::vector<double> xs;
    const int n = 240;
    for (int j = 0; j <= n; ++j) xs.push_back(1e-5 * std::pow(1e3, static_cast<double>(j) / n));  // 1e-5 .. 1e-2
    xs.push_back(16.0 * d.p0_bar * d.p0_bar / pi * rho);
    std::sort(xs.begin(), xs.end());
    d.curves.push_back(fig7_curve(rho, d.p0_bar, d.N, d.c_over_R, xs));
  }
  return d;
}

}  // namespace adhroll::paper
