// What the two fixes share (fix_adhroll_base.h).
#include "fix_adhroll_base.h"

#include <cstring>

namespace adhroll_lammps {

using namespace LAMMPS_NS::FixConst;

FixBase::FixBase(LAMMPS_NS::LAMMPS* lmp, int narg, char** arg, const char* style,
                 std::vector<std::string> plane_keywords)
    : Fix(lmp, narg, arg), style_(style), opt_(std::move(plane_keywords)) {}

void FixBase::finish_parse() {
  tables_ = open_tables(lmp, command(), opt_.model);
  restart_global = 1;
  dynamic_group_allow = 1;
  vector_flag = 1;
  size_vector = 3;
  global_freq = 1;
  extvector = 0;  // totals, never divided by the atom count (thermo_modify norm, the default in lj units)
}

adhroll::AsperityModel FixBase::bind(double gamma_over_p0rho, double p0_over_Estar) const {
  return tables_.bind(opt_.model, gamma_over_p0rho, p0_over_Estar);
}

int FixBase::setmask() { return POST_FORCE; }

void FixBase::init() {
  if (std::strncmp(update->integrate_style, "respa", 5) == 0)
    error->all(FLERR, command() + " does not support run_style respa");
  if (update->whichflag == 2) error->warning(FLERR, command() + " does not act during energy minimization");
}

void FixBase::setup(int vflag) {
  check_atoms();
  post_force(vflag);
}

double FixBase::compute_vector(int n) { return vector_.get(lmp, n); }

void FixBase::write_restart(FILE* fp) { vector_.write_restart(lmp, fp); }

void FixBase::restart(char* buf) { vector_.read_restart(lmp, buf); }

}  // namespace adhroll_lammps
