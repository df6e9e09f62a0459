// pair_style adhroll (pair_adhroll.h; lammps/doc/pair_adhroll.rst documents the commands, units and output).
//
// Per listed pair i, j of radii r_i, r_j: R = r_i r_j/(r_i + r_j) (the Derjaguin effective radius of two
// spheres), c = r_i + r_j - |x_i - x_j|, and in rho units (rho = R) the contact is one Maugis-Dugdale asperity
// with gammabar = W/(P0 R) and p0bar = P0/E* (docs/model.md §2; P0 and E* as energy/volume, i.e. LAMMPS's
// pressure divided by force->nktv2p). The hysteresis rule is adhroll::step's (docs/model.md §4): a detached
// contact follows the approach branch (nothing until c >= c^r = -W/P0), an attached one the withdrawal branch
// (the stable state until c < c^l, then it detaches, dissipating dw E* R^3, docs/model.md §5). The normal
// force q E* R^2 acts along the line of centres (q > 0 pushes the spheres apart).
//
// Every contact has its own R, so nothing is bound per contact: table states come from the table's unbound
// evaluation, each contact's material located on the table once (AsperityTable::locate, kept per listed pair while
// the neighbour list stands, with the lambda stencil's sum of its last octave) and its states
// AsperityTable::state(branch, located, c), and `model exact` keeps a bounded cache of exact models per type pair
// keyed by R. A model is bound only where a scalar is needed: at a detachment (dw), at a jump-in with a tangential
// spring (the pull-off force), and at init (the reach of the neighbour lists).
//
// With `rough RHO DENSITY` the contact is the rough sphere (docs/model.md §12-13): bound once per type pair
// (bind_rough) and scaled to each contact's R, its reduced state kept in the contact's record (rough_step); the
// rolling-resistance moments are applied by the history fix once every other torque is known.
#include "pair_adhroll.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include <adhroll/error.hpp>
#include <adhroll/material.hpp>
#include <adhroll/model.hpp>

#include "fix_adhroll_pair_history.h"
#include "neigh_list.h"
#include "neighbor.h"

using namespace LAMMPS_NS;
using adhroll_lammps::num;

namespace {
const char* const kStyle = "pair_style adhroll";
constexpr int kFc = 3;     // extra entry: the pull-off force |min q| E* R^2 (with a tangential spring)
constexpr int kRough = 4;  // extra entries 4-7: the rough contact's K, X, L and c (SphereContactHistory, lengths)
// The geometry the rough sphere is bound with; each contact takes its own (RHO/R_eff, DENSITY R_eff^2) from it
// by with_geometry, which recomputes nothing (docs/model.md §12, "Scaling").
constexpr double kBoundRhoOverR = 0.5;
}  // namespace

struct PairAdhroll::Model {
  /// Per type pair, exact models keyed by R (model exact only).
  std::vector<adhroll_lammps::RadiusCache<adhroll::ExactAsperity>> exact;
  /// Per type pair, Lennard-Jones models keyed by R (law lj only; table or exact).
  std::vector<adhroll_lammps::RadiusCache<adhroll::LJAsperity>> lj;
};

PairAdhroll::PairAdhroll(LAMMPS* lmp) : Pair(lmp) {
  single_enable = 1;
  single_extra = 3;  // compute pair/local p1, p2, p3: c, attached, normal force
  svector = new double[single_extra];
  nextra = 2;  // compute pair adhroll: [1] cumulative loss, [2] attached contacts
  pvector = new double[nextra]();
  restartinfo = 1;
  no_virial_fdotr_compute = 1;
  finitecutflag = 1;
  model_ = std::make_unique<Model>();
}

PairAdhroll::~PairAdhroll() {
  delete[] svector;
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  if (history_ != nullptr && modify->find_fix(FixAdhrollPairHistory::id_name) >= 0)
    modify->delete_fix(FixAdhrollPairHistory::id_name);
}

void PairAdhroll::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) setflag[i][j] = 0;
  coeff_.assign(static_cast<std::size_t>(n + 1) * (n + 1), Coeff{});
  derived_.assign(coeff_.size(), Derived{});
}

// ---- commands ----

void PairAdhroll::settings(int narg, char** arg) {
  adhroll_lammps::ArgReader args(lmp, kStyle, narg, arg, 0);
  options_ = adhroll_lammps::ModelOptions{};
  while (!args.done()) {
    const std::string key = args.word("a keyword");
    if (!options_.parse(key, args))
      args.fail("unknown keyword '" + key + "' (expected law, model, table, fallback or cache)");
  }
  if (options_.exact && !options_.table_path.empty()) args.fail("'table FILE' cannot be used with 'model exact'");
  tables_ = {};
}

