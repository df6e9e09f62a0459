// adhroll-lammps: LAMMPS (the installed library) with adhroll's fix styles added to its style map before the
// input runs. It takes lmp's command line (-in, -var, -log, -screen, ...); without -in it reads stdin, like lmp.
#include <mpi.h>

#include <cstdio>
#include <cstring>

#include "adhroll_lammps_common.h"

namespace {

bool asks_for_help(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "-help") == 0) return true;
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0 && asks_for_help(argc, argv))
    std::printf(
        "adhroll-lammps: LAMMPS with adhroll's styles (lammps/README.md, lammps/doc/*.rst)\n"
        "* Pair styles added by adhroll:\n"
        "  pair_style adhroll [model table|exact] [table FILE] [fallback none|exact] [cache N]\n"
        "  pair_coeff I J work W cohesion P0 (modulus ESTAR | youngs E poisson NU) [damping GN]\n"
        "      [tangential KT GT MU] [rough RHO DENSITY]\n"
        "  compute ID group-ID pair adhroll   # [1] cumulative hysteresis loss, [2] attached contacts\n"
        "* Fix styles added by adhroll:\n"
        "  fix ID group adhroll/wall zplane|xplane|yplane LO HI work W cohesion P0 modulus ESTAR\n"
        "      [model table|exact] [table FILE] [fallback none|exact] [cache N]\n"
        "  fix ID group adhroll/roll yplane YLO YHI work W cohesion P0 modulus ESTAR rho RHO ring N [rows NROWS]\n"
        "      [sigma S] [inertia F] [model table|exact] [table FILE] [fallback none|exact] [cache N]\n"
        "It takes lmp's command line; LAMMPS's own help (its styles) follows.\n\n");
  // LAMMPS prints its help and exits inside the constructor when asked to.
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  adhroll_lammps::register_styles(lmp);
  lmp->input->file();
  delete lmp;
  MPI_Finalize();
  return 0;
}
