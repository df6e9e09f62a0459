// adhroll-sphere-figures: the rough sphere's figures (docs/model.md §12-§13). Writes the data into DIR as CSV:
//   sphere_mu_r.csv           mu_r against the load, the sphere beside the cylinder with the same asperities;
//   sphere_loop.csv           P(c) in the three motions: a sphere's normal hysteresis loop, and rolling;
//   sphere_tracking.csv       steady rolling: the continuum against discrete tracked asperities;
//   sphere_tracking_path.csv  a combined path: tracked asperities against the reduced contact state.
// apps/sphere_figures/plot.py draws them (sphere_mu_r.png, sphere_loop.png, sphere_tracking.png).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/error.hpp"
#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"
#include "sphere_tracking.hpp"  // tests/: the explicit tracking the tests use

namespace {

using namespace adhroll;

// The paper's material (Fig. 4): gamma/(p0 rho) = 0.01, p0/E* = 0.1, rho/R = 0.01. The cylinder has N = 5000
// asperities around a cross-section, a square lattice of pitch l = 2 pi R/N; the sphere the same areal density,
// ETA = (R/l)^2.
constexpr double kGamma = 0.01, kP0 = 0.1, kRho = 0.01;
constexpr long long kN = 5000;

std::ofstream open(const std::string& dir, const std::string& name) {
  std::ofstream f(dir + "/" + name);
  if (!f) throw Error(ErrorKind::bad_argument, "cannot write " + dir + "/" + name);
  f.precision(10);
  return f;
}

/// mu_r = M/(P R) on the rising branch (P > 0), from the load's zero to c/R = 0.02, for both bodies and with
/// Gaussian heights (sigma/R = 2e-5).
void mu_r(const std::string& dir) {
  const double pitch = 2.0 * boost::math::double_constants::pi / static_cast<double>(kN), eta = 1.0 / (pitch * pitch);
  const AsperityModel model = AsperityModel::bind(ModelSource::table, kGamma, kP0);
  const RoughSphere sphere(model, SphereGeometry{kRho, eta});
  const Cylinder cyl(model, Geometry{kRho, kN});
  std::ofstream f = open(dir, "sphere_mu_r.csv");
  f << "# mu_r = M/(P R) against the load: sphere P/(E* R^2) (ETA = " << eta
    << "), cylinder P/(E* R l) per unit length (N = " << kN << ", phase-averaged), rho/R = 0.01\n";
  f << "body,heights,c_over_R,load,mu_r\n";
  const double c0 = sphere.solve_load(0.0).c_over_R.at(0);
  for (int i = 0; i <= 160; ++i) {
    const double c = c0 + (0.02 - c0) * std::pow(10.0, -4.0 + 4.0 * i / 160.0);
    for (int h = 0; h < 2; ++h) {
      const SphereState s = h ? sphere.state(c, Motion{}, SphereHeights{2e-5}) : sphere.state(c);
      if (s.mu_r)
        f << "sphere," << (h ? "gaussian" : "single") << ',' << c << ',' << s.load_over_EstarR2 << ',' << *s.mu_r
          << '\n';
      Evaluation e;
      e.phase_average = true;
      if (h) e.heights = Heights::gaussian, e.sigma_over_R = 2e-5;
      const CylinderState cs = cyl.state(c, e);
      if (cs.load_over_EstarR2 > 0.0)
        f << "cylinder," << (h ? "gaussian" : "single") << ',' << c << ',' << cs.load_over_EstarR2 / pitch << ','
          << cs.moment_over_EstarR3 / cs.load_over_EstarR2 << '\n';
    }
  }
}

/// P(c) pressed in from far away to 1e-3 R and pulled back from 1e-3, 5e-4 and 2e-4 R, and rolling (ETA = 1e5).
void loop(const std::string& dir) {
  const RoughSphere sp(AsperityTable::embedded().asperity(kGamma, kP0), SphereGeometry{kRho, 1e5});
  std::ofstream f = open(dir, "sphere_loop.csv");
  f << "# P(c) of a rough sphere (gamma/(p0 rho) 0.01, p0/E* 0.1, rho/R 0.01, ETA 1e5) in the three motions\n";
  f << "motion,c_max_over_R,c_over_R,P_over_EstarR2\n";
  const double lo = sp.c_l_over_R() - 2e-5;
  for (int i = 0; i <= 600; ++i) {
    const double c = lo + (1e-3 - lo) * i / 600.0;
    f << "approach,," << c << ',' << sp.state(c, Motion::approach()).load_over_EstarR2 << '\n';
    f << "rolling,," << c << ',' << sp.state(c).load_over_EstarR2 << '\n';
    for (double cm : {1e-3, 5e-4, 2e-4})
      if (c <= cm)
        f << "withdrawal," << cm << ',' << c << ',' << sp.state(c, Motion::withdrawal(cm)).load_over_EstarR2 << '\n';
  }
}

/// Steady rolling at several c: the continuum against Poisson asperities (8 seeds, strips 20 contact radii long).
void steady_tracking(const std::string& dir) {
  const TableAsperity m = AsperityTable::embedded().asperity(kGamma, kP0);
  const double eta = 1e5;
  const RoughSphere sp(m, SphereGeometry{kRho, eta});
  std::ofstream f = open(dir, "sphere_tracking.csv");
  f << "# steady rolling, ETA 1e5: continuum against tracked asperities (mean and standard error over 8 seeds)\n";
  f << "c_over_R,N,P_continuum,P_tracked,P_se,M_continuum,M_tracked,M_se\n";
  const double cr = sp.c_r_over_R(), cl = sp.c_l_over_R();
  for (double c : {cr + 2e-6, cr + 2e-5, -5e-5, 0.0, 1e-4, 2e-4, 4e-4, 7e-4, 1e-3, 1.5e-3}) {
    const double rl = std::sqrt(2.0 * (c - cl)), rr = std::sqrt(2.0 * (c - cr)), dx = rr / 40, roll = 20 * rl;
    tracking::Stat P, M;
    for (int seed = 0; seed < 8; ++seed) {
      tracking::Tracker t(m, kRho, eta, 0.0, roll + 3 * rl, 1.01 * rl, 100 + seed, false, 0.0, rl + dx);
      double sP = 0, sM = 0, n = 0;
      for (double X = 0; X < roll; X += dx) {
        const tracking::Sums s = t.step(c, dx);
        if (X < 2 * rl) continue;
        sP += s.P, sM += s.M_hang, n += 1;
      }
      P.add(sP / n), M.add(sM / n);
    }
    const SphereState s = sp.state(c);
    f << c << ',' << s.N << ',' << s.load_over_EstarR2 << ',' << P.mean() << ',' << P.se() << ','
      << s.moment_over_EstarR3 << ',' << M.mean() << ',' << M.se() << '\n';
  }
}

/// Pressed to 1e-3 R, pulled back to 2e-4 R, rolled two contact radii and pulled off while rolling at
/// dc/ds = r_r: stratified asperities (256 seeds) against the reduced contact state, step by step.
void tracking_path(const std::string& dir) {
  const TableAsperity m = AsperityTable::embedded().asperity(kGamma, kP0);
  const double eta = 1e5;
  const RoughSphere sp(m, SphereGeometry{kRho, eta});
  const double cm = 1e-3, far = -2.5e-4, cr = sp.c_r_over_R(), cl = sp.c_l_over_R();
  const double rl = std::sqrt(2.0 * (cm - cl)), rr = std::sqrt(2.0 * (cm - cr)), dx = rr / 100;
  std::vector<tracking::PathStep> path;
  tracking::press(path, far, cm, 100);
  tracking::press(path, cm, 2e-4, 100);
  for (double s = 0; s < 2 * rl; s += dx) path.push_back({2e-4, dx});
  for (double c = 2e-4; c > far;) path.push_back({c = std::max(c - rr * dx, far), dx});
  double length = 0;
  for (const tracking::PathStep& s : path) length += s.ds;
  std::vector<tracking::Stat> P(path.size()), M(path.size());
  for (int seed = 0; seed < 256; ++seed) {
    tracking::Tracker t(m, kRho, eta, -rl - dx, length + rl + dx, 1.01 * rl, 20000 + seed, true, 0.0, rl + 2 * dx);
    for (std::size_t j = 0; j < path.size(); ++j) {
      const tracking::Sums s = t.step(path[j].c, path[j].ds);
      P[j].add(s.P), M[j].add(s.M_hang);
    }
  }
  std::ofstream f = open(dir, "sphere_tracking_path.csv");
  f << "# press to 1e-3 R, pull back to 2e-4 R, roll 2 contact radii, pull off rolling at dc/ds = r_r (ETA 1e5): "
       "256 seeds of stratified asperities against the reduced contact state\n";
  f << "step,rolled_over_R,c_over_R,P_tracked,P_se,M_tracked,M_se,P_reduced,M_reduced\n";
  SphereContactHistory h;
  double rolled = 0;
  for (std::size_t j = 0; j < path.size(); ++j) {
    const SphereContactStep r = sp.step(h, path[j].c, path[j].ds);
    rolled += path[j].ds;
    f << j << ',' << rolled << ',' << path[j].c << ',' << P[j].mean() << ',' << P[j].se() << ',' << M[j].mean() << ','
      << M[j].se() << ',' << r.load_over_EstarR2 << ',' << r.moment_over_EstarR3 << '\n';
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app(
      "adhroll-sphere-figures: the rough sphere's figures' data (docs/model.md §12-§13) as CSV; "
      "apps/sphere_figures/plot.py draws them.");
  std::string out;
  app.add_option("--out", out, "the directory to write into (created if missing)")->type_name("DIR")->required();
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(out);
    mu_r(out);
    loop(out);
    steady_tracking(out);
    tracking_path(out);
  } catch (const std::exception& e) {
    std::cerr << "adhroll-sphere-figures: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
