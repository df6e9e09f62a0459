// fix adhroll/wall (fix_adhroll_wall.h; lammps/README.md documents the command, its units and its output).
//
// Per atom i of radius r and per wall (planes normal to the axis of xplane, yplane or zplane):
// c = r - (distance from the centre to the plane), and in rho units
// (rho = r) the asperity has gammabar = W/(P0 r) and p0bar = P0/E* (P0 and E* as energy/volume, i.e. LAMMPS's
// pressure divided by force->nktv2p, which is 1 in si, cgs and lj units). adhroll::step advances the atom's
// ContactHistory for that wall to c/r (the hysteresis rule of docs/model.md §4: jump-in at c^r, jump-out below
// c^l) and returns q/(E* r^2); the force on the atom along the wall's normal is q E* r^2 (q > 0 pushes the atom
// away from the wall). A completed detachment dissipated dw E* r^3 (docs/model.md §5), which the fix adds to
// its cumulative loss.
#include "fix_adhroll_wall.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <type_traits>

#include <adhroll/contact.hpp>
#include <adhroll/material.hpp>

using namespace LAMMPS_NS;
using namespace FixConst;
using adhroll_lammps::num;

namespace {
const char* const kStyle = "adhroll/wall";
}

FixAdhrollWall::FixAdhrollWall(LAMMPS* lmp, int narg, char** arg)
    : FixBase(lmp, narg, arg, kStyle, {"zplane", "xplane", "yplane"}) {
  adhroll_lammps::ArgReader args(lmp, command(), narg, arg, 3);
  if (!atom->radius_flag)
    args.fail("requires atom_style sphere (atoms with a radius); this run's atom style has no radius");
  if (domain->dimension != 3) args.fail("needs a 3-d simulation; in 2-d use fix adhroll/roll");
  parse(
      narg, arg, [](const std::string&, adhroll_lammps::ArgReader&) { return false; }, "");
  const char axis = static_cast<char>('x' + opt_.axis);
  if (domain->periodicity[opt_.axis])
    error->warning(FLERR, command() + ": " + axis + " is periodic; the walls act only as planes inside the box");
  jump_in_ = adhroll_lammps::free_beyond(opt_.model, opt_.work, opt_.cohesion_e);

  if (tables_.md) {
    const adhroll::TableDomain& d = tables_.md->domain();
    const double p0bar = opt_.cohesion / opt_.modulus;
    if (!opt_.model.fallback_exact && !(p0bar >= d.p0_bar_min && p0bar <= d.p0_bar_max))
      args.fail("cohesion/modulus = P0/ESTAR = " + num(p0bar) + " is outside the table's domain p0/E* in [" +
                num(d.p0_bar_min) + ", " + num(d.p0_bar_max) + "]; " + hint());
  }
  table_cache_.reset(opt_.model.cache_capacity);
  exact_cache_.reset(opt_.model.cache_capacity);
  lj_cache_.reset(opt_.model.cache_capacity);

  restart_peratom = 1;
  create_attribute = 1;
  peratom_flag = 1;
  size_peratom_cols = n_output;
  peratom_freq = 1;
  maxexchange = n_output;

  FixAdhrollWall::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) FixAdhrollWall::set_arrays(i);
}

FixAdhrollWall::~FixAdhrollWall() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state_);
}

double FixAdhrollWall::gamma_bar(double radius) const { return opt_.work / (opt_.cohesion_e * radius); }

adhroll::TableAsperity FixAdhrollWall::bind_table(double radius) const {
  return *bind(gamma_bar(radius), opt_.cohesion / opt_.modulus).table_model();
}

adhroll::ExactAsperity FixAdhrollWall::bind_exact(double radius) const {
  return *bind(gamma_bar(radius), opt_.cohesion / opt_.modulus).exact_model();
}

adhroll::LJAsperity FixAdhrollWall::bind_lj(double radius) const {
  return *bind(gamma_bar(radius), opt_.cohesion / opt_.modulus).lj_model();
}

