// `adhroll-figures`: CSV files, the gnuplot runs and the JSON summary. See output.hpp.
//
// Each figure's plot is a checked-in script, paper/figN.gp, compiled into the program (scripts.S); it reads
// DIR/figN.csv and the few numbers it draws besides the data (ranges, labels), which are passed to it as
// gnuplot variables: gnuplot -e "csv='DIR/figN.csv'; png='DIR/figN.png'; terminal='pngcairo'; ..." figN.gp.
#include "output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "adhroll/error.hpp"
#include "adhroll_tools/files.hpp"
#include "adhroll_tools/gnuplot.hpp"
#include "adhroll_tools/io_error.hpp"
#include "adhroll_tools/process.hpp"
#include "figures.hpp"

extern "C" {  // paper/fig3.gp .. fig9.gp, NUL-terminated (scripts.S, assembled by the build)
extern const char adhroll_paper_fig3_gp[], adhroll_paper_fig4_gp[], adhroll_paper_fig5_gp[], adhroll_paper_fig6_gp[],
    adhroll_paper_fig7_gp[], adhroll_paper_fig8_gp[], adhroll_paper_fig9_gp[];
}

namespace adhroll::paper {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

/// A CSV cell: 12 significant digits (the plots need no more; the JSON summary carries full precision).
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  return b;
}

/// One gnuplot run: a figure's script (the text of paper/<name>.gp) and the numbers it draws.
struct Plot {
  std::string name;  ///< fig3 .. fig7
  const char* script;
  tools::GnuplotVars vars;
};

// ---- Fig. 3 ----
Plot fig3(const fs::path& dir, const std::vector<Fig3Panel>& panels, Json& j) {
  std::ostringstream csv;
  csv << "panel,series,c_over_rho,q_over_Estar_rho2,a_over_rho,branch,stable\n";
  const char* names[] = {"a", "b"};
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Fig3Panel& f = panels[k];
    for (const CurvePoint& p : f.curve)
      csv << names[k] << ",curve," << num(p.state.c_over_rho) << "," << num(p.state.q_over_Estar_rho2) << ","
          << num(p.state.a_over_rho) << "," << to_string(p.state.kind) << "," << (p.stable ? 1 : 0) << "\n";
    const TableAsperity a = bind(f.gamma_bar, f.p0_bar);
    for (const char* series : {"approach", "withdrawal", "loss"}) {
      for (std::size_t i = 0; i < f.c.size(); ++i) {
        const double c = f.c[i];
        const bool r = series[0] == 'a';
        if (series[0] == 'l' && (c < f.c_l || c > f.c_r)) continue;
        const AsperityState st = r ? a.approach(c) : a.withdrawal(c);
        csv << names[k] << "," << series << "," << num(c) << "," << num(r ? f.q_r[i] : f.q_l[i]) << ","
            << num(st.a_over_rho) << "," << to_string(st.kind) << ",1\n";
      }
    }
  }
  tools::write_text((dir / "fig3.csv").string(), csv.str());

  // Per panel: the numbers its title, arrows and labels show. q_mid: q^l at the middle of [c^l, c^r], where
  // the loss label points.
  Plot plot{"fig3", adhroll_paper_fig3_gp, {}};
  std::vector<double> gamma, p0, lambda, c_min, c_max, c_r, c_l, dw, q_mid, landing_q, onset_c, onset_q;
  for (const Fig3Panel& f : panels) {
    double q = 0;
    for (std::size_t i = 0; i < f.c.size(); ++i)
      if (f.c[i] <= 0.5 * (f.c_l + f.c_r)) q = f.q_l[i];
    gamma.push_back(f.gamma_bar), p0.push_back(f.p0_bar), lambda.push_back(f.lambda);
    c_min.push_back(f.c_min), c_max.push_back(f.c_max), c_r.push_back(f.c_r), c_l.push_back(f.c_l);
    dw.push_back(f.dw), q_mid.push_back(q), landing_q.push_back(f.landing.q_over_Estar_rho2);
    onset_c.push_back(f.onset.c_over_rho), onset_q.push_back(f.onset.q_over_Estar_rho2);
  }
  plot.vars.set_array("gamma", gamma).set_array("p0", p0).set_array("lambda", lambda).set_array("c_min", c_min);
  plot.vars.set_array("c_max", c_max).set_array("c_r", c_r).set_array("c_l", c_l).set_array("dw", dw);
  plot.vars.set_array("q_mid", q_mid).set_array("landing_q", landing_q).set_array("onset_c", onset_c);
  plot.vars.set_array("onset_q", onset_q);

  Json& out = j["fig3"] = Json::array();
  for (const Fig3Panel& f : panels)
    out.push_back(Json{{"gamma_over_p0rho", f.gamma_bar},
                       {"p0_over_Estar", f.p0_bar},
                       {"lambda", f.lambda},
                       {"c_r_over_rho", f.c_r},
                       {"c_l_over_rho", f.c_l},
                       {"c_contact_over_rho", f.c_contact},
                       {"dw_over_Estar_rho3", f.dw},
                       {"dw_quadrature", f.dw_quadrature},
                       {"pull_off", f.pull_off},
                       {"landing_q", f.landing.q_over_Estar_rho2},
                       {"landing_a", f.landing.a_over_rho},
                       {"landing_branch", to_string(f.landing.kind)},
                       {"fold_q", f.fold.q_over_Estar_rho2},
                       {"fold_branch", to_string(f.fold.kind)}});
  return plot;
}

