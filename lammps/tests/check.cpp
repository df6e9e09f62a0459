// adhroll-lammps-check: checks the dumps and printed totals of adhroll-lammps runs against adhroll's C++ API.
// Each subcommand prints what it measured and exits 1 when a check fails (lammps/tests/README.md lists them).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include <adhroll/adhroll.hpp>

#include "check_util.hpp"
#include "dump.hpp"

namespace {

using adhroll_check::expect;
using adhroll_check::Frame;
using adhroll_check::g;
using adhroll_check::read_dump;
constexpr double kEps = std::numeric_limits<double>::epsilon();
using boost::math::double_constants::pi;

/// The run's material, in its own units: W (energy/area), P0 and E* (pressure; divided by nktv2p, LAMMPS's
/// pressure per energy/volume, they are energy/volume: this struct keeps them so).
struct Material {
  double W = 0, P0 = 0, E = 0;
  double nktv2p = 1;
  std::string table;  // empty: the embedded table (of the law)
  std::string law = "md";
  void add(CLI::App& app) {
    app.add_option("--law", law, "the adhesion law, md or lj")->check(CLI::IsMember({"md", "lj"}));
    app.add_option("--work", W, "W")->required();
    app.add_option("--cohesion", P0, "P0")->required();
    app.add_option("--modulus", E, "E*")->required();
    app.add_option("--nktv2p", nktv2p, "the units' pressure per energy/volume (1 in si, cgs, lj)");
    app.add_option("--table", table, "table file (default: embedded)");
    app.final_callback([this] {
      P0 /= nktv2p;
      E /= nktv2p;
    });
  }
  adhroll::AsperityTable tables() const {
    return table.empty() ? adhroll::AsperityTable::embedded() : adhroll::AsperityTable::open(table);
  }
  /// The asperity gamma/(p0 rho), p0/E* under the law, on the table (or the exact model).
  adhroll::AsperityModel bind(double gb, double pb, bool exact) const {
    if (law == "lj") {
      const adhroll::ModelSource src = exact ? adhroll::ModelSource::exact : adhroll::ModelSource::table;
      return table.empty() ? adhroll::AsperityModel::bind(adhroll::AdhesionLaw::lennard_jones, src, gb, pb)
                           : adhroll::AsperityModel::bind(src, adhroll::LJTable::open(table), gb, pb);
    }
    return exact ? adhroll::AsperityModel(adhroll::ExactAsperity(adhroll::Material(gb, pb)))
                 : adhroll::AsperityModel(tables().asperity(gb, pb));
  }
};

/// One sphere of radius r under either model (and either law), with its own hysteresis.
class Sphere {
 public:
  Sphere(const Material& m, double r, bool exact) : r_(r), model_(m.bind(m.W / (m.P0 * r), m.P0 / m.E, exact)) {}
  adhroll::AsperityState step(double c_over_rho) { return model_.step(h_, c_over_rho); }
  const adhroll::ContactHistory& history() const { return h_; }
  double c_r() const { return model_.c_r(); }
  double c_l() const { return model_.c_l(); }
  double dw() const { return model_.dw(); }
  double q_landing() const { return model_.landing().q_over_Estar_rho2; }
  double q_fold() const {
    if (const adhroll::TableAsperity* t = model_.table_model()) return t->q_l(c_l());
    if (const adhroll::ExactAsperity* e = model_.exact_model()) return e->withdrawal(c_l()).q_over_Estar_rho2;
    return model_.jump_out_state().q_over_Estar_rho2;
  }
  /// Maugis force scale F/(E* rho^2) = pi gammabar p0bar (pi w rho under either law).
  double F() const { return model_.material().scales().F_over_Estar_rho2; }
  double radius() const { return r_; }

