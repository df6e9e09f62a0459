// The rolling-resistance torque of fix adhroll/roll near omega = 0 (lammps/README.md, "At omega = 0"), and the
// same rule for a contact between two bodies (the torque pair_style adhroll's rough contact applies).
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

/// The same rule for a contact between bodies i and j: the torque on i (j gets its opposite) that resists their
/// relative rolling spin w = omega_i - omega_j (the caller removes the twist about the contact normal). With
/// k = dt ftm2v (1/I_i + 1/I_j), the change of w per unit torque over one step, and tau_other the other torques
/// as the equivalent relative torque (I_i I_j/(I_i + I_j)) (tau_i/I_i - tau_j/I_j), the relative spin one step
/// later without this torque is w* = w + k tau_other. The result is -u min(M, |u|) / |u| with u = w/k + tau_other:
/// the full moment against w* while it cannot reverse it within one step, else exactly what stops it; so it never
/// reverses the relative spin and holds a contact at rest under other torques below M.
inline void resisting_pair_torque(double M, const double w[3], const double tau_other[3], double k, double out[3]) {
  double u[3], n2 = 0.0;
  for (int a = 0; a < 3; ++a) {
    u[a] = w[a] / k + tau_other[a];
    n2 += u[a] * u[a];
  }
  const double n = std::sqrt(n2);
  const double s = n > M ? M / n : 1.0;
  for (int a = 0; a < 3; ++a) out[a] = -s * u[a];
}

}  // namespace adhroll_lammps
