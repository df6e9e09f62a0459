/* A C99 program using the installed adhroll through adhroll/adhroll.h: every function of the C API, its
 * results against each other (table against exact model, the contact's hysteresis against the branches),
 * and its failures (code, message naming the value, nothing written). argv[1]: the installed table file.
 * Exits 0 if every check holds; prints each failed check. */
#include <adhroll/adhroll.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

static int failures = 0;

#define CHECK(cond)                                                   \
  do {                                                                \
    if (!(cond)) {                                                    \
      ++failures;                                                     \
      printf("%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                 \
  } while (0)

/* The call failed with `code`, its message contains `needle`, and the next successful call clears it. */
static void expect_error(int rc, int code, const char* needle) {
  CHECK(rc == code);
  if (strstr(adhroll_last_error(), needle) == NULL) {
    ++failures;
    printf("message \"%s\" does not contain \"%s\"\n", adhroll_last_error(), needle);
  }
}

/* |x - ref| <= tol |ref| */
static int close_rel(double x, double ref, double tol) { return fabs(x - ref) <= tol * fabs(ref); }

static void asperities(const adhroll_table* table) {
  adhroll_asperity *t = NULL, *e = NULL;
  double lam, cr, cl, dw, po, lam_e, cr_e, cl_e, dw_e, po_e;
  const double c[4] = {-0.012, -0.005, 0.02, 0.3};
  double q[4], a[4], qe[4], ae[4];
  int i, is_exact = -1;

  CHECK(adhroll_asperity_bind(table, 0.01, 0.1, 0, &t) == ADHROLL_OK && t != NULL);
  CHECK(strcmp(adhroll_last_error(), "") == 0);
  CHECK(adhroll_asperity_bind(NULL, 0.01, 0.1, 0, &e) == ADHROLL_OK && e != NULL);
  CHECK(adhroll_asperity_scalars(t, &lam, &cr, &cl, &dw, &po) == ADHROLL_OK);
  CHECK(adhroll_asperity_scalars(e, &lam_e, &cr_e, &cl_e, &dw_e, &po_e) == ADHROLL_OK);
  CHECK(adhroll_asperity_scalars(t, NULL, NULL, NULL, NULL, NULL) == ADHROLL_OK);
  /* Both solve the scalars exactly (the table binds them by root solves): a few ulps apart at most. */
  CHECK(close_rel(lam, lam_e, 1e-15) && close_rel(cl, cl_e, 1e-12) && close_rel(dw, dw_e, 1e-12));
  CHECK(cr == -0.01 && cr_e == -0.01 && po < 0.0 && dw > 0.0 && cl < cr);
  CHECK(adhroll_asperity_is_exact(t, &is_exact) == ADHROLL_OK && is_exact == 0);
  CHECK(adhroll_asperity_is_exact(e, &is_exact) == ADHROLL_OK && is_exact == 1);

  /* The table against the exact model on both branches: normalized error <= 1e-7 (the runtime's bound;
     q is compared relative to max(|q|, the force scale F = pi w rho = pi 1e-3 in rho units)). */
  CHECK(adhroll_asperity_eval(t, ADHROLL_WITHDRAWAL, 4, c, q, a) == ADHROLL_OK);
  CHECK(adhroll_asperity_eval(e, ADHROLL_WITHDRAWAL, 4, c, qe, ae) == ADHROLL_OK);
  for (i = 0; i < 4; ++i) CHECK(fabs(q[i] - qe[i]) <= 1e-7 * fmax(fabs(qe[i]), 3.14159e-3));
  CHECK(q[0] < 0.0 && a[3] > 0.0);
  CHECK(adhroll_asperity_eval(t, ADHROLL_APPROACH, 4, c, q, NULL) == ADHROLL_OK);
  CHECK(q[0] == 0.0 && q[1] < 0.0); /* nothing below c^r on approach; adhesive just above it */
  CHECK(adhroll_asperity_eval(t, ADHROLL_APPROACH, 0, NULL, NULL, NULL) == ADHROLL_OK);

  /* Failures: code, message, nothing written. */
  {
    double bad[2] = {0.01, NAN}, out[2] = {7.0, 7.0};
    adhroll_asperity* none = NULL;
    expect_error(adhroll_asperity_eval(t, ADHROLL_APPROACH, 2, bad, out, NULL), ADHROLL_BAD_ARGUMENT, "nan");
    CHECK(out[0] == 7.0 && out[1] == 7.0);
    bad[1] = 11.0;
    expect_error(adhroll_asperity_eval(e, ADHROLL_WITHDRAWAL, 2, bad, out, out), ADHROLL_BAD_ARGUMENT, "11");
    CHECK(out[0] == 7.0 && out[1] == 7.0);
    expect_error(adhroll_asperity_eval(t, 2, 2, c, out, NULL), ADHROLL_BAD_ARGUMENT, "branch = 2");
    expect_error(adhroll_asperity_eval(t, ADHROLL_APPROACH, 2, NULL, out, NULL), ADHROLL_BAD_ARGUMENT, "c_over_rho");
    expect_error(adhroll_asperity_eval(NULL, ADHROLL_APPROACH, 2, c, out, NULL), ADHROLL_BAD_ARGUMENT, "NULL");
    CHECK(out[0] == 7.0);
    expect_error(adhroll_asperity_scalars(NULL, &lam, NULL, NULL, NULL, NULL), ADHROLL_BAD_ARGUMENT, "NULL");
    expect_error(adhroll_asperity_bind(table, 3.0, 0.1, 0, &none), ADHROLL_OUT_OF_DOMAIN, "3");
    CHECK(none == NULL);
    expect_error(adhroll_asperity_bind(table, -1.0, 0.1, 0, &none), ADHROLL_BAD_ARGUMENT, "-1");
    expect_error(adhroll_asperity_bind(NULL, 0.01, NAN, 0, &none), ADHROLL_BAD_ARGUMENT, "nan");
    expect_error(adhroll_asperity_bind(table, 0.01, 0.1, 5, &none), ADHROLL_BAD_ARGUMENT, "exact_fallback = 5");
    expect_error(adhroll_asperity_bind(table, 0.01, 0.1, 0, NULL), ADHROLL_BAD_ARGUMENT, "out");
    CHECK(none == NULL);
    CHECK(adhroll_asperity_bind(table, 3.0, 0.1, 1, &none) == ADHROLL_OK && none != NULL);
    CHECK(adhroll_asperity_is_exact(none, &is_exact) == ADHROLL_OK && is_exact == 1);
    adhroll_asperity_free(none);
  }

  /* One contact through two cycles: zero until c^r, attached down to c^l, then free again. */
  {
    adhroll_contact h = {{0.0, 0.0}};
    const double path[8] = {-0.02, -0.011, -0.009, -0.012, cl + 1e-9, cl - 1e-9, -0.009, cl - 1e-3};
    double qs, as, qw;
    int k;
    for (k = 0; k < 8; ++k) {
      CHECK(adhroll_contact_step(t, &h, path[k], &qs, &as) == ADHROLL_OK);
      if (k == 0 || k == 1 || k == 5 || k == 7) CHECK(qs == 0.0 && h.state[0] == 0.0);
      if (k == 2 || k == 3 || k == 4 || k == 6) {
        CHECK(adhroll_asperity_eval(t, ADHROLL_WITHDRAWAL, 1, &path[k], &qw, NULL) == ADHROLL_OK);
        CHECK(h.state[0] == 1.0 && qs == qw && qs < 0.0);
      }
    }
    CHECK(h.state[1] == 2.0);
    h.state[0] = 0.5;
    qs = 7.0;
    expect_error(adhroll_contact_step(t, &h, 0.0, &qs, NULL), ADHROLL_BAD_ARGUMENT, "0.5");
    CHECK(h.state[0] == 0.5 && h.state[1] == 2.0 && qs == 7.0);
    h.state[0] = 0.0;
    expect_error(adhroll_contact_step(t, &h, NAN, &qs, NULL), ADHROLL_BAD_ARGUMENT, "nan");
    expect_error(adhroll_contact_step(t, NULL, 0.0, &qs, NULL), ADHROLL_BAD_ARGUMENT, "contact");
    CHECK(qs == 7.0 && h.state[1] == 2.0);
  }

  adhroll_asperity_free(t);
  adhroll_asperity_free(e);
}

static void cylinder(const adhroll_table* table) {
  adhroll_asperity* a = NULL;
  adhroll_cylinder *c = NULL, *none = NULL;
  double P = 0, Sr, Sn, M, M_g, roots[8], cr, cl, cmax, Pr;
  long long nr, nl;
  size_t n = 99;
  const double pi = 3.14159265358979323846;

  CHECK(adhroll_asperity_bind(table, 0.01, 0.1, 0, &a) == ADHROLL_OK);
  /* Fig. 4's cylinder: rho/R = 0.01, N = 5000. */
  CHECK(adhroll_cylinder_new(a, 0.01, 5000, &c) == ADHROLL_OK && c != NULL);
  adhroll_asperity_free(a); /* the cylinder keeps its own copy */
  CHECK(adhroll_cylinder_limits(c, &cr, &cl, &cmax) == ADHROLL_OK);
  CHECK(cr == -0.01 * 0.01 && cl < cr && cmax > 0.0);
  CHECK(adhroll_cylinder_state(c, 9e-4, &P, &nr, &nl, &Sr, &Sn) == ADHROLL_OK);
  CHECK(P > 0.0 && nr > 0 && nl >= nr && Sr > 0.0);
  CHECK(fabs(Sn - pow(2.0 * pi / 5000.0, 2) * (double)(1 + nr + nl)) <= 1e-15 * Sn);
  CHECK(adhroll_cylinder_state(c, 9e-4, NULL, NULL, NULL, NULL, NULL) == ADHROLL_OK);
  CHECK(adhroll_cylinder_moment(c, 9e-4, 0.0, &M) == ADHROLL_OK && M > 0.0);
  CHECK(adhroll_cylinder_moment(c, 9e-4, 0.01, &M_g) == ADHROLL_OK && M_g > 0.0 && M_g < M);

  /* Every root of P(c) = P at the state's load: 9e-4 is one of them (to the solver's 2e-15 relative). */
  CHECK(adhroll_cylinder_solve_load(c, P, 8, roots, &n) == ADHROLL_OK && n >= 1 && n <= 8);
  {
    size_t i, hit = 0;
    for (i = 0; i < n && i < 8; ++i) {
      if (fabs(roots[i] - 9e-4) <= 1e-13) hit = 1;
      CHECK(adhroll_cylinder_state(c, roots[i], &Pr, NULL, NULL, NULL, NULL) == ADHROLL_OK);
      CHECK(fabs(Pr - P) <= 1e-12 * P);
    }
    CHECK(hit == 1);
  }
  CHECK(adhroll_cylinder_solve_load(c, P, 0, NULL, &n) == ADHROLL_OK && n >= 1);
  CHECK(adhroll_cylinder_solve_load(c, 1e3, 8, roots, &n) == ADHROLL_OK && n == 0);

  /* Failures. */
  M = 7.0;
  n = 99;
  expect_error(adhroll_cylinder_moment(c, 9e-4, -0.01, &M), ADHROLL_BAD_ARGUMENT, "sigma/R = -0.01");
  expect_error(adhroll_cylinder_moment(c, NAN, 0.0, &M), ADHROLL_BAD_ARGUMENT, "nan");
  CHECK(M == 7.0);
  expect_error(adhroll_cylinder_state(c, 2.0, &P, NULL, NULL, NULL, NULL), ADHROLL_BAD_ARGUMENT, "2");
  expect_error(adhroll_cylinder_state(NULL, 9e-4, &P, NULL, NULL, NULL, NULL), ADHROLL_BAD_ARGUMENT, "NULL");
  expect_error(adhroll_cylinder_solve_load(c, NAN, 8, roots, &n), ADHROLL_BAD_ARGUMENT, "nan");
  expect_error(adhroll_cylinder_solve_load(c, P, 8, NULL, &n), ADHROLL_BAD_ARGUMENT, "c_roots");
  CHECK(n == 99);
  expect_error(adhroll_cylinder_new(NULL, 0.01, 5000, &none), ADHROLL_BAD_ARGUMENT, "NULL");
  CHECK(adhroll_asperity_bind(NULL, 0.01, 0.1, 0, &a) == ADHROLL_OK);
  expect_error(adhroll_cylinder_new(a, 1.5, 5000, &none), ADHROLL_BAD_ARGUMENT, "1.5");
  expect_error(adhroll_cylinder_new(a, 0.01, 0, &none), ADHROLL_BAD_ARGUMENT, "N = 0");
  CHECK(none == NULL);
  adhroll_asperity_free(a);
  adhroll_cylinder_free(c);
}

/* Gaussian heights, the lattice phase, how much the cylinder bobs, and the validity warnings. */
static void rough_cylinder(const adhroll_table* table) {
  adhroll_asperity* a = NULL;
  adhroll_cylinder *c = NULL, *shifted = NULL, *none = NULL;
  double P, Sr, Sn, E_P, E_Nr, E_Nl, E_Sr, E_Sn, roots[8], Pr, lo = 7.0, hi, phi_lo, phi_hi;
  long long nr, nl;
  size_t n = 0, i, length = 99;
  int reached = 7;
  char text[1024], small[8];
  const double P_target = 1.25e-4, sigma = 1e-4;

  CHECK(adhroll_asperity_bind(table, 0.01, 0.1, 0, &a) == ADHROLL_OK);
  CHECK(adhroll_cylinder_new(a, 0.01, 5000, &c) == ADHROLL_OK);
  CHECK(adhroll_cylinder_new_phase(a, 0.01, 5000, 0.5, &shifted) == ADHROLL_OK && shifted != NULL);

  /* sigma 0 without the average: adhroll_cylinder_state's numbers, to the bit. */
  CHECK(adhroll_cylinder_state(c, 9e-4, &P, &nr, &nl, &Sr, &Sn) == ADHROLL_OK);
  CHECK(adhroll_cylinder_expected_state(c, 9e-4, 0.0, 0, &E_P, &E_Nr, &E_Nl, &E_Sr, &E_Sn) == ADHROLL_OK);
  CHECK(E_P == P && E_Nr == (double)nr && E_Nl == (double)nl && E_Sr == Sr && E_Sn == Sn);
  /* Gaussian heights: real counts, another load; the phase average too. */
  CHECK(adhroll_cylinder_expected_state(c, 9e-4, sigma, 0, &E_P, &E_Nr, NULL, NULL, NULL) == ADHROLL_OK);
  CHECK(E_P > 0.0 && E_P != P && E_Nr != floor(E_Nr));
  CHECK(adhroll_cylinder_expected_state(c, 9e-4, 0.0, 1, &E_P, NULL, NULL, NULL, NULL) == ADHROLL_OK);
  CHECK(E_P > 0.0 && E_P != P);
  /* Every root of the expected load carries it (roots converge to about 2e-15 relative in c). */
  CHECK(adhroll_cylinder_solve_load_ex(c, P_target, sigma, 0, 8, roots, &n) == ADHROLL_OK && n >= 1 && n <= 8);
  for (i = 0; i < n && i < 8; ++i) {
    CHECK(adhroll_cylinder_expected_state(c, roots[i], sigma, 0, &Pr, NULL, NULL, NULL, NULL) == ADHROLL_OK);
    CHECK(close_rel(Pr, P_target, 1e-12));
  }
  /* Another phase moves the load. */
  CHECK(adhroll_cylinder_state(shifted, 9e-4, &Pr, NULL, NULL, NULL, NULL) == ADHROLL_OK && Pr != P);

  /* The phase range holds phase 0's roots. */
  CHECK(adhroll_cylinder_phase_range(c, P_target, &reached, &lo, &hi, &phi_lo, &phi_hi) == ADHROLL_OK);
  CHECK(reached == 1 && lo <= hi && phi_lo >= 0.0 && phi_lo < 1.0 && phi_hi >= 0.0 && phi_hi < 1.0);
  CHECK(adhroll_cylinder_solve_load(c, P_target, 8, roots, &n) == ADHROLL_OK && n >= 1);
  for (i = 0; i < n && i < 8; ++i) CHECK(lo <= roots[i] && roots[i] <= hi);

  /* Warnings at the paper's Fig. 4 state: the spots (a ~ 3e-3 R) overlap at the pitch 2 pi/5000. */
  CHECK(adhroll_cylinder_warnings(c, 9e-4, 0.0, text, sizeof text, &length) == ADHROLL_OK);
  CHECK(length > 0 && length < sizeof text && strlen(text) == length && text[length - 1] == '\n');
  CHECK(strstr(text, "contact spots wider than half the pitch") != NULL);
  CHECK(adhroll_cylinder_warnings(c, 9e-4, 0.0, small, sizeof small, &length) == ADHROLL_OK);
  CHECK(strlen(small) == sizeof small - 1 && strncmp(small, text, sizeof small - 1) == 0);

  /* Failures write nothing. */
  E_P = 7.0;
  n = 99;
  length = 99;
  reached = 7;
  expect_error(adhroll_cylinder_expected_state(c, NAN, sigma, 0, &E_P, NULL, NULL, NULL, NULL), ADHROLL_BAD_ARGUMENT,
               "nan");
  expect_error(adhroll_cylinder_expected_state(shifted, 9e-4, 0.0, 1, &E_P, NULL, NULL, NULL, NULL),
               ADHROLL_BAD_ARGUMENT, "lattice phase = 0.5");
  expect_error(adhroll_cylinder_solve_load_ex(c, P_target, -sigma, 0, 8, roots, &n), ADHROLL_BAD_ARGUMENT, "sigma/R");
  expect_error(adhroll_cylinder_phase_range(c, NAN, &reached, &lo, NULL, NULL, NULL), ADHROLL_BAD_ARGUMENT, "nan");
  expect_error(adhroll_cylinder_phase_range(NULL, P_target, &reached, NULL, NULL, NULL, NULL), ADHROLL_BAD_ARGUMENT,
               "NULL");
  expect_error(adhroll_cylinder_warnings(c, NAN, 0.0, text, sizeof text, &length), ADHROLL_BAD_ARGUMENT, "nan");
  expect_error(adhroll_cylinder_new_phase(a, 0.01, 5000, 1.0, &none), ADHROLL_BAD_ARGUMENT, "phase = 1");
  CHECK(E_P == 7.0 && n == 99 && length == 99 && reached == 7 && none == NULL);

  adhroll_cylinder_free(shifted);
  adhroll_cylinder_free(c);
  adhroll_asperity_free(a);
}

/* The rough sphere: its motions, the inverse at a load, the warnings, and its refusals (nothing written). */
static void rough_sphere(const adhroll_table* table) {
  adhroll_asperity* a = NULL;
  adhroll_sphere *s = NULL, *none = NULL;
  adhroll_sphere_point st, back, kept;
  adhroll_sphere_motion withdraw = {ADHROLL_MOTION_WITHDRAWAL, 1, 1e-3};
  adhroll_sphere_motion approach = {ADHROLL_MOTION_APPROACH, 0, 0.0};
  adhroll_sphere_motion bad_kind = {7, 0, 0.0}, stray_c_max = {ADHROLL_MOTION_ROLLING, 1, 1e-3};
  adhroll_sphere_motion below = {ADHROLL_MOTION_WITHDRAWAL, 1, 1e-4};
  double cr, cl, cmax, dw, roots[4];
  size_t n = 0, i, length = 0;
  char text[512];

  CHECK(adhroll_asperity_bind(table, 0.01, 0.1, 0, &a) == ADHROLL_OK);
  /* rho/R = 1e-3 with 1e5 asperities per R^2. */
  CHECK(adhroll_sphere_new(a, 1e-3, 1e5, &s) == ADHROLL_OK && s != NULL);
  adhroll_asperity_free(a); /* the sphere keeps its own copy */
  a = NULL;
  CHECK(adhroll_sphere_limits(s, &cr, &cl, &cmax, &dw) == ADHROLL_OK && cl < cr && dw > 0.0 && cmax > 1e-3);
  CHECK(adhroll_sphere_state(s, 5e-4, NULL, 0.0, &st) == ADHROLL_OK);
  CHECK(st.c_over_R == 5e-4 && st.P > 0.0 && st.M > 0.0 && st.N > 0.0 && st.S_r > 0.0 && st.has_mu_r == 1);
  CHECK(close_rel(st.mu_r, st.M / st.P, 1e-15)); /* M/(P R) in R units */
  /* Withdrawal from c_max holds more asperities than the approach, and rolls nothing. */
  CHECK(adhroll_sphere_state(s, 5e-4, &withdraw, 0.0, &back) == ADHROLL_OK && back.M == 0.0);
  CHECK(adhroll_sphere_state(s, 5e-4, &approach, 0.0, &kept) == ADHROLL_OK && back.N > kept.N);
  /* Far out nothing interacts: mu_r is undefined. */
  CHECK(adhroll_sphere_state(s, -1.0, NULL, 0.0, &kept) == ADHROLL_OK && kept.P == 0.0 && kept.has_mu_r == 0);
  /* The load's roots carry it. */
  CHECK(adhroll_sphere_solve_load(s, st.P, NULL, 0.0, 4, roots, &n) == ADHROLL_OK && n == 1);
  for (i = 0; i < n; ++i) {
    CHECK(adhroll_sphere_state(s, roots[i], NULL, 0.0, &kept) == ADHROLL_OK);
    CHECK(close_rel(kept.P, st.P, 1e-12));
  }
  CHECK(adhroll_sphere_state(s, 5e-4, NULL, 1e-5, &kept) == ADHROLL_OK && kept.P > 0.0); /* Gaussian heights */
  CHECK(adhroll_sphere_warnings(s, 5e-4, NULL, 0.0, text, sizeof text, &length) == ADHROLL_OK);
  CHECK(strlen(text) == length && strstr(text, "a/rho") != NULL);

  /* Failures write nothing. */
  kept = st;
  n = 99;
  expect_error(adhroll_sphere_new(a, 1e-3, 0.0, &none), ADHROLL_BAD_ARGUMENT, "NULL");
  CHECK(adhroll_asperity_bind(table, 0.01, 0.1, 0, &a) == ADHROLL_OK);
  expect_error(adhroll_sphere_new(a, 1e-3, 0.0, &none), ADHROLL_BAD_ARGUMENT, "eta R^2 = 0");
  expect_error(adhroll_sphere_new(a, 1e-3, INFINITY, &none), ADHROLL_BAD_ARGUMENT, "eta R^2 = inf");
  expect_error(adhroll_sphere_new(a, 1.0, 1e5, &none), ADHROLL_BAD_ARGUMENT, "rho/R = 1");
  expect_error(adhroll_sphere_state(s, 5e-4, &bad_kind, 0.0, &kept), ADHROLL_BAD_ARGUMENT, "motion->kind = 7");
  expect_error(adhroll_sphere_state(s, 5e-4, &stray_c_max, 0.0, &kept), ADHROLL_BAD_ARGUMENT, "only to withdrawal");
  expect_error(adhroll_sphere_state(s, 5e-4, &below, 0.0, &kept), ADHROLL_BAD_ARGUMENT, "below c/R");
  expect_error(adhroll_sphere_solve_load(s, NAN, NULL, 0.0, 4, roots, &n), ADHROLL_BAD_ARGUMENT, "nan");
  CHECK(kept.P == st.P && n == 99 && none == NULL);
  adhroll_asperity_free(a);
  adhroll_sphere_free(s);
}

int main(int argc, char** argv) {
  adhroll_table *embedded = NULL, *file = NULL, *none = NULL;
  printf("adhroll %s\n", adhroll_version());
  CHECK(strlen(adhroll_version()) >= 5);
  CHECK(adhroll_table_open(NULL, &embedded) == ADHROLL_OK && embedded != NULL);
  if (argc > 1) CHECK(adhroll_table_open(argv[1], &file) == ADHROLL_OK && file != NULL);
  expect_error(adhroll_table_open("/nonexistent/adhroll.h5", &none), ADHROLL_BAD_TABLE, "/nonexistent/adhroll.h5");
  CHECK(none == NULL);
  expect_error(adhroll_table_open(NULL, NULL), ADHROLL_BAD_ARGUMENT, "out");
  adhroll_table_free(NULL);
  adhroll_asperity_free(NULL);
  adhroll_cylinder_free(NULL);
  adhroll_sphere_free(NULL);

  asperities(embedded);
  if (file) asperities(file);
  cylinder(embedded);
  rough_cylinder(embedded);
  rough_sphere(embedded);
  adhroll_table_free(embedded);
  adhroll_table_free(file);
  CHECK(adhroll_table_open(NULL, &embedded) == ADHROLL_OK);
  CHECK(strcmp(adhroll_last_error(), "") == 0);
  adhroll_table_free(embedded);

  if (failures)
    printf("%d check(s) failed\n", failures);
  else
    printf("all C API checks passed\n");
  return failures ? 1 : 0;
}
