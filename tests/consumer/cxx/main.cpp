// Links the installed adhroll from a C++-only project: the embedded table against the exact model at one
// point, and the SI sphere against the rho-unit asperity it wraps.
#include <adhroll/adhroll.hpp>
#include <adhroll/si.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const adhroll::TableAsperity a = adhroll::AsperityTable::embedded().asperity(0.01, 0.1);
  const adhroll::ExactAsperity e(adhroll::Material(0.01, 0.1));
  const double q = a.q_l(0.05), qe = e.withdrawal(0.05).q_over_Estar_rho2;
  const double err = std::fabs(q - qe) / std::fabs(qe);
  std::printf("q_l(0.05) table %.12g exact %.12g rel err %.2e\n", q, qe, err);
  // rho = 1 um, E* = 1 GPa, w = 0.01 J/m^2, p0 = 100 MPa: gamma/(p0 rho) = 1e-4, p0/E* = 0.1.
  const adhroll::si::Sphere s(1e-6, 1e9, 0.01, 1e8);
  const adhroll::TableAsperity b = adhroll::AsperityTable::embedded().asperity(1e-4, 0.1);
  const double f = s.force(5e-8, adhroll::Branch::withdrawal), fb = b.q_l(0.05) * 1e9 * 1e-12;
  std::printf("si force %.12g N, rho units %.12g N\n", f, fb);
  // The runtime's accuracy bound (1e-7); the SI force is the same table value times E* rho^2 (a few ulps).
  return err <= 1e-7 && std::fabs(f - fb) <= 1e-14 * std::fabs(fb) ? 0 : 1;
}
