// The checker's subcommands for pair_style adhroll (lammps/tests/README.md lists them): a two-sphere cycle
// against the exact curve at R_eff, a contact held in the hysteresis band, the cumulative loss counted from
// per-contact output, and two dumps that agree within a stated tolerance.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <adhroll/adhroll.hpp>
#include <adhroll/sphere.hpp>

#include "check_util.hpp"
#include "dump.hpp"

namespace adhroll_check {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The pair's material in the run's units (P0 and E* as energy/volume after dividing by nktv2p).
struct PairMaterial {
  double W = 0, P0 = 0, E = 0, nktv2p = 1;
  std::string model = "table";
  std::string law = "md";
  void add(CLI::App& app) {
    app.add_option("--law", law, "the adhesion law, md or lj")->check(CLI::IsMember({"md", "lj"}));
    app.add_option("--work", W, "W")->required();
    app.add_option("--cohesion", P0, "P0")->required();
    app.add_option("--modulus", E, "the pair's E*")->required();
    app.add_option("--nktv2p", nktv2p);
    app.add_option("--model", model)->check(CLI::IsMember({"table", "exact"}));
  }
  double gamma_bar(double R) const { return W / (P0 / nktv2p * R); }
  double p0_bar() const { return P0 / E; }
  double E_e() const { return E / nktv2p; }
};

/// One contact replayed independently of the pair style: the hysteresis rule on the exact model or on the
/// table's unbound states, at R = r_i r_j/(r_i + r_j); under law lj, adhroll::step on the bound model.
class Contact {
 public:
  Contact(const PairMaterial& m, double R, bool exact)
      : R_(R), gb_(m.gamma_bar(R)), pb_(m.p0_bar()), lj_(m.law == "lj") {
    if (lj_)
      bound_.emplace(adhroll::AsperityModel::bind(adhroll::AdhesionLaw::lennard_jones,
                                                  exact ? adhroll::ModelSource::exact : adhroll::ModelSource::table,
                                                  gb_, pb_));
    else if (exact)
      exact_.emplace(adhroll::Material(gb_, pb_));
    else
      table_ = std::make_shared<adhroll::AsperityTable>(adhroll::AsperityTable::embedded());
  }
  /// q/(E* R^2) at c/R, advancing the state.
  double step(double c_over_R) {
    if (lj_) {
      adhroll::ContactHistory h{attached_ ? 1.0 : 0.0, 0.0};
      const double q = bound_->step(h, c_over_R).q_over_Estar_rho2;
      detachments_ += static_cast<int>(h.detachments);
      attached_ = adhroll::attached(h);
      return q;
    }
    const adhroll::Branch b = attached_ ? adhroll::Branch::withdrawal : adhroll::Branch::approach;
    const adhroll::AsperityState s = exact_ ? (attached_ ? exact_->withdrawal(c_over_R) : exact_->approach(c_over_R))
                                            : table_->state(b, gb_, pb_, c_over_R);
    const bool now = s.kind != adhroll::ContactKind::none;
    if (attached_ && !now) ++detachments_;
    attached_ = now;
    return s.q_over_Estar_rho2;
  }
  bool attached() const { return attached_; }
  int detachments() const { return detachments_; }
  const adhroll::AsperityModel& bound() {
    if (!bound_)
      bound_.emplace(exact_ ? adhroll::AsperityModel(*exact_) : adhroll::AsperityModel(table_->asperity(gb_, pb_)));
    return *bound_;
  }
  double F() const { return adhroll::Material(gb_, pb_).scales().F_over_Estar_rho2; }

