/* adhroll's C API (C99, and C++): the asperity, its per-contact hysteresis, the rough cylinder and the
 * rough sphere.
 *
 * Units as the command line tool: rho units for one asperity (c/rho, q/(E* rho^2), a/rho,
 * dw/(E* rho^3), with gamma_over_p0rho = gamma/(p0 rho) and p0_over_Estar = p0/E*), R units for the
 * cylinder (c/R, P/(E* R^2), S/R^2, M/(E* R^3), per row of asperities) and for the sphere (c/R,
 * P/(E* R^2), M/(E* R^3), S_r/R^2, with its density ETA = eta R^2). c > 0 is pressed in, q > 0 is
 * compressive.
 *
 * Errors. Every int function returns ADHROLL_OK or an error code. A failing call sets this thread's
 * message (adhroll_last_error(), which names the offending value and the valid range), writes nothing
 * through its output pointers, and leaves *out NULL. A successful call sets the message to "". No C++
 * exception crosses this interface.
 *
 * Threads. Handles are immutable after creation and every call on them is thread-safe; free a handle
 * only when no call uses it. An adhroll_contact belongs to its caller (one per contact, not shared).
 * A cylinder, a sphere or an asperity keeps what it needs alive: the table and the asperity it was made from
 * may be freed first.
 */
#ifndef ADHROLL_ADHROLL_H
#define ADHROLL_ADHROLL_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

enum {
  ADHROLL_OK = 0,
  ADHROLL_BAD_ARGUMENT = 1,
  ADHROLL_BAD_TABLE = 2,
  ADHROLL_OUT_OF_DOMAIN = 3,
  ADHROLL_INTERNAL = 4
};
enum { ADHROLL_APPROACH = 0, ADHROLL_WITHDRAWAL = 1 };
/* Adhesion laws (docs/model.md §15) and where a bound model's states come from. */
enum { ADHROLL_LAW_MD = 0, ADHROLL_LAW_LJ = 1 };
enum { ADHROLL_SOURCE_TABLE = 0, ADHROLL_SOURCE_EXACT = 1, ADHROLL_SOURCE_TABLE_OR_EXACT = 2 };
typedef struct adhroll_table adhroll_table;       /* opaque */
typedef struct adhroll_asperity adhroll_asperity; /* opaque: a bound material (table or exact) */
typedef struct adhroll_cylinder adhroll_cylinder; /* opaque */
/* Per-contact hysteresis: state[0] is 1 while attached, else 0; state[1] counts the completed
   attach-detach loops (each lost dw). All zero: never touched. Other values are refused. */
typedef struct adhroll_contact {
  double state[2];
} adhroll_contact; /* all zero: never touched */

/* --- Version and errors -------------------------------------------------------------------------- */

/* The library's version, "major.minor.patch". */
const char* adhroll_version(void);
/* This thread's last failure; "" after a successful call. Valid until this thread's next call. */
const char* adhroll_last_error(void);

/* --- Tables ---------------------------------------------------------------------------------------- */

/* Opens and validates a table file, or the embedded default table for path NULL (ADHROLL_BAD_TABLE if
   the file is missing or bad). */
int adhroll_table_open(const char* path, adhroll_table** out);
/* Frees a table; NULL is a no-op (as for every _free below). */
void adhroll_table_free(adhroll_table* t);

/* --- Asperities (rho units) ------------------------------------------------------------------------- */

/* Binds a material. On a table: ADHROLL_OUT_OF_DOMAIN outside the table's domain unless exact_fallback
   is 1 (then the exact model serves it); exact_fallback must be 0 or 1. t NULL: the exact model, for
   any finite gamma_over_p0rho > 0 and p0_over_Estar > 0. */
int adhroll_asperity_bind(const adhroll_table* t, double gamma_over_p0rho, double p0_over_Estar, int exact_fallback,
                          adhroll_asperity** out);
