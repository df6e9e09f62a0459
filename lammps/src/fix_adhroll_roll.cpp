// fix adhroll/roll (fix_adhroll_roll.h; lammps/README.md documents the command, its units and its output).
//
// Per disk of radius R and per wall: c = R - (distance from the centre to the plane). One row of the lattice
// (a pitch of axis length) carries, in steady rolling, the load P_row = E* R^2 load_over_EstarR2(c/R)
// (GM2007 (2.13)) and the moment M_row = E* R^3 moment_over_EstarR3(c/R) (GM2007 (4.2)-(4.4), docs/model.md
// §7), and a unit length of the disk carries `rows` rows. So the force on the disk along the wall's normal is
// rows P_row and the rolling-resistance torque about z has magnitude M = rows M_row, times LAMMPS's unit length.
//
// Near omega = 0 (lammps/README.md, "At rest"): with I = inertia m R^2 and k = dt ftm2v / I, the spin the
// disk would have half a step later without this torque is w* = omega_z + k tau_z (tau_z: the torque already
// on the atom). The fix applies -sign(w*) min(M, |w*|/k): the full moment while it cannot reverse the spin
// within one step, else exactly what stops it. A disk at rest stays at rest while the other torques on it
// stay below M; there is no chatter about omega = 0.
#include "fix_adhroll_roll.h"

#include <cmath>
#include <cstring>
#include <exception>

#include <boost/math/constants/constants.hpp>

#include <adhroll/material.hpp>

#include "rolling_rule.h"

using namespace LAMMPS_NS;
using namespace FixConst;
using adhroll_lammps::num;

namespace {
const char* const kStyle = "adhroll/roll";
using boost::math::double_constants::pi;
}  // namespace

FixAdhrollRoll::FixAdhrollRoll(LAMMPS* lmp, int narg, char** arg) : FixBase(lmp, narg, arg, kStyle, {"yplane"}) {
  adhroll_lammps::ArgReader args(lmp, command(), narg, arg, 3);
  if (!atom->sphere_flag || !atom->omega_flag || !atom->torque_flag || !atom->rmass_flag)
    args.fail("requires atom_style sphere (radius, per-atom mass, omega and torque)");
  if (domain->dimension != 2) args.fail("needs a 2-d simulation (dimension 2: disks are cylinders of unit length)");
  bool have_rho = false, have_ring = false;
  const auto extra = [&](const std::string& key, adhroll_lammps::ArgReader& a) {
    if (key == "rho") {
      rho_ = a.positive("rho RHO (asperity tip radius, length)");
      have_rho = true;
    } else if (key == "ring") {
      ring_ = a.integer("ring N (asperities around the circumference)", 1, adhroll::Geometry::max_N);
      have_ring = true;
    } else if (key == "rows") {
      rows_ = a.positive("rows NROWS (rows of asperities per unit length, 1/length)");
    } else if (key == "sigma") {
      sigma_ = a.positive("sigma S (r.m.s. asperity height, length)");
    } else if (key == "inertia") {
      inertia_ = a.positive("inertia F (I = F m R^2)");
    } else {
      return false;
    }
    return true;
  };
  parse(narg, arg, extra, ", rho, ring, rows, sigma or inertia");
  if (!have_rho) args.fail("missing 'rho RHO' (asperity tip radius, length)");
  if (!have_ring) args.fail("missing 'ring N' (asperities around the circumference)");

  // One asperity material for every disk: gammabar = W/(P0 rho), p0bar = P0/E*.
  const double gamma_bar = opt_.work / (opt_.cohesion_e * rho_), p0_bar = opt_.cohesion / opt_.modulus;
  try {
    model_.emplace(bind(gamma_bar, p0_bar));
  } catch (const adhroll::Error& e) {
    args.fail(std::string("the asperity (W/(P0 rho), P0/ESTAR) = (") + num(gamma_bar) + ", " + num(p0_bar) +
              "): " + adhroll::with_hint(e, hint()).what());
  }
  cache_.reset(opt_.model.cache_capacity);
}

double FixAdhrollRoll::rows_per_length(double R) const {
  return rows_ > 0.0 ? rows_ : static_cast<double>(ring_) / (2.0 * pi * R);
}

adhroll::Cylinder FixAdhrollRoll::cylinder(double R) const {
  return adhroll::Cylinder(*model_, adhroll::Geometry{rho_ / R, ring_});
}

void FixAdhrollRoll::check_atoms() {
  std::string msg;
  const double* radius = atom->radius;
  const int* mask = atom->mask;
  for (int i = 0; i < atom->nlocal && msg.empty(); ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double R = radius[i];
    try {
      cache_.get(R, [&](double r) { return cylinder(r); });
    } catch (const std::exception& e) {
      msg = command() + ": atom " + std::to_string(static_cast<long long>(atom->tag[i])) + " has radius " + num(R) +
            " (rho/R = " + num(rho_ / R) + "): " + e.what();
    }
  }
  adhroll_lammps::stop_if_any(lmp, msg);
}

void FixAdhrollRoll::post_force(int /*vflag*/) {
  vector_.new_step();
  double** x = atom->x;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int* mask = atom->mask;
  const double dt = update->dt;
  const double ftm2v = force->ftm2v;
  const auto make = [&](double r) { return cylinder(r); };
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double R = radius[i];
    const double k = dt * ftm2v / (inertia_ * rmass[i] * R * R);  // spin change per unit torque over one step
    const double rows = rows_per_length(R);
    adhroll::Evaluation heights;  // single level; sigma > 0: the moment over Gaussian heights (GM2007 (4.4))
    heights.sigma_over_R = sigma_ / R;
    for (int w = 0; w < 2; ++w) {
      if (!(w == 0 ? opt_.planes.has_lo : opt_.planes.has_hi)) continue;
      const double c_over_R = (R - (w == 0 ? x[i][1] - opt_.planes.lo : opt_.planes.hi - x[i][1])) / R;
      double P = 0, M = 0;
      bool contact = false;
      try {
        const adhroll::Cylinder& cyl = cache_.get(R, make);
        contact = c_over_R >= cyl.c_r_over_R();
        P = rows * opt_.modulus_e * R * R * cyl.load_over_EstarR2(c_over_R);
        M = rows * opt_.modulus_e * R * R * R * cyl.moment_over_EstarR3(c_over_R, heights);
      } catch (const std::exception& e) {
        error->one(FLERR, command() + ": atom " + std::to_string(static_cast<long long>(atom->tag[i])) + " (radius " +
                              num(R) + ", c/R = " + num(c_over_R) + " at the " + (w == 0 ? "lower" : "upper") +
                              " wall): " + e.what());
      }
      const double fy = w == 0 ? P : -P;  // P > 0 pushes the disk off the wall
      f[i][1] += fy;
      vector_.add_force(-fy);
      if (contact) vector_.add_count();
      // The rolling-resistance torque, limited near omega = 0 (see the top of this file).
      const double tau_z = adhroll_lammps::resisting_torque(M, omega[i][2], torque[i][2], k);
      torque[i][2] += tau_z;
      // Work against the torque over this step, -tau_z omega(n) dt with omega(n) the full-step spin; counted once
      // per step (setup recomputes the forces of a step already counted).
      if (!update->setupflag) vector_.add_loss(-tau_z * (omega[i][2] + 0.5 * k * torque[i][2]) * dt);
    }
  }
}

double FixAdhrollRoll::memory_usage() { return static_cast<double>(cache_.size()) * sizeof(adhroll::Cylinder); }
