// The per-contact history of pair_style adhroll (an internal fix the pair style creates; lammps/README.md,
// "How the contacts keep their history"). Each contact's record lives in two places:
//  - during a run, in arrays parallel to the pair style's neighbour list (one record per listed pair), which
//    the force loop reads and writes;
//  - on reneighbouring steps, at the end of a run and before a restart file is written, copied into per-atom
//    partner lists keyed by the partner's tag, held by both atoms of every contact that has a state. Those
//    lists move with their atoms (exchange, sort, restart files); after the new list is built the records are
//    put back beside it. With newton_pair on, a pair with a ghost atom is listed on one rank only, so that
//    rank's record is sent to the ghost's owner by a reverse communication.
// It also applies the rough contacts' rolling-resistance torques (post_force, once every other torque on the
// atoms is known; see apply_rolling()).
#ifdef FIX_CLASS
// clang-format off
FixStyle(ADHROLL/PAIR/HISTORY,FixAdhrollPairHistory);
// clang-format on
#else

#ifndef ADHROLL_LAMMPS_FIX_ADHROLL_PAIR_HISTORY_H
#define ADHROLL_LAMMPS_FIX_ADHROLL_PAIR_HISTORY_H

#include <cstddef>
#include <vector>

#include "lammps_headers.h"

namespace LAMMPS_NS {

class FixAdhrollPairHistory : public Fix {
 public:
  /// Doubles per contact record: the attached flag (0 or 1), then n_extra more per-contact values (the
  /// tangential spring's elongation [0..2], the pull-off force [3], and the rough contact's reduced state [4..7]:
  /// K, X, L and c of adhroll::SphereContactHistory in length units).
  static constexpr int n_extra = 8;
  static constexpr int n_record = 1 + n_extra;
  static constexpr const char* id_name = "ADHROLL_PAIR_HISTORY";

  FixAdhrollPairHistory(class LAMMPS*, int, char**);
  ~FixAdhrollPairHistory() override;
  int setmask() override;
  void init() override;
  void setup_post_neighbor() override;
  void pre_exchange() override;
  void post_neighbor() override;
  void end_of_step() override;
  void setup(int) override;
  void post_force(int) override;
  void post_run() override;
  void min_pre_exchange() override { pre_exchange(); }
  void min_post_neighbor() override { post_neighbor(); }
  void write_restart(FILE*) override;
  void restart(char*) override;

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
  int pack_forward_comm(int, int*, double*, int, int*) override;
  void unpack_forward_comm(int, int, double*) override;
  int pack_reverse_comm_size(int, int) override;
  int pack_reverse_comm(int, int, double*) override;
  void unpack_reverse_comm(int, int*, double*) override;

  /// The neighbour list whose pairs the records follow (the pair style's), set by the pair style.
  void set_list(NeighList* list) { list_ = list; }
  /// The attached flags of atom i's listed pairs ([jj]: its jj-th neighbour), valid from post_neighbor until the
  /// next exchange. Kept apart from the other values so that the pairs far apart read one dense array.
  double* flags(int i) { return flags_.data() + first_[i]; }
  /// The other values of the listed pair (i, jj-th neighbour).
  double* extra(int i, int jj) { return extra_.data() + (first_[i] + jj) * n_extra; }
  /// The attached flag of the pair (i, j) wherever the list holds it, or null (for compute pair/local: not fast).
  const double* find(int i, int j) const;
  /// The other values of the pair (i, j) wherever the list holds it, or null.
  const double* find_extra(int i, int j) const;
  /// This rank's share of the cumulative hysteresis loss (energy), kept in restart files.
  double& loss() { return loss_; }

  /// A rough contact's rolling-resistance moment M (torque units), queued by the pair style's compute for
  /// post_force: local atom i, neighbour j (local or ghost), the unit normal n from j to i.
  struct Roll {
    int i = 0, j = 0;
    double M = 0, n[3] = {0, 0, 0};
  };
  /// Turns the rolling torques on (the pair style has rough contacts; the same on every rank: it communicates).
  void set_rolling(bool on) { rolling_ = on; }
  /// This step's queued moments, cleared by the pair style at the start of its compute.
  std::vector<Roll>& rolls() { return rolls_; }

 private:
  /// Copies every listed pair's record with a state into both atoms' partner lists (see the top).
  void records_to_partners();
  /// Puts the partner lists' records beside the current neighbour list (zero where a pair has none).
  void partners_to_records();
  /// Whether the listed pair at position k has a state, and its record (flag, then extra) in `rec`.
  bool record_at(std::size_t k, double* rec) const;
  /// Applies the queued moments by the pair form of the roll fix's rule (rolling_rule.h), with every other
  /// torque on both atoms (the owners' totals, also for ghosts) as the torque it holds against.
  void apply_rolling();

  NeighList* list_ = nullptr;
  bool records_valid_ = false;
  std::vector<double> flags_;       // one per listed pair
  std::vector<double> extra_;       // n_extra per listed pair
  std::vector<std::size_t> first_;  // first listed pair of each local atom
  int nlocal_list_ = 0, nall_list_ = 0;

  // Per atom (owned; ghosts only during records_to_partners): (partner tag, record) pairs, flattened.
  std::vector<std::vector<double> > partners_;
  double loss_ = 0.0;

  bool rolling_ = false;
  std::vector<Roll> rolls_;
  enum class Exchange { partners, torques } exchange_ = Exchange::partners;  // what reverse communication carries
  std::vector<double> torque_all_;  // [3 per atom, ghosts included] the torques before the rolling torques
  std::vector<double> rolling_tq_;  // [3 per atom, ghosts included] the rolling torques
};

}  // namespace LAMMPS_NS

#endif
#endif