/* Binds a material under an adhesion law on the embedded tables: ADHROLL_LAW_MD gives the model
   adhroll_asperity_bind gives (on the default table, or exact), ADHROLL_LAW_LJ the Lennard-Jones law's (its
   table: ADHROLL_OUT_OF_DOMAIN naming mu and the domain outside it, ADHROLL_BAD_TABLE if none is built in;
   ADHROLL_SOURCE_TABLE_OR_EXACT then uses the exact Lennard-Jones model). source is an ADHROLL_SOURCE_ value. */
int adhroll_asperity_bind_law(int law, int source, double gamma_over_p0rho, double p0_over_Estar,
                              adhroll_asperity** out);
void adhroll_asperity_free(adhroll_asperity* a);
/* The asperity's law (ADHROLL_LAW_MD or _LJ), Tabor's mu, and whether its curve has jumps (has_jumps 1:
   c_r and c_l are the law's jumps; 0: a single-valued Lennard-Jones curve, no loop, dw = 0, and c_r, c_l are
   the thresholds the rough bodies use). Any output may be NULL. */
int adhroll_asperity_law(const adhroll_asperity* a, int* law, double* mu, int* has_jumps);
/* Maugis' lambda, jump-in c^r/rho, jump-out c^l/rho, loss per cycle dw/(E* rho^3) and pull-off
   min q/(E* rho^2). Any output may be NULL. */
int adhroll_asperity_scalars(const adhroll_asperity* a, double* lambda, double* c_r, double* c_l, double* dw,
                             double* pull_off);
/* n states on one branch (ADHROLL_APPROACH: q^r, ADHROLL_WITHDRAWAL: q^l): q/(E* rho^2) and a/rho at
   each c/rho <= 10. Every c is checked before anything is written; q may be the same array as
   c_over_rho; q or a_over_rho may be NULL. */
int adhroll_asperity_eval(const adhroll_asperity* a, int branch, size_t n, const double* c_over_rho, double* q,
                          double* a_over_rho);
/* 1 if the asperity computes its states by root solves (the exact model, or a table's exact fallback),
   0 if it interpolates the table. */
int adhroll_asperity_is_exact(const adhroll_asperity* a, int* is_exact);
/* The asperity's states at its jumps, each written as {c/rho, q/(E* rho^2), a/rho}: jump_out at the fold c^l (the
   last stable state on withdrawal), jump_in where the jump at c^r lands on the stable branch. Solved exactly, on a
   table too: they are the reference at the jumps (an evaluation at c^l, a rounded fold, is accurate only to about
   the square root of its rounding there). Either array may be NULL. */
int adhroll_asperity_jump_states(const adhroll_asperity* a, double jump_out[3], double jump_in[3]);

/* --- Contacts --------------------------------------------------------------------------------------- */

/* Advances the contact to c/rho and returns its state, keeping the hysteresis in *h: from all zero, q = 0
   until c >= c^r (jump-in), then the stable branch until c < c^l (jump-out), then q = 0 until c >= c^r
   again. On failure *h is unchanged. q or a_over_rho may be NULL. */
int adhroll_contact_step(const adhroll_asperity* a, adhroll_contact* h, double c_over_rho, double* q,
                         double* a_over_rho);

/* --- Cylinders (R units, per row of asperities, as the command line) -------------------------------- */

/* N asperities of radius rho around the cylinder's cross-section: 0 < rho_over_R < 1, 1 <= N <= 1e7. */
int adhroll_cylinder_new(const adhroll_asperity* a, double rho_over_R, long long N, adhroll_cylinder** out);
/* The same with the lattice at phase 0 <= phase < 1: the asperities sit at angles (i + phase) 2 pi/N from
   the bottom. Phase 0 is adhroll_cylinder_new's lattice, with one asperity at the bottom; at any other phase
   none is there, N_r counts every approaching asperity and S_n = (l/R)^2 (N_r + N_l). The moment does not
   depend on the phase. */
int adhroll_cylinder_new_phase(const adhroll_asperity* a, double rho_over_R, long long N, double phase,
                               adhroll_cylinder** out);