 private:
  double R_, gb_, pb_;
  bool lj_;  // law lj: adhroll::step on bound_
  std::optional<adhroll::ExactAsperity> exact_;
  std::shared_ptr<adhroll::AsperityTable> table_;
  std::optional<adhroll::AsperityModel> bound_;
  bool attached_ = false;
  int detachments_ = 0;
};

struct Pair2 {
  double r1, r2, R, dist, c, q_on_1;  // q_on_1: the force on atom 1 along the line from 2 to 1, as force
  long long p1 = 0, p2 = 0;
};
Pair2 pair_of(const Frame& f, long long a = 1, long long b = 2) {
  const std::size_t i = f.row_of(a), j = f.row_of(b);
  Pair2 p;
  p.r1 = f.at(i, "radius");
  p.r2 = f.at(j, "radius");
  p.R = p.r1 * p.r2 / (p.r1 + p.r2);
  double d[3], fn = 0;
  const char* xs[3] = {"x", "y", "z"};
  const char* fs[3] = {"fx", "fy", "fz"};
  for (int k = 0; k < 3; ++k) d[k] = f.has(xs[k]) ? f.at(i, xs[k]) - f.at(j, xs[k]) : 0.0;
  p.dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  for (int k = 0; k < 3; ++k)
    if (f.has(fs[k])) fn += f.at(i, fs[k]) * d[k] / p.dist;
  p.c = p.r1 + p.r2 - p.dist;
  p.q_on_1 = fn;
  if (f.has("proc")) {
    p.p1 = static_cast<long long>(f.at(i, "proc"));
    p.p2 = static_cast<long long>(f.at(j, "proc"));
  }
  return p;
}

// ---- pair-cycle: two spheres through one approach-withdrawal cycle ----

struct CycleOptions {
  std::string dump;
  PairMaterial mat;
  double tol_exact = 0, tol_same = 0, loss = 0;
  long long exact_every = 1;  // compare with the exact model at every n-th frame (and the last)
};

void pair_cycle(const CycleOptions& o) {
  const auto frames = read_dump(o.dump);
  const Pair2 p0 = pair_of(frames[0]);
  const double R = p0.R, ER2 = o.mat.E_e() * R * R;
  Contact exact(o.mat, R, true), same(o.mat, R, o.mat.model == "exact");
  double err_exact = 0, err_same = 0, area = 0, h = 0, c_prev = 0, q_prev = 0;
  bool attached_seen = false;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Pair2 p = pair_of(frames[k]);
    const double c = p.c / R, q = p.q_on_1 / ER2;
    const double qs = same.step(c);
    // Monotone each way: at the frames where the exact model is stepped, its history is that of every frame.
    if (k % static_cast<std::size_t>(o.exact_every) == 0 || k + 1 == frames.size()) {
      const double qe = exact.step(c);
      err_exact = std::max(err_exact, std::fabs(q - qe) / std::max(std::fabs(qe), exact.F()));
    }
    err_same = std::max(err_same, std::fabs(q - qs) / std::max(std::fabs(qs), exact.F()));
    attached_seen = attached_seen || same.attached();
    if (k > 0) {
      area += 0.5 * (q + q_prev) * (c - c_prev);
      h = std::max(h, std::fabs(c - c_prev));
    }
    c_prev = c;
    q_prev = q;
  }
  expect(frames.size() > 100, std::to_string(frames.size()) + " dumped steps; R_eff = " + g(R));
  expect(attached_seen && same.detachments() == 1 && !same.attached(), "the pair jumped in and out exactly once");
  expect(err_exact <= o.tol_exact, "dumped q = F.n/(E* R^2) against the exact model at R_eff: max error " +
                                       g(err_exact) + " (normalized by max(|q|, F)) <= " + g(o.tol_exact));
  expect(err_same <= o.tol_same,
         "against the same model replayed (" + o.mat.model + "): max error " + g(err_same) + " <= " + g(o.tol_same));
  // The loop area's only discretization error is at the jumps, at most half a step times each jump (the
  // smooth parts are O(h^1.5)): the bound h (|q_landing| + |q_fold|).
  const adhroll::AsperityModel& m = same.bound();
  const double dw = m.dw(), tol = h * (std::fabs(m.landing().q_over_Estar_rho2) +
                                       std::fabs(m.withdrawal(m.c_l()).q_over_Estar_rho2));
  expect(std::fabs(area - dw) <= tol, "loop area " + g(area) + " against dw " + g(dw) + ": error " +
                                          g(std::fabs(area - dw)) + " <= the time-step bound " + g(tol));
  const double expected = dw * o.mat.E_e() * R * R * R;
  expect(std::fabs(o.loss - expected) <= 1e-13 * expected,
         "compute pair's cumulative loss " + g(o.loss) + " equals dw E* R_eff^3 = " + g(expected) + " to 1e-13");
}

// ---- pair-band: the pair is attached inside [c^l, c^r), split across ranks ----

struct BandOptions {
  std::string dump;
  PairMaterial mat;
  long long from_step = 0;
  bool need_split = false;
  double rho = 0, density = 0, c_max = 0;  // the rough pair, pressed to c_max (R units) before the band
};

/// The rough pair (--rho, --density) held in the band after a press to c_max: every frame's force against the
/// rough sphere pulled back from c_max (the withdrawal motion, which the reduced state holds exactly at rest).
void rough_band(const BandOptions& o, const std::vector<Frame>& frames) {
  const double R = pair_of(frames[0]).R, ER2 = o.mat.E_e() * R * R;
  const double gb = o.mat.W / (o.mat.P0 / o.mat.nktv2p * o.rho);
  const adhroll::AsperityTable table = adhroll::AsperityTable::embedded();
  const adhroll::RoughSphere sphere(
      adhroll::AsperityModel::bind(adhroll::ModelSource::table, table, gb, o.mat.p0_bar()),
      adhroll::SphereGeometry{o.rho / R, o.density * R * R});
  std::size_t n = 0, split = 0, in_band = 0;
  double err = 0, scale = 0;
  std::set<long long> procs;
  for (const Frame& f : frames) {
    if (f.step < o.from_step) continue;
    const Pair2 p = pair_of(f);
    const double c = p.c / R, q = p.q_on_1 / ER2;
    ++n;
    if (c >= sphere.c_l_over_R() && c < sphere.c_r_over_R() && q < 0) ++in_band;
    const double P = sphere.state(c, adhroll::Motion::withdrawal(o.c_max)).load_over_EstarR2;
    err = std::max(err, std::fabs(q - P));
    scale = std::max(scale, std::fabs(P));
    if (p.p1 != p.p2) ++split;
    procs.insert(p.p1);
    procs.insert(p.p2);
  }
  expect(n > 0 && in_band == n,
         std::to_string(in_band) + " of " + std::to_string(n) + " frames from step " + std::to_string(o.from_step) +
             " hold the rough pair attached in the band [c^l, c^r) = [" + g(sphere.c_l_over_R()) + ", " +
             g(sphere.c_r_over_R()) + ") R_eff with an adhesive force");
  // At rest the reduced state is exact for normal motion (docs/model.md §13): the style's state and the withdrawal
  // motion's integrals agree to the bound curves' accuracy (1e-10 of the load's scale; measured 6e-12).
  expect(err <= 1e-10 * scale, "the force is the rough sphere's pulled back from c_max = " + g(o.c_max) +
                                   " R: max difference " + g(err) + " <= 1e-10 x " + g(scale));
  if (o.need_split)
    expect(split > 0 && procs.size() >= 2, "the two atoms were owned by different ranks in " + std::to_string(split) +
                                               " frames (ranks seen: " + std::to_string(procs.size()) + ")");
}

