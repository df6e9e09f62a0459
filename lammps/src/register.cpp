// Registers adhroll's fix styles in a LAMMPS instance (adhroll_lammps_common.h).
#include "adhroll_lammps_common.h"
#include "fix_adhroll_roll.h"
#include "fix_adhroll_wall.h"

namespace adhroll_lammps {
namespace {

template <class T>
LAMMPS_NS::Fix* make_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

}  // namespace

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  (*lmp->modify->fix_map)["adhroll/wall"] = &make_fix<LAMMPS_NS::FixAdhrollWall>;
  (*lmp->modify->fix_map)["adhroll/roll"] = &make_fix<LAMMPS_NS::FixAdhrollRoll>;
}

}  // namespace adhroll_lammps