void FixAdhrollWall::check_atoms() {
  // Everything a bind or a step would reject, found before the run, on every rank at once.
  std::string msg;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  double** x = atom->x;
  for (int i = 0; i < atom->nlocal && msg.empty(); ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double r = radius[i];
    const std::string who = "atom " + std::to_string(static_cast<long long>(atom->tag[i])) + " has radius " + num(r);
    if (!(std::isfinite(r) && r > 0.0)) {
      msg = who + ": every atom of the group must be a sphere of finite radius > 0";
      break;
    }
    const double g = gamma_bar(r);
    if (!(std::isfinite(g) && g > 0.0)) {
      msg = who + ", so gamma/(p0 rho) = W/(P0 radius) = " + num(g) + " is not finite";
      break;
    }
    if (const std::string why = adhroll_lammps::outside_lj_table(opt_.model, tables_, g, opt_.cohesion / opt_.modulus);
        !why.empty()) {
      msg = who + ", so " + why + "; " + hint();
      break;
    }
    if (tables_.md && !opt_.model.fallback_exact) {
      const adhroll::TableDomain& d = tables_.md->domain();
      if (!(g >= d.gamma_bar_min && g <= d.gamma_bar_max)) {
        msg = who + ", so gamma/(p0 rho) = W/(P0 radius) = " + num(g) + " lies outside the table's domain [" +
              num(d.gamma_bar_min) + ", " + num(d.gamma_bar_max) + "] (radii from " +
              num(opt_.work / (opt_.cohesion_e * d.gamma_bar_max)) + " to " +
              num(opt_.work / (opt_.cohesion_e * d.gamma_bar_min)) + " in this run's units); " + hint();
        break;
      }
    }
    for (int w = 0; w < 2; ++w) {
      if (!(w == 0 ? opt_.planes.has_lo : opt_.planes.has_hi)) continue;
      const double c = r - (w == 0 ? x[i][opt_.axis] - opt_.planes.lo : opt_.planes.hi - x[i][opt_.axis]);
      if (!(c / r <= adhroll::ExactAsperity::max_c_over_rho))
        msg = who + " and penetrates the " + (w == 0 ? "lower" : "upper") + " wall by c = " + num(c) +
              " (c/radius = " + num(c / r) + "; at most " + num(adhroll::ExactAsperity::max_c_over_rho) +
              " is supported): is it on the wrong side of the wall?";
    }
  }
  if (!msg.empty()) msg = command() + ": " + msg;
  adhroll_lammps::stop_if_any(lmp, msg);
}

void FixAdhrollWall::post_force(int /*vflag*/) {
  vector_.new_step();
  if (opt_.model.lennard_jones())
    apply(lj_cache_);
  else if (opt_.model.exact)
    apply(exact_cache_);
  else
    apply(table_cache_);
}

template <class Model>
void FixAdhrollWall::apply(adhroll_lammps::RadiusCache<Model>& cache) {
  double** x = atom->x;
  double** f = atom->f;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  const int nlocal = atom->nlocal;
  const std::size_t flushes = cache.flushes();
  const auto bind = [this](double r) {
    if constexpr (std::is_same_v<Model, adhroll::TableAsperity>)
      return bind_table(r);
    else if constexpr (std::is_same_v<Model, adhroll::LJAsperity>)
      return bind_lj(r);
    else
      return bind_exact(r);
  };
  const int axis = opt_.axis;
  const bool has[2] = {opt_.planes.has_lo, opt_.planes.has_hi};
  const double lo = opt_.planes.lo, hi = opt_.planes.hi;
  for (int i = 0; i < nlocal; ++i) {
    double* si = state_[i];
    si[n_state] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    const double r = radius[i], xa = x[i][axis];
    // Distance from each plane; detached and farther than r + jump_in_ (under Maugis-Dugdale c < c^r = -W/P0,
    // the comparison step() makes; under Lennard-Jones beyond the tail's cut): nothing acts and nothing changes.
    // This test is all an atom far from the walls costs.
    const double dist[2] = {xa - lo, hi - xa};
    const bool near[2] = {has[0] && (si[0] != 0.0 || dist[0] <= r + jump_in_),
                          has[1] && (si[2] != 0.0 || dist[1] <= r + jump_in_)};
    if (!near[0] && !near[1]) continue;
    double fa = 0.0;
    bool attached = false;
    for (int w = 0; w < 2; ++w) {
      if (!near[w]) continue;
      double* s = si + 2 * w;
      const double c_over_rho = (r - dist[w]) / r;
      try {
        const Model& model = cache.get(r, bind, si[n_output]);
        adhroll::ContactHistory h{s[0], s[1]};
        const adhroll::AsperityState st = adhroll::step(model, h, c_over_rho);
        if (h.detachments != s[1]) vector_.add_loss((h.detachments - s[1]) * model.dw() * opt_.modulus_e * r * r * r);
        s[0] = h.attached;
        s[1] = h.detachments;
        const double q = st.q_over_Estar_rho2 * opt_.modulus_e * r * r;  // > 0 pushes the atom off the wall
        fa += w == 0 ? q : -q;
        attached = attached || adhroll::attached(h);
      } catch (const std::exception& e) {
        error->one(FLERR, command() + ": atom " + std::to_string(static_cast<long long>(atom->tag[i])) + " (radius " +
                              num(r) + ", c/radius = " + num(c_over_rho) + " at the " + (w == 0 ? "lower" : "upper") +
                              " wall): " + e.what());
      }
    }
    f[i][axis] += fa;
    si[n_state] = fa;
    vector_.add_force(-fa);  // the force the atom exerts on the walls
    if (attached) vector_.add_count();
  }
  if (cache.flushes() != flushes) warn_flushes(cache.flushes());
}