void pair_band(const BandOptions& o) {
  const auto frames = read_dump(o.dump);
  if (o.rho > 0) return rough_band(o, frames);
  const Pair2 p0 = pair_of(frames[0]);
  Contact same(o.mat, p0.R, o.mat.model == "exact");
  const adhroll::AsperityModel& m = same.bound();
  std::size_t n = 0, split = 0, in_band = 0;
  double err = 0;
  std::set<long long> procs;
  for (const Frame& f : frames) {
    if (f.step < o.from_step) continue;
    const Pair2 p = pair_of(f);
    const double c = p.c / p.R, q = p.q_on_1 / (o.mat.E_e() * p.R * p.R);
    ++n;
    if (c >= m.c_l() && c < m.c_r() && q < 0) ++in_band;
    const adhroll::AsperityState w = m.withdrawal(c);
    err = std::max(err, std::fabs(q - w.q_over_Estar_rho2) / same.F());
    if (p.p1 != p.p2) ++split;
    procs.insert(p.p1);
    procs.insert(p.p2);
  }
  expect(n > 0 && in_band == n, std::to_string(in_band) + " of " + std::to_string(n) + " frames from step " +
                                    std::to_string(o.from_step) + " hold the pair attached in the band [c^l, c^r) = [" +
                                    g(m.c_l()) + ", " + g(m.c_r()) + ") R_eff with an adhesive force");
  // The run's table states are the unbound ones, the bound model's agree to the table's accuracy.
  expect(err <= 1e-7, "the force follows the withdrawal branch: max error " + g(err) + " (normalized by F) <= 1e-7");
  if (o.need_split)
    expect(split > 0 && procs.size() >= 2, "the two atoms were owned by different ranks in " + std::to_string(split) +
                                               " frames (ranks seen: " + std::to_string(procs.size()) + ")");
}

// ---- pair-detachments, pair-loss: the cumulative loss from per-contact output, every step ----

/// Reads a local dump (tag1 tag2 attached per entry, every step), from a file or "-" (stdin, e.g. a FIFO the
/// run writes), and writes every contact's detachment count ("tag1 tag2 count"), then a line
/// "attached N lost L": the contacts attached in the last frame and the attached contacts that left the output
/// without detaching.
void pair_detachments(const std::string& local, const std::string& out) {
  std::ifstream file;
  if (local != "-") file.open(local);
  std::istream& in = local == "-" ? std::cin : file;
  std::map<std::pair<long long, long long>, int> prev, now, detached;
  std::string line;
  long long frames = 0, lost = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) != 0) throw std::runtime_error("local dump: expected ITEM: TIMESTEP");
    std::getline(in, line);
    std::getline(in, line);  // ITEM: NUMBER OF ENTRIES
    std::getline(in, line);
    const long long n = std::stoll(line);
    for (int k = 0; k < 5; ++k) std::getline(in, line);  // ITEM: BOX BOUNDS, three bounds, ITEM: ENTRIES
    now.clear();
    for (long long e = 0; e < n; ++e) {
      std::getline(in, line);
      std::istringstream row(line);
      double a = 0, b = 0, att = 0;
      row >> a >> b >> att;
      const long long ta = static_cast<long long>(a), tb = static_cast<long long>(b);
      now[{std::min(ta, tb), std::max(ta, tb)}] = att != 0.0 ? 1 : 0;
    }
    for (const auto& [key, att] : prev) {
      if (!att) continue;
      const auto it = now.find(key);
      if (it == now.end())
        ++lost;  // an attached contact left the list without detaching
      else if (!it->second)
        ++detached[key];
    }
    std::swap(prev, now);
    ++frames;
  }
  long long attached = 0;
  for (const auto& kv : prev) attached += kv.second;
  std::ofstream o(out);
  for (const auto& [key, count] : detached) o << key.first << ' ' << key.second << ' ' << count << '\n';
  o << "attached " << attached << " lost " << lost << " frames " << frames << '\n';
}