 private:
  double r_;
  adhroll::AsperityModel model_;
  adhroll::ContactHistory h_;
};

// ---- cycle: one sphere's dumped force against the exact curve and against the run's own model ----

struct CycleOptions {
  std::string dump, model = "table";
  Material mat;
  double plane = 0, tol_exact = 0, tol_same = 0, loss = 0;
  long long exact_every = 1;  // compare with the exact model at every n-th frame (and the last)
  std::string side = "lo";    // lo: the plane faces +z (ZLO); hi: it faces -z (ZHI)
  long long id = 1;
};

void cycle(const CycleOptions& o) {
  const auto frames = read_dump(o.dump);
  const double r = frames[0].at(frames[0].row_of(o.id), "radius");
  Sphere exact(o.mat, r, true), same(o.mat, r, o.model == "exact");
  const double Er2 = o.mat.E * r * r;
  double err_exact = 0, err_same = 0, area = 0, h = 0, c_prev = 0, q_prev = 0;
  bool flags_agree = true, attached_seen = false;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    const std::size_t row = f.row_of(o.id);
    const double s = o.side == "lo" ? 1.0 : -1.0;  // the wall's normal, into the box
    const double c = (r - s * (f.at(row, "z") - o.plane)) / r;
    const double q = s * f.at(row, "fz") / Er2;
    const double qs = same.step(c).q_over_Estar_rho2;
    // The cycle is monotone each way, so at the frames where the exact model is stepped its history is the one
    // stepping every frame would give (it depends on which thresholds c has crossed, not on the frames between).
    if (k % static_cast<std::size_t>(o.exact_every) == 0 || k + 1 == frames.size()) {
      const double qe = exact.step(c).q_over_Estar_rho2;
      err_exact = std::max(err_exact, std::fabs(q - qe) / std::max(std::fabs(qe), exact.F()));
    }
    err_same = std::max(err_same, std::fabs(q - qs) / std::max(std::fabs(qs), exact.F()));
    const std::string att = o.side == "lo" ? "f_w[1]" : "f_w[3]", det = o.side == "lo" ? "f_w[2]" : "f_w[4]";
    const std::string other_att = o.side == "lo" ? "f_w[3]" : "f_w[1]",
                      other_det = o.side == "lo" ? "f_w[4]" : "f_w[2]";
    flags_agree = flags_agree && f.at(row, att) == same.history().attached &&
                  f.at(row, det) == same.history().detachments && f.at(row, other_att) == 0.0 &&
                  f.at(row, other_det) == 0.0 && f.at(row, "f_w[5]") == f.at(row, "fz");
    attached_seen = attached_seen || same.history().attached == 1.0;
    if (k > 0) {  // loop area: trapezoids of the dumped q over the dumped c
      area += 0.5 * (q + q_prev) * (c - c_prev);
      h = std::max(h, std::fabs(c - c_prev));
    }
    c_prev = c;
    q_prev = q;
  }
  expect(frames.size() > 100, std::to_string(frames.size()) + " dumped steps");
  expect(attached_seen && same.history().detachments == 1.0 && same.history().attached == 0.0,
         "the sphere jumped in and out exactly once");
  expect(flags_agree, "the dumped state of the " + o.side +
                          " wall (f_w[1..4]) follows adhroll::step at every step, the "
                          "other wall's stays untouched, and f_w[5] is the force");
  expect(err_exact <= o.tol_exact, "dumped q against the exact model: max error " + g(err_exact) +
                                       " (normalized by max(|q|, F)) <= " + g(o.tol_exact));
  expect(err_same <= o.tol_same,
         "dumped q against the run's own model (" + o.model + "): max error " + g(err_same) + " <= " + g(o.tol_same));
  // The loop area: the only discretization error is where q jumps (at c^r on the way in, at c^l on the way
  // out), each worth at most half a step times the jump; the smooth parts' trapezoid errors are O(h^1.5)
  // (a square root at the fold). So the bound is h (|q_landing| + |q_fold|).
  const double dw = same.dw(), tol = h * (std::fabs(same.q_landing()) + std::fabs(same.q_fold()));
  expect(std::fabs(area - dw) <= tol, "loop area of the dump " + g(area) + " against dw " + g(dw) + ": error " +
                                          g(std::fabs(area - dw)) + " (" + g(std::fabs(area - dw) / dw) +
                                          " relative) <= the time-step bound " + g(tol) + " (step in c/rho " + g(h) +
                                          ")");
  const double loss_expected = dw * o.mat.E * r * r * r;
  expect(std::fabs(o.loss - loss_expected) <= 1e-13 * loss_expected,
         "the fix's cumulative loss " + g(o.loss) + " equals dw E* r^3 = " + g(loss_expected) + " to 1e-13 (rounding)");
}

// ---- same: two dumps hold the same frames, value for value (text), apart from ignored columns ----

struct SameOptions {
  std::string a, b;
  std::vector<std::string> ignore;
  long long from_step = std::numeric_limits<long long>::min();
  long long min_frames = 1;
  double tol = 0;  ///< 0: the text of every value equal; else |a - b| <= tol max|column| in the frame
};

