// The C++ API in a few lines: bind a material, evaluate it, sum it over a rough cylinder (adhroll.hpp).
#include <adhroll/adhroll.hpp>

#include <cstdio>

int main() {
  using namespace adhroll;
  // Bind a material once (lambda, the scales, the exact scalars, its own cells); states are then lookups.
  // ModelSource::table refuses a material outside the table; table_or_exact solves the exact model there.
  const AsperityModel asperity = AsperityModel::bind(ModelSource::table, /*gamma/(p0 rho)*/ 0.01, /*p0/E**/ 0.1);
  const AsperityState s = asperity.withdrawal(/*c/rho*/ 0.02);  // q^l/(E* rho^2), a/rho
  double c[3] = {-0.015, 0.0, 0.05}, q[3];
  asperity.evaluate(Branch::approach, c, 3, q, nullptr);  // a batch on one branch
  std::printf("c^r = %g, c^l = %.6g, dw = %.6g; q^l(0.02) = %.6g, q^r(0.05) = %.6g\n", asperity.c_r(), asperity.c_l(),
              asperity.dw(), s.q_over_Estar_rho2, q[2]);

  // A rough cylinder of N = 5000 such asperities, rho/R = 0.01 (R units, per row of asperities).
  const Cylinder cyl(asperity, Geometry{/*rho/R*/ 0.01, /*N*/ 5000});
  const LoadSolutions all = cyl.solve_load(/*P/(E* R^2)*/ 1.25e-4);  // every root and every jump over it
  const CylinderState st = cyl.state(all.c_over_R.front());
  std::printf("P = 1.25e-4 at c/R = %.6g: N_r = %g, N_l = %g, M/(E* R^3) = %.6g\n", st.c_over_R, st.N_r, st.N_l,
              st.moment_over_EstarR3);

  // How each state is evaluated is one value: here Gaussian asperity heights of r.m.s. sigma/R = 2e-5.
  Evaluation gaussian;
  gaussian.heights = Heights::gaussian;
  gaussian.sigma_over_R = 2e-5;
  std::printf("with Gaussian heights: P/(E* R^2) = %.6g there\n", cyl.load_over_EstarR2(st.c_over_R, gaussian));
  return all.c_over_R.empty() ? 1 : 0;
}