PairAdhroll::Coeff PairAdhroll::parse_coeff(int narg, char** arg, int first) const {
  const std::string cmd = std::string("pair_coeff ") + arg[0] + " " + arg[1];
  adhroll_lammps::ArgReader args(lmp, cmd, narg, arg, first);
  Coeff c;
  bool youngs = false, poisson = false, modulus = false;
  while (!args.done()) {
    const std::string key = args.word("a keyword");
    if (key == "work") {
      c.work = args.positive("work W (energy/area)");
    } else if (key == "cohesion") {
      c.cohesion = args.positive("cohesion P0 (pressure)");
    } else if (key == "modulus") {
      c.modulus = args.positive("modulus ESTAR (pressure)");
      modulus = true;
    } else if (key == "youngs") {
      c.youngs = args.positive("youngs E (Young's modulus, pressure)");
      youngs = true;
    } else if (key == "poisson") {
      c.poisson = args.number("poisson NU (Poisson's ratio)");
      if (!(c.poisson > -1.0 && c.poisson < 0.5))
        args.fail("poisson NU = " + num(c.poisson) + " is invalid: it must be in (-1, 0.5)");
      poisson = true;
    } else if (key == "damping") {
      c.damping = args.number("damping GN (normal damping, 1/time)");
      if (!(c.damping >= 0.0)) args.fail("damping GN = " + num(c.damping) + " is invalid: it must be >= 0");
    } else if (key == "tangential") {
      c.kt = args.positive("tangential KT (tangential stiffness, force/length)");
      c.gammat = args.number("tangential GT (tangential damping, 1/time)");
      if (!(c.gammat >= 0.0)) args.fail("tangential GT = " + num(c.gammat) + " is invalid: it must be >= 0");
      c.mu = args.number("tangential MU (friction coefficient)");
      if (!(c.mu >= 0.0)) args.fail("tangential MU = " + num(c.mu) + " is invalid: it must be >= 0");
    } else if (key == "rough") {
      c.rho = args.positive("rough RHO (asperity tip radius, length)");
      c.density = args.positive("rough DENSITY (asperities per unit area)");
    } else {
      args.fail("unknown keyword '" + key +
                "' (expected work, cohesion, modulus, youngs, poisson, damping, tangential or rough)");
    }
  }
  if (!(c.work > 0)) args.fail("missing 'work W' (work of adhesion, energy/area)");
  if (!(c.cohesion > 0)) args.fail("missing 'cohesion P0' (Dugdale cohesive stress, pressure)");
  if (modulus && (youngs || poisson)) args.fail("give either 'modulus ESTAR' or 'youngs E poisson NU', not both");
  if (youngs != poisson) args.fail("'youngs E' and 'poisson NU' go together");
  if (!modulus && !youngs) args.fail("missing 'modulus ESTAR' or 'youngs E poisson NU' (contact modulus, pressure)");
  if (youngs) c.modulus = c.youngs / (2.0 * (1.0 - c.poisson * c.poisson));  // two spheres of one material
  c.set = 1;
  return c;
}

void PairAdhroll::coeff(int narg, char** arg) {
  if (narg < 2)
    error->all(FLERR, std::string("pair_coeff (pair_style adhroll): expected I J work W cohesion P0 modulus ESTAR"));
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  const Coeff c = parse_coeff(narg, arg, 2);
  for (int i = ilo; i <= ihi; ++i)
    for (int j = std::max(jlo, i); j <= jhi; ++j) {
      coeff_[index(i, j)] = coeff_[index(j, i)] = c;
      setflag[i][j] = 1;
    }
}

PairAdhroll::Coeff PairAdhroll::mix(const Coeff& a, const Coeff& b) const {
  // LAMMPS's granular convention: geometric means, and the contact modulus of two materials
  // 1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b, i.e. 1/E* = 1/(2 E*_aa) + 1/(2 E*_bb).
  Coeff c;
  c.set = 2;
  c.work = std::sqrt(a.work * b.work);
  c.cohesion = std::sqrt(a.cohesion * b.cohesion);
  c.modulus = 1.0 / (0.5 / a.modulus + 0.5 / b.modulus);
  c.damping = std::sqrt(a.damping * b.damping);
  c.kt = std::sqrt(a.kt * b.kt);
  c.gammat = std::sqrt(a.gammat * b.gammat);
  c.mu = std::sqrt(a.mu * b.mu);
  c.rho = std::sqrt(a.rho * b.rho);  // rough only if both are (0 otherwise)
  c.density = std::sqrt(a.density * b.density);
  return c;
}

void PairAdhroll::radius_bounds() {
  const int n = atom->ntypes;
  // [0, n]: the largest radius per type; [n + 1, 2n + 1]: minus the smallest (both reduced with MPI_MAX).
  std::vector<double> mine(2 * (n + 1), 0.0), all(mine.size());
  for (int t = 0; t <= n; ++t) mine[n + 1 + t] = -std::numeric_limits<double>::max();
  for (int i = 0; i < atom->nlocal; ++i) {
    const int t = atom->type[i];
    mine[t] = std::max(mine[t], atom->radius[i]);
    mine[n + 1 + t] = std::max(mine[n + 1 + t], -atom->radius[i]);  // max of -r: the smallest radius
  }
  MPI_Allreduce(mine.data(), all.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_MAX, world);
  rmax_.assign(all.begin(), all.begin() + n + 1);
  rmin_.resize(n + 1);
  for (int t = 0; t <= n; ++t) rmin_[t] = -all[n + 1 + t];
}

