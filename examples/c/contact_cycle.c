/* One asperity contact driven through three approach-withdrawal cycles, as a DEM code would step it:
   the hysteresis lives in an adhroll_contact (two doubles) per contact. Units: rho units. */
#include <adhroll/adhroll.h>
#include <math.h>
#include <stdio.h>

int main(void) {
  adhroll_table* table = NULL;
  adhroll_asperity* asp = NULL;
  adhroll_contact contact = {{0.0, 0.0}}; /* all zero: never touched */
  double c_r, c_l, dw, c, q, q_prev = 0.0, c_prev, work = 0.0;
  int i;
  if (adhroll_table_open(NULL, &table) != ADHROLL_OK ||                 /* the embedded table */
      adhroll_asperity_bind(table, 0.01, 0.1, 0, &asp) != ADHROLL_OK || /* gamma/(p0 rho), p0/E* */
      adhroll_asperity_scalars(asp, NULL, &c_r, &c_l, &dw, NULL) != ADHROLL_OK) {
    fprintf(stderr, "adhroll: %s\n", adhroll_last_error());
    return 1;
  }
  /* c(t) swings from below the jump-out c^l to above the jump-in c^r; integrate q dc (trapezoids). */
  c_prev = c_l - 0.01;
  for (i = 0; i <= 30000; ++i) {
    c = c_l - 0.01 + (0.05 - c_l) * 0.5 * (1.0 - cos(i * 3 * 2 * 3.14159265358979 / 30000));
    if (adhroll_contact_step(asp, &contact, c, &q, NULL) != ADHROLL_OK) {
      fprintf(stderr, "adhroll: %s\n", adhroll_last_error());
      return 1;
    }
    if (i > 0) work += 0.5 * (q + q_prev) * (c - c_prev);
    q_prev = q;
    c_prev = c;
  }
  printf("c^r = %.6g, c^l = %.6g, loss per cycle dw = %.6g (E* rho^3)\n", c_r, c_l, dw);
  printf("%g loops completed; dissipated %.6g = %.6f dw\n", contact.state[1], work, work / dw);
  adhroll_asperity_free(asp);
  adhroll_table_free(table);
  /* Trapezoids across the two jumps cost about |q| dc each: well below a percent of dw here. */
  return contact.state[1] == 3.0 && fabs(work / dw - 3.0) < 0.03 ? 0 : 1;
}
