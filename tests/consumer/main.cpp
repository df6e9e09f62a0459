// Links the installed adhroll and checks the embedded table against the exact model at one point.
#include <adhroll/table.hpp>
#include <cmath>
#include <cstdio>

int main() {
  const adhroll::Asperity a = adhroll::TableSet::embedded().asperity(0.01, 0.1);
  const adhroll::ExactAsperity e(adhroll::Material(0.01, 0.1));
  const double q = a.q_l(0.05), qe = e.withdrawal(0.05).q_over_Estar_rho2;
  const double err = std::fabs(q - qe) / std::fabs(qe);
  std::printf("q_l(0.05) table %.12g exact %.12g rel err %.2e\n", q, qe, err);
  return err <= 1e-7 ? 0 : 1;  // the runtime's accuracy bound
}