void PairAdhroll::init_style() {
  if (!atom->sphere_flag)
    error->all(FLERR, std::string(kStyle) + ": requires atom_style sphere (radius, mass, omega, torque per atom)");
  if (!comm->ghost_velocity)
    error->all(FLERR, std::string(kStyle) + ": requires ghost-atom velocities: add 'comm_modify vel yes'");
  if (std::strncmp(update->integrate_style, "respa", 5) == 0)
    error->all(FLERR, std::string(kStyle) + " does not support run_style respa");
  neighbor->request(this, instance_me);

  const int ifix = modify->find_fix(FixAdhrollPairHistory::id_name);
  if (ifix >= 0)
    history_ = static_cast<FixAdhrollPairHistory*>(modify->fix[ifix]);
  else
    history_ = static_cast<FixAdhrollPairHistory*>(
        modify->add_fix(std::string(FixAdhrollPairHistory::id_name) + " all ADHROLL/PAIR/HISTORY"));

  if (!options_.exact && !tables_.md && !tables_.lj) tables_ = adhroll_lammps::open_tables(lmp, kStyle, options_);
  const std::size_t n = coeff_.size();
  const bool lj = options_.lennard_jones();
  model_->exact.assign(options_.exact && !lj ? n : 0,
                       adhroll_lammps::RadiusCache<adhroll::ExactAsperity>(options_.cache_capacity));
  model_->lj.assign(lj ? n : 0, adhroll_lammps::RadiusCache<adhroll::LJAsperity>(options_.cache_capacity));
  radius_bounds();
  spheres_.clear();
  spheres_.resize(n);
  any_tangential_ = any_rough_ = false;
}

void PairAdhroll::init_list(int /*id*/, NeighList* ptr) {
  list = ptr;
  history_->set_list(ptr);
}

double PairAdhroll::gamma_bar(int it, int jt, double R) const {
  return coeff_[index(it, jt)].work / (derived_[index(it, jt)].cohesion_e * R);
}

double PairAdhroll::reach(int it, int jt, double R_max, double R_min) {
  // -c^l grows with R for every lambda (the DMT end tends to W/P0, the JKR end grows like R^(1/3)); the maximum
  // is taken over a log grid of the pair's radii all the same, so that the lists never depend on that. Under
  // Lennard-Jones every threshold lies inside the tail's cut, jump_in (c^l >= c_cut): the cut is the reach.
  const Derived& d = derived_[index(it, jt)];
  double most = d.jump_in;
  if (options_.lennard_jones()) return most;
  const int n = 17;
  for (int k = 0; k < n; ++k) {
    const double R = R_min * std::pow(R_max / R_min, n == 1 ? 1.0 : static_cast<double>(k) / (n - 1));
    most = std::max(most, -tables_.bind(options_, gamma_bar(it, jt, R), d.p0_bar).c_l() * R);
  }
  return most;
}