/// The largest magnitude in column col of a frame (the scale a --tol difference is measured against).
double column_scale(const Frame& f, std::size_t col) {
  double m = 0;
  for (const auto& row : f.value) m = std::max(m, std::fabs(row[col]));
  return m;
}

void same(const SameOptions& o) {
  const auto fa = read_dump(o.a), fb = read_dump(o.b);
  std::vector<const Frame*> A, B;
  for (const auto& f : fa)
    if (f.step >= o.from_step) A.push_back(&f);
  for (const auto& f : fb)
    if (f.step >= o.from_step) B.push_back(&f);
  expect(A.size() == B.size() && static_cast<long long>(A.size()) >= o.min_frames,
         std::to_string(A.size()) + " and " + std::to_string(B.size()) + " frames from step " +
             (o.from_step == std::numeric_limits<long long>::min() ? std::string("0") : std::to_string(o.from_step)) +
             " (at least " + std::to_string(o.min_frames) + ")");
  long long values = 0, differ = 0;
  std::string first;
  for (std::size_t k = 0; k < std::min(A.size(), B.size()); ++k) {
    const Frame& x = *A[k];
    const Frame& y = *B[k];
    if (x.step != y.step || x.text.size() != y.text.size()) {
      ++differ;
      if (first.empty()) first = "frame " + std::to_string(k) + ": steps or atom counts differ";
      continue;
    }
    for (std::size_t col = 0; col < x.columns.size(); ++col) {
      if (std::find(o.ignore.begin(), o.ignore.end(), x.columns[col]) != o.ignore.end()) continue;
      const std::size_t col_b = y.column(x.columns[col]);
      const double bound = o.tol > 0 ? o.tol * column_scale(x, col) : 0;
      for (std::size_t row = 0; row < x.text.size(); ++row, ++values) {
        if (x.text[row][col] == y.text[row][col_b]) continue;
        if (o.tol > 0 && std::fabs(x.value[row][col] - y.value[row][col_b]) <= bound) continue;
        ++differ;
        if (first.empty())
          first = "step " + std::to_string(x.step) + ", row " + std::to_string(row) + ", " + x.columns[col] + ": " +
                  x.text[row][col] + " vs " + y.text[row][col_b];
      }
    }
  }
  expect(differ == 0 && values > 0, std::to_string(values) + " values compared, " + std::to_string(differ) + " differ" +
                                        (first.empty() ? "" : " (first: " + first + ")"));
}

// ---- moved: atoms owned by another rank in dump b than in dump a (column proc) ----

void moved(const std::string& a, const std::string& b, long long min) {
  const auto fa = read_dump(a), fb = read_dump(b);
  const Frame& x = fa.back();
  const Frame& y = fb.back();
  long long n = 0;
  for (std::size_t row = 0; row < x.value.size(); ++row) {
    const long long id = static_cast<long long>(x.at(row, "id"));
    if (x.at(row, "proc") != y.at(y.row_of(id), "proc")) ++n;
  }
  expect(n >= min,
         std::to_string(n) + " atoms changed rank between the two dumps (at least " + std::to_string(min) + ")");
}

// ---- band: at a step, atoms attached inside the hysteresis band [c^l, c^r), where only the state tells ----

struct BandOptions {
  std::string dump, model = "table";
  Material mat;
  double zlo = 0, zhi = 0;
  std::string side = "lo";  // lo: the wall at zlo (facing +z); hi: the wall at zhi (facing -z)
  long long step = 0, min = 1;
  bool need_procs = false;
};