struct LossOptions {
  std::string detachments, atoms;
  PairMaterial mat;
  double loss = 0, attached = -1;
  long long min_detachments = 1, min_frames = 2;
};

std::map<long long, double> radii_of(const std::string& path) {
  const auto frames = read_dump(path);
  std::map<long long, double> r;
  const Frame& f = frames.back();
  for (std::size_t row = 0; row < f.value.size(); ++row)
    r[static_cast<long long>(f.at(row, "id"))] = f.at(row, "radius");
  return r;
}

void pair_loss(const LossOptions& o) {
  const auto radii = radii_of(o.atoms);
  std::ifstream in(o.detachments);
  if (!in) throw std::runtime_error("cannot open " + o.detachments);
  long long events = 0, contacts = 0, attached = -1, lost = -1, frames = 0;
  double sum = 0;
  const auto table = adhroll::AsperityTable::embedded();
  for (std::string w; in >> w;) {
    if (w == "attached") {
      std::string l, f;
      in >> attached >> l >> lost >> f >> frames;
      break;
    }
    long long t2 = 0, count = 0;
    const long long t1 = std::stoll(w);
    in >> t2 >> count;
    const double r1 = radii.at(t1), r2 = radii.at(t2), R = r1 * r2 / (r1 + r2);
    const double dw = o.mat.model == "exact"
                          ? adhroll::ExactAsperity(adhroll::Material(o.mat.gamma_bar(R), o.mat.p0_bar())).dw()
                          : table.asperity(o.mat.gamma_bar(R), o.mat.p0_bar()).dw();
    sum += static_cast<double>(count) * dw * o.mat.E_e() * R * R * R;
    events += count;
    ++contacts;
  }
  expect(frames >= o.min_frames, std::to_string(frames) + " steps of per-contact output read");
  expect(lost == 0, std::to_string(lost) + " attached contacts left the neighbour lists without detaching");
  expect(events >= o.min_detachments, std::to_string(events) + " detachments of " + std::to_string(contacts) +
                                          " distinct contacts (at least " + std::to_string(o.min_detachments) + ")");
  // Two sums of the same positive terms in different orders (ranks, newton off halves) differ by at most
  // 2 (terms) eps sum.
  const double tol = 2.0 * static_cast<double>(events + 1) * kEps * sum;
  expect(std::fabs(o.loss - sum) <= tol,
         "compute pair's cumulative loss " + g(o.loss) + " against sum(detachments dw(R_eff) E* R_eff^3) = " + g(sum) +
             " from the per-contact output: difference " + g(std::fabs(o.loss - sum)) + " <= " + g(tol));
  if (o.attached >= 0)
    expect(static_cast<double>(attached) == o.attached, "attached contacts at the end: " + std::to_string(attached) +
                                                            " in the per-contact output, " + g(o.attached) +
                                                            " from compute pair");
}

// ---- pair-friction: damping and the tangential spring along a prescribed path ----

struct FrictionOptions {
  std::string dump;
  PairMaterial mat;
  double gn = 0, kt = 0, gt = 0, mu = 0, dt = 0;
};

struct V3 {
  double x = 0, y = 0, z = 0;
};
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }
V3 vec(const Frame& f, std::size_t row, const char* a, const char* b) {
  return {f.at(row, a), f.at(row, b), 0.0};  // the path lies in the x-y plane
}