double PairAdhroll::init_one(int i, int j) {
  if (!setflag[i][j]) {
    if (!setflag[i][i] || !setflag[j][j])
      error->all(FLERR, "pair_coeff " + std::to_string(i) + " " + std::to_string(j) +
                            " (pair_style adhroll) is not set, and cannot be mixed without pair_coeff " +
                            std::to_string(i) + " " + std::to_string(i) + " and " + std::to_string(j) + " " +
                            std::to_string(j));
    coeff_[index(i, j)] = coeff_[index(j, i)] = mix(coeff_[index(i, i)], coeff_[index(j, j)]);
  }
  const Coeff& c = coeff_[index(i, j)];
  Derived d;
  d.cohesion_e = c.cohesion / force->nktv2p;
  d.modulus_e = c.modulus / force->nktv2p;
  d.p0_bar = c.cohesion / c.modulus;
  d.work_over_cohesion = c.work / d.cohesion_e;
  d.jump_in = adhroll_lammps::free_beyond(options_, c.work, d.cohesion_e);  // the same for every R
  d.tangential = c.kt > 0.0;
  d.rough = c.rho > 0.0;
  any_tangential_ = any_tangential_ || d.tangential;
  any_rough_ = any_rough_ || d.rough;
  history_->set_rolling(any_rough_);
  derived_[index(i, j)] = derived_[index(j, i)] = d;

  const std::string who = "pair_coeff " + std::to_string(i) + " " + std::to_string(j);
  if (rmax_[i] <= 0.0 || rmax_[j] <= 0.0) return d.jump_in;  // no atoms of a type yet: nothing to reach
  const double R_max = rmax_[i] * rmax_[j] / (rmax_[i] + rmax_[j]);
  const double R_min = rmin_[i] * rmin_[j] / (rmin_[i] + rmin_[j]);
  if (!(R_min > 0.0))
    error->all(FLERR, std::string(kStyle) + ": atoms of type " + std::to_string(rmin_[i] > 0 ? j : i) +
                          " have radius " + num(std::min(rmin_[i], rmin_[j])) + ": every atom must have a radius > 0");
  if (!d.rough)  // mu grows with R: the smallest and the largest effective radii bound its range
    for (const double R : {R_min, R_max})
      if (const std::string why = adhroll_lammps::outside_lj_table(options_, tables_, gamma_bar(i, j, R), d.p0_bar);
          !why.empty())
        error->all(FLERR, who + ": the effective radius " + num(R) + " gives " + why +
                              "; use 'pair_style adhroll law lj fallback exact' or 'law lj model exact'");
  if (!d.rough && tables_.md && options_.source() == adhroll::ModelSource::table) {
    const adhroll::TableDomain& dom = tables_.md->domain();
    const double g_hi = gamma_bar(i, j, R_min), g_lo = gamma_bar(i, j, R_max);
    if (!(d.p0_bar >= dom.p0_bar_min && d.p0_bar <= dom.p0_bar_max))
      error->all(FLERR, who + ": cohesion/modulus = P0/ESTAR = " + num(d.p0_bar) +
                            " is outside the table's domain p0/E* in [" + num(dom.p0_bar_min) + ", " +
                            num(dom.p0_bar_max) + "]; use 'pair_style adhroll model exact'");
    if (!(g_lo >= dom.gamma_bar_min && g_hi <= dom.gamma_bar_max))
      error->all(FLERR, who + ": effective radii from " + num(R_min) + " to " + num(R_max) + " give W/(P0 R) from " +
                            num(g_lo) + " to " + num(g_hi) + ", outside the table's domain [" + num(dom.gamma_bar_min) +
                            ", " + num(dom.gamma_bar_max) + "] (effective radii from " +
                            num(c.work / (d.cohesion_e * dom.gamma_bar_max)) + " to " +
                            num(c.work / (d.cohesion_e * dom.gamma_bar_min)) +
                            "); use 'pair_style adhroll model exact'");
  }
  if (d.rough) {
    d.reach = bind_rough(i, j, R_min);
  } else {
    try {
      d.reach = reach(i, j, R_max, R_min);
    } catch (const std::exception& e) {
      error->all(FLERR, who + ": " + e.what());
    }
  }
  derived_[index(i, j)] = derived_[index(j, i)] = d;
  // Contacts reach beyond touching by up to d.reach; the lists must find every pair that far apart.
  return rmax_[i] + rmax_[j] + d.reach;
}

double PairAdhroll::bind_rough(int it, int jt, double R_min) {
  const Coeff& c = coeff_[index(it, jt)];
  const Derived& d = derived_[index(it, jt)];
  const std::string who = "pair_coeff " + std::to_string(it) + " " + std::to_string(jt);
  if (!(c.rho < R_min))
    error->all(FLERR, who + ": rough RHO = " + num(c.rho) + " is not below the effective radius R_eff = " + num(R_min) +
                          " of the pair's smallest atoms (types " + std::to_string(it) + " and " + std::to_string(jt) +
                          "): the asperities' tip radius must be in (0, R_eff)");
  try {
    // One asperity of tip radius RHO: gammabar = W/(P0 RHO), p0bar = P0/E* (docs/model.md §2), the same for every
    // contact of the pair, so that the sphere is bound once.
    const double gb = c.work / (d.cohesion_e * c.rho);
    const adhroll::AsperityModel m = tables_.bind(options_, gb, d.p0_bar);
    spheres_[index(it, jt)] = spheres_[index(jt, it)] = std::make_shared<const adhroll::RoughSphere>(
        m, adhroll::SphereGeometry{kBoundRhoOverR, c.density * (c.rho / kBoundRhoOverR) * (c.rho / kBoundRhoOverR)});
  } catch (const std::exception& e) {
    error->all(FLERR, who + ": rough RHO = " + num(c.rho) + " DENSITY = " + num(c.density) + ": " + e.what());
  }
  // The asperities jump out at the asperity's c^l: the same separation for every R_eff (rho units scale).
  return -spheres_[index(it, jt)]->c_l_over_R() * c.rho / kBoundRhoOverR;
}

// ---- forces ----