void band(const BandOptions& o) {
  const auto frames = read_dump(o.dump);
  long long best = -1;
  std::set<long long> procs;
  std::size_t band_frames = 0;
  std::map<double, std::pair<double, double>> thresholds;  // radius -> (c^l, c^r)
  for (const Frame& f : frames) {
    if (o.step >= 0 && f.step != o.step) continue;
    long long n = 0;
    for (std::size_t row = 0; row < f.value.size(); ++row) {
      const double r = f.at(row, "radius");
      auto it = thresholds.find(r);
      if (it == thresholds.end()) {
        const Sphere s(o.mat, r, o.model == "exact");
        it = thresholds.emplace(r, std::make_pair(s.c_l(), s.c_r())).first;
      }
      const bool lo = o.side == "lo";
      const double c = (r - (lo ? f.at(row, "z") - o.zlo : o.zhi - f.at(row, "z"))) / r;
      // Attached to that wall (its flag) with an adhesive force: towards the wall, -z for lo and +z for hi.
      const bool adhesive = lo ? f.at(row, "f_w[5]") < 0.0 : f.at(row, "f_w[5]") > 0.0;
      if (c >= it->second.first && c < it->second.second && f.at(row, lo ? "f_w[1]" : "f_w[3]") == 1.0 && adhesive) {
        ++n;
        if (f.has("proc")) procs.insert(static_cast<long long>(f.at(row, "proc")));
      }
    }
    if (n > 0) ++band_frames;
    best = std::max(best, n);
  }
  expect(best >= o.min, (o.step >= 0 ? "at step " + std::to_string(o.step) + ", " : std::string("")) +
                            std::to_string(best) +
                            " atoms attached with an adhesive force inside the band [c^l, c^r) "
                            "(at least " +
                            std::to_string(o.min) + ")");
  if (o.need_procs)
    expect(
        procs.count(0) && procs.count(1), "while attached in the band the sphere was owned by ranks {" +
                                              [&] {
                                                std::string s;
                                                for (auto p : procs) s += std::to_string(p) + " ";
                                                return s;
                                              }() +
                                              "} over " + std::to_string(band_frames) + " frames (needs 0 and 1)");
}

// ---- deposition: the cumulative loss against sum(detachments x dw E* r^3), the totals against the dump ----

struct DepositionOptions {
  std::string dump, model = "table";
  Material mat;
  double loss = 0, force = 0, attached = 0;
  long long min_atoms = 1000;
};

void deposition(const DepositionOptions& o) {
  const auto frames = read_dump(o.dump);
  const Frame& f = frames.back();
  const adhroll::AsperityTable tables = o.mat.tables();
  double sum = 0, f_abs = 0, f_sum = 0;
  long long events = 0, attached = 0;
  std::set<double> radii;
  for (std::size_t row = 0; row < f.value.size(); ++row) {
    const double r = f.at(row, "radius");
    radii.insert(r);
    const double gb = o.mat.W / (o.mat.P0 * r), pb = o.mat.P0 / o.mat.E;
    const double dw =
        o.model == "exact" ? adhroll::ExactAsperity(adhroll::Material(gb, pb)).dw() : tables.asperity(gb, pb).dw();
    const double det = f.at(row, "f_w[2]") + f.at(row, "f_w[4]");
    events += static_cast<long long>(det);
    sum += det * dw * o.mat.E * r * r * r;
    if (f.at(row, "f_w[1]") == 1.0 || f.at(row, "f_w[3]") == 1.0) ++attached;
    f_sum += f.at(row, "f_w[5]");
    f_abs += std::fabs(f.at(row, "f_w[5]"));
  }
  const long long n = static_cast<long long>(f.value.size());
  expect(n >= o.min_atoms, std::to_string(n) + " atoms of " + std::to_string(radii.size()) +
                               " distinct radii (at least " + std::to_string(o.min_atoms) + " atoms)");
  expect(events > 0,
         std::to_string(events) + " completed detachments, " + std::to_string(attached) + " atoms attached at the end");
  // The fix adds one term per detachment (on each rank, then over ranks), this sum one per atom: each is within
  // (its number of terms) eps sum of the exact sum (all terms >= 0).
  const double tol_loss = static_cast<double>(events + n) * kEps * sum;
  expect(std::fabs(o.loss - sum) <= tol_loss,
         "cumulative loss " + g(o.loss) + " against sum(detachments x dw E* r^3) " + g(sum) + ": difference " +
             g(std::fabs(o.loss - sum)) + " <= (detachments + atoms) eps sum = " + g(tol_loss));
  expect(o.attached == static_cast<double>(attached),
         "attached atoms: fix " + g(o.attached) + ", dump " + std::to_string(attached));
  const double tol_f = 2.0 * static_cast<double>(n) * kEps * f_abs;
  expect(std::fabs(o.force + f_sum) <= tol_f, "force on the wall " + g(o.force) + " against -sum(f_w[5]) " + g(-f_sum) +
                                                  ": difference " + g(std::fabs(o.force + f_sum)) +
                                                  " <= 2 n eps sum|f| = " + g(tol_f));
}

// ---- totals: two runs' global vectors agree to the rounding of their different summation orders ----

struct TotalsOptions {
  std::string dump;          // the final frame gives n, sum|f| and the loss scale
  std::vector<double> a, b;  // force, attached, loss
};