void pair_friction(const FrictionOptions& o) {
  // The standard linear spring with history, Coulomb-limited (lammps/doc/pair_adhroll.rst): the elongation xi
  // is turned into the tangent plane at its length, grows by v_t dt, F_t = -k_t xi - g_t m_eff v_t, and at
  // |F_t| > mu |F_md + 2 F_c| it is scaled down to that and xi set to match. The normal force is the
  // Maugis-Dugdale force minus g_n m_eff v_n. Replayed here from the dumped positions and velocities.
  const auto frames = read_dump(o.dump);
  const Pair2 p0 = pair_of(frames[0]);
  Contact same(o.mat, p0.R, o.mat.model == "exact");
  const double ER2 = o.mat.E_e() * p0.R * p0.R;
  const double Fc = -same.bound().pull_off() * ER2;
  double err_n = 0, err_t = 0, scale = 0;
  std::size_t slipping = 0, sticking = 0, damped = 0;
  V3 xi;
  for (const Frame& f : frames) {
    const std::size_t i = f.row_of(1), j = f.row_of(2);
    const double mi = f.at(i, "mass"), mj = f.at(j, "mass"), meff = mi * mj / (mi + mj);
    const V3 d = vec(f, i, "x", "y") - vec(f, j, "x", "y");
    const double r = norm(d);
    const V3 n = (1.0 / r) * d;
    const double c = f.at(i, "radius") + f.at(j, "radius") - r;
    const double q = same.step(c / p0.R);
    if (!same.attached()) {
      xi = V3{};
      continue;
    }
    const V3 vr = vec(f, i, "vx", "vy") - vec(f, j, "vx", "vy");
    const double vn = dot(vr, n);
    const V3 vt = vr - vn * n;
    const double fmd = q * ER2, fn = fmd - o.gn * meff * vn;
    const double len0 = norm(xi);
    xi = xi - dot(xi, n) * n;
    if (norm(xi) > 0) xi = (len0 / norm(xi)) * xi;
    xi = xi + o.dt * vt;
    V3 ft = (-o.kt) * xi - (o.gt * meff) * vt;
    const double limit = o.mu * std::fabs(fmd + 2.0 * Fc);
    if (norm(ft) > limit && o.kt > 0) {
      ft = (limit / norm(ft)) * ft;
      xi = (-1.0 / o.kt) * (ft + (o.gt * meff) * vt);
      ++slipping;
    } else if (norm(ft) > 0) {
      ++sticking;
    }
    if (std::fabs(o.gn * meff * vn) > 0) ++damped;
    const V3 f1 = vec(f, i, "fx", "fy");
    const double f1n = dot(f1, n);
    const V3 f1t = f1 - f1n * n;
    scale = std::max(scale, std::max(std::fabs(fn), Fc));
    err_n = std::max(err_n, std::fabs(f1n - fn));
    err_t = std::max(err_t, norm(f1t - ft));
  }
  const bool plain = o.gn == 0 && o.kt == 0;  // no keyword: the force must be the normal MD force alone
  if (plain)
    expect(damped == 0 && sticking == 0 && slipping == 0, "no damping and no tangential force to replay");
  else
    expect(damped > 100 && sticking > 10 && slipping > 100,
           std::to_string(damped) + " damped steps, " + std::to_string(sticking) + " sticking and " +
               std::to_string(slipping) + " slipping tangential steps (at least 100, 10, 100)");
  // The dumped forces and the replay compute the same expressions in other orders: rounding only.
  expect(err_n <= 1e-12 * scale, "normal force F_md - g_n m_eff v_n: max difference " + g(err_n) + " <= 1e-12 x " +
                                     g(scale) + " (the largest of |F_n| and F_c)");
  expect(err_t <= 1e-12 * scale, "tangential force (spring, damping, Coulomb limit mu |F_n + 2 F_c|): max difference " +
                                     g(err_t) + " <= 1e-12 x " + g(scale));
}

// ---- close: two dumps agree atom by atom within a tolerance relative to each column's scale ----

struct CloseOptions {
  std::string a, b;
  std::vector<std::string> columns;
  double rel = 0;
};

void close(const CloseOptions& o) {
  const Frame A = read_dump(o.a).back(), B = read_dump(o.b).back();
  expect(A.step == B.step && A.value.size() == B.value.size(),
         "the last frames: step " + std::to_string(A.step) + ", " + std::to_string(A.value.size()) + " atoms");
  for (const std::string& col : o.columns) {
    double scale = 0, worst = 0;
    for (std::size_t r = 0; r < A.value.size(); ++r) scale = std::max(scale, std::fabs(A.at(r, col)));
    for (std::size_t r = 0; r < A.value.size(); ++r) {
      const long long id = static_cast<long long>(A.at(r, "id"));
      worst = std::max(worst, std::fabs(A.at(r, col) - B.at(B.row_of(id), col)));
    }
    expect(worst <= o.rel * scale, col + ": largest difference " + g(worst) + " = " + g(scale > 0 ? worst / scale : 0) +
                                       " of the column's largest value " + g(scale) + " (at most " + g(o.rel) + ")");
  }
}

// ---- pair-rough: a rough pair pressed, pulled back, rolled and pulled off, replayed on the library directly ----

struct RoughOptions {
  std::string dump;
  PairMaterial mat;
  double rho = 0, density = 0, dt = 0;
  long long roll_from = 0, steady_from = 0, roll_to = 0;  // the rolling phase (steps), its steady half
  double loss_pulled = 0, loss_steady = 0, loss_rolled = 0, loss = 0;
  double tol_force = 0, tol_moment = 0, tol_steady = 0, tol_transient = 0;
};

V3 v3(const Frame& f, std::size_t row, const char* a, const char* b, const char* c) {
  return {f.at(row, a), f.at(row, b), f.at(row, c)};
}