// ---- Fig. 4 ----
Json fig4_case(const Fig4Case& k) {
  return Json{{"gamma_over_p0rho", k.gamma_bar},
              {"exact_model", k.exact_model},
              {"roots", k.roots},
              {"n_roots", static_cast<long long>(k.roots.size())},
              {"c_over_R", k.state.c_over_R},
              {"P", k.state.load_over_EstarR2},
              {"N_r", k.state.N_r},
              {"N_l", k.state.N_l},
              {"S_n", k.state.nominal_area_over_R2},
              {"S_r", k.state.real_area_over_R2},
              {"M", k.moment}};
}

Plot fig4(const fs::path& dir, const Fig4Data& d, Json& j) {
  std::ostringstream csv;
  csv << "case,gamma_over_p0rho,index,side,x_over_R,c_over_R,q_over_EstarR2,q_over_l2Estar,a_over_R\n";
  const double l2 = d.pitch * d.pitch;
  for (const Fig4Case* k : {&d.adhesion, &d.no_adhesion})
    for (const ProfilePoint& p : k->profile)
      csv << (k == &d.adhesion ? "adhesion" : "no_adhesion") << "," << num(k->gamma_bar) << "," << p.index << ","
          << to_string(p.side) << "," << num(p.x_over_R) << "," << num(p.c_over_R) << "," << num(p.q_over_EstarR2)
          << "," << num(p.q_over_EstarR2 / l2) << "," << num(p.a_over_R) << "\n";
  tools::write_text((dir / "fig4.csv").string(), csv.str());

  Plot plot{"fig4", adhroll_paper_fig4_gp, {}};
  plot.vars.set("load", d.load).set("rho", d.rho_over_R).set("N", static_cast<double>(d.N));
  plot.vars.set("A_c", d.adhesion.state.c_over_R).set("A_Nr", static_cast<double>(d.adhesion.state.N_r));
  plot.vars.set("A_Nl", static_cast<double>(d.adhesion.state.N_l)).set("B_c", d.no_adhesion.state.c_over_R);
  plot.vars.set("B_Nr", static_cast<double>(d.no_adhesion.state.N_r))
      .set("B_Nl", static_cast<double>(d.no_adhesion.state.N_l));

  j["fig4"] = Json{{"load", d.load},
                   {"rho_over_R", d.rho_over_R},
                   {"N", d.N},
                   {"paper_N_r", 46},
                   {"paper_N_l", 53},
                   {"adhesion", fig4_case(d.adhesion)},
                   {"no_adhesion", fig4_case(d.no_adhesion)}};
  return plot;
}

// ---- Fig. 5 ----
Json fig5_curve(const Fig5Curve& k) {
  long long pieces = 0;
  for (const Fig5Point& p : k.points) pieces = std::max(pieces, p.piece);
  return Json{{"gamma_over_p0rho", k.gamma_bar},
              {"exact_model", k.exact_model},
              {"c_r_over_R", k.c_r},
              {"c_l_over_R", k.c_l},
              {"c_max_over_R", k.points.back().c},
              {"pieces", pieces},
              {"samples", static_cast<long long>(k.points.size())},
              {"P_min_with_contact", k.P_min}};
}