double PairAdhroll::rough_step(int i, int j, int jj, int it, int jt, double R, double c, const double n[3],
                               double share, bool& attached) {
  const Coeff& cf = coeff_[index(it, jt)];
  const Derived& d = derived_[index(it, jt)];
  const adhroll::RoughSphere* bound = spheres_[index(it, jt)].get();
  if (bound == nullptr)
    fail_pair(i, j, c,
              "no rough sphere was bound for their types (no such atoms when the run started): start a new run");
  const adhroll::RoughSphere sphere = bound->with_geometry({cf.rho / R, cf.density * R * R});
  double* ex = history_->extra(i, jj) + kRough;
  adhroll::SphereContactHistory h{ex[0] / R, ex[1] / R, ex[2] / R, ex[3] / R};
  const bool touched = ex[0] > 0.0 || ex[1] > 0.0 || ex[2] > 0.0;
  // The rolled distance of the step: the relative rolling velocity R_eff (omega_i - omega_j) x n (the standard
  // granular rolling displacement rate; the twist about n does not roll) over one time step. None while LAMMPS
  // sets up a run (the forces of the same positions again).
  double** omega = atom->omega;
  double w[3];
  for (int a = 0; a < 3; ++a) w[a] = omega[i][a] - omega[j][a];
  const double wn = w[0] * n[0] + w[1] * n[1] + w[2] * n[2];
  double w2 = 0.0;
  for (int a = 0; a < 3; ++a) w2 += (w[a] - wn * n[a]) * (w[a] - wn * n[a]);
  const double ds = update->setupflag ? 0.0 : R * std::sqrt(w2) * update->dt;
  // Nothing moved: the state stands, with the moment that holds the contact at rest (a step of ds = 0 would
  // take it for a normal motion, docs/model.md §13).
  const adhroll::SphereContactStep st =
      touched && ds == 0.0 && c == ex[3] ? sphere.contact_load(h) : sphere.step(h, c / R, ds / R);
  attached = h.memory_over_R > 0.0 || h.memory_offset_over_R > 0.0 || h.band_length_over_R > 0.0;
  ex[0] = attached ? h.memory_over_R * R : 0.0;
  ex[1] = attached ? h.memory_offset_over_R * R : 0.0;
  ex[2] = attached ? h.band_length_over_R * R : 0.0;
  ex[3] = attached ? c : 0.0;
  const double ER3 = d.modulus_e * R * R * R;
  history_->loss() += share * st.dissipated_over_EstarR3 * ER3;  // docs/model.md §13: dw per jump-out
  const double M = st.moment_over_EstarR3 * ER3;
  if (attached && M > 0.0) {
    FixAdhrollPairHistory::Roll roll;
    roll.i = i;
    roll.j = j;
    roll.M = M;
    for (int a = 0; a < 3; ++a) roll.n[a] = n[a];
    history_->rolls().push_back(roll);
  }
  return st.load_over_EstarR2 * d.modulus_e * R * R;  // P E* R_eff^2, > 0 pushes them apart
}

double PairAdhroll::loss_per_cycle(int it, int jt, double R) {
  const Derived& d = derived_[index(it, jt)];
  const double g = gamma_bar(it, jt, R);
  double dw;
  if (options_.exact)
    dw =
        model_->exact[index(it, jt)]
            .get(R, [&](double r) { return adhroll::ExactAsperity(adhroll::Material(gamma_bar(it, jt, r), d.p0_bar)); })
            .dw();
  else
    dw = tables_.bind(options_, g, d.p0_bar).dw();
  return dw * d.modulus_e * R * R * R;  // docs/model.md §5: dw in E* rho^3
}

const adhroll::LJAsperity& PairAdhroll::lj_model(int it, int jt, double R) {
  return model_->lj[index(it, jt)].get(R, [&](double r) {
    return *tables_.bind(options_, gamma_bar(it, jt, r), derived_[index(it, jt)].p0_bar).lj_model();
  });
}

double PairAdhroll::lj_step(int it, int jt, double R, double c_over_R, bool was, bool& now, double share) {
  const Derived& d = derived_[index(it, jt)];
  const adhroll::LJAsperity& m = lj_model(it, jt, R);
  adhroll::ContactHistory h{was ? 1.0 : 0.0, 0.0};
  const adhroll::AsperityState st = adhroll::step(m, h, c_over_R);
  now = adhroll::attached(h);
  if (h.detachments > 0.0) history_->loss() += share * m.dw() * d.modulus_e * R * R * R;  // docs/model.md §5
  return st.q_over_Estar_rho2 * d.modulus_e * R * R;
}

void PairAdhroll::fail_pair(int i, int j, double c, const char* what) {
  error->one(FLERR, std::string(kStyle) + ": atoms " + std::to_string(static_cast<long long>(atom->tag[i])) + " and " +
                        std::to_string(static_cast<long long>(atom->tag[j])) + " (radii " + num(atom->radius[i]) +
                        " and " + num(atom->radius[j]) + ", c = " + num(c) + "): " + what);
}

adhroll::LocatedMaterial& PairAdhroll::located(int i, int jj, double gamma_bar_R, double p0_bar) {
  int& k = slot_[history_->first(i) + static_cast<std::size_t>(jj)];
  if (k >= 0 && located_[static_cast<std::size_t>(k)].is(gamma_bar_R, p0_bar, options_.source()))
    return located_[static_cast<std::size_t>(k)];
  if (k < 0) {
    k = static_cast<int>(located_.size());
    located_.push_back(tables_.md->locate(gamma_bar_R, p0_bar, options_.source()));
  } else if (!located_[static_cast<std::size_t>(k)].is(gamma_bar_R, p0_bar, options_.source())) {
    located_[static_cast<std::size_t>(k)] = tables_.md->locate(gamma_bar_R, p0_bar, options_.source());  // R changed
  }
  return located_[static_cast<std::size_t>(k)];
}

