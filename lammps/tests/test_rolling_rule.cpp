// The rolling-resistance torque near omega = 0 (lammps/src/rolling_rule.h), on its own.
#include <catch2/catch.hpp>

#include "rolling_rule.h"

using adhroll_lammps::resisting_pair_torque;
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

TEST_CASE("the pair rule: the relative spin is never reversed, a contact at rest is held below M", "[lammps]") {
  const double w_fast[3] = {0.3, -0.4, 0.0}, none[3] = {0.0, 0.0, 0.0};  // |w|/k = 5 > M
  double t[3];
  resisting_pair_torque(M, w_fast, none, k, t);
  // The full moment, against w: |t| = M, t parallel to -w (to rounding).
  CHECK(std::hypot(t[0], t[1], t[2]) == Approx(M).epsilon(1e-15));
  CHECK(t[0] * w_fast[1] - t[1] * w_fast[0] == Approx(0.0).margin(1e-15));
  CHECK(t[0] * w_fast[0] + t[1] * w_fast[1] < 0.0);
  // A relative spin it can stop within one step is stopped exactly (to rounding), not reversed.
  const double w_slow[3] = {0.06, -0.08, 0.0};  // |w|/k = 1 < M
  resisting_pair_torque(M, w_slow, none, k, t);
  for (int a = 0; a < 3; ++a) CHECK(std::fabs(w_slow[a] + k * t[a]) <= 4e-16 * 0.1);
  // At rest under other torques of magnitude <= M: exactly their opposite, the contact stays at rest.
  const double rest[3] = {0.0, 0.0, 0.0}, push[3] = {1.2, -1.6, 0.0};  // |push| = 2 = M
  resisting_pair_torque(M, rest, push, k, t);
  for (int a = 0; a < 3; ++a) CHECK(t[a] == -push[a]);
  // Along one axis it is the disk rule.
  for (double omega : {5.0, 0.15, -0.15, 0.0})
    for (double tau : {0.0, 1.5, 3.0}) {
      const double w1[3] = {0.0, 0.0, omega}, t1[3] = {0.0, 0.0, tau};
      resisting_pair_torque(M, w1, t1, k, t);
      CHECK(t[2] == Approx(resisting_torque(M, omega, tau, k)).epsilon(1e-15));
    }
}