void adhroll_cylinder_free(adhroll_cylinder* c);
/* The cylinder's jump-in c^r/R, jump-out c^l/R and largest supported c/R. Any output may be NULL. */
int adhroll_cylinder_limits(const adhroll_cylinder* c, double* c_r, double* c_l, double* max_c);
/* Load, interacting neighbours (approaching N_r, leaving N_l), real and nominal areas at central
   penetration c/R, single-level heights. Any output may be NULL. */
int adhroll_cylinder_state(const adhroll_cylinder* c, double c_over_R, double* P, long long* N_r, long long* N_l,
                           double* S_r, double* S_n);
/* The rolling-resistance moment M/(E* R^3) per row: single-level heights for sigma_over_R = 0, the moment
   over Gaussian heights of that r.m.s. for sigma_over_R > 0 (N1 = N Phi((c - c^r)/sigma)). */
int adhroll_cylinder_moment(const adhroll_cylinder* c, double c_over_R, double sigma_over_R, double* M);
/* Every c/R with P(c) = P, ascending: *n_roots is their number, of which the first min(capacity, *n_roots)
   are written (c_roots may be NULL if capacity is 0). No root is not an error: the load is then never
   reached, or P(c) jumps over it. */
int adhroll_cylinder_solve_load(const adhroll_cylinder* c, double P, size_t capacity, double* c_roots, size_t* n_roots);

/* Gaussian heights and the phase average, as the command line's --heights gaussian --sigma-over-R S (here
   sigma_over_R > 0; 0 means single-level heights) and --phase-average (here phase_average = 1; it must be 0
   or 1, and a cylinder at a phase other than 0 refuses it). */

/* Load, counts and areas at c/R as real numbers: with sigma_over_R > 0 the expectations over independent
   Gaussian asperity heights of that r.m.s. (c/R + 8 sigma/R must not exceed the largest supported c/R),
   with phase_average = 1 the averages over the lattice phase, with both the average of the expectations;
   with sigma_over_R = 0 and phase_average = 0 adhroll_cylinder_state's values, bit for bit. Any output may
   be NULL. */
int adhroll_cylinder_expected_state(const adhroll_cylinder* c, double c_over_R, double sigma_over_R, int phase_average,
                                    double* P, double* N_r, double* N_l, double* S_r, double* S_n);
/* Every c/R where that load (as adhroll_cylinder_expected_state computes it) equals P, ascending; written as
   adhroll_cylinder_solve_load writes its roots (with sigma_over_R = 0 and phase_average = 0 it gives the same
   roots). The expected load is smooth: no gaps. The phase-averaged one jumps at c^r. */
int adhroll_cylinder_solve_load_ex(const adhroll_cylinder* c, double P, double sigma_over_R, int phase_average,
                                   size_t capacity, double* c_roots, size_t* n_roots);
/* How much a cylinder rolling steadily under the load P bobs: the lowest and the highest single-level root of
   P(c) = P over every lattice phase (c_min <= c_max, R units), and the phases in [0, 1) where they occur.
   *reached is 1 if some phase has a root, else 0; then nothing else is written. reached must not be NULL; the
   other outputs may be. Each extreme is a root at the phase reported; where the extreme root jumps away as
   the phase moves on, it is the root at the last phase (to a double) before the jump (docs/model.md §8). */
int adhroll_cylinder_phase_range(const adhroll_cylinder* c, double P, int* reached, double* c_min, double* c_max,
                                 double* phase_at_min, double* phase_at_max);
/* The model assumptions the state at c/R stretches (sigma_over_R = 0: single-level heights; > 0: the r.m.s.
   spot over Gaussian heights, with c/R + 8 sigma/R in the domain), as text: one message per line, each ending
   in '\n' ("" when nothing is stretched), in the order contact spots wider than half the pitch, a/rho > 0.2,
   |c^l|/R > 0.01. Each message names its value and its limit. *length is the full text's length without the
   terminating NUL, whatever capacity is. buf receives the first min(capacity - 1, *length) characters and a NUL
   when capacity > 0 (so the text is whole when *length < capacity); buf may be NULL if capacity is 0, length
   may be NULL. */