Plot fig5(const fs::path& dir, const Fig5Data& d, const Fig5Gaussian& g, Json& j) {
  std::ostringstream csv;
  csv << "case,piece,c_over_R,P_over_EstarR2,S_n_over_R2,S_r_over_R2,N_r,N_l\n";
  for (const Fig5Curve* k : {&d.adhesion, &d.no_adhesion}) {
    for (const Fig5Point& p : k->points)
      csv << (k == &d.adhesion ? "adhesion" : "no_adhesion") << "," << p.piece << "," << num(p.c) << "," << num(p.P)
          << "," << num(p.S_n) << "," << num(p.S_r) << "," << p.N_r << "," << p.N_l << "\n";
  }
  tools::write_text((dir / "fig5.csv").string(), csv.str());
  // Gaussian heights beside them, in a file of their own (the expectations: real counts).
  std::ostringstream gcsv;
  gcsv << "c_over_R,P_over_EstarR2,S_n_over_R2,S_r_over_R2,N_r,N_l\n";
  for (const Fig5GaussPoint& p : g.points)
    gcsv << num(p.c) << "," << num(p.P) << "," << num(p.S_n) << "," << num(p.S_r) << "," << num(p.N_r) << ","
         << num(p.N_l) << "\n";
  const fs::path gauss_csv = dir / "fig5_gaussian.csv";
  tools::write_text(gauss_csv.string(), gcsv.str());

  // The axes' extents: the largest areas overall, and in the inset (adhesion, P up to -P_min/4).
  double sn_max = 0, sr_max = 0, zoom_sn = 0, zoom_sr = 0;
  const double zoom_hi = -0.25 * d.adhesion.P_min;
  for (const Fig5Curve* k : {&d.adhesion, &d.no_adhesion})
    for (const Fig5Point& p : k->points) {
      sn_max = std::max(sn_max, p.S_n);
      sr_max = std::max(sr_max, p.S_r);
      if (k == &d.adhesion && p.P <= zoom_hi) zoom_sn = std::max(zoom_sn, p.S_n), zoom_sr = std::max(zoom_sr, p.S_r);
    }
  for (const Fig5GaussPoint& p : g.points)
    if (p.P <= d.P_max) sn_max = std::max(sn_max, p.S_n), sr_max = std::max(sr_max, p.S_r);
  Plot plot{"fig5", adhroll_paper_fig5_gp, {}};
  plot.vars.set("rho", d.rho_over_R)
      .set("N", static_cast<double>(d.N))
      .set("P_max", d.P_max)
      .set("P_min", d.adhesion.P_min);
  plot.vars.set_array("S_max", {sn_max, sr_max}).set_array("S_zoom", {zoom_sn, zoom_sr});
  plot.vars.set("csv_gauss", gauss_csv.string()).set("sigma", g.sigma_over_R);

  j["fig5"] = Json{{"rho_over_R", d.rho_over_R},
                   {"N", d.N},
                   {"P_max", d.P_max},
                   {"adhesion", fig5_curve(d.adhesion)},
                   {"no_adhesion", fig5_curve(d.no_adhesion)}};
  j["fig5_gaussian"] = Json{{"gamma_over_p0rho", g.gamma_bar},
                            {"sigma_over_R", g.sigma_over_R},
                            {"samples", static_cast<long long>(g.points.size())},
                            {"P_min_with_contact", g.P_min},
                            {"max_load_error", g.max_load_error}};
  return plot;
}

// ---- Fig. 8 ----
Plot fig8(const fs::path& dir, const Fig8Data& d, Json& j) {
  std::ostringstream csv;
  csv << "set,c_over_R,P_average,P_low,P_high,P_phase0,P_sampled_mean\n";
  double band = 0;
  for (const auto* set : {&d.points, &d.zoom})
    for (const Fig8Point& p : *set) {
      csv << (set == &d.points ? "sweep," : "zoom,") << num(p.c) << "," << num(p.P_average) << "," << num(p.P_low)
          << "," << num(p.P_high) << "," << num(p.P_phase0) << "," << num(p.P_sampled_mean) << "\n";
      band = std::max(band, p.P_high - p.P_low);
    }
  tools::write_text((dir / "fig8.csv").string(), csv.str());
  Plot plot{"fig8", adhroll_paper_fig8_gp, {}};
  plot.vars.set("rho", d.rho_over_R).set("N", static_cast<double>(d.N)).set("phases", static_cast<double>(d.phases));
  plot.vars.set("c_r", d.c_r).set("c_top", d.points.back().c).set("P_top", d.points.back().P_high).set("band", band);
  plot.vars.set("load", d.load).set("c_bob_lo", d.bobbing.c_min_over_R).set("c_bob_hi", d.bobbing.c_max_over_R);
  plot.vars.set("c_avg_root", d.average_root).set("zoom_lo", d.zoom.front().c).set("zoom_hi", d.zoom.back().c);
  j["fig8"] = Json{{"gamma_over_p0rho", d.gamma_bar},
                   {"rho_over_R", d.rho_over_R},
                   {"N", d.N},
                   {"phases", d.phases},
                   {"largest_band", band},
                   {"load", d.load},
                   {"root_of_average", d.average_root},
                   {"bobbing", Json{{"c_min_over_R", d.bobbing.c_min_over_R},
                                    {"c_max_over_R", d.bobbing.c_max_over_R},
                                    {"phase_at_min", d.bobbing.phase_at_min},
                                    {"phase_at_max", d.bobbing.phase_at_max}}}};
  return plot;
}