void pair_rough(const RoughOptions& o) {
  // The library's reduced contact state stepped directly at the pair's own geometry (the style binds its sphere
  // once per material and scales it), with the rolled distance R |(omega_1 - omega_2) x n| dt of each step and
  // the style's documented rule for a step where nothing moved (the state stands).
  const auto frames = read_dump(o.dump);
  const Pair2 p0 = pair_of(frames[0]);
  const double R = p0.R, E = o.mat.E_e(), ER2 = E * R * R, ER3 = ER2 * R;
  const double gb = o.mat.W / (o.mat.P0 / o.mat.nktv2p * o.rho);  // one asperity: W/(P0 RHO)
  const adhroll::AsperityTable table = adhroll::AsperityTable::embedded();
  const adhroll::AsperityModel m =
      o.mat.model == "exact" ? adhroll::AsperityModel::bind(adhroll::ModelSource::exact, gb, o.mat.p0_bar())
                             : adhroll::AsperityModel::bind(adhroll::ModelSource::table, table, gb, o.mat.p0_bar());
  const adhroll::RoughSphere sphere(m, adhroll::SphereGeometry{o.rho / R, o.density * R * R});
  adhroll::SphereContactHistory h;
  double c_prev = 0, lost = 0, lost_pulled = 0, lost_steady = 0, lost_rolled = 0, work_roll = 0, work_steady = 0;
  double fmax = 0, mmax = 0, err_f = 0, err_m = 0, err_opp = 0, M_end = 0, c_end = 0;
  std::size_t rolling_frames = 0, attached_frames = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    const Frame& f = frames[k];
    const std::size_t i = f.row_of(1), j = f.row_of(2);
    const Pair2 p = pair_of(f);
    const V3 nn = {1.0, 0.0, 0.0};  // the path lies on the x axis: the twist about it does not roll
    const V3 w1 = v3(f, i, "omegax", "omegay", "omegaz"), w2 = v3(f, j, "omegax", "omegay", "omegaz");
    const V3 w = w1 - w2, wt = w - dot(w, nn) * nn;
    const double ds = R * norm(wt) * o.dt;
    const bool touched = h.memory_over_R > 0 || h.memory_offset_over_R > 0 || h.band_length_over_R > 0;
    const adhroll::SphereContactStep st =
        touched && ds == 0.0 && p.c == c_prev ? sphere.contact_load(h) : sphere.step(h, p.c / R, ds / R);
    if (!(h.memory_over_R > 0 || h.memory_offset_over_R > 0 || h.band_length_over_R > 0)) h = {};
    c_prev = p.c;
    lost += st.dissipated_over_EstarR3 * ER3;
    if (f.step <= o.roll_from) lost_pulled = lost;
    if (f.step <= o.steady_from) lost_steady = lost;
    if (f.step <= o.roll_to) lost_rolled = lost;
    // The force on atom 1 along n (from 2 to 1) and the torques: -M w/|w| on 1 and +M w/|w| on 2 while the spin
    // is far beyond what one step's torque could stop (the rule's full moment).
    const double P = st.load_over_EstarR2 * ER2, M = st.moment_over_EstarR3 * ER3;
    const V3 t1 = v3(f, i, "tqx", "tqy", "tqz"), t2 = v3(f, j, "tqx", "tqy", "tqz");
    const V3 expect_t = norm(wt) > 0 ? (-M / norm(wt)) * wt : V3{};
    fmax = std::max(fmax, std::fabs(P));
    mmax = std::max(mmax, M);
    err_f = std::max(err_f, std::fabs(p.q_on_1 - P));
    err_m = std::max(err_m, norm(t1 - expect_t));
    err_opp = std::max(err_opp, norm(t1 + t2));
    if (M > 0) ++rolling_frames;
    if (h.memory_over_R > 0) ++attached_frames;
    if (f.step > o.roll_from && f.step <= o.roll_to) {
      const double power = -(dot(t1, w1) + dot(t2, w2));  // the rate of work against the rolling torques
      work_roll += power * o.dt;
      if (f.step > o.steady_from) work_steady += power * o.dt;
    }
    if (f.step == o.roll_to) {
      M_end = norm(t1);
      c_end = p.c;
    }
  }
  expect(rolling_frames > 100 && attached_frames > rolling_frames && h.memory_over_R == 0,
         std::to_string(attached_frames) + " attached and " + std::to_string(rolling_frames) +
             " rolling steps; detached at the end (R_eff = " + g(R) + ", RHO/R = " + g(o.rho / R) + ")");
  // The style and the replay evaluate the same state at the same c: rounding only (the style keeps the state in
  // lengths, the replay in R units).
  expect(err_f <= o.tol_force * fmax,
         "normal force P E* R^2 against the library's reduced state stepped directly: max "
         "difference " +
             g(err_f) + " <= " + g(o.tol_force) + " x max |P| " + g(fmax));
  expect(err_m <= o.tol_moment * mmax, "torque on sphere 1 = -M w/|w| (the rule's full moment): max difference " +
                                           g(err_m) + " <= " + g(o.tol_moment) + " x max M " + g(mmax));
  expect(err_opp <= o.tol_moment * mmax, "torques on the two spheres equal and opposite: max |t1 + t2| " + g(err_opp));
  // At the end of the rolling the memory is the steady crescent: its moment is the rolling sphere's at that c.
  const double M_steady = sphere.state(c_end / R, adhroll::Motion::rolling()).moment_over_EstarR3 * ER3;
  expect(std::fabs(M_end - M_steady) <= o.tol_steady * M_steady,
         "steady rolling at c = " + g(c_end / R) + " R: |torque| " + g(M_end) + " against RoughSphere::state's M " +
             g(M_steady) + ": relative difference " + g(std::fabs(M_end - M_steady) / M_steady) +
             " <= " + g(o.tol_steady));
  // Energy: compute pair's loss is the replay's, phase by phase (rounding of sums of a few thousand terms), and
  // the work against the rolling torque is the energy dissipated while rolling: exactly per step in steady rolling
  // (docs/model.md §13), within the memory's build-up over the whole rolling phase.
  const double tol_sum = 1e-12;
  const std::pair<double, double> phases[] = {
      {o.loss_pulled, lost_pulled}, {o.loss_steady, lost_steady}, {o.loss_rolled, lost_rolled}, {o.loss, lost}};
  for (const auto& [style, replay] : phases)
    expect(std::fabs(style - replay) <= tol_sum * replay,
           "compute pair's cumulative loss " + g(style) + " against the replay's " + g(replay) + " (to 1e-12)");
  const double d_steady = o.loss_rolled - o.loss_steady, d_roll = o.loss_rolled - o.loss_pulled;
  expect(std::fabs(work_steady - d_steady) <= o.tol_steady * d_steady,
         "steady rolling: work against the rolling torque " + g(work_steady) + " against the loss " + g(d_steady) +
             ": relative difference " + g(std::fabs(work_steady - d_steady) / d_steady) + " <= " + g(o.tol_steady));
  expect(std::fabs(work_roll - d_roll) <= o.tol_transient * d_roll,
         "the whole rolling phase: work " + g(work_roll) + " against the loss " + g(d_roll) + ": relative difference " +
             g(std::fabs(work_roll - d_roll) / d_roll) + " <= " + g(o.tol_transient));
}

