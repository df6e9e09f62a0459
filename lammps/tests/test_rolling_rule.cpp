// The rolling-resistance torque near omega = 0 (lammps/src/rolling_rule.h), on its own.
#include <catch2/catch.hpp>

#include "rolling_rule.h"

using adhroll_lammps::resisting_torque;

namespace {
constexpr double M = 2.0, k = 0.1;  // moment, spin change per unit torque over one step
// The spin one step later, with the other torque and the resisting one.
double next_spin(double omega, double tau_other) {
  return omega + k * (tau_other + resisting_torque(M, omega, tau_other, k));
}
}  // namespace

TEST_CASE("the full moment opposes a spin it cannot stop within one step", "[lammps]") {
  CHECK(resisting_torque(M, 5.0, 0.0, k) == -M);
  CHECK(resisting_torque(M, -5.0, 0.0, k) == M);
  CHECK(resisting_torque(M, 0.2 + 1e-12, 0.0, k) == -M);  // |omega|/k just above M
}

TEST_CASE("a spin the moment can stop within one step is stopped, not reversed", "[lammps]") {
  for (double omega : {0.15, -0.15, 1e-9, -1e-300}) {
    const double tau = resisting_torque(M, omega, 0.0, k);
    CHECK(std::fabs(tau) <= M);
    // Exactly what stops it, to the rounding of one product and one quotient.
    CHECK(std::fabs(next_spin(omega, 0.0)) <= 4e-16 * std::fabs(omega));
  }
}

TEST_CASE("a disk at rest stays at rest while the other torques stay below M", "[lammps]") {
  for (double tau_other : {0.0, 1.5, -1.5, M, -M}) {
    CHECK(resisting_torque(M, 0.0, tau_other, k) == -tau_other);
    CHECK(next_spin(0.0, tau_other) == 0.0);
  }
  // Above M the disk starts to turn, under the difference.
  CHECK(resisting_torque(M, 0.0, 3.0, k) == -M);
  CHECK(next_spin(0.0, 3.0) == Approx(k * (3.0 - M)).epsilon(1e-15));
}