// ---- Fig. 9 ----
Plot fig9(const fs::path& dir, const Fig9Data& d, Json& j) {
  std::ostringstream csv;
  csv << "case,gamma_over_p0rho,sigma_over_R,c_over_R,P_over_EstarR2,M_over_EstarR3,mu_r\n";
  for (const Fig9Curve& k : d.curves)
    for (const Fig9Point& p : k.points)
      csv << k.name << "," << num(k.gamma_bar) << "," << num(k.sigma_over_R) << "," << num(p.c) << "," << num(p.P)
          << "," << num(p.M) << "," << (std::isnan(p.mu_r) ? std::string("nan") : num(p.mu_r)) << "\n";
  tools::write_text((dir / "fig9.csv").string(), csv.str());
  Plot plot{"fig9", adhroll_paper_fig9_gp, {}};
  plot.vars.set("rho", d.rho_over_R).set("N", static_cast<double>(d.N)).set("p0", d.p0_bar).set("P_max", d.P_max);
  plot.vars.set("load", d.load).set("mu_at_load", d.mu_r_at_load).set("sigma", d.curves[1].sigma_over_R);
  j["fig9"] = Json{{"p0_over_Estar", d.p0_bar},
                   {"rho_over_R", d.rho_over_R},
                   {"N", d.N},
                   {"load", d.load},
                   {"mu_r_at_load", d.mu_r_at_load}};
  return plot;
}

// ---- Fig. 6 ----
Plot fig6(const fs::path& dir, const Fig6Data& d, Json& j) {
  std::ostringstream csv;
  csv << "d_over_R,c_over_R,M_single_over_EstarR3,M_gauss_over_EstarR3\n";
  for (const Fig6Point& p : d.points)
    csv << num(p.d) << "," << num(-p.d) << "," << num(p.M_single) << "," << num(p.M_gauss) << "\n";
  tools::write_text((dir / "fig6.csv").string(), csv.str());

  Plot plot{"fig6", adhroll_paper_fig6_gp, {}};
  plot.vars.set("gamma", d.gamma_bar).set("p0", d.p0_bar).set("rho", d.rho_over_R).set("N", static_cast<double>(d.N));
  plot.vars.set("sigma", d.sigma_over_R).set("c_r", d.c_r).set("M_sat", d.M_saturation);
  plot.vars.set("d_min", d.points.front().d).set("d_max", d.points.back().d);

  j["fig6"] = Json{{"gamma_over_p0rho", d.gamma_bar},
                   {"p0_over_Estar", d.p0_bar},
                   {"rho_over_R", d.rho_over_R},
                   {"sigma_over_R", d.sigma_over_R},
                   {"N", d.N},
                   {"c_r_over_R", d.c_r},
                   {"M_saturation", d.M_saturation},
                   {"d_min_over_R", d.points.front().d},
                   {"M_gauss_at_d_min", d.points.front().M_gauss},
                   {"d_max_over_R", d.points.back().d},
                   {"M_gauss_at_d_max", d.points.back().M_gauss}};
  return plot;
}

