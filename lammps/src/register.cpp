// Registers adhroll's styles in a LAMMPS instance (adhroll_lammps_common.h).
#include "adhroll_lammps_common.h"
#include "fix_adhroll_pair_history.h"
#include "fix_adhroll_roll.h"
#include "fix_adhroll_wall.h"
#include "pair_adhroll.h"

namespace adhroll_lammps {
namespace {

template <class T>
LAMMPS_NS::Fix* make_fix(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

template <class T>
LAMMPS_NS::Pair* make_pair(LAMMPS_NS::LAMMPS* lmp) {
  return new T(lmp);
}

}  // namespace

void register_styles(LAMMPS_NS::LAMMPS* lmp) {
  (*lmp->modify->fix_map)["adhroll/wall"] = &make_fix<LAMMPS_NS::FixAdhrollWall>;
  (*lmp->modify->fix_map)["adhroll/roll"] = &make_fix<LAMMPS_NS::FixAdhrollRoll>;
  // The per-contact history pair_style adhroll creates for itself (never given in an input).
  (*lmp->modify->fix_map)["ADHROLL/PAIR/HISTORY"] = &make_fix<LAMMPS_NS::FixAdhrollPairHistory>;
  (*lmp->force->pair_map)["adhroll"] = &make_pair<LAMMPS_NS::PairAdhroll>;
}

}  // namespace adhroll_lammps

extern "C" void adhroll_lammps_register(void* lmp) {
  adhroll_lammps::register_styles(static_cast<LAMMPS_NS::LAMMPS*>(lmp));
}
