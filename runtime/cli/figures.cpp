// The paper's figures 3-7: data (public API only) and gnuplot output. See figures.hpp.
#include "figures.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/error.hpp"
#include "adhroll/table.hpp"
#include "json.hpp"

namespace adhroll::cli {
namespace paper {
namespace {

constexpr double pi = 3.141592653589793238462643383279502884;
constexpr double inf = std::numeric_limits<double>::infinity();

double below(double x) { return std::nextafter(x, -inf); }

/// 2 sin^2(i pi/N) (GM2007 (2.1) with l/(2R) = pi/N), R units.
double s_of(long long i, long long N) {
  const double t = std::sin(pi * static_cast<double>(i) / static_cast<double>(N));
  return 2.0 * t * t;
}

/// The table model where the table covers the material, else the exact model (Fallback::exact).
Asperity bind(double gamma_bar, double p0_bar) {
  return TableSet::embedded().asperity(gamma_bar, p0_bar, Fallback::exact);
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
  const Asperity a = bind(g, p0);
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
  const Asperity a = bind(g, p0);
  k.exact_model = a.uses_exact_fallback();
  const BasicCylinder<Asperity> cyl(a, geo);
  const LoadSolutions sol = cyl.solve_load(load);
  k.roots = sol.c_over_R;
  if (k.roots.empty())
    throw Error(ErrorKind::internal, "figure 4: P/(E* R^2) = " + std::to_string(load) + " has no solution for gamma/(p0 rho) = " +
                                         std::to_string(g));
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
  const Asperity a = bind(g, p0);
  f.exact_model = a.uses_exact_fallback();
  const BasicCylinder<Asperity> cyl(a, geo);
  f.c_r = cyl.c_r_over_R();
  f.c_l = cyl.c_l_over_R();
  // Breakpoints of P(c) above c^r: c^r + s_i (right, i >= 1) and c^l + s_i (left, i >= 1). Within each
  // interval the interacting set is fixed; it is sampled from its start with (j/K)^2 spacing, because an
  // entering left asperity makes P move like sqrt(c - c_break), and up to the double below its end.
  const auto push = [&](double c, long long piece) {
    const CylinderState st = cyl.state(c);
    f.points.push_back(Fig5Point{c, st.load_over_EstarR2, st.nominal_area_over_R2, st.real_area_over_R2, st.N_r,
                                 st.N_l, piece});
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
  f.M_saturation = static_cast<double>(N) * (17.0 / 12.0) * pi * p0 * std::pow(b_star, 4) * rho * rho * rho / (2.0 * pi);
  f.x_saturation = 16.0 * p0 * p0 / pi * rho;  // gammabar = 16 p0bar^2/pi <=> lambda = 2 (9/256)^(1/3)
  for (double x : xs) {
    const double g = x / rho;
    const Asperity a = bind(g, p0);
    const BasicCylinder<Asperity> cyl(a, Geometry{rho, N});
    if (c < cyl.c_r_over_R()) throw Error(ErrorKind::internal, "figure 7: the penetration lies below c^r");
    f.points.push_back(Fig7Point{x, g, a.lambda(), a.dw(), cyl.moment_over_EstarR3(c)});
  }
  return f;
}

}  // namespace

std::vector<Fig3Panel> fig3_data() {
  return {fig3_panel(0.01, 0.1, -0.025, 0.015), fig3_panel(0.1, 0.1, -0.116, -0.06)};
}

Fig4Data fig4_data() {
  Fig4Data d;
  d.rho_over_R = 0.01;
  d.N = 5000;
  d.load = 1.25e-4;
  d.pitch = 2.0 * pi / static_cast<double>(d.N);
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
  d.P_max = 3e-4;
  const Geometry geo{d.rho_over_R, d.N};
  d.adhesion = fig5_curve(0.01, 0.1, geo, d.P_max);
  d.no_adhesion = fig5_curve(1e-9, 0.1, geo, d.P_max);
  return d;
}

Fig6Data fig6_data() {
  Fig6Data d;
  d.gamma_bar = 0.1;
  d.p0_bar = 0.1;
  d.rho_over_R = 0.01;
  d.sigma_over_R = 0.01;
  d.N = 10000;
  const BasicCylinder<Asperity> cyl(bind(d.gamma_bar, d.p0_bar), Geometry{d.rho_over_R, d.N});
  d.c_r = cyl.c_r_over_R();
  d.M_saturation = static_cast<double>(d.N) * cyl.dw_over_EstarR3() / (2.0 * pi);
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

}  // namespace paper

// ---- output -----------------------------------------------------------------------------------------
namespace {

namespace fs = std::filesystem;
using namespace paper;

/// floor(log10 |v|): the power of ten an axis is scaled by.
int decade(double v) { return static_cast<int>(std::floor(std::log10(std::fabs(v)))); }

/// v as gnuplot enhanced text, e.g. 1.25×10^{-4}.
std::string sci(double v) {
  const int e = decade(v);
  char b[64];
  std::snprintf(b, sizeof b, "%.3g×10^{%d}", v / std::pow(10.0, e), e);
  return b;
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

/// A gnuplot single-quoted string ('' escapes a quote).
std::string gp_quote(const std::string& s) {
  std::string r = "'";
  for (char ch : s) {
    if (ch == '\'') r += "''";
    else r += ch;
  }
  return r + "'";
}

/// A POSIX-shell single-quoted word.
std::string sh_quote(const std::string& s) {
  std::string r = "'";
  for (char ch : s) {
    if (ch == '\'') r += "'\\''";
    else r += ch;
  }
  return r + "'";
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
  f.close();
  if (!f) throw Error(ErrorKind::bad_argument, "adhroll figures: cannot write " + p.string());
}

std::string read_text(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Gnuplot {
  std::string terminal;           // "pngcairo" or "png"
  std::vector<std::string> jobs;  // scripts written, to be run by run_all
};

Gnuplot find_gnuplot(const fs::path& dir) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw Error(ErrorKind::internal,
                "adhroll figures needs gnuplot on PATH (Debian: apt-get install gnuplot-nox; see scripts/install-deps.sh)");
  const fs::path probe = dir / ".gnuplot-terminals.txt";
  const std::string cmd = "gnuplot -e 'set terminal' >" + sh_quote(probe.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string list = read_text(probe);
  std::error_code ec;
  fs::remove(probe, ec);
  if (rc != 0) throw Error(ErrorKind::internal, "adhroll figures: 'gnuplot -e \"set terminal\"' failed: " + list);
  // `set terminal` lists one terminal a line, its name first.
  bool cairo = false, gd = false;
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    std::istringstream words(line);
    std::string first;
    words >> first;
    cairo = cairo || first == "pngcairo";
    gd = gd || first == "png";
  }
  Gnuplot g;
  if (cairo || gd) {
    g.terminal = cairo ? "pngcairo" : "png";
    return g;
  }
  throw Error(ErrorKind::internal, "adhroll figures: this gnuplot has neither the pngcairo nor the png terminal");
}

/// Writes name.gp (the preamble plus body) and runs it; checks the exit status and the PNG.
void run_gnuplot(Gnuplot& g, const fs::path& dir, const std::string& name, int w, int h,
                 const std::string& body) {
  const fs::path png = dir / (name + ".png"), gp = dir / (name + ".gp"), log = dir / (name + ".gnuplot-log.txt");
  std::ostringstream s;
  s << "# " << name << ": generated by adhroll figures (runtime/cli/figures.cpp); run: gnuplot " << name << ".gp\n";
  if (g.terminal == "pngcairo")
    s << "set terminal pngcairo size " << w << "," << h << " enhanced font 'Sans,12' linewidth 1.2\n";
  else
    s << "set terminal png size " << w << "," << h << " enhanced\n";
  s << "set encoding utf8\n"
    << "set output " << gp_quote(png.string()) << "\n"
    << "set datafile separator ','\n"
    << "csv = " << gp_quote((dir / (name + ".csv")).string()) << "\n"
    << "set grid lc rgb '#dddddd'\n"
    << "set key box opaque\n"
    << body;
  write_text(gp, s.str());
  std::error_code ec;
  fs::remove(png, ec);
  g.jobs.push_back(name);
}

/// Runs one written script; returns "" or what went wrong.
std::string run_one(const fs::path& dir, const std::string& name) {
  const fs::path png = dir / (name + ".png"), gp = dir / (name + ".gp"), log = dir / (name + ".gnuplot-log.txt");
  const std::string cmd = "gnuplot " + sh_quote(gp.string()) + " >" + sh_quote(log.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  const std::string out = read_text(log);
  std::error_code ec;
  fs::remove(log, ec);
  const bool exited = rc != -1 && WIFEXITED(rc);
  if (!exited || WEXITSTATUS(rc) != 0)
    return "gnuplot failed on " + gp.string() + " (status " + std::to_string(exited ? WEXITSTATUS(rc) : rc) + "): " + out;
  if (!fs::exists(png) || fs::file_size(png) == 0) return "gnuplot did not write " + png.string() + ": " + out;
  return "";
}

/// Runs every script at once (one gnuplot process each: they are independent) and checks each one.
void run_all(const Gnuplot& g, const fs::path& dir) {
  std::vector<std::string> errors(g.jobs.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < g.jobs.size(); ++k)
    threads.emplace_back([&, k] { errors[k] = run_one(dir, g.jobs[k]); });
  for (std::thread& t : threads) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw Error(ErrorKind::internal, "adhroll figures: " + e);
}

// ---- Fig. 3 ----
void fig3(Gnuplot& g, const fs::path& dir, const std::vector<Fig3Panel>& panels, Json& j) {
  std::ostringstream csv;
  csv << "panel,series,c_over_rho,q_over_Estar_rho2,a_over_rho,branch,stable\n";
  const char* names[] = {"a", "b"};
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Fig3Panel& f = panels[k];
    for (const CurvePoint& p : f.curve)
      csv << names[k] << ",curve," << num(p.state.c_over_rho) << "," << num(p.state.q_over_Estar_rho2) << ","
          << num(p.state.a_over_rho) << "," << to_string(p.state.branch) << "," << (p.stable ? 1 : 0) << "\n";
    const Asperity a = bind(f.gamma_bar, f.p0_bar);
    for (const char* series : {"approach", "withdrawal", "loss"}) {
      for (std::size_t i = 0; i < f.c.size(); ++i) {
        const double c = f.c[i];
        const bool r = series[0] == 'a';
        if (series[0] == 'l' && (c < f.c_l || c > f.c_r)) continue;
        const AsperityState st = r ? a.approach(c) : a.withdrawal(c);
        csv << names[k] << "," << series << "," << num(c) << "," << num(r ? f.q_r[i] : f.q_l[i]) << ","
            << num(st.a_over_rho) << "," << to_string(st.branch) << ",1\n";
      }
    }
  }
  write_text(dir / "fig3.csv", csv.str());

  std::ostringstream gp;
  gp << "set multiplot title 'Fig. 3: force on one Maugis-Dugdale asperity against its penetration "
        "(approach and withdrawal branches)' font ',14'\n"
     << "sel(p,s) = strcol(1) eq p && strcol(2) eq s\n"
     << "set xlabel 'c/{/Symbol r}   (penetration; > 0 pressed in)'\n"
     << "set ylabel 'q/(E^* {/Symbol r}^2)   (> 0 compressive)'\n"
     << "unset key\n"
     << "set offsets 0, 0, graph 0.1, graph 0.04\n"
     << "set format y '%.3f'\n"
     << "set size 0.5, 0.82\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Fig3Panel& f = panels[k];
    const std::string p = names[k];
    // The loss label sits right of c^r and points into the shaded area at its middle.
    double q_mid = 0, c_mid = 0.5 * (f.c_l + f.c_r);
    for (std::size_t i = 0; i < f.c.size(); ++i)
      if (f.c[i] <= c_mid) q_mid = f.q_l[i];
    const double lx = f.c_r + 0.08 * (f.c_max - f.c_min), ly = 0.75 * f.landing.q_over_Estar_rho2;
    gp << "set origin " << (k == 0 ? "0" : "0.5") << ", 0.11\n"
       << "unset arrow; unset label\n"
       << "set title sprintf('(" << p << ") {/Symbol g}/(p_0{/Symbol r}) = %g, p_0/E^* = %g, {/Symbol l} = %.3f', "
       << num(f.gamma_bar) << ", " << num(f.p0_bar) << ", " << num(f.lambda) << ")\n"
       << "set xrange [" << num(f.c_min) << ":" << num(f.c_max) << "]\n"
       << "set arrow from " << num(f.c_r) << ", graph 0 to " << num(f.c_r)
       << ", graph 1 nohead dt 3 lc rgb '#1f4e9c'\n"
       << "set arrow from " << num(f.c_l) << ", graph 0 to " << num(f.c_l)
       << ", graph 1 nohead dt 3 lc rgb '#b22222'\n"
       << "set label 'c^r' at " << num(f.c_r) << ", graph 0.96 offset 0.4,0 tc rgb '#1f4e9c'\n"
       << "set label 'c^l' at " << num(f.c_l) << ", graph 0.96 offset -2.0,0 tc rgb '#b22222'\n"
       << "set label sprintf('{/Symbol D}w = %.3g E^*{/Symbol r}^3', " << num(f.dw) << ") at " << num(lx) << ", "
       << num(ly) << " left front font ',11'\n"
       << "set arrow from " << num(lx) << ", " << num(ly) << " to " << num(c_mid) << ", " << num(0.7 * q_mid)
       << " head size screen 0.01,20 lw 1.5 front\n"
       << "set label 'onset of contact' at " << num(f.onset.c_over_rho) << ", " << num(f.onset.q_over_Estar_rho2)
       << " point pt 7 ps 1.3 lc rgb '#2a9d8f' offset 1,-0.8 front font ',10'\n"
       << "plot csv skip 1 using 3:(sel('" << p << "','loss') ? $4 : NaN) with filledcurves y1=0 "
       << "fs transparent solid 0.35 noborder lc rgb '#f4a261', \\\n"
       << "  '' skip 1 using 3:(sel('" << p << "','curve') ? $4 : NaN) with lines lw 1.2 lc rgb '#000000', \\\n"
       << "  '' skip 1 using 3:(sel('" << p << "','withdrawal') ? $4 : NaN) with lines lw 5 lc rgb '#b22222', \\\n"
       << "  '' skip 1 using 3:(sel('" << p << "','approach') ? $4 : NaN) with lines lw 2.5 dt (8,4) "
       << "lc rgb '#1f4e9c', \\\n"
       << "  '' skip 1 using 3:(sel('" << p << "','curve') && strcol(6) eq 'no_contact' ? $4 : NaN) with lines "
       << "lw 2 lc rgb '#2a9d8f'\n";
  }
  // The legend: a full-width strip below both panels (its curves lie outside its empty range).
  gp << "set origin 0, 0\nset size 1, 0.12\nunset title; unset xlabel; unset ylabel; unset tics; unset border\n"
     << "unset arrow; unset label; set offsets 0, 0, 0, 0\nset xrange [0:1]; set yrange [0:1]\n"
     << "set key center center horizontal maxrows 2 font ',11' spacing 1.2 width 2 box opaque\n"
     << "plot '+' using 1:(2):(3) with filledcurves fs solid 0.5 noborder lc rgb '#f4a261' "
        "title '{/Symbol D}w: loss per approach-withdrawal cycle', \\\n"
     << "  2 with lines lw 1.2 lc rgb '#000000' title 'equilibrium curve (thin black alone: unstable)', \\\n"
     << "  2 with lines lw 2 lc rgb '#2a9d8f' title 'no-contact part of the curve (a = 0)', \\\n"
     << "  2 with lines lw 5 lc rgb '#b22222' title 'withdrawal q^l (jump-out at c^l)', \\\n"
     << "  2 with lines lw 2.5 dt (8,4) lc rgb '#1f4e9c' title 'approach q^r (jump-in at c^r)'\n"
     << "unset multiplot\n";
  run_gnuplot(g, dir, "fig3", 1400, 720, gp.str());

  j.key("fig3").open('[');
  for (const Fig3Panel& f : panels) {
    j.open('{').field("gamma_over_p0rho", f.gamma_bar).field("p0_over_Estar", f.p0_bar).field("lambda", f.lambda);
    j.field("c_r_over_rho", f.c_r).field("c_l_over_rho", f.c_l).field("c_contact_over_rho", f.c_contact);
    j.field("dw_over_Estar_rho3", f.dw).field("dw_quadrature", f.dw_quadrature).field("pull_off", f.pull_off);
    j.field("landing_q", f.landing.q_over_Estar_rho2).field("landing_a", f.landing.a_over_rho);
    j.key("landing_branch").string(to_string(f.landing.branch));
    j.field("fold_q", f.fold.q_over_Estar_rho2).key("fold_branch").string(to_string(f.fold.branch)).close('}');
  }
  j.close(']');
}

// ---- Fig. 4 ----
void fig4(Gnuplot& g, const fs::path& dir, const Fig4Data& d, Json& j) {
  std::ostringstream csv;
  csv << "case,gamma_over_p0rho,index,side,x_over_R,c_over_R,q_over_EstarR2,q_over_l2Estar,a_over_R\n";
  const double l2 = d.pitch * d.pitch;
  for (const Fig4Case* k : {&d.adhesion, &d.no_adhesion})
    for (const ProfilePoint& p : k->profile)
      csv << (k == &d.adhesion ? "adhesion" : "no_adhesion") << "," << num(k->gamma_bar) << "," << p.index << ","
          << to_string(p.side) << "," << num(p.x_over_R) << "," << num(p.c_over_R) << "," << num(p.q_over_EstarR2)
          << "," << num(p.q_over_EstarR2 / l2) << "," << num(p.a_over_R) << "\n";
  write_text(dir / "fig4.csv", csv.str());

  const auto& A = d.adhesion.state;
  const auto& B = d.no_adhesion.state;
  std::ostringstream gp;
  gp << "set title sprintf(\"Fig. 4: mean pressure per asperity at P/(E^*R^2) = " << sci(d.load) << "\\n"
        "{/*0.9 {/Symbol r}/R = %g, N = %d, p_0/E^* = 0.1, l/R = 2{/Symbol p}/N; first root of P(c) = P}\", "
     << num(d.rho_over_R) << ", " << d.N << ")\n"
     << "set xlabel 'x_i/R  (rolling direction  {/Symbol \\256};  x > 0 approaching, x < 0 leaving)'\n"
     << "set ylabel 'q_i/(l^2 E^*)'\n"
     << "set key top left font ',11'\n"
     << "set xzeroaxis lt -1 lw 1\n"
     << "set offsets graph 0.03, graph 0.03, graph 0.2, graph 0.05\n"
     << "plot csv skip 1 using 5:(strcol(1) eq 'adhesion' ? $8 : NaN) with linespoints pt 7 ps 0.6 lw 2 "
        "lc rgb '#b22222' title sprintf('1: adhesion, {/Symbol g}/(p_0{/Symbol r}) = 0.01  (c/R = %.4g, N^r = %d, "
        "N^l = %d)', "
     << num(A.c_over_R) << ", " << A.N_r << ", " << A.N_l << "), \\\n"
     << "  '' skip 1 using 5:(strcol(1) eq 'no_adhesion' ? $8 : NaN) with linespoints pt 6 ps 0.6 lw 2 "
        "lc rgb '#1f4e9c' title sprintf('2: no adhesion, {/Symbol g}/(p_0{/Symbol r}) = 10^{-9}  (c/R = %.4g, "
        "N^r = %d, N^l = %d)', "
     << num(B.c_over_R) << ", " << B.N_r << ", " << B.N_l << ")\n";
  run_gnuplot(g, dir, "fig4", 1000, 620, gp.str());

  const auto write_case = [&](const Fig4Case& k) {
    j.open('{').field("gamma_over_p0rho", k.gamma_bar).key("exact_model").boolean(k.exact_model);
    j.key("roots").open('[');
    for (double c : k.roots) j.num(c);
    j.close(']').key("n_roots").integer(static_cast<long long>(k.roots.size()));
    j.field("c_over_R", k.state.c_over_R).field("P", k.state.load_over_EstarR2).key("N_r").integer(k.state.N_r);
    j.key("N_l").integer(k.state.N_l).field("S_n", k.state.nominal_area_over_R2).field("S_r", k.state.real_area_over_R2);
    j.field("M", k.moment).close('}');
  };
  j.key("fig4").open('{').field("load", d.load).field("rho_over_R", d.rho_over_R).key("N").integer(d.N);
  j.key("paper_N_r").integer(46).key("paper_N_l").integer(53);
  j.key("adhesion");
  write_case(d.adhesion);
  j.key("no_adhesion");
  write_case(d.no_adhesion);
  j.close('}');
}

// ---- Fig. 5 ----
void fig5(Gnuplot& g, const fs::path& dir, const Fig5Data& d, Json& j) {
  std::ostringstream csv;
  csv << "case,piece,c_over_R,P_over_EstarR2,S_n_over_R2,S_r_over_R2,N_r,N_l\n";
  for (const Fig5Curve* k : {&d.adhesion, &d.no_adhesion}) {
    for (const Fig5Point& p : k->points)
      csv << (k == &d.adhesion ? "adhesion" : "no_adhesion") << "," << p.piece << "," << num(p.c) << "," << num(p.P)
          << "," << num(p.S_n) << "," << num(p.S_r) << "," << p.N_r << "," << p.N_l << "\n";
  }
  write_text(dir / "fig5.csv", csv.str());

  // Axes in round powers of ten (gnuplot's own exponent formats read badly at these magnitudes).
  double sn_max = 0, sr_max = 0, zoom_s = 0;
  const double zoom_lo = 1.1 * d.adhesion.P_min, zoom_hi = -0.25 * d.adhesion.P_min;
  for (const Fig5Curve* k : {&d.adhesion, &d.no_adhesion})
    for (const Fig5Point& p : k->points) {
      sn_max = std::max(sn_max, p.S_n);
      sr_max = std::max(sr_max, p.S_r);
      if (k == &d.adhesion && p.P <= zoom_hi) zoom_s = std::max(zoom_s, p.S_n);
    }
  const int eP = decade(d.P_max), eN = decade(sn_max), eR = decade(sr_max);
  std::ostringstream gp;
  gp << "set multiplot title sprintf('Fig. 5: contact areas per row against the load  ({/Symbol r}/R = %g, N = %d, "
        "p_0/E^* = 0.1); every branch of P(c), c ascending', "
     << num(d.rho_over_R) << ", " << d.N << ") font ',14'\n"
     << "set xzeroaxis lt -1\n"
     << "set arrow 1 from 0, graph 0 to 0, graph 1 nohead lc rgb '#888888'\n"
     << "fP = 1e" << -eP << "\n"
     << "# piece(col, case): true on the rows of `case` with contact, false on the first row of each piece, so that\n"
     << "# `with lines` breaks between pieces (the thick lines); the thin lines join every row, jumps included.\n"
     << "last = -1\n"
     << "piece(col, case) = (new = column(col) != last, last = column(col), strcol(1) eq case && column(col) > 0 && !new)\n";
  for (int panel = 0; panel < 2; ++panel) {
    const int col = panel == 0 ? 5 : 6, e = panel == 0 ? eN : eR;
    const double x0 = panel == 0 ? 0.0 : 0.5;
    const std::string name = panel == 0 ? "S_n" : "S_r";
    gp << "fS = 1e" << -e << "\n"
       << "set lmargin at screen " << x0 + 0.065 << "; set rmargin at screen " << x0 + 0.48 << "\n"
       << "set bmargin at screen 0.1; set tmargin at screen 0.86\n"
       << "set title '" << (panel == 0 ? "nominal area S_n = l^2 (1 + N^r + N^l)" : "real area S_r = {/Symbol p} "
                                                                                     "{/Symbol S} a_i^2  (legend: left)") << "'\n"
       << "set xlabel '10^{" << -eP << "} × P/(E^* R^2)'\n"
       << "set ylabel '10^{" << -e << "} × " << name << "/R^2'\n"
       << "set xrange [" << num(1.15 * std::min(d.adhesion.P_min, -0.05 * d.P_max) * std::pow(10.0, -eP)) << ":"
       << num(d.P_max * std::pow(10.0, -eP)) << "]\n"
       << "set yrange [0:" << num((panel == 0 ? 1.2 : 1.45) * (panel == 0 ? sn_max : sr_max) * std::pow(10.0, -e)) << "]\n"
       << (panel == 0 ? "set key top left font ',11'\n" : "unset key\n")  // one legend serves both panels
       << "plot csv skip 1 using ($4*fP):(piece(2, 'adhesion') ? $" << col << "*fS : NaN) with lines lw 3 "
       << "lc rgb '#b22222' title '1: adhesion, {/Symbol g}/(p_0{/Symbol r}) = 0.01', \\\n"
       << "  '' skip 1 using ($4*fP):(strcol(1) eq 'adhesion' && $2 > 0 ? $" << col << "*fS : NaN) with lines lw 0.7 "
       << "lc rgb '#b22222' title 'thin: jumps of P(c) (an asperity enters)', \\\n"
       << "  '' skip 1 using ($4*fP):(piece(2, 'no_adhesion') ? $" << col << "*fS : NaN) with lines lw 3 "
       << "lc rgb '#1f4e9c' title '2: no adhesion, {/Symbol g}/(p_0{/Symbol r}) = 10^{-9}', \\\n"
       << "  '' skip 1 using ($4*fP):(strcol(1) eq 'no_adhesion' && $2 > 0 ? $" << col << "*fS : NaN) with lines lw 0.7 "
       << "lc rgb '#1f4e9c' notitle\n";
    // Inset: the negative loads, where the curve turns back (two states at one P) and jumps at each entry.
    const double ix0 = panel == 0 ? x0 + 0.29 : x0 + 0.11, iy0 = panel == 0 ? 0.18 : 0.5;
    double zs = 0;
    for (const Fig5Point& p : d.adhesion.points)
      if (p.P <= zoom_hi) zs = std::max(zs, panel == 0 ? p.S_n : p.S_r);
    gp << "set lmargin at screen " << ix0 << "; set rmargin at screen " << ix0 + 0.17 << "\n"
       << "set bmargin at screen " << iy0 << "; set tmargin at screen " << iy0 + 0.29 << "\n"
       << "set title 'zoom: contact at P < 0' font ',10' offset 0,-0.5\nunset xlabel; unset ylabel\n"
       << "set tics font ',9'\nset object 1 rectangle from graph 0, graph 0 to graph 1, graph 1 behind "
          "fc rgb 'white' fs solid 1.0\n"
       << "set xrange [" << num(zoom_lo * std::pow(10.0, -eP)) << ":" << num(zoom_hi * std::pow(10.0, -eP)) << "]\n"
       << "set yrange [0:" << num(1.1 * zs * std::pow(10.0, -e)) << "]\nunset key\n"
       << "plot csv skip 1 using ($4*fP):(piece(2, 'adhesion') ? $" << col << "*fS : NaN) with lines lw 3 "
       << "lc rgb '#b22222', \\\n"
       << "  '' skip 1 using ($4*fP):(strcol(1) eq 'adhesion' && $2 > 0 ? $" << col << "*fS : NaN) with lines lw 0.7 "
       << "lc rgb '#b22222'\n"
       << "unset object 1; set tics font ',12'; set title font ',12' offset 0,0\n";
  }
  gp << "unset multiplot\n";
  run_gnuplot(g, dir, "fig5", 1400, 620, gp.str());

  const auto write_curve = [&](const Fig5Curve& k) {
    double c_top = k.points.back().c;
    long long pieces = 0;
    for (const Fig5Point& p : k.points) pieces = std::max(pieces, p.piece);
    j.open('{').field("gamma_over_p0rho", k.gamma_bar).key("exact_model").boolean(k.exact_model);
    j.field("c_r_over_R", k.c_r).field("c_l_over_R", k.c_l).field("c_max_over_R", c_top);
    j.key("pieces").integer(pieces).key("samples").integer(static_cast<long long>(k.points.size()));
    j.field("P_min_with_contact", k.P_min).close('}');
  };
  j.key("fig5").open('{').field("rho_over_R", d.rho_over_R).key("N").integer(d.N).field("P_max", d.P_max);
  j.key("adhesion");
  write_curve(d.adhesion);
  j.key("no_adhesion");
  write_curve(d.no_adhesion);
  j.close('}');
}

// ---- Fig. 6 ----
void fig6(Gnuplot& g, const fs::path& dir, const Fig6Data& d, Json& j) {
  std::ostringstream csv;
  csv << "d_over_R,c_over_R,M_single_over_EstarR3,M_gauss_over_EstarR3\n";
  for (const Fig6Point& p : d.points)
    csv << num(p.d) << "," << num(-p.d) << "," << num(p.M_single) << "," << num(p.M_gauss) << "\n";
  write_text(dir / "fig6.csv", csv.str());

  std::ostringstream gp;
  const int e = decade(d.M_saturation);
  gp << "set title sprintf(\"Fig. 6: rolling-resistance moment per row against the gap d = -c\\n"
        "{/*0.9 {/Symbol g}/(p_0{/Symbol r}) = %g, p_0/E^* = %g, {/Symbol r}/R = %g, N = %d}\", "
     << num(d.gamma_bar) << ", " << num(d.p0_bar) << ", " << num(d.rho_over_R) << ", " << d.N << ")\n"
     << "set xlabel 'd/R = -c/R   (gap between the cylinder and the half-space)'\n"
     << "set ylabel '10^{" << -e << "} × M/(E^* R^3)'\n"
     << "fM = 1e" << -e << "\n"
     << "set xrange [" << num(d.points.front().d) << ":" << num(d.points.back().d) << "]\n"
     << "set yrange [" << num(-0.04 * d.M_saturation * std::pow(10.0, -e)) << ":"
     << num(1.22 * d.M_saturation * std::pow(10.0, -e)) << "]\n"
     << "set key top right font ',11'\n"
     << "set arrow from " << num(-d.c_r) << ", graph 0 to " << num(-d.c_r) << ", graph 1 nohead dt 3 lc rgb '#555555'\n"
     << "set label 'd = -c^r' at " << num(-d.c_r) << ", graph 0.25 offset 0.5,0 font ',10'\n"
     << "set label sprintf('saturation N{/Symbol D}w/(2{/Symbol p}) = %.4g E^*R^3', " << num(d.M_saturation) << ") at graph 0.03, first "
     << num(d.M_saturation * std::pow(10.0, -e)) << " offset 0,0.8 font ',10'\n"
     << "plot csv skip 1 using 1:($3*fM) with lines lw 3 lc rgb '#b22222' title '1: single-level heights, N_1 = N "
        "for c ≥ c^r', \\\n"
     << "  '' skip 1 using 1:($4*fM) with lines lw 3 dt (8,4) lc rgb '#1f4e9c' title sprintf('2: Gaussian heights, "
        "{/Symbol s}/R = %g, N_1 = N {/Symbol F}((c - c^r)/{/Symbol s})', "
     << num(d.sigma_over_R) << ")\n";
  run_gnuplot(g, dir, "fig6", 1000, 620, gp.str());

  j.key("fig6").open('{').field("gamma_over_p0rho", d.gamma_bar).field("p0_over_Estar", d.p0_bar);
  j.field("rho_over_R", d.rho_over_R).field("sigma_over_R", d.sigma_over_R).key("N").integer(d.N);
  j.field("c_r_over_R", d.c_r).field("M_saturation", d.M_saturation);
  j.field("d_min_over_R", d.points.front().d).field("M_gauss_at_d_min", d.points.front().M_gauss);
  j.field("d_max_over_R", d.points.back().d).field("M_gauss_at_d_max", d.points.back().M_gauss).close('}');
}

// ---- Fig. 7 ----
void fig7(Gnuplot& g, const fs::path& dir, const Fig7Data& d, Json& j) {
  std::ostringstream csv;
  csv << "rho_over_R,gamma_over_p0R,gamma_over_p0rho,lambda,dw_over_Estar_rho3,M_over_EstarR3\n";
  for (const Fig7Curve& k : d.curves)
    for (const Fig7Point& p : k.points)
      csv << num(k.rho_over_R) << "," << num(p.x) << "," << num(p.gamma_bar) << "," << num(p.lambda) << ","
          << num(p.dw) << "," << num(p.M) << "\n";
  write_text(dir / "fig7.csv", csv.str());

  std::ostringstream gp;
  double M_max = 0;
  for (const Fig7Curve& k : d.curves) M_max = std::max(M_max, k.M_saturation);
  const int e = decade(M_max);
  gp << "set title sprintf(\"Fig. 7: rolling-resistance moment per row against the work of adhesion {/Symbol g}\\n"
        "{/*0.9 p_0/E^* = %g, N = %d, single-level heights at c/R = %g (above c^r)}\", "
     << num(d.p0_bar) << ", " << d.N << ", " << num(d.c_over_R) << ")\n"
     << "set xlabel '{/Symbol g}/(p_0 R)   ( = {/Symbol g}/(p_0{/Symbol r}) × {/Symbol r}/R )'\n"
     << "set ylabel '10^{" << -e << "} × M/(E^* R^3)'\n"
     << "fM = 1e" << -e << "\n"
     << "set logscale x\n"
     << "set format x '10^{%T}'\n"
     << "set xrange [" << num(d.curves[0].points.front().x) << ":" << num(d.curves[0].points.back().x) << "]\n"
     << "set yrange [0:" << num(1.15 * M_max * std::pow(10.0, -e)) << "]\n"
     << "set key top left font ',11'\n";
  const char* colours[] = {"#b22222", "#1f4e9c"};
  for (std::size_t k = 0; k < d.curves.size(); ++k)
    gp << "set arrow from " << num(d.curves[k].x_saturation) << ", graph 0 to " << num(d.curves[k].x_saturation)
       << ", graph 1 nohead dt 3 lc rgb '" << colours[k] << "'\n";
  gp << "set label \"right of the dotted lines {/Symbol l} ≤ 0.655:\\nthe whole loop lies on the no-contact branch,\\n"
        "so {/Symbol D}w/(E^*{/Symbol r}^3) no longer depends on {/Symbol g}\" at "
     << num(d.curves[1].x_saturation) << ", graph 0.3 left offset 1,0 font ',10'\n";
  gp << "plot ";
  for (std::size_t k = 0; k < d.curves.size(); ++k) {
    const double rho = d.curves[k].rho_over_R;
    gp << (k ? ", \\\n  '' " : "csv ") << "skip 1 using 2:(abs($1 - " << num(rho) << ") < 1e-9 ? $6*fM : NaN) with lines lw 3 "
       << (k ? "dt (8,4) " : "") << "lc rgb '" << colours[k] << "' title '" << k + 1 << ": {/Symbol r}/R = " << num(rho)
       << "'";
  }
  gp << "\n";
  run_gnuplot(g, dir, "fig7", 1000, 620, gp.str());

  j.key("fig7").open('{').field("p0_over_Estar", d.p0_bar).key("N").integer(d.N).field("c_over_R", d.c_over_R);
  j.key("curves").open('[');
  for (const Fig7Curve& k : d.curves) {
    j.open('{').field("rho_over_R", k.rho_over_R).field("x_saturation", k.x_saturation);
    j.field("M_saturation_closed_form", k.M_saturation).field("M_at_x_max", k.points.back().M);
    j.field("M_at_x_min", k.points.front().M).close('}');
  }
  j.close(']').close('}');
}

}  // namespace

std::string write_figures(const std::string& out_dir) {
  if (out_dir.empty()) throw Error(ErrorKind::bad_argument, "adhroll figures: --out DIR is empty");
  const fs::path dir = fs::absolute(fs::path(out_dir));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw Error(ErrorKind::bad_argument, "adhroll figures: cannot create the directory " + dir.string() +
                                             (ec ? ": " + ec.message() : ""));
  Gnuplot g = find_gnuplot(dir);
  Json j;
  j.open('{').key("out").string(dir.string()).key("terminal").string(g.terminal);
  fig3(g, dir, fig3_data(), j);
  fig4(g, dir, fig4_data(), j);
  fig5(g, dir, fig5_data(), j);
  fig6(g, dir, fig6_data(), j);
  fig7(g, dir, fig7_data(), j);
  run_all(g, dir);
  j.key("files").open('[');
  for (int k = 3; k <= 7; ++k) j.string("fig" + std::to_string(k) + ".png").string("fig" + std::to_string(k) + ".csv");
  j.close(']').close('}');
  return j.text();
}

}  // namespace adhroll::cli
