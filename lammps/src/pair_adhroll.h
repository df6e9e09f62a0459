// pair_style adhroll: every pair of spheres (atom_style sphere) is one adhesive contact (Maugis-Dugdale, or
// Lennard-Jones with law lj) of effective radius R = r_i r_j / (r_i + r_j), with its hysteresis kept per contact
// (lammps/README.md and lammps/doc/pair_adhroll.rst document the commands).
//
//   pair_style adhroll [law md|lj] [model table|exact] [table FILE] [fallback none|exact] [cache N]
//   pair_coeff I J work W cohesion P0 (modulus ESTAR | youngs E poisson NU) [damping GN]
//       [tangential KT GT MU] [rough RHO DENSITY]
#ifdef PAIR_CLASS
// clang-format off
PairStyle(adhroll,PairAdhroll);
// clang-format on
#else

#ifndef ADHROLL_LAMMPS_PAIR_ADHROLL_H
#define ADHROLL_LAMMPS_PAIR_ADHROLL_H

#include <memory>
#include <string>
#include <vector>

#include <adhroll/exact.hpp>
#include <adhroll/lj_asperity.hpp>
#include <adhroll/sphere.hpp>
#include <adhroll/table.hpp>

#include "adhroll_lammps_common.h"
#include "pair.h"

namespace LAMMPS_NS {

class FixAdhrollPairHistory;

class PairAdhroll : public Pair {
 public:
  PairAdhroll(class LAMMPS*);
  ~PairAdhroll() override;
  void compute(int, int) override;
  void settings(int, char**) override;
  void coeff(int, char**) override;
  void init_style() override;
  double init_one(int, int) override;
  void init_list(int, class NeighList*) override;
  double single(int, int, int, int, double, double, double, double&) override;
  void write_restart(FILE*) override;
  void read_restart(FILE*) override;
  void write_restart_settings(FILE*) override;
  void read_restart_settings(FILE*) override;
  double memory_usage() override;

  /// One type pair's coefficients as given (or mixed), in the run's units.
  struct Coeff {
    int set = 0;                                 ///< 1 when pair_coeff gave it, 2 when mixed
    double work = 0, cohesion = 0, modulus = 0;  ///< W (energy/area), P0 and E* (pressure)
    double youngs = 0, poisson = -2;             ///< youngs/poisson (E* = E/(2(1-nu^2))); poisson -2: not given
    double damping = 0;                          ///< normal damping gamma_n (1/time; 0: none)
    double kt = 0, gammat = 0, mu = 0;           ///< tangential spring (force/length), damping (1/time), friction
    double rho = 0, density = 0;                 ///< rough: asperity tip radius, asperities per area (0: smooth)
  };

 private:
  /// What the force loop uses for one type pair, derived from its Coeff in init_one.
  struct Derived {
    double cohesion_e = 0, modulus_e = 0;  ///< P0 and E* as energy/volume
    double p0_bar = 0;                     ///< P0/E*
    double work_over_cohesion = 0;         ///< W/P0 (length): gammabar = W/(P0 R)
    double jump_in = 0;  ///< free_beyond: the separation beyond which a detached contact feels nothing (length)
    double reach = 0;    ///< the largest jump-out separation -c^l over the pair's radii
    bool tangential = false;
    bool rough = false;  ///< rough: the contact is the rough sphere spheres_[index] at each pair's R_eff
  };
  struct Model;  // the per-radius caches of bound models (model exact; law lj)

  void allocate();
  Coeff parse_coeff(int narg, char** arg, int first) const;
  Coeff mix(const Coeff& a, const Coeff& b) const;
  /// gamma/(p0 rho) = W/(P0 R) for a type pair at effective radius R.
  double gamma_bar(int it, int jt, double R) const;
  /// Per type: the largest and smallest radius of any atom (all ranks; collective).
  void radius_bounds();
  /// The contact's loss per detachment dw E* R^3 (energy), from a model bound at R.
  double loss_per_cycle(int it, int jt, double R);
  /// Law lj: the type pair's model bound at effective radius R (cached per type pair, `cache N` radii).
  const adhroll::LJAsperity& lj_model(int it, int jt, double R);
  /// Law lj, smooth contacts: the state by adhroll::step (the far-field attraction acts outside the loop too);
  /// `was`/`now`: attached before and after; adds a completed loop's loss. Returns the normal force.
  double lj_step(int it, int jt, double R, double c_over_R, bool was, bool& now, double share);
  /// The largest jump-out separation over effective radii in (0, R_max] (bound models, at init).
  double reach(int it, int jt, double R_max, double R_min);
  [[noreturn]] void fail_pair(int i, int j, double c, const char* what);
  /// Binds the rough sphere of a type pair (once per material; every contact scales it to its own R_eff) and
  /// checks RHO against the pair's smallest effective radius. Returns the jump-out separation -c^l (length).
  double bind_rough(int it, int jt, double R_min);
  /// One step of a rough contact (listed pair i, jj-th neighbour j) at penetration c and effective radius R:
  /// advances its reduced state, adds its loss, queues its rolling-resistance moment for the history fix and
  /// returns the normal force (> 0 pushes apart). Sets `attached`.
  double rough_step(int i, int j, int jj, int it, int jt, double R, double c, const double n[3], double share,
                    bool& attached);

  adhroll_lammps::ModelOptions options_;
  adhroll_lammps::ModelTables tables_;  // the law's table (none with model exact)
  std::unique_ptr<Model> model_;
  std::vector<Coeff> coeff_;  // [(ntypes+1)^2], index it*(ntypes+1)+jt
  std::vector<Derived> derived_;
  std::vector<std::shared_ptr<const adhroll::RoughSphere> > spheres_;  // per type pair (rough only), rho/R = 1/2
  std::vector<double> rmax_, rmin_;                                    // per type
  /// The table's material of a listed pair at (i, jj) (model table): each contact has its own R_eff, so its own
  /// gammabar = W/(P0 R_eff), located on the table once and kept while the neighbour list stands.
  inline adhroll::LocatedMaterial& located(int i, int jj, double gamma_bar_R, double p0_bar);
  FixAdhrollPairHistory* history_ = nullptr;
  // Per listed pair: its material's index in located_, or -1 (none yet). Both are emptied at each new neighbour list;
  // located_ holds only the pairs that came within range since (448 bytes each).
  std::vector<int> slot_;
  std::vector<adhroll::LocatedMaterial> located_;
  bigint located_list_ = -1;  // the timestep of the neighbour list they follow (neighbor->lastcall)
  bool any_tangential_ = false;
  bool any_rough_ = false;
  double attached_ = 0;  // this step's attached contacts on this rank (ghost pairs count 1/2 with newton off)
  std::size_t index(int it, int jt) const { return static_cast<std::size_t>(it) * (atom->ntypes + 1) + jt; }
};

}  // namespace LAMMPS_NS

#endif
#endif
