// Plugin entry point, for a LAMMPS built with the PLUGIN package: `plugin load adhrollplugin.so` in an input
// script (or -pk / LAMMPS_PLUGIN_PATH) registers adhroll's styles. Built only where lammpsplugin.h is installed
// (lammps/CMakeLists.txt); Debian's LAMMPS has no PLUGIN package, so this file is not compiled or tested there.
#include "lammpsplugin.h"
#include "version.h"

#include "fix_adhroll_pair_history.h"
#include "fix_adhroll_roll.h"
#include "fix_adhroll_wall.h"
#include "pair_adhroll.h"

namespace {

template <class T>
LAMMPS_NS::Fix* create(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg) {
  return new T(lmp, narg, arg);
}

void add(lammpsplugin_regfunc register_plugin, void* lmp, void* handle, const char* name, const char* info,
         LAMMPS_NS::Fix* (*creator)(LAMMPS_NS::LAMMPS*, int, char**)) {
  lammpsplugin_t plugin{};
  plugin.version = LAMMPS_VERSION;  // LAMMPS warns when it differs from the running version
  plugin.style = "fix";
  plugin.name = name;
  plugin.info = info;
  plugin.author = "adhroll";
  plugin.creator.v2 = reinterpret_cast<lammpsplugin_factory2*>(creator);  // LAMMPS casts it back to a FixCreator
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);
}

LAMMPS_NS::Pair* create_pair(LAMMPS_NS::LAMMPS* lmp) { return new LAMMPS_NS::PairAdhroll(lmp); }

}  // namespace

extern "C" void lammpsplugin_init(void* lmp, void* handle, void* regfunc) {
  const auto register_plugin = reinterpret_cast<lammpsplugin_regfunc>(regfunc);
  add(register_plugin, lmp, handle, "adhroll/wall", "adhroll: Maugis-Dugdale spheres on flat walls, with hysteresis",
      &create<LAMMPS_NS::FixAdhrollWall>);
  add(register_plugin, lmp, handle, "adhroll/roll", "adhroll: rolling resistance of rough cylinders (2-d disks)",
      &create<LAMMPS_NS::FixAdhrollRoll>);
  add(register_plugin, lmp, handle, "ADHROLL/PAIR/HISTORY", "adhroll: the contacts' history of pair_style adhroll",
      &create<LAMMPS_NS::FixAdhrollPairHistory>);
  lammpsplugin_t pair{};
  pair.version = LAMMPS_VERSION;
  pair.style = "pair";
  pair.name = "adhroll";
  pair.info = "adhroll: Maugis-Dugdale sphere-sphere contacts with hysteresis";
  pair.author = "adhroll";
  pair.creator.v1 = reinterpret_cast<lammpsplugin_factory1*>(&create_pair);  // LAMMPS casts it to a PairCreator
  pair.handle = handle;
  (*register_plugin)(&pair, lmp);
}