void PairAdhroll::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  double** x = atom->x;
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* type = atom->type;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double dt = update->dt;
  double& loss = history_->loss();
  double attached = 0.0;  // this step's attached contacts, kept apart from the arrays the loop writes
  history_->rolls().clear();
  if (neighbor->lastcall != located_list_ || slot_.size() != history_->n_listed()) {  // a new list: new pairs
    located_list_ = neighbor->lastcall;
    slot_.assign(history_->n_listed(), -1);
    located_.clear();
  }

  int i = 0, j = 0;
  double c = 0.0;
  try {
    for (int ii = 0; ii < list->inum; ++ii) {
      i = list->ilist[ii];
      const double ri = radius[i];
      const int it = type[i];
      if (ri > rmax_[it])
        error->one(FLERR, std::string(kStyle) + ": atom " + std::to_string(static_cast<long long>(atom->tag[i])) +
                              " has radius " + num(ri) + ", larger than the largest radius of type " +
                              std::to_string(it) + " when the run started (" + num(rmax_[it]) +
                              "), for which the neighbour lists were set up: start a new run");
      const int* jlist = list->firstneigh[i];
      const int jnum = list->numneigh[i];
      double* flag = history_->flags(i);
      const Derived* di = derived_.data() + index(it, 0);
      const double xi0 = x[i][0], xi1 = x[i][1], xi2 = x[i][2];
      for (int jj = 0; jj < jnum; ++jj) {
        j = jlist[jj] & NEIGHMASK;
        const double dx = xi0 - x[j][0], dy = xi1 - x[j][1], dz = xi2 - x[j][2];
        const double rsq = dx * dx + dy * dy + dz * dz;
        const int jt = type[j];
        const Derived& d = di[jt];
        const double rj = radius[j], radsum = ri + rj;
        const bool was = flag[jj] != 0.0;
        // Detached and beyond jump_in (c^r = -W/P0, or the Lennard-Jones tail's cut; R-independent): nothing acts
        // and nothing changes. This test is all a pair far apart costs.
        if (!was && rsq >= (radsum + d.jump_in) * (radsum + d.jump_in)) continue;
        const double r = std::sqrt(rsq);
        const double inv_R = radsum / (ri * rj);  // 1/R, R = r_i r_j/(r_i + r_j)
        const double R = 1.0 / inv_R;
        c = radsum - r;
        const double share = (newton_pair || j < nlocal) ? 1.0 : 0.5;  // newton off: both ranks list a ghost pair
        double* ex = history_->extra(i, jj);
        const double nx = dx / r, ny = dy / r, nz = dz / r;
        double fn = 0.0;       // > 0 pushes them apart
        bool touching = true;  // attached (law lj: false for a detached pair in the tail's attraction)
        if (d.rough) {
          const double n[3] = {nx, ny, nz};
          bool now = false;
          fn = rough_step(i, j, jj, it, jt, R, c, n, share, now);
          if (!now) {
            if (was) {
              flag[jj] = 0.0;
              for (int k = 0; k < FixAdhrollPairHistory::n_extra; ++k) ex[k] = 0.0;
            }
            continue;
          }
          flag[jj] = 1.0;
        } else if (options_.lennard_jones()) {
          fn = lj_step(it, jt, R, c * inv_R, was, touching, share);
          if (was && !touching) {
            flag[jj] = 0.0;
            for (int k = 0; k < FixAdhrollPairHistory::n_extra; ++k) ex[k] = 0.0;
          } else if (touching && !was) {
            flag[jj] = 1.0;
            if (d.tangential) ex[kFc] = -lj_model(it, jt, R).pull_off() * d.modulus_e * R * R;
          }
          if (!touching && fn == 0.0) continue;  // outside the loop only the tail's attraction acts
        } else {
          const double c_over_R = c * inv_R, gamma_bar_R = d.work_over_cohesion * inv_R;  // gammabar = W/(P0 R)
          adhroll::AsperityState st;
          if (options_.exact) {
            const adhroll::ExactAsperity& m = model_->exact[index(it, jt)].get(R, [&](double rr) {
              return adhroll::ExactAsperity(adhroll::Material(gamma_bar(it, jt, rr), d.p0_bar));
            });
            st = was ? m.withdrawal(c_over_R) : m.approach(c_over_R);
          } else {
            st = tables_.md->state(was ? adhroll::Branch::withdrawal : adhroll::Branch::approach,
                                   located(i, jj, gamma_bar_R, d.p0_bar), c_over_R);
          }
          const bool now = st.kind != adhroll::ContactKind::none;
          if (was && !now) {
            loss += share * loss_per_cycle(it, jt, R);
            flag[jj] = 0.0;
            for (int k = 0; k < FixAdhrollPairHistory::n_extra; ++k) ex[k] = 0.0;
            continue;
          }
          if (!now) continue;
          if (!was) {
            flag[jj] = 1.0;
            if (d.tangential) ex[kFc] = -tables_.bind(options_, gamma_bar_R, d.p0_bar).pull_off() * d.modulus_e * R * R;
          }
          fn = st.q_over_Estar_rho2 * d.modulus_e * R * R;
        }
        if (touching) attached += share;

        double ft[3] = {0.0, 0.0, 0.0};
        const Coeff& cf = coeff_[index(it, jt)];
        if (touching && (cf.damping > 0.0 || d.tangential)) {
          const double meff = rmass[i] * rmass[j] / (rmass[i] + rmass[j]);
          const double vr[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
          const double vn = vr[0] * nx + vr[1] * ny + vr[2] * nz;
          const double fmd = fn;
          fn -= cf.damping * meff * vn;  // viscous normal damping, F = -gamma_n m_eff v_n
          if (d.tangential) {
            // Relative velocity of the contact points (i minus j), a_i = r_i - c/2 from each centre.
            const double ai = ri - 0.5 * c, aj = rj - 0.5 * c;
            const double w[3] = {ai * omega[i][0] + aj * omega[j][0], ai * omega[i][1] + aj * omega[j][1],
                                 ai * omega[i][2] + aj * omega[j][2]};
            const double vt[3] = {vr[0] - vn * nx - (w[1] * nz - w[2] * ny), vr[1] - vn * ny - (w[2] * nx - w[0] * nz),
                                  vr[2] - vn * nz - (w[0] * ny - w[1] * nx)};
            double* xi = ex;  // the spring's elongation, kept in the tangent plane at its length
            const double len0 = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
            const double xn = xi[0] * nx + xi[1] * ny + xi[2] * nz;
            for (int k = 0; k < 3; ++k) xi[k] -= xn * (k == 0 ? nx : k == 1 ? ny : nz);
            const double len1 = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
            if (len1 > 0.0)
              for (int k = 0; k < 3; ++k) xi[k] *= len0 / len1;
            for (int k = 0; k < 3; ++k) xi[k] += vt[k] * dt;
            for (int k = 0; k < 3; ++k) ft[k] = -cf.kt * xi[k] - cf.gammat * meff * vt[k];
            // Coulomb limit on the adhesive contact's load, mu |F_n + 2 F_c| (the form LAMMPS's JKR and DMT use).
            const double limit = cf.mu * std::fabs(fmd + 2.0 * ex[kFc]);
            const double ftmag = std::sqrt(ft[0] * ft[0] + ft[1] * ft[1] + ft[2] * ft[2]);
            if (ftmag > limit) {
              const double s = ftmag > 0.0 ? limit / ftmag : 0.0;
              for (int k = 0; k < 3; ++k) {
                ft[k] *= s;
                xi[k] = -(ft[k] + cf.gammat * meff * vt[k]) / cf.kt;  // the spring at the slip limit
              }
            }
            const double tq[3] = {ny * ft[2] - nz * ft[1], nz * ft[0] - nx * ft[2],
                                  nx * ft[1] - ny * ft[0]};  // n x F_t
            for (int k = 0; k < 3; ++k) torque[i][k] -= ai * tq[k];
            if (newton_pair || j < nlocal)
              for (int k = 0; k < 3; ++k) torque[j][k] -= aj * tq[k];
          }
        }
        const double fx = fn * nx + ft[0], fy = fn * ny + ft[1], fz = fn * nz + ft[2];
        f[i][0] += fx;
        f[i][1] += fy;
        f[i][2] += fz;
        if (newton_pair || j < nlocal) {
          f[j][0] -= fx;
          f[j][1] -= fy;
          f[j][2] -= fz;
        }
        if (evflag) ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, dx, dy, dz);
      }
    }
  } catch (const std::exception& e) {
    fail_pair(i, j, c, e.what());
  }
  attached_ = attached;
  pvector[0] = loss;
  pvector[1] = attached_;
}

