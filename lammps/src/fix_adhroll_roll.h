// fix adhroll/roll: the rough-cylinder model (docs/model.md §6-§8) for disks rolling on flat walls in 2-d
// (lammps/README.md documents the command, its units and its output). LAMMPS's 2-d disks are cylinders of
// unit length along z; each is a rigid cylinder of its own radius R whose surface carries a lattice of
// Maugis-Dugdale asperities of tip radius rho: N around the circumference, `rows` per unit length of the axis.
//
//   fix ID group-ID adhroll/roll yplane YLO YHI work W cohesion P0 modulus ESTAR rho RHO ring N [rows NROWS]
//       [sigma S] [inertia F] [model table|exact] [table FILE] [fallback none|exact] [cache N]
#ifdef FIX_CLASS
// clang-format off
FixStyle(adhroll/roll,FixAdhrollRoll);
// clang-format on
#else

#ifndef ADHROLL_LAMMPS_FIX_ADHROLL_ROLL_H
#define ADHROLL_LAMMPS_FIX_ADHROLL_ROLL_H

#include <memory>
#include <optional>

#include <adhroll/asperity.hpp>
#include <adhroll/cylinder.hpp>
#include <adhroll/exact.hpp>
#include <adhroll/model.hpp>
#include <adhroll/table.hpp>

#include "adhroll_lammps_common.h"
#include "fix_adhroll_base.h"

namespace LAMMPS_NS {

class FixAdhrollRoll : public adhroll_lammps::FixBase {
 public:
  FixAdhrollRoll(class LAMMPS*, int, char**);
  void post_force(int) override;
  double memory_usage() override;

 private:
  /// The cylinder for a disk of radius R (the cache's entry).
  adhroll::Cylinder cylinder(double R) const;
  void check_atoms() override;
  /// Rows of asperities per unit length for a disk of radius R: `rows`, or N/(2 pi R) (square lattice).
  double rows_per_length(double R) const;

  double rho_ = 0;        // asperity tip radius (length)
  long long ring_ = 0;    // asperities around the circumference
  double rows_ = 0;       // rows per unit length (0: square lattice)
  double sigma_ = 0;      // r.m.s. asperity height (length; 0: single level)
  double inertia_ = 0.5;  // I = inertia m R^2
  std::optional<adhroll::AsperityModel> model_;
  adhroll_lammps::RadiusCache<adhroll::Cylinder> cache_;
};

}  // namespace LAMMPS_NS

#endif
#endif
