// adhroll-lj-figures: the two laws compared (docs/model.md §15): the loss per cycle against Tabor's mu for the
// Lennard-Jones law and the Maugis-Dugdale law at the matched lambda = 1.157 mu, and the paper's Fig. 7 (the
// rolling-resistance moment against the work of adhesion at fixed cohesive stress) under both. Writes
// DIR/lj_dw.csv, DIR/lj_fig7.csv and draws DIR/lj_dw.png, DIR/lj_fig7.png with the gnuplot scripts beside this
// file (apps/lj_figures/*.gp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/lennard_jones.hpp"
#include "adhroll/lj_table.hpp"
#include "adhroll/version.hpp"
#include "adhroll_tools/command_line.hpp"
#include "adhroll_tools/files.hpp"
#include "adhroll_tools/gnuplot.hpp"

namespace {

using namespace adhroll;
using boost::math::double_constants::pi;

constexpr double kP0 = 0.1;  // p0/E*, as the paper's Fig. 7

double gamma_for_mu(double mu, double p0) {
  return p0 * p0 * std::pow(9.0 * std::sqrt(3.0) / 16.0, 3) / (mu * mu * mu);
}

/// Loss per cycle in pi w rho eps (the Lennard-Jones units) from dw/(E* rho^3).
double in_lj_units(double dw, const Material& m) {
  return dw / (pi * m.work_over_Estar_rho() * lj_range_over_rho(m.gamma_bar()));
}

/// The Lennard-Jones loss per cycle (pi w rho eps) on a grid in mu, by the exact model (it depends on mu alone),
/// denser near the critical mu where the loop is born.
std::vector<std::pair<double, double>> lj_losses() {
  std::vector<std::pair<double, double>> out;
  for (const double mu :
       {0.3, 0.5, 0.6, 0.65, 0.7, 0.72, 0.75, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.5, 8.0, 10.0})
    out.emplace_back(mu, LennardJonesCurve(mu, 4.0).dw());
  return out;
}

void loss_against_mu(const std::string& dir, const std::vector<std::pair<double, double>>& lj) {
  std::ostringstream csv;
  csv.precision(10);
  csv << "mu,lambda,dw_lj,dw_md\n";
  for (const auto& [mu, dw_lj] : lj) {
    const Material m(gamma_for_mu(mu, kP0), kP0);
    csv << mu << "," << m.lambda() << "," << dw_lj << "," << in_lj_units(ExactAsperity(m).dw(), m) << "\n";
  }
  tools::write_text(dir + "/lj_dw.csv", csv.str());
}

void fig7(const std::string& dir, const std::vector<std::pair<double, double>>& lj) {
  // M = N dw/(2 pi) per row when every asperity reaches c^r (single-level heights; docs/model.md §7), so
  // M/(E* R^3) = N (dw/(E* rho^3)) (rho/R)^3/(2 pi), against gamma/(p0 R) = gammabar rho/R, at fixed p0/E* = 0.1.
  const double N = 1e4;
  std::ostringstream csv;
  csv.precision(10);
  csv << "rho_over_R,gamma_over_p0R,gamma_bar,mu,M_md,M_lj\n";
  for (const double r : {0.01, 0.012})
    for (const auto& [mu, dw_lj] : lj) {
      const double g = gamma_for_mu(mu, kP0);
      const Material m(g, kP0);
      const double k = N * r * r * r / (2.0 * pi);
      const double dw_lj_rho = dw_lj * pi * m.work_over_Estar_rho() * lj_range_over_rho(g);  // E* rho^3
      csv << r << "," << g * r << "," << g << "," << mu << "," << k * ExactAsperity(m).dw() << "," << k * dw_lj_rho
          << "\n";
    }
  tools::write_text(dir + "/lj_fig7.csv", csv.str());
}

/// The convergence table of docs/model.md §15: each refinement's largest relative change of c_r, c_l, the
/// pull-off, the loss and four states against the default numerics.
void convergence(const std::string& dir) {
  std::ostringstream md;
  md << "| mu | order 8 | order 12 | order 20 | finest panel / 2 | grading 1.3 | reach 400 | step 0.1 |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const double mu : {0.5, 1.0, 2.0, 5.0}) {
    const double dmax = 8.0;
    const LennardJonesCurve base(mu, dmax);
    const auto change = [&](const LennardJonesNumerics& n) {
      const LennardJonesCurve c(mu, dmax, n);
      const auto rel = [](double a, double b) { return std::fabs(a - b) / std::max(1.0, std::fabs(b)); };
      double d = std::max(rel(c.pull_off(), base.pull_off()), rel(c.dw(), base.dw()));
      if (c.delta_r() && base.delta_r())
        d = std::max({d, rel(*c.delta_r(), *base.delta_r()), rel(*c.delta_l(), *base.delta_l())});
      for (const double delta : {-3.0, -1.0, 1.0, 6.0})
        d = std::max({d, rel(c.approach(delta).P, base.approach(delta).P),
                      rel(c.withdrawal(delta).P, base.withdrawal(delta).P),
                      rel(c.approach(delta).A, base.approach(delta).A)});
      char b[32];
      std::snprintf(b, sizeof b, "%.1e", d);
      return std::string(b);
    };
    LennardJonesNumerics o8, o12, o20, edge, grading, reach, step;
    o8.panel_order = 8;
    o12.panel_order = 12;
    o20.panel_order = 20;
    edge.edge_cell = 0.05;
    grading.grading = 1.3;
    reach.reach = 400;
    step.max_step = 0.1;
    md << "| " << mu;
    for (const auto* n : {&o8, &o12, &o20, &edge, &grading, &reach, &step}) md << " | " << change(*n);
    md << " |\n";
  }
  tools::write_text(dir + "/lj_convergence.md", md.str());
}

