// A Maugis-Dugdale sphere and a rough cylinder in SI units (adhroll/si.hpp).
#include <adhroll/si.hpp>

#include <cstdio>

int main() {
  using namespace adhroll;
  // A 1 um asperity tip: E* = 1 GPa, w = 1 J/m^2, p0 = 100 MPa (gamma/(p0 rho) = 0.01, p0/E* = 0.1).
  const si::Sphere tip(/*radius*/ 1e-6, /*elastic_modulus*/ 1e9, /*work_of_adhesion*/ 1.0, /*cohesive_stress*/ 1e8);
  std::printf("jump-in at %.4g m, jump-out at %.4g m, pull-off %.4g N, loss per cycle %.4g J\n",
              tip.jump_in_penetration(), tip.jump_out_penetration(), tip.pull_off_force(), tip.loss_per_cycle());
  for (double pen : {-5e-9, 2e-8})
    std::printf("penetration %g m: force %.5g N approaching, %.5g N withdrawing\n", pen,
                tip.force(pen, Branch::approach), tip.force(pen, Branch::withdrawal));

  // A cylinder of radius 100 um with 5000 such tips around it, rolling under 10 kN per metre of length.
  const si::Cylinder roller(tip, /*radius*/ 1e-4, /*N*/ 5000);
  const si::CylinderState s = roller.at_load(/*load_per_length*/ 1e4);  // the smallest root: see si.hpp
  std::printf("under %.4g N/m: penetration %.4g m, moment %.4g N m/m, %g + %g tips in contact\n", s.load_per_length,
              s.penetration, s.moment_per_length, s.N_r, s.N_l);
  // Tip heights Gaussian with r.m.s. 1 um in the moment alone (the paper's mixed model, GM2007 (4.4)).
  si::Evaluation mixed;
  mixed.sigma = 1e-6;
  std::printf("rolling-resistance coefficient mu_r = M/(P R) = %.4g (single-level), %.4g (sigma = 1 um)\n",
              roller.rolling_resistance(1e4), roller.rolling_resistance(1e4, mixed));
  // Tip heights Gaussian (sigma = 10 nm) in the load too; how much the roller bobs; the stretched assumptions.
  si::Evaluation gaussian;
  gaussian.heights = Heights::gaussian;
  gaussian.sigma = 1e-8;
  const si::CylinderState g = roller.state(s.penetration, gaussian);
  const si::PhaseRange bob = roller.phase_range(1e4);
  std::printf("expected load %.4g N/m there; rolling, it bobs by %.3g m; %zu model assumptions stretched\n",
              g.load_per_length, bob.penetration_max - bob.penetration_min, roller.warnings(s.penetration).size());
  return 0;
}