// ---- pair-spin-stop: a rough pair's relative spin slowed by the rolling torques until it stops ----

void pair_spin_stop(const std::string& dump, bool other_torques) {
  const auto frames = read_dump(dump);
  const auto inertia = [](const Frame& f, std::size_t row) {
    return 0.4 * f.at(row, "mass") * f.at(row, "radius") * f.at(row, "radius");  // solid spheres
  };
  const Frame& f0 = frames.front();
  const std::size_t a = f0.row_of(1), b = f0.row_of(2);
  const double I1 = inertia(f0, a), I2 = inertia(f0, b);
  const double w0 = f0.at(a, "omegaz") - f0.at(b, "omegaz");
  const double L0 = I1 * f0.at(a, "omegaz") + I2 * f0.at(b, "omegaz");
  double w_prev = w0, grew = 0, most_negative = 0, L_err = 0, w1_stop = 0;
  long long stopped_at = -1;
  for (const Frame& f : frames) {
    const std::size_t i = f.row_of(1), j = f.row_of(2);
    const double w = f.at(i, "omegaz") - f.at(j, "omegaz");
    grew = std::max(grew, w - w_prev);
    most_negative = std::min(most_negative, w);
    L_err = std::max(L_err, std::fabs(I1 * f.at(i, "omegaz") + I2 * f.at(j, "omegaz") - L0));
    // Stopped: within rounding of w0 (the two spins are each about w0, their difference cancels to 1e-12 of it).
    if (std::fabs(w) <= 1e-12 * w0) {
      if (stopped_at < 0) {
        stopped_at = f.step;
        w1_stop = f.at(i, "omegaz");
      }
    } else {
      stopped_at = -1;
    }
    w_prev = w;
  }
  expect(w0 > 0 && stopped_at > 100 && stopped_at < frames.back().step,
         "the relative spin " + g(w0) + " stopped at step " + std::to_string(stopped_at) +
             " and stayed stopped to step " + std::to_string(frames.back().step) + " (|w| <= 1e-12 w0)");
  // Never reversed, and without other torques never grew: rounding of the two spins' difference only (1e-12 w0).
  // (Other torques may speed it up while it rolls: only the rolling torque is bounded by M.)
  expect(most_negative >= -1e-12 * w0 && (other_torques || grew <= 1e-12 * w0),
         "never reversed (least " + g(most_negative) + ")" +
             (other_torques ? std::string() : " and never grew (most " + g(grew) + ")") + " beyond 1e-12 w0");
  if (other_torques) {  // held at rest while other torques (below M) change both spins
    const double w1_end = frames.back().at(frames.back().row_of(1), "omegaz");
    expect(std::fabs(w1_end - w1_stop) > 1e-2 * w0, "held at rest under the other torques: sphere 1's spin went from " +
                                                        g(w1_stop) + " to " + g(w1_end) +
                                                        " meanwhile (by more than 1e-2 w0)");
    return;
  }
  // Equal and opposite torques: the angular momentum about z is kept, to the integration's rounding.
  expect(L_err <= 1e-12 * std::fabs(L0),
         "angular momentum I1 w1 + I2 w2 kept: largest change " + g(L_err) + " <= 1e-12 x " + g(std::fabs(L0)));
}
}  // namespace