double PairAdhroll::single(int i, int j, int itype, int jtype, double rsq, double /*factor_coul*/, double /*factor_lj*/,
                           double& fforce) {
  // The normal force of the contact's current state (damping and the tangential force are not included).
  const double radsum = atom->radius[i] + atom->radius[j];
  const double r = std::sqrt(rsq);
  const double c = radsum - r;
  const double* flag = history_->find(i, j);
  const bool attached = flag != nullptr && *flag != 0.0;
  svector[0] = c;
  svector[1] = attached ? 1.0 : 0.0;
  svector[2] = 0.0;
  fforce = 0.0;
  const Derived& d = derived_[index(itype, jtype)];
  // Detached: no force, except the Lennard-Jones tail's attraction on a smooth contact.
  if (r == 0.0 || (!attached && (d.rough || !options_.lennard_jones()))) return 0.0;
  const double R = atom->radius[i] * atom->radius[j] / radsum;
  if (d.rough) {  // the load of the contact's reduced state
    const double* ex = history_->find_extra(i, j) + kRough;
    const adhroll::SphereContactHistory h{ex[0] / R, ex[1] / R, ex[2] / R, ex[3] / R};
    const Coeff& cf = coeff_[index(itype, jtype)];
    try {
      svector[2] = spheres_[index(itype, jtype)]
                       ->with_geometry({cf.rho / R, cf.density * R * R})
                       .contact_load(h)
                       .load_over_EstarR2 *
                   d.modulus_e * R * R;
    } catch (const std::exception& e) {
      fail_pair(i, j, c, e.what());
    }
    fforce = svector[2] / r;
    return 0.0;
  }
  adhroll::AsperityState st;
  try {
    if (options_.lennard_jones())
      st = attached ? lj_model(itype, jtype, R).withdrawal(c / R) : lj_model(itype, jtype, R).approach(c / R);
    else if (options_.exact)
      st = model_->exact[index(itype, jtype)]
               .get(R,
                    [&](double rr) {
                      return adhroll::ExactAsperity(adhroll::Material(gamma_bar(itype, jtype, rr), d.p0_bar));
                    })
               .withdrawal(c / R);
    else
      st = tables_.md->state(adhroll::Branch::withdrawal, gamma_bar(itype, jtype, R), d.p0_bar, c / R,
                             options_.source());
  } catch (const std::exception& e) {
    fail_pair(i, j, c, e.what());
  }
  svector[2] = st.q_over_Estar_rho2 * d.modulus_e * R * R;
  fforce = svector[2] / r;
  return 0.0;  // a hysteretic force has no potential energy
}

