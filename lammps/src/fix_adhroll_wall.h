// fix adhroll/wall: every atom (atom_style sphere) a Maugis-Dugdale sphere of its own radius against flat walls
// normal to x, y or z, with its hysteresis kept per atom and per wall (lammps/doc/fix_adhroll_wall.rst documents
// the command).
//
//   fix ID group-ID adhroll/wall zplane|xplane|yplane LO HI work W cohesion P0 modulus ESTAR [model table|exact]
//       [table FILE] [fallback none|exact] [cache N]
#ifdef FIX_CLASS
// clang-format off
FixStyle(adhroll/wall,FixAdhrollWall);
// clang-format on
#else

#ifndef ADHROLL_LAMMPS_FIX_ADHROLL_WALL_H
#define ADHROLL_LAMMPS_FIX_ADHROLL_WALL_H

#include <memory>
#include <string>

#include <adhroll/asperity.hpp>
#include <adhroll/contact.hpp>
#include <adhroll/exact.hpp>
#include <adhroll/lj_asperity.hpp>
#include <adhroll/table.hpp>

#include "adhroll_lammps_common.h"
#include "fix_adhroll_base.h"

namespace LAMMPS_NS {

class FixAdhrollWall : public adhroll_lammps::FixBase {
 public:
  FixAdhrollWall(class LAMMPS*, int, char**);
  ~FixAdhrollWall() override;
  void post_force(int) override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double*) override;
  int unpack_exchange(int, double*) override;
  int pack_restart(int, double*) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  /// Per-atom columns. The first five are the per-atom output f_ID[1..5]: the hysteresis state (attached,
  /// detachments) for the lower wall, then for the upper one, kept through exchange and restart; then this
  /// step's wall force on the atom along the walls' normal (recomputed every step, so exchanged but not written to
  /// restart files). The sixth is the atom's slot hint in the per-radius cache (reset on exchange and restart).
  static constexpr int n_state = 4;
  static constexpr int n_output = 5;
  static constexpr int n_cols = 6;

 private:
  template <class Model>
  void apply(adhroll_lammps::RadiusCache<Model>& cache);
  /// gammabar = W/(P0 radius): the one expression both the binds and the skip test use.
  double gamma_bar(double radius) const;
  adhroll::TableAsperity bind_table(double radius) const;
  adhroll::ExactAsperity bind_exact(double radius) const;
  adhroll::LJAsperity bind_lj(double radius) const;
  /// Collective: every atom of the group has a usable radius (stops LAMMPS naming the first bad one).
  void check_atoms() override;
  void warn_flushes(std::size_t flushes);

  double jump_in_ = 0;  // free_beyond (length): an atom farther than r + jump_in_ from a wall feels nothing
  adhroll_lammps::RadiusCache<adhroll::TableAsperity> table_cache_;
  adhroll_lammps::RadiusCache<adhroll::ExactAsperity> exact_cache_;
  adhroll_lammps::RadiusCache<adhroll::LJAsperity> lj_cache_;  // law lj (table or exact)
  std::size_t flushes_warned_ = 0;

  double** state_ = nullptr;  // [nmax][n_cols]
};

}  // namespace LAMMPS_NS

#endif
#endif