std::function<void()> add_pair_checks(CLI::App& app) {
  auto co = std::make_shared<CycleOptions>();
  auto* c = app.add_subcommand("pair-cycle", "two spheres (pair_style adhroll) through one cycle");
  c->add_option("--dump", co->dump)->required();
  co->mat.add(*c);
  c->add_option("--tol-exact", co->tol_exact)->required();
  c->add_option("--exact-every", co->exact_every, "compare with the exact model at every N-th frame (default 1)")
      ->check(CLI::PositiveNumber);
  c->add_option("--tol-same", co->tol_same)->required();
  c->add_option("--loss", co->loss)->required();

  auto bo = std::make_shared<BandOptions>();
  auto* b = app.add_subcommand("pair-band", "a pair attached inside the hysteresis band");
  b->add_option("--dump", bo->dump)->required();
  bo->mat.add(*b);
  b->add_option("--from-step", bo->from_step);
  b->add_flag("--need-split", bo->need_split, "the two atoms must have been on different ranks");
  b->add_option("--rho", bo->rho, "rough: RHO");
  b->add_option("--density", bo->density, "rough: DENSITY");
  b->add_option("--c-max", bo->c_max, "rough: the deepest press before the band, c/R");

  auto dlocal = std::make_shared<std::string>("-"), dout = std::make_shared<std::string>();
  auto* dt = app.add_subcommand("pair-detachments", "every contact's detachments from per-contact output");
  dt->add_option("--local", *dlocal, "the local dump (tag1 tag2 attached every step; - for stdin)");
  dt->add_option("--out", *dout)->required();

  auto lo = std::make_shared<LossOptions>();
  auto* l = app.add_subcommand("pair-loss", "cumulative loss against the detachments pair-detachments counted");
  l->add_option("--detachments", lo->detachments)->required();
  l->add_option("--atoms", lo->atoms, "an atom dump with id and radius")->required();
  lo->mat.add(*l);
  l->add_option("--loss", lo->loss)->required();
  l->add_option("--attached", lo->attached);
  l->add_option("--min-detachments", lo->min_detachments);
  l->add_option("--min-frames", lo->min_frames);

  auto fo = std::make_shared<FrictionOptions>();
  auto* fr = app.add_subcommand("pair-friction", "damping and the tangential spring along a prescribed path");
  fr->add_option("--dump", fo->dump)->required();
  fo->mat.add(*fr);
  fr->add_option("--damping", fo->gn)->required();
  fr->add_option("--kt", fo->kt)->required();
  fr->add_option("--gt", fo->gt)->required();
  fr->add_option("--mu", fo->mu)->required();
  fr->add_option("--dt", fo->dt)->required();

  auto ro = std::make_shared<RoughOptions>();
  auto* rg = app.add_subcommand("pair-rough", "a rough pair pressed, pulled, rolled and pulled off");
  rg->add_option("--dump", ro->dump)->required();
  ro->mat.add(*rg);
  rg->add_option("--rho", ro->rho)->required();
  rg->add_option("--density", ro->density)->required();
  rg->add_option("--dt", ro->dt)->required();
  rg->add_option("--roll-from", ro->roll_from)->required();
  rg->add_option("--steady-from", ro->steady_from)->required();
  rg->add_option("--roll-to", ro->roll_to)->required();
  rg->add_option("--loss-pulled", ro->loss_pulled)->required();
  rg->add_option("--loss-steady", ro->loss_steady)->required();
  rg->add_option("--loss-rolled", ro->loss_rolled)->required();
  rg->add_option("--loss", ro->loss)->required();
  rg->add_option("--tol-force", ro->tol_force)->required();
  rg->add_option("--tol-moment", ro->tol_moment)->required();
  rg->add_option("--tol-steady", ro->tol_steady)->required();
  rg->add_option("--tol-transient", ro->tol_transient)->required();

  auto stop_dump = std::make_shared<std::string>();
  auto stop_other = std::make_shared<bool>(false);
  auto* sp = app.add_subcommand("pair-spin-stop", "a rough pair's relative spin slowed until it stops");
  sp->add_option("--dump", *stop_dump)->required();
  sp->add_flag("--other-torques", *stop_other, "other torques act: held at rest under them, no angular momentum check");

  auto so = std::make_shared<CloseOptions>();
  auto* s = app.add_subcommand("close", "two dumps' last frames agree within a relative tolerance");
  s->add_option("--a", so->a)->required();
  s->add_option("--b", so->b)->required();
  s->add_option("--columns", so->columns)->required();
  s->add_option("--rel", so->rel, "tolerance relative to the column's largest |value|")->required();

  return [=] {
    if (*c) pair_cycle(*co);
    if (*b) pair_band(*bo);
    if (*dt) pair_detachments(*dlocal, *dout);
    if (*l) pair_loss(*lo);
    if (*s) close(*so);
    if (*fr) pair_friction(*fo);
    if (*rg) pair_rough(*ro);
    if (*sp) pair_spin_stop(*stop_dump, *stop_other);
  };
}

}  // namespace adhroll_check