// ---- restart files: the settings and the coefficients (the contacts' history is in the fix's per-atom data) ----

void PairAdhroll::write_restart_settings(FILE* fp) {
  // flags[1]: bit 0 fallback exact, bit 1 law lj (files written before the law keyword read as law md).
  const int flags[3] = {options_.exact ? 1 : 0, (options_.fallback_exact ? 1 : 0) | (options_.lennard_jones() ? 2 : 0),
                        static_cast<int>(options_.table_path.size())};
  const double cache = static_cast<double>(options_.cache_capacity);
  std::fwrite(flags, sizeof(int), 3, fp);
  std::fwrite(&cache, sizeof(double), 1, fp);
  std::fwrite(options_.table_path.data(), 1, options_.table_path.size(), fp);
}

void PairAdhroll::read_restart_settings(FILE* fp) {
  int flags[3] = {0, 0, 0};
  double cache = 0.0;
  std::string path;
  if (comm->me == 0) {
    if (std::fread(flags, sizeof(int), 3, fp) != 3 || std::fread(&cache, sizeof(double), 1, fp) != 1)
      error->one(FLERR, std::string(kStyle) + ": truncated restart file");
    path.resize(static_cast<std::size_t>(flags[2]));
    if (flags[2] > 0 && std::fread(&path[0], 1, path.size(), fp) != path.size())
      error->one(FLERR, std::string(kStyle) + ": truncated restart file");
  }
  MPI_Bcast(flags, 3, MPI_INT, 0, world);
  MPI_Bcast(&cache, 1, MPI_DOUBLE, 0, world);
  path.resize(static_cast<std::size_t>(flags[2]));
  if (flags[2] > 0) MPI_Bcast(&path[0], flags[2], MPI_CHAR, 0, world);
  options_ = adhroll_lammps::ModelOptions{};
  options_.exact = flags[0] != 0;
  options_.fallback_exact = (flags[1] & 1) != 0;
  options_.law = (flags[1] & 2) != 0 ? adhroll::AdhesionLaw::lennard_jones : adhroll::AdhesionLaw::maugis_dugdale;
  options_.cache_capacity = static_cast<std::size_t>(cache);
  options_.table_path = path;
  tables_ = {};
}

void PairAdhroll::write_restart(FILE* fp) {
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      const int set = setflag[i][j];
      std::fwrite(&set, sizeof(int), 1, fp);
      if (set) std::fwrite(&coeff_[index(i, j)], sizeof(Coeff), 1, fp);
    }
}

void PairAdhroll::read_restart(FILE* fp) {
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) {
      int set = 0;
      Coeff c;
      if (comm->me == 0) {
        if (std::fread(&set, sizeof(int), 1, fp) != 1 || (set && std::fread(&c, sizeof(Coeff), 1, fp) != 1))
          error->one(FLERR, std::string(kStyle) + ": truncated restart file");
      }
      MPI_Bcast(&set, 1, MPI_INT, 0, world);
      if (!set) continue;
      MPI_Bcast(&c, static_cast<int>(sizeof(Coeff)), MPI_BYTE, 0, world);
      coeff_[index(i, j)] = coeff_[index(j, i)] = c;
      setflag[i][j] = 1;
    }
}

double PairAdhroll::memory_usage() {
  double bytes = Pair::memory_usage();
  bytes += static_cast<double>(coeff_.size() * (sizeof(Coeff) + sizeof(Derived)));
  for (const auto& cache : model_->exact) bytes += static_cast<double>(cache.size() * sizeof(adhroll::ExactAsperity));
  for (const auto& cache : model_->lj)  // the table-bound cells (an exact curve's states: not counted)
    cache.for_each([&bytes](const adhroll::LJAsperity& a) {
      bytes += static_cast<double>(sizeof(a) + (a.table_model() ? a.table_model()->memory_bytes() : 0));
    });
  if (!spheres_.empty())  // the rough spheres' bound curves, once per type pair
    for (int i = 1; i <= atom->ntypes; ++i)
      for (int j = i; j <= atom->ntypes; ++j)
        if (spheres_[index(i, j)]) bytes += static_cast<double>(spheres_[index(i, j)]->memory_bytes());
  return bytes;
}
