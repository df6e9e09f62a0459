// The per-contact history of pair_style adhroll (fix_adhroll_pair_history.h).
#include "fix_adhroll_pair_history.h"

#include <algorithm>
#include <cstring>

#include "neigh_list.h"
#include "output.h"
#include "rolling_rule.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int kEntry = FixAdhrollPairHistory::n_record + 1;  // partner tag, then its record
// A record as the pair's other atom sees it: the tangential spring's elongation (entries 1-3) changes sign.
void mirrored(const double* rec, double* out) {
  for (int k = 0; k < FixAdhrollPairHistory::n_record; ++k) out[k] = (k >= 1 && k <= 3) ? -rec[k] : rec[k];
}
}  // namespace

FixAdhrollPairHistory::FixAdhrollPairHistory(LAMMPS* lmp, int narg, char** arg) : Fix(lmp, narg, arg) {
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange_dynamic = 1;
  maxexchange = 1;
  comm_forward = 3;  // the torques on ghost atoms, for the rolling torques
  comm_reverse = 3;  // the rolling torques on ghost atoms, to their owners (newton_pair on)
  FixAdhrollPairHistory::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixAdhrollPairHistory::~FixAdhrollPairHistory() {
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
}

int FixAdhrollPairHistory::setmask() {
  return PRE_EXCHANGE | POST_NEIGHBOR | END_OF_STEP | POST_FORCE | MIN_PRE_EXCHANGE | MIN_POST_NEIGHBOR;
}

void FixAdhrollPairHistory::init() {
  if (!atom->tag_enable) error->all(FLERR, std::string("pair_style adhroll: needs atom IDs (atom_modify id yes)"));
}

bool FixAdhrollPairHistory::record_at(std::size_t k, double* rec) const {
  rec[0] = flags_[k];
  bool any = rec[0] != 0.0;
  for (int m = 0; m < n_extra; ++m) {
    rec[1 + m] = extra_[k * n_extra + m];
    any = any || rec[1 + m] != 0.0;
  }
  return any;
}

void FixAdhrollPairHistory::records_to_partners() {
  if (!records_valid_ || list_ == nullptr) return;  // the partner lists are current already
  const tagint* tag = atom->tag;
  const bool newton = force->newton_pair != 0;
  const int nclear = newton ? nall_list_ : nlocal_list_;
  for (int i = 0; i < nclear; ++i) partners_[i].clear();
  double rec[n_record], mirror[n_record];
  for (int ii = 0; ii < list_->inum; ++ii) {
    const int i = list_->ilist[ii];
    const int* jlist = list_->firstneigh[i];
    for (int jj = 0; jj < list_->numneigh[i]; ++jj) {
      if (!record_at(first_[i] + static_cast<std::size_t>(jj), rec)) continue;
      const int j = jlist[jj] & NEIGHMASK;
      partners_[i].push_back(static_cast<double>(tag[j]));
      partners_[i].insert(partners_[i].end(), rec, rec + n_record);
      if (j < nlocal_list_ || newton) {
        mirrored(rec, mirror);
        partners_[j].push_back(static_cast<double>(tag[i]));
        partners_[j].insert(partners_[j].end(), mirror, mirror + n_record);
      }
    }
  }
  // newton_pair on: the ghosts' records go to their owners (reverse_comm below), then leave the ghosts.
  if (newton) {
    comm->reverse_comm_fix_variable(this);
    for (int i = nlocal_list_; i < nall_list_; ++i) partners_[i].clear();
  }
  std::size_t most = 0;
  for (int i = 0; i < nlocal_list_; ++i) most = std::max(most, partners_[i].size());
  maxexchange = static_cast<int>(most) + 1;
}

void FixAdhrollPairHistory::partners_to_records() {
  if (list_ == nullptr) return;
  const tagint* tag = atom->tag;
  const int nlocal = atom->nlocal;
  first_.assign(static_cast<std::size_t>(nlocal) + 1, 0);
  std::size_t total = 0;
  for (int ii = 0; ii < list_->inum; ++ii) {
    const int i = list_->ilist[ii];
    first_[i] = total;
    total += static_cast<std::size_t>(list_->numneigh[i]);
  }
  flags_.assign(total, 0.0);
  extra_.assign(total * n_extra, 0.0);
  for (int ii = 0; ii < list_->inum; ++ii) {
    const int i = list_->ilist[ii];
    const std::vector<double>& p = partners_[i];
    if (p.empty()) continue;
    const int* jlist = list_->firstneigh[i];
    for (int jj = 0; jj < list_->numneigh[i]; ++jj) {
      const double t = static_cast<double>(tag[jlist[jj] & NEIGHMASK]);
      for (std::size_t k = 0; k < p.size(); k += kEntry)
        if (p[k] == t) {
          flags(i)[jj] = p[k + 1];
          std::memcpy(extra(i, jj), &p[k + 2], n_extra * sizeof(double));
          break;
        }
    }
  }
  nlocal_list_ = nlocal;
  nall_list_ = nlocal + atom->nghost;
  records_valid_ = true;
}

const double* FixAdhrollPairHistory::find(int i, int j) const {
  if (!records_valid_ || list_ == nullptr) return nullptr;
  for (const int a : {i, j}) {
    const int b = a == i ? j : i;
    if (a >= nlocal_list_) continue;
    const int* jlist = list_->firstneigh[a];
    for (int jj = 0; jj < list_->numneigh[a]; ++jj)
      if ((jlist[jj] & NEIGHMASK) == b) return flags_.data() + first_[a] + jj;
  }
  return nullptr;
}

const double* FixAdhrollPairHistory::find_extra(int i, int j) const {
  const double* flag = find(i, j);
  return flag == nullptr ? nullptr : extra_.data() + static_cast<std::size_t>(flag - flags_.data()) * n_extra;
}

void FixAdhrollPairHistory::setup_post_neighbor() { partners_to_records(); }

void FixAdhrollPairHistory::pre_exchange() {
  records_to_partners();
  records_valid_ = false;  // the atoms are about to move: the list's indices go stale
  rolls_.clear();          // and so do the queued moments' (the pair style queues them again)
}

void FixAdhrollPairHistory::post_neighbor() { partners_to_records(); }

void FixAdhrollPairHistory::end_of_step() {
  // A restart file written at the end of this step takes the partner lists: bring them up to date.
  if (output->restart_flag && output->next_restart == update->ntimestep) records_to_partners();
}

void FixAdhrollPairHistory::setup(int /*vflag*/) {
  if (rolling_) apply_rolling();
}

void FixAdhrollPairHistory::post_force(int /*vflag*/) {
  if (rolling_) apply_rolling();
}

void FixAdhrollPairHistory::apply_rolling() {
  // Collective (forward and reverse communication): every rank comes here on every step once rolling is on.
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  const bool newton = force->newton_pair != 0;
  double** torque = atom->torque;
  double** omega = atom->omega;
  const double* rmass = atom->rmass;
  const double* radius = atom->radius;
  torque_all_.assign(3 * static_cast<std::size_t>(nall), 0.0);
  for (int i = 0; i < nlocal; ++i)
    for (int a = 0; a < 3; ++a) torque_all_[3 * i + a] = torque[i][a];
  comm->forward_comm_fix(this, 3);  // the ghosts' torques: their owners' totals
  rolling_tq_.assign(torque_all_.size(), 0.0);
  const double dt_ftm2v = update->dt * force->ftm2v;
  for (const Roll& r : rolls_) {
    const double Ii = 0.4 * rmass[r.i] * radius[r.i] * radius[r.i];  // solid spheres (fix nve/sphere's inertia)
    const double Ij = 0.4 * rmass[r.j] * radius[r.j] * radius[r.j];
    const double Ieq = Ii * Ij / (Ii + Ij);
    double w[3], tau[3];
    for (int a = 0; a < 3; ++a) {
      w[a] = omega[r.i][a] - omega[r.j][a];
      tau[a] = Ieq * (torque_all_[3 * r.i + a] / Ii - torque_all_[3 * r.j + a] / Ij);
    }
    // Rolling only: the twist about the normal is not resisted.
    const double wn = w[0] * r.n[0] + w[1] * r.n[1] + w[2] * r.n[2];
    const double tn = tau[0] * r.n[0] + tau[1] * r.n[1] + tau[2] * r.n[2];
    for (int a = 0; a < 3; ++a) {
      w[a] -= wn * r.n[a];
      tau[a] -= tn * r.n[a];
    }
    double out[3];
    adhroll_lammps::resisting_pair_torque(r.M, w, tau, dt_ftm2v * (1.0 / Ii + 1.0 / Ij), out);
    for (int a = 0; a < 3; ++a) rolling_tq_[3 * r.i + a] += out[a];
    if (newton || r.j < nlocal)
      for (int a = 0; a < 3; ++a) rolling_tq_[3 * r.j + a] -= out[a];
  }
  if (newton) {
    exchange_ = Exchange::torques;
    comm->reverse_comm_fix(this, 3);
    exchange_ = Exchange::partners;
  }
  for (int i = 0; i < nlocal; ++i)
    for (int a = 0; a < 3; ++a) torque[i][a] += rolling_tq_[3 * i + a];
}

void FixAdhrollPairHistory::post_run() { records_to_partners(); }

void FixAdhrollPairHistory::write_restart(FILE* fp) {
  double total = 0.0;
  MPI_Allreduce(&loss_, &total, 1, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    const int size = static_cast<int>(sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(&total, sizeof(double), 1, fp);
  }
}

void FixAdhrollPairHistory::restart(char* buf) {
  double total = 0.0;
  std::memcpy(&total, buf, sizeof(double));
  loss_ = comm->me == 0 ? total : 0.0;  // summed over ranks wherever it is read
}

// ---- per-atom partner lists: grown, copied, exchanged and written to restart files with the atoms ----

double FixAdhrollPairHistory::memory_usage() {
  double bytes = static_cast<double>((flags_.capacity() + extra_.capacity()) * sizeof(double) +
                                     first_.capacity() * sizeof(std::size_t));
  for (const auto& p : partners_) bytes += static_cast<double>(sizeof(p) + p.capacity() * sizeof(double));
  return bytes;
}

void FixAdhrollPairHistory::grow_arrays(int nmax) { partners_.resize(static_cast<std::size_t>(nmax)); }

void FixAdhrollPairHistory::copy_arrays(int i, int j, int /*delflag*/) { partners_[j] = partners_[i]; }

void FixAdhrollPairHistory::set_arrays(int i) { partners_[i].clear(); }

int FixAdhrollPairHistory::pack_exchange(int i, double* buf) {
  const std::vector<double>& p = partners_[i];
  buf[0] = static_cast<double>(p.size());
  std::copy(p.begin(), p.end(), buf + 1);
  return static_cast<int>(p.size()) + 1;
}

int FixAdhrollPairHistory::unpack_exchange(int nlocal, double* buf) {
  const int n = static_cast<int>(buf[0]);
  partners_[nlocal].assign(buf + 1, buf + 1 + n);
  return n + 1;
}

int FixAdhrollPairHistory::pack_restart(int i, double* buf) {
  const std::vector<double>& p = partners_[i];
  buf[0] = static_cast<double>(p.size() + 2);  // LAMMPS's convention: this fix's value count, itself included
  buf[1] = static_cast<double>(p.size());
  std::copy(p.begin(), p.end(), buf + 2);
  return static_cast<int>(p.size()) + 2;
}

void FixAdhrollPairHistory::unpack_restart(int nlocal, int nth) {
  double** extra = atom->extra;
  int m = 0;
  for (int k = 0; k < nth; ++k) m += static_cast<int>(extra[nlocal][m]);  // skip the fixes stored before this one
  const int n = static_cast<int>(extra[nlocal][m + 1]);
  partners_[nlocal].assign(extra[nlocal] + m + 2, extra[nlocal] + m + 2 + n);
}

int FixAdhrollPairHistory::size_restart(int i) { return static_cast<int>(partners_[i].size()) + 2; }

int FixAdhrollPairHistory::maxsize_restart() {
  int most = 2;
  for (int i = 0; i < atom->nlocal; ++i) most = std::max(most, size_restart(i));
  return most;
}

int FixAdhrollPairHistory::pack_reverse_comm_size(int n, int first) {
  int size = 0;
  for (int i = first; i < first + n; ++i) size += static_cast<int>(partners_[i].size()) + 1;
  return size;
}

int FixAdhrollPairHistory::pack_forward_comm(int n, int* list, double* buf, int /*pbc_flag*/, int* /*pbc*/) {
  double** torque = atom->torque;
  int m = 0;
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) buf[m++] = list[k] < atom->nlocal ? torque[list[k]][a] : torque_all_[3 * list[k] + a];
  return m;
}

void FixAdhrollPairHistory::unpack_forward_comm(int n, int first, double* buf) {
  for (int k = 0; k < 3 * n; ++k) torque_all_[3 * static_cast<std::size_t>(first) + k] = buf[k];
}

int FixAdhrollPairHistory::pack_reverse_comm(int n, int first, double* buf) {
  if (exchange_ == Exchange::torques) {
    std::copy(rolling_tq_.begin() + 3 * first, rolling_tq_.begin() + 3 * (first + n), buf);
    return 3 * n;
  }
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    const std::vector<double>& p = partners_[i];
    buf[m++] = static_cast<double>(p.size());
    std::copy(p.begin(), p.end(), buf + m);
    m += static_cast<int>(p.size());
  }
  return m;
}

void FixAdhrollPairHistory::unpack_reverse_comm(int n, int* list, double* buf) {
  if (exchange_ == Exchange::torques) {
    for (int k = 0; k < n; ++k)
      for (int a = 0; a < 3; ++a) rolling_tq_[3 * static_cast<std::size_t>(list[k]) + a] += buf[3 * k + a];
    return;
  }
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int size = static_cast<int>(buf[m++]);
    std::vector<double>& p = partners_[list[k]];
    p.insert(p.end(), buf + m, buf + m + size);
    m += size;
  }
}
