// The rolling-resistance torque of fix adhroll/roll near omega = 0 (lammps/README.md, "At omega = 0").
// No LAMMPS dependency, so that it is tested on its own (lammps/tests/test_rolling_rule.cpp).
#pragma once
#include <algorithm>
#include <cmath>

namespace adhroll_lammps {

/// The torque about z that resists rolling: -sign(w*) min(M, |w*|/k), where w* = omega + k tau_other is the spin
/// the disk would have one step later without it (k = dt ftm2v / I: spin change per unit torque over one step;
/// tau_other: the torque already on the disk). The full moment M while it cannot reverse the spin within one
/// step, else exactly what stops it. Computed as -clamp(omega/k + tau_other, -M, M), so that a disk at rest
/// under |tau_other| <= M gets exactly -tau_other and stays exactly at rest.
inline double resisting_torque(double M, double omega, double tau_other, double k) {
  return -std::clamp(omega / k + tau_other, -M, M);
}

}  // namespace adhroll_lammps