void FixAdhrollWall::warn_flushes(std::size_t flushes) {
  if (flushes_warned_ != 0) return;
  flushes_warned_ = flushes;
  error->warning(FLERR, command() + ": more than " + std::to_string(opt_.model.cache_capacity) +
                            " distinct radii interacted with the wall, so the per-radius cache was emptied and is "
                            "refilled as needed; if this happens every step, raise 'cache N'");
}

// ---- per-atom state: grown, copied, exchanged and written to restart files with the atoms ----

double FixAdhrollWall::memory_usage() {
  double bytes = static_cast<double>(atom->nmax) * n_cols * sizeof(double);
  // A table-bound material also holds its own cells (TableAsperity::memory_bytes; none on the exact fallback).
  table_cache_.for_each([&bytes](const adhroll::TableAsperity& a) {
    bytes += static_cast<double>(sizeof(adhroll::TableAsperity) + a.memory_bytes());
  });
  bytes += static_cast<double>(exact_cache_.size()) * sizeof(adhroll::ExactAsperity);
  lj_cache_.for_each([&bytes](const adhroll::LJAsperity& a) {  // the table-bound cells (the exact curve: not counted)
    bytes += static_cast<double>(sizeof(adhroll::LJAsperity) + (a.table_model() ? a.table_model()->memory_bytes() : 0));
  });
  return bytes;
}

void FixAdhrollWall::grow_arrays(int nmax) {
  memory->grow(state_, nmax, n_cols, "adhroll/wall:state");
  array_atom = state_;
}

void FixAdhrollWall::copy_arrays(int i, int j, int /*delflag*/) {
  for (int m = 0; m < n_cols; ++m) state_[j][m] = state_[i][m];
}

void FixAdhrollWall::set_arrays(int i) {
  for (int m = 0; m < n_output; ++m) state_[i][m] = 0.0;  // never touched
  state_[i][n_output] = -1.0;                             // no slot hint
}

int FixAdhrollWall::pack_exchange(int i, double* buf) {
  for (int m = 0; m < n_output; ++m) buf[m] = state_[i][m];
  return n_output;
}

int FixAdhrollWall::unpack_exchange(int nlocal, double* buf) {
  for (int m = 0; m < n_output; ++m) state_[nlocal][m] = buf[m];
  state_[nlocal][n_output] = -1.0;  // this rank's cache has other slots
  return n_output;
}

int FixAdhrollWall::pack_restart(int i, double* buf) {
  buf[0] = n_state + 1;  // LAMMPS's convention: the first value counts this fix's values, itself included
  for (int m = 0; m < n_state; ++m) buf[m + 1] = state_[i][m];
  return n_state + 1;
}

void FixAdhrollWall::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);  // skip the fixes stored before this one
  ++m;
  for (int k = 0; k < n_state; ++k) state_[nlocal][k] = extra[nlocal][m++];
  state_[nlocal][n_state] = 0.0;    // recomputed at the next force evaluation
  state_[nlocal][n_output] = -1.0;  // no slot hint
}

int FixAdhrollWall::size_restart(int /*nlocal*/) { return n_state + 1; }

int FixAdhrollWall::maxsize_restart() { return n_state + 1; }