/// The values of docs/model.md §15 (LJ units), and the critical mu by bisection on the existence of a turning
/// point (as tests/test_lennard_jones.cpp finds it).
void values(const std::string& dir) {
  std::ostringstream md;
  md.precision(6);
  md << "| mu | pull-off q/(pi w rho) | c_r/eps | c_l/eps | dw/(pi w rho eps) |\n|---|---|---|---|---|\n";
  for (const double mu : {0.3, 0.5, 1.0, 2.0, 3.0, 5.0}) {
    const LennardJonesCurve c(mu, 4.0);
    md << "| " << mu << " | " << c.pull_off() << " | "
       << (c.delta_r() ? std::to_string(*c.delta_r()) : std::string("none")) << " | "
       << (c.delta_l() ? std::to_string(*c.delta_l()) : std::string("none")) << " | " << c.dw() << " |\n";
  }
  const auto has_fold = [](double mu) {
    const LennardJonesCurve c(mu, 1.0);
    std::vector<double> s;
    for (int i = 0; i < 141; ++i) s.push_back(-3.0 + 3.5 * i / 140.0);
    double least = HUGE_VAL;
    for (const LJPoint& p : c.at_parameters(s)) least = std::min(least, p.slope);
    return least < 0;
  };
  double lo = 0.6, hi = 0.8;
  for (int i = 0; i < 12; ++i) {
    const double mid = 0.5 * (lo + hi);
    (has_fold(mid) ? hi : lo) = mid;
  }
  md << "\ncritical mu (the first turning point): " << 0.5 * (lo + hi) << " +- " << 0.5 * (hi - lo) << "\n";
  tools::write_text(dir + "/lj_values.md", md.str());
}

void draw(const std::string& dir, const std::string& name) {
  tools::GnuplotVars v;
  v.set("csv", dir + "/" + name + ".csv").set("png", dir + "/" + name + ".png");
  const std::string err =
      tools::run_gnuplot(v, std::string(ADHROLL_LJ_FIGURES_DIR) + "/" + name + ".gp", dir + "/" + name + ".png");
  if (!err.empty()) throw Error(ErrorKind::bad_argument, err);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  bool tables = false;
  return tools::tool_main(
      "adhroll-lj-figures",
      [&] {
        CLI::App app("adhroll-lj-figures " ADHROLL_VERSION_STRING
                     ": the Lennard-Jones and Maugis-Dugdale laws compared (loss per cycle against mu; the paper's "
                     "Fig. 7 under both). Writes DIR/lj_dw.csv, DIR/lj_fig7.csv and their PNGs (gnuplot).",
                     "adhroll-lj-figures");
        tools::add_help_and_version(app, ADHROLL_VERSION_STRING);
        app.add_option("--out", out, "the directory to write into (created if missing)")->type_name("DIR")->required();
        app.add_flag("--tables", tables,
                     "also write DIR/lj_convergence.md and DIR/lj_values.md (docs/model.md §15's tables; minutes)");
        return tools::parse_command_line(app, argc, argv);
      },
      [&] {
        std::filesystem::create_directories(out);  // before the minutes of solves, so that a bad DIR fails at once
        const auto lj = lj_losses();
        loss_against_mu(out, lj);
        fig7(out, lj);
        draw(out, "lj_dw");
        draw(out, "lj_fig7");
        if (tables) {
          convergence(out);
          values(out);
        }
        std::cout << "{\"written\": [\"lj_dw.csv\", \"lj_dw.png\", \"lj_fig7.csv\", \"lj_fig7.png\"]}\n";
        return 0;
      });
}