void totals(const TotalsOptions& o) {
  const auto frames = read_dump(o.dump);
  const Frame& f = frames.back();
  double f_abs = 0, events = 0;
  for (std::size_t row = 0; row < f.value.size(); ++row) {
    f_abs += std::fabs(f.at(row, "f_w[5]"));
    events += f.at(row, "f_w[2]") + f.at(row, "f_w[4]");
  }
  const double n = static_cast<double>(f.value.size());
  // Each total is within (its number of terms) eps sum|terms| of the exact sum: n for the force, one per
  // detachment for the loss. Two of them differ by at most twice that.
  const double tol_f = 2.0 * n * kEps * f_abs, tol_loss = 2.0 * events * kEps * std::fabs(o.a[2]);
  expect(std::fabs(o.a[0] - o.b[0]) <= tol_f, "force on the wall: " + g(o.a[0]) + " and " + g(o.b[0]) +
                                                  ", difference " + g(std::fabs(o.a[0] - o.b[0])) +
                                                  " <= 2 n eps sum|f| = " + g(tol_f));
  expect(o.a[1] == o.b[1], "attached atoms: " + g(o.a[1]) + " and " + g(o.b[1]));
  expect(std::fabs(o.a[2] - o.b[2]) <= tol_loss, "cumulative loss: " + g(o.a[2]) + " and " + g(o.b[2]) +
                                                     ", difference " + g(std::fabs(o.a[2] - o.b[2])) +
                                                     " <= 2 detachments eps loss = " + g(tol_loss));
}

// ---- roll: a disk's normal force, its spin-down under the rolling-resistance moment, and its stop ----

struct RollOptions {
  std::string dump, model = "table";
  Material mat;
  double rho = 0, rows = 0, sigma = 0, ylo = 0, inertia = 0.5, dt = 0;
  std::optional<double> yhi;  // the disk rolls on the upper wall (facing -y) at yhi instead of the lower one
  long long ring = 0, id = 1;
  std::vector<double> fix;  // the fix's global vector: force on the wall, disks in contact, cumulative loss
};