// ---- Fig. 7 ----
Plot fig7(const fs::path& dir, const Fig7Data& d, Json& j) {
  std::ostringstream csv;
  csv << "rho_over_R,gamma_over_p0R,gamma_over_p0rho,lambda,dw_over_Estar_rho3,M_over_EstarR3\n";
  for (const Fig7Curve& k : d.curves)
    for (const Fig7Point& p : k.points)
      csv << num(k.rho_over_R) << "," << num(p.x) << "," << num(p.gamma_bar) << "," << num(p.lambda) << "," << num(p.dw)
          << "," << num(p.M) << "\n";
  tools::write_text((dir / "fig7.csv").string(), csv.str());

  std::vector<double> rho, x_sat;
  double M_max = 0;
  for (const Fig7Curve& k : d.curves) {
    rho.push_back(k.rho_over_R);
    x_sat.push_back(k.x_saturation);
    M_max = std::max(M_max, k.M_saturation);
  }
  Plot plot{"fig7", adhroll_paper_fig7_gp, {}};
  plot.vars.set("p0", d.p0_bar).set("N", static_cast<double>(d.N)).set("c", d.c_over_R).set("M_max", M_max);
  plot.vars.set("x_min", d.curves[0].points.front().x).set("x_max", d.curves[0].points.back().x);
  plot.vars.set_array("rho", rho).set_array("x_sat", x_sat);

  Json curves = Json::array();
  for (const Fig7Curve& k : d.curves)
    curves.push_back(Json{{"rho_over_R", k.rho_over_R},
                          {"x_saturation", k.x_saturation},
                          {"M_saturation_closed_form", k.M_saturation},
                          {"M_at_x_max", k.points.back().M},
                          {"M_at_x_min", k.points.front().M}});
  j["fig7"] = Json{{"p0_over_Estar", d.p0_bar}, {"N", d.N}, {"c_over_R", d.c_over_R}, {"curves", curves}};
  return plot;
}

// ---- gnuplot ----

/// The PNG terminal to draw with: pngcairo (antialiased) if this gnuplot has it, else png.
std::string png_terminal() {
  tools::ProcessResult r;
  try {
    r = tools::run_process({"gnuplot", "-e", "print GPVAL_TERMINALS"});
  } catch (const tools::IoError&) {
    throw tools::IoError(
        "adhroll-figures needs gnuplot on PATH (Debian: apt-get install gnuplot-nox; see scripts/install-deps.sh)");
  }
  if (r.exit_code != 0) throw tools::IoError("adhroll-figures: gnuplot -e 'print GPVAL_TERMINALS' failed: " + r.err);
  std::istringstream words(r.err + " " + r.out);  // gnuplot prints to stderr
  bool cairo = false, gd = false;
  for (std::string w; words >> w;) cairo = cairo || w == "pngcairo", gd = gd || w == "png";
  if (!cairo && !gd)
    throw tools::IoError("adhroll-figures: this gnuplot has neither the pngcairo nor the png terminal");
  return cairo ? "pngcairo" : "png";
}

/// Draws one plot; "" or what went wrong.
std::string draw(const fs::path& dir, const std::string& terminal, Plot p) {
  const std::string png = (dir / (p.name + ".png")).string();
  p.vars.set("csv", (dir / (p.name + ".csv")).string()).set("png", png).set("terminal", terminal);
  return tools::run_gnuplot(p.vars, "paper/" + p.name + ".gp", png, p.script);
}

/// Draws every plot at once (one gnuplot each: they are independent) and checks each one.
void draw_all(const fs::path& dir, const std::string& terminal, const std::vector<Plot>& plots) {
  std::vector<std::string> errors(plots.size());
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < plots.size(); ++k)
    threads.emplace_back([&, k] {
      try {
        errors[k] = draw(dir, terminal, plots[k]);
      } catch (const std::exception& e) {
        errors[k] = e.what();
      }
    });
  for (std::thread& t : threads) t.join();
  for (const std::string& e : errors)
    if (!e.empty()) throw tools::IoError("adhroll-figures: " + e);
}

}  // namespace

std::string write_figures(const std::string& out_dir) {
  if (out_dir.empty()) throw Error(ErrorKind::bad_argument, "adhroll-figures: --out DIR is empty");
  const fs::path dir = fs::absolute(fs::path(out_dir));
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw tools::IoError("adhroll-figures: cannot create the directory " + dir.string() +
                         (ec ? ": " + ec.message() : ""));
  const std::string terminal = png_terminal();
  Json j = {{"out", dir.string()}, {"terminal", terminal}};
  std::vector<Plot> plots;
  plots.push_back(fig3(dir, fig3_data(), j));
  plots.push_back(fig4(dir, fig4_data(), j));
  plots.push_back(fig5(dir, fig5_data(), fig5_gaussian_data(), j));
  plots.push_back(fig6(dir, fig6_data(), j));
  plots.push_back(fig7(dir, fig7_data(), j));
  plots.push_back(fig8(dir, fig8_data(), j));
  plots.push_back(fig9(dir, fig9_data(), j));
  draw_all(dir, terminal, plots);
  Json files = Json::array();
  for (const Plot& p : plots) files.push_back(p.name + ".png"), files.push_back(p.name + ".csv");
  files.push_back("fig5_gaussian.csv");
  j["files"] = files;
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace adhroll::paper