int adhroll_cylinder_warnings(const adhroll_cylinder* c, double c_over_R, double sigma_over_R, char* buf,
                              size_t capacity, size_t* length);

/* --- Rough spheres (R units, as the command line's `adhroll sphere`) ------------------------------------
   A rigid sphere of radius R carrying asperities of tip radius rho at areal density eta, all at one level (or
   Gaussian heights), as a continuum: every result is an expectation over the asperities' positions
   (docs/model.md §12). */

typedef struct adhroll_sphere adhroll_sphere; /* opaque */
/* The three motions: steady rolling along +x, approach from far away, withdrawal after pressing to c_max. */
enum { ADHROLL_MOTION_ROLLING = 0, ADHROLL_MOTION_APPROACH = 1, ADHROLL_MOTION_WITHDRAWAL = 2 };
/* A motion. has_c_max is 1 exactly for ADHROLL_MOTION_WITHDRAWAL, which needs c_max_over_R >= c/R (at most
   the largest supported c/R); it must be 0 for the other motions. A NULL motion is steady rolling. */
typedef struct adhroll_sphere_motion {
  int kind; /* ADHROLL_MOTION_* */
  int has_c_max;
  double c_max_over_R;
} adhroll_sphere_motion;
/* One state, as `adhroll sphere` prints it: c/R, P/(E* R^2), M/(E* R^3) (the moment resisting rolling; 0
   unless rolling), S_r/R^2 (real contact area), N (expected number of interacting asperities, a real), and
   mu_r = M/(P R) where has_mu_r is 1 (P > 0); where P <= 0, has_mu_r is 0 and mu_r is 0 (the command line's
   null). */
typedef struct adhroll_sphere_point {
  double c_over_R, P, M, S_r, N;
  int has_mu_r;
  double mu_r;
} adhroll_sphere_point;

/* Binds a rough sphere to a material: 0 < rho_over_R < 1 and density = eta R^2, finite and > 0. */
int adhroll_sphere_new(const adhroll_asperity* a, double rho_over_R, double density, adhroll_sphere** out);
void adhroll_sphere_free(adhroll_sphere* s);
/* The jump-in c^r/R, jump-out c^l/R, largest supported c/R and one asperity's loss per cycle dw/(E* R^3).
   Any output may be NULL. */
int adhroll_sphere_limits(const adhroll_sphere* s, double* c_r, double* c_l, double* max_c, double* dw);
/* The state at c/R in a motion: single-level heights for sigma_over_R = 0, the expectation over independent
   Gaussian heights of that r.m.s. for sigma_over_R > 0 (c/R + 8 sigma/R, and c_max/R + 8 sigma/R, within the
   largest supported c/R). out must not be NULL. */
int adhroll_sphere_state(const adhroll_sphere* s, double c_over_R, const adhroll_sphere_motion* motion,
                         double sigma_over_R, adhroll_sphere_point* out);
/* Every c/R with P(c) = P in the motion (sigma_over_R as for adhroll_sphere_state), ascending: at most two
   (P(c) falls, then rises, and never jumps). Written as adhroll_cylinder_solve_load writes its roots. */
int adhroll_sphere_solve_load(const adhroll_sphere* s, double P, const adhroll_sphere_motion* motion,
                              double sigma_over_R, size_t capacity, double* c_roots, size_t* n_roots);
/* The model assumptions the state at c/R stretches, as text, one message per line (each ending in '\n'; ""
   when nothing is stretched), in the order contact spots wider than half the mean spacing, a/rho > 0.2,
   |c^l|/R > 0.01, an interaction radius r/R > 0.2. buf, capacity and length as for adhroll_cylinder_warnings. */
int adhroll_sphere_warnings(const adhroll_sphere* s, double c_over_R, const adhroll_sphere_motion* motion,
                            double sigma_over_R, char* buf, size_t capacity, size_t* length);

#ifdef __cplusplus
}
#endif

#endif /* ADHROLL_ADHROLL_H */