void roll(const RollOptions& o) {
  const auto frames = read_dump(o.dump);
  const Frame& f0 = frames.front();
  const std::size_t r0 = f0.row_of(o.id);
  const double R = f0.at(r0, "radius"), m = f0.at(r0, "mass"), I = o.inertia * m * R * R;
  const double c_over_R = (R - (o.yhi ? *o.yhi - f0.at(r0, "y") : f0.at(r0, "y") - o.ylo)) / R;
  const double rows = o.rows > 0 ? o.rows : static_cast<double>(o.ring) / (2.0 * pi * R);
  const double gb = o.mat.W / (o.mat.P0 * o.rho), pb = o.mat.P0 / o.mat.E;
  const adhroll::AsperityModel asp = o.mat.bind(gb, pb, false);
  const adhroll::Cylinder cyl(asp, adhroll::Geometry{o.rho / R, o.ring});
  // Normal force per unit length: rows x P_row (GM2007 (2.13) through the cylinder model).
  const double P = rows * o.mat.E * R * R * cyl.load_over_EstarR2(c_over_R);
  // The disk presses the lower wall towards -y and the upper one towards +y.
  const double on_wall = o.yhi ? P : -P;
  expect(std::fabs(o.fix[0] - on_wall) <= 1e-12 * std::fabs(P),
         "force on the " + std::string(o.yhi ? "upper" : "lower") + " wall " + g(o.fix[0]) + " = " +
             (o.yhi ? "+" : "-") + "rows P_row(c) = " + g(on_wall) + " to 1e-12 (c/R = " + g(c_over_R) + ")");
  // The moment per unit length, in closed form: each of the N asperities of each row completes one loop per
  // revolution (a fraction Phi((c - c^r)/sigma) of them with Gaussian heights), so 2 pi M = rows N Phi dw E* rho^3.
  const double phi =
      o.sigma > 0 ? 0.5 * std::erfc(-(c_over_R * R - asp.c_r() * o.rho) / (o.sigma * std::sqrt(2.0))) : 1.0;
  const double M = rows * static_cast<double>(o.ring) * phi * asp.dw() * o.mat.E * std::pow(o.rho, 3) / (2.0 * pi);
  // The dumped spin: theta by trapezoids (exact for the constant torque Verlet applies), KE = I omega^2 / 2.
  std::vector<double> w, theta, ke;
  for (const Frame& f : frames) {
    w.push_back(f.at(f.row_of(o.id), "omegaz"));
    theta.push_back(theta.empty() ? 0.0 : theta.back() + 0.5 * (w[w.size() - 2] + w.back()) * o.dt);
    ke.push_back(0.5 * I * w.back() * w.back());
  }
  const double w0 = w.front();
  if (w0 == 0.0) {
    expect(std::all_of(w.begin(), w.end(), [](double x) { return x == 0.0; }),
           "a disk at rest stays at rest: omega = 0 at all " + std::to_string(w.size()) + " steps");
    expect(o.fix[2] == 0.0, "and no work is done against its torque: " + g(o.fix[2]));
    return;
  }
  // Energy lost per revolution against 2 pi M: KE is linear in theta while the full moment acts.
  const auto ke_at = [&](double th) {
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(theta.begin(), theta.end(), th) - theta.begin());
    const double t = (th - theta[k - 1]) / (theta[k] - theta[k - 1]);
    return ke[k - 1] + t * (ke[k] - ke[k - 1]);
  };
  const int revs = static_cast<int>(std::floor(theta.back() / (2.0 * pi)));
  double worst = 0;
  for (int j = 1; j <= revs; ++j)
    worst = std::max(worst, std::fabs((ke_at(2.0 * pi * (j - 1)) - ke_at(2.0 * pi * j)) / (2.0 * pi * M) - 1.0));
  expect(revs >= 3, std::to_string(revs) + " full revolutions before the disk stopped (at least 3)");
  // Rounding only: theta sums ~1e4 trapezoids (relative n eps), and the KE differences cancel ~revs digits.
  expect(worst <= 1e-9, "energy lost per revolution = 2 pi M = " + g(2.0 * pi * M) + " to " + g(worst) +
                            " relative (<= 1e-9) over every revolution");
  // The stop: the spin falls by k M per step (k = dt/I) and stops at step w0/(k M), never reversing after.
  const double k = o.dt / I;
  std::size_t stop = w.size();
  for (std::size_t n = 0; n < w.size(); ++n)
    if (std::fabs(w[n]) <= 1e-12 * std::fabs(w0)) {
      stop = n;
      break;
    }
  const double predicted = std::fabs(w0) / (k * M);
  expect(stop < w.size() && std::fabs(static_cast<double>(stop) - predicted) <= 1.0,
         "the spin stops at step " + std::to_string(stop) + ", predicted w0 I/(M dt) = " + g(predicted) +
             " (within one step)");
  bool quiet = true, monotone = true;
  for (std::size_t n = 1; n < w.size(); ++n) {
    if (n >= stop && std::fabs(w[n]) > 1e-12 * std::fabs(w0)) quiet = false;
    if (std::fabs(w[n]) > std::fabs(w[n - 1]) || w[n] * w0 < -1e-12 * w0 * w0) monotone = false;
  }
  expect(monotone, "|omega| never grows and omega never reverses (no chatter about omega = 0)");
  expect(quiet, "after the stop |omega| <= 1e-12 w0 for the remaining " + std::to_string(w.size() - stop) + " steps");
  // The fix's cumulative work against the torque: counted once per step with the full-step spin, so within one
  // step's work M w0 dt of the energy the spin lost.
  const double lost = ke.front() - ke.back(), tol = M * std::fabs(w0) * o.dt;
  expect(std::fabs(o.fix[2] - lost) <= tol, "the fix's cumulative loss " + g(o.fix[2]) +
                                                " against the spin's energy loss " + g(lost) + ": difference " +
                                                g(std::fabs(o.fix[2] - lost)) + " <= M w0 dt = " + g(tol));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"adhroll-lammps-check: checks adhroll-lammps dumps against adhroll's C++ API"};
  app.require_subcommand(1);

  CycleOptions co;
  auto* c = app.add_subcommand("cycle", "one sphere through one approach-withdrawal cycle");
  c->add_option("--dump", co.dump)->required();
  co.mat.add(*c);
  c->add_option("--model", co.model)->check(CLI::IsMember({"table", "exact"}));
  c->add_option("--plane", co.plane, "the wall's position");
  c->add_option("--side", co.side, "lo (the wall faces +z) or hi (it faces -z)")->check(CLI::IsMember({"lo", "hi"}));
  c->add_option("--id", co.id);
  c->add_option("--tol-exact", co.tol_exact, "max normalized error against the exact model")->required();
  c->add_option("--exact-every", co.exact_every, "compare with the exact model at every N-th frame (default 1)")
      ->check(CLI::PositiveNumber);
  c->add_option("--tol-same", co.tol_same, "max normalized error against the run's model")->required();
  c->add_option("--loss", co.loss, "the fix's cumulative loss (f_ID[3])")->required();

  SameOptions so;
  auto* s = app.add_subcommand("same", "two dumps agree value for value");
  s->add_option("--a", so.a)->required();
  s->add_option("--b", so.b)->required();
  s->add_option("--ignore", so.ignore, "columns not compared");
  s->add_option("--from-step", so.from_step);
  s->add_option("--min-frames", so.min_frames);
  s->add_option("--tol", so.tol,
                "allowed difference, relative to the column's largest magnitude in the frame (default 0: equal text)");

  BandOptions bo;
  auto* b = app.add_subcommand("band", "atoms attached inside the hysteresis band");
  b->add_option("--dump", bo.dump)->required();
  bo.mat.add(*b);
  b->add_option("--model", bo.model)->check(CLI::IsMember({"table", "exact"}));
  b->add_option("--zlo", bo.zlo);
  b->add_option("--zhi", bo.zhi);
  b->add_option("--side", bo.side, "lo or hi: the wall the atoms are attached to")->check(CLI::IsMember({"lo", "hi"}));
  b->add_option("--step", bo.step, "the step to look at (-1: every step)")->required();
  b->add_option("--min", bo.min);
  b->add_flag("--need-procs", bo.need_procs, "the band atoms must have been on ranks 0 and 1 (dump column proc)");

  DepositionOptions dpo;
  auto* d = app.add_subcommand("deposition", "cumulative loss and totals of a deposition");
  d->add_option("--dump", dpo.dump)->required();
  dpo.mat.add(*d);
  d->add_option("--model", dpo.model)->check(CLI::IsMember({"table", "exact"}));
  d->add_option("--loss", dpo.loss)->required();
  d->add_option("--force", dpo.force)->required();
  d->add_option("--attached", dpo.attached)->required();
  d->add_option("--min-atoms", dpo.min_atoms);

  TotalsOptions to;
  auto* t = app.add_subcommand("totals", "two runs' global vectors agree");
  t->add_option("--dump", to.dump)->required();
  t->add_option("--a", to.a, "force attached loss")->required()->expected(3);
  t->add_option("--b", to.b, "force attached loss")->required()->expected(3);

  std::string ma, mb;
  long long mmin = 1;
  auto* m = app.add_subcommand("moved", "atoms changed rank between two dumps");
  m->add_option("--a", ma)->required();
  m->add_option("--b", mb)->required();
  m->add_option("--min", mmin);

  RollOptions ro;
  auto* r = app.add_subcommand("roll", "a disk spinning down under fix adhroll/roll");
  r->add_option("--dump", ro.dump)->required();
  ro.mat.add(*r);
  r->add_option("--rho", ro.rho)->required();
  r->add_option("--ring", ro.ring)->required();
  r->add_option("--rows", ro.rows, "rows per unit length (default: square lattice)");
  r->add_option("--sigma", ro.sigma, "r.m.s. asperity height (default: single level)");
  r->add_option("--ylo", ro.ylo);
  r->add_option("--yhi", ro.yhi, "the disk rolls on the upper wall at this y");
  r->add_option("--inertia", ro.inertia);
  r->add_option("--dt", ro.dt)->required();
  r->add_option("--id", ro.id);
  r->add_option("--fix", ro.fix, "the fix's global vector")->required()->expected(3);

  const auto pair_checks = adhroll_check::add_pair_checks(app);
  CLI11_PARSE(app, argc, argv);
  try {
    pair_checks();
    if (*c) cycle(co);
    if (*s) same(so);
    if (*b) band(bo);
    if (*d) deposition(dpo);
    if (*t) totals(to);
    if (*m) moved(ma, mb, mmin);
    if (*r) roll(ro);
  } catch (const std::exception& e) {
    std::printf("FAIL: %s\n", e.what());
    return 1;
  }
  const int failures = adhroll_check::failures();
  std::printf("%s\n", failures == 0 ? "all checks passed" : (std::to_string(failures) + " check(s) failed").c_str());
  return failures == 0 ? 0 : 1;
}
