// The C API (adhroll/adhroll.h) over the C++ library. Every entry point runs its body through guard(),
// which catches every exception, maps adhroll::ErrorKind to a return code and keeps the message per
// thread. Bodies compute everything first and write their outputs last, so a failing call writes nothing
// (not even *out, which a caller initialises to NULL).
#include "adhroll/adhroll.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <new>
#include <optional>
#include <string>
#include <utility>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/version.hpp"

struct adhroll_table {
  adhroll::AsperityTable table;
};
struct adhroll_asperity {
  adhroll::AsperityModel model;
};
/// A cylinder and its lattice phase (the C API gives the phase at creation; the core takes it per call).
struct adhroll_cylinder {
  adhroll::Cylinder cylinder;
  double phase;
};
struct adhroll_sphere {
  adhroll::RoughSphere sphere;
};

namespace {

using adhroll::ErrorKind;
using adhroll::detail::fail;
using adhroll::detail::format_double;

thread_local std::string last_error;
thread_local bool out_of_memory = false;  // the message itself could not be built

int code_of(ErrorKind k) noexcept {
  switch (k) {
    case ErrorKind::bad_argument: return ADHROLL_BAD_ARGUMENT;
    case ErrorKind::out_of_domain: return ADHROLL_OUT_OF_DOMAIN;
    case ErrorKind::bad_table: return ADHROLL_BAD_TABLE;
    case ErrorKind::internal: return ADHROLL_INTERNAL;
  }
  return ADHROLL_INTERNAL;
}

/// Runs body(); returns ADHROLL_OK, or the failure's code with the message "<function>: <what>".
template <class Body>
int guard(const char* function, Body&& body) noexcept {
  out_of_memory = false;
  try {
    try {
      body();
      last_error.clear();
      return ADHROLL_OK;
    } catch (const adhroll::Error& e) {
      last_error = std::string(function) + ": " + e.what();
      return code_of(e.kind());
    } catch (const std::bad_alloc&) {
      last_error = std::string(function) + ": out of memory";
    } catch (const std::exception& e) {
      last_error = std::string(function) + ": internal error: " + e.what();
    } catch (...) {
      last_error = std::string(function) + ": internal error (unknown exception)";
    }
  } catch (...) {  // building the message itself failed (no memory): report a static one
    last_error.clear();
    out_of_memory = true;
  }
  return ADHROLL_INTERNAL;
}

// The checks build their messages only when they fail: a successful call allocates nothing for them.
template <class T>
void require_handle(const T* p, const char* name) {
  if (!p)
    fail(ErrorKind::bad_argument,
         std::string(name) + " is NULL: pass a handle made by its adhroll_*_new/open/bind call");
}

void require_out(const void* p, const char* name) {
  if (!p) fail(ErrorKind::bad_argument, std::string(name) + " is NULL");
}

adhroll::Branch direction_of(int branch) {
  if (branch == ADHROLL_APPROACH) return adhroll::Branch::approach;
  if (branch == ADHROLL_WITHDRAWAL) return adhroll::Branch::withdrawal;
  fail(ErrorKind::bad_argument,
       "branch = " + std::to_string(branch) + " is invalid: it must be ADHROLL_APPROACH (0) or ADHROLL_WITHDRAWAL (1)");
}

template <class T>
void put(T* out, T v) noexcept {
  if (out) *out = v;
}

/// The C API's way to say how a state is evaluated: sigma_over_R > 0 means Gaussian heights of that r.m.s.
/// (only the moment uses them in adhroll_cylinder_moment), phase_average is 0 or 1, the phase is the
/// cylinder's own. The core validates the rest.
adhroll::Evaluation evaluation(const adhroll_cylinder* c, double sigma_over_R, int phase_average = 0) {
  if (phase_average != 0 && phase_average != 1)
    fail(ErrorKind::bad_argument,
         "phase_average = " + std::to_string(phase_average) + " is invalid: it must be 0 or 1");
  adhroll::Evaluation e;
  e.heights = sigma_over_R > 0.0 ? adhroll::Heights::gaussian : adhroll::Heights::single;
  e.sigma_over_R = sigma_over_R;
  e.phase = c->phase;
  e.phase_average = phase_average == 1;
  return e;
}

adhroll_cylinder* new_cylinder(const adhroll_asperity* a, double rho_over_R, long long N, double phase) {
  adhroll::validate(adhroll::Evaluation{adhroll::Heights::single, 0.0, adhroll::GaussianN1::shifted_by_c_r, phase});
  return new adhroll_cylinder{adhroll::Cylinder(a->model, adhroll::Geometry{rho_over_R, N}), phase};
}

/// The roots written as adhroll_cylinder_solve_load writes them (after every check passed).
void write_roots(const adhroll::LoadSolutions& sol, std::size_t capacity, double* c_roots, std::size_t* n_roots) {
  const std::size_t n = sol.c_over_R.size();
  for (std::size_t i = 0; i < n && i < capacity; ++i) c_roots[i] = sol.c_over_R[i];
  *n_roots = n;
}

void require_roots(std::size_t capacity, const double* c_roots, const std::size_t* n_roots) {
  require_out(n_roots, "n_roots");
  if (capacity > 0 && !c_roots)
    fail(ErrorKind::bad_argument, "c_roots is NULL with capacity = " + std::to_string(capacity));
}

void require_text(const char* buf, std::size_t capacity) {
  if (capacity > 0 && !buf) fail(ErrorKind::bad_argument, "buf is NULL with capacity = " + std::to_string(capacity));
}

/// Warnings as the C API's text: one message per line, cut to the buffer, with its full length.
template <class List>
void write_text(const List& warnings, char* buf, std::size_t capacity, std::size_t* length) {
  std::string text;
  for (const auto& w : warnings) text += w.message + "\n";
  if (capacity > 0) {
    const std::size_t n = std::min(capacity - 1, text.size());
    text.copy(buf, n);
    buf[n] = '\0';
  }
  put(length, text.size());
}

/// The C motion as the core's (NULL: steady rolling); the core checks c_max against c and the domain.
adhroll::Motion motion_of(const adhroll_sphere_motion* m) {
  if (!m) return adhroll::Motion::rolling();
  if (m->kind < ADHROLL_MOTION_ROLLING || m->kind > ADHROLL_MOTION_WITHDRAWAL)
    fail(ErrorKind::bad_argument, "motion->kind = " + std::to_string(m->kind) +
                                      " is invalid: it must be ADHROLL_MOTION_ROLLING (0), ADHROLL_MOTION_APPROACH "
                                      "(1) or ADHROLL_MOTION_WITHDRAWAL (2)");
  if (m->has_c_max != 0 && m->has_c_max != 1)
    fail(ErrorKind::bad_argument,
         "motion->has_c_max = " + std::to_string(m->has_c_max) + " is invalid: it must be 0 or 1");
  const auto kind = static_cast<adhroll::MotionKind>(m->kind);  // the enums agree: rolling, approach, withdrawal
  return adhroll::Motion{kind, m->has_c_max ? std::optional<double>(m->c_max_over_R) : std::nullopt};
}

/// sigma_over_R > 0: Gaussian heights of that r.m.s.; 0: one level (the core refuses the rest).
adhroll::Evaluation sphere_evaluation(double sigma_over_R) {
  adhroll::Evaluation e;
  e.heights = sigma_over_R > 0.0 ? adhroll::Heights::gaussian : adhroll::Heights::single;
  e.sigma_over_R = sigma_over_R;
  return e;
}

}  // namespace

extern "C" {

const char* adhroll_version(void) { return ADHROLL_VERSION_STRING; }

const char* adhroll_last_error(void) {
  return out_of_memory ? "adhroll: out of memory (while reporting an error)" : last_error.c_str();
}

int adhroll_table_open(const char* path, adhroll_table** out) {
  return guard("adhroll_table_open", [&] {
    require_out(out, "out");
    adhroll::AsperityTable t = path ? adhroll::AsperityTable::open(path) : adhroll::AsperityTable::embedded();
    *out = new adhroll_table{std::move(t)};
  });
}

void adhroll_table_free(adhroll_table* t) { delete t; }

int adhroll_asperity_bind(const adhroll_table* t, double gamma_over_p0rho, double p0_over_Estar, int exact_fallback,
                          adhroll_asperity** out) {
  return guard("adhroll_asperity_bind", [&] {
    require_out(out, "out");
    if (exact_fallback != 0 && exact_fallback != 1)
      fail(ErrorKind::bad_argument,
           "exact_fallback = " + std::to_string(exact_fallback) + " is invalid: it must be 0 or 1");
    using adhroll::ModelSource;
    const ModelSource source = !t               ? ModelSource::exact
                               : exact_fallback ? ModelSource::table_or_exact
                                                : ModelSource::table;
    try {
      *out =
          new adhroll_asperity{source == ModelSource::exact
                                   ? adhroll::AsperityModel::bind(source, gamma_over_p0rho, p0_over_Estar)
                                   : adhroll::AsperityModel::bind(source, t->table, gamma_over_p0rho, p0_over_Estar)};
    } catch (const adhroll::Error& e) {
      throw adhroll::with_hint(e, "pass exact_fallback = 1 to use the exact model");
    }
  });
}

int adhroll_asperity_bind_law(int law, int source, double gamma_over_p0rho, double p0_over_Estar,
                              adhroll_asperity** out) {
  return guard("adhroll_asperity_bind_law", [&] {
    require_out(out, "out");
    if (law != ADHROLL_LAW_MD && law != ADHROLL_LAW_LJ)
      fail(ErrorKind::bad_argument,
           "law = " + std::to_string(law) + " is invalid: it must be ADHROLL_LAW_MD (0) or ADHROLL_LAW_LJ (1)");
    if (source < ADHROLL_SOURCE_TABLE || source > ADHROLL_SOURCE_TABLE_OR_EXACT)
      fail(ErrorKind::bad_argument, "source = " + std::to_string(source) +
                                        " is invalid: it must be ADHROLL_SOURCE_TABLE (0), _EXACT (1) or "
                                        "_TABLE_OR_EXACT (2)");
    using adhroll::ModelSource;
    const ModelSource s = source == ADHROLL_SOURCE_TABLE   ? ModelSource::table
                          : source == ADHROLL_SOURCE_EXACT ? ModelSource::exact
                                                           : ModelSource::table_or_exact;
    const adhroll::AdhesionLaw l =
        law == ADHROLL_LAW_LJ ? adhroll::AdhesionLaw::lennard_jones : adhroll::AdhesionLaw::maugis_dugdale;
    try {
      *out = new adhroll_asperity{adhroll::AsperityModel::bind(l, s, gamma_over_p0rho, p0_over_Estar)};
    } catch (const adhroll::Error& e) {
      throw adhroll::with_hint(e, "pass source = ADHROLL_SOURCE_TABLE_OR_EXACT to use the exact model");
    }
  });
}

void adhroll_asperity_free(adhroll_asperity* a) { delete a; }

int adhroll_asperity_law(const adhroll_asperity* a, int* law, double* mu, int* has_jumps) {
  return guard("adhroll_asperity_law", [&] {
    require_handle(a, "asperity");
    const adhroll::LJAsperity* lj = a->model.lj_model();
    if (law) *law = lj ? ADHROLL_LAW_LJ : ADHROLL_LAW_MD;
    put(mu, a->model.mu());
    if (has_jumps) *has_jumps = lj && lj->single_valued() ? 0 : 1;
  });
}

int adhroll_asperity_scalars(const adhroll_asperity* a, double* lambda, double* c_r, double* c_l, double* dw,
                             double* pull_off) {
  return guard("adhroll_asperity_scalars", [&] {
    require_handle(a, "asperity");
    put(lambda, a->model.lambda());
    put(c_r, a->model.c_r());
    put(c_l, a->model.c_l());
    put(dw, a->model.dw());
    put(pull_off, a->model.pull_off());
  });
}

int adhroll_asperity_eval(const adhroll_asperity* a, int branch, size_t n, const double* c_over_rho, double* q,
                          double* a_over_rho) {
  return guard("adhroll_asperity_eval", [&] {
    require_handle(a, "asperity");
    const adhroll::Branch d = direction_of(branch);
    if (n > 0 && !c_over_rho) fail(ErrorKind::bad_argument, "c_over_rho is NULL with n = " + std::to_string(n));
    a->model.evaluate(d, c_over_rho, n, q, a_over_rho);  // validates every c before writing
  });
}

int adhroll_contact_step(const adhroll_asperity* a, adhroll_contact* h, double c_over_rho, double* q,
                         double* a_over_rho) {
  return guard("adhroll_contact_step", [&] {
    require_handle(a, "asperity");
    if (!h) fail(ErrorKind::bad_argument, "contact is NULL: pass the caller's adhroll_contact (all zero when new)");
    adhroll::ContactHistory hist{h->state[0], h->state[1]};
    const adhroll::AsperityState s = a->model.step(hist, c_over_rho);  // validates hist and c first
    h->state[0] = hist.attached;
    h->state[1] = hist.detachments;
    put(q, s.q_over_Estar_rho2);
    put(a_over_rho, s.a_over_rho);
  });
}

int adhroll_cylinder_new(const adhroll_asperity* a, double rho_over_R, long long N, adhroll_cylinder** out) {
  return guard("adhroll_cylinder_new", [&] {
    require_out(out, "out");
    require_handle(a, "asperity");
    *out = new_cylinder(a, rho_over_R, N, 0.0);
  });
}

void adhroll_cylinder_free(adhroll_cylinder* c) { delete c; }

int adhroll_cylinder_state(const adhroll_cylinder* c, double c_over_R, double* P, long long* N_r, long long* N_l,
                           double* S_r, double* S_n) {
  return guard("adhroll_cylinder_state", [&] {
    require_handle(c, "cylinder");
    const adhroll::CylinderState s = c->cylinder.state(c_over_R, evaluation(c, 0.0));
    put(P, s.load_over_EstarR2);
    put(N_r, static_cast<long long>(s.N_r));  // whole numbers at one level and one phase
    put(N_l, static_cast<long long>(s.N_l));
    put(S_r, s.real_area_over_R2);
    put(S_n, s.nominal_area_over_R2);
  });
}

int adhroll_cylinder_moment(const adhroll_cylinder* c, double c_over_R, double sigma_over_R, double* M) {
  return guard("adhroll_cylinder_moment", [&] {
    require_handle(c, "cylinder");
    require_out(M, "M");
    adhroll::Evaluation e = evaluation(c, sigma_over_R);
    e.heights = adhroll::Heights::single;  // sigma is the moment's alone here (GM2007 (4.4))
    *M = c->cylinder.moment_over_EstarR3(c_over_R, e);
  });
}

int adhroll_cylinder_solve_load(const adhroll_cylinder* c, double P, size_t capacity, double* c_roots,
                                size_t* n_roots) {
  return guard("adhroll_cylinder_solve_load", [&] {
    require_handle(c, "cylinder");
    require_roots(capacity, c_roots, n_roots);
    write_roots(c->cylinder.solve_load(P, evaluation(c, 0.0)), capacity, c_roots, n_roots);
  });
}

int adhroll_asperity_is_exact(const adhroll_asperity* a, int* is_exact) {
  return guard("adhroll_asperity_is_exact", [&] {
    require_handle(a, "asperity");
    require_out(is_exact, "is_exact");
    *is_exact = a->model.evaluates_exactly() ? 1 : 0;
  });
}

int adhroll_asperity_jump_states(const adhroll_asperity* a, double jump_out[3], double jump_in[3]) {
  return guard("adhroll_asperity_jump_states", [&] {
    require_handle(a, "asperity");
    const adhroll::AsperityState o = a->model.jump_out_state(), i = a->model.jump_in_state();
    for (const auto& [out, s] : {std::pair<double*, const adhroll::AsperityState*>{jump_out, &o}, {jump_in, &i}})
      if (out) {
        out[0] = s->c_over_rho;
        out[1] = s->q_over_Estar_rho2;
        out[2] = s->a_over_rho;
      }
  });
}

int adhroll_cylinder_limits(const adhroll_cylinder* c, double* c_r, double* c_l, double* max_c) {
  return guard("adhroll_cylinder_limits", [&] {
    require_handle(c, "cylinder");
    put(c_r, c->cylinder.c_r_over_R());
    put(c_l, c->cylinder.c_l_over_R());
    put(max_c, c->cylinder.max_c_over_R());
  });
}

int adhroll_cylinder_new_phase(const adhroll_asperity* a, double rho_over_R, long long N, double phase,
                               adhroll_cylinder** out) {
  return guard("adhroll_cylinder_new_phase", [&] {
    require_out(out, "out");
    require_handle(a, "asperity");
    *out = new_cylinder(a, rho_over_R, N, phase);
  });
}

int adhroll_cylinder_expected_state(const adhroll_cylinder* c, double c_over_R, double sigma_over_R, int phase_average,
                                    double* P, double* N_r, double* N_l, double* S_r, double* S_n) {
  return guard("adhroll_cylinder_expected_state", [&] {
    require_handle(c, "cylinder");
    const adhroll::CylinderState s = c->cylinder.state(c_over_R, evaluation(c, sigma_over_R, phase_average));
    put(P, s.load_over_EstarR2);
    put(N_r, s.N_r);
    put(N_l, s.N_l);
    put(S_r, s.real_area_over_R2);
    put(S_n, s.nominal_area_over_R2);
  });
}

int adhroll_cylinder_solve_load_ex(const adhroll_cylinder* c, double P, double sigma_over_R, int phase_average,
                                   size_t capacity, double* c_roots, size_t* n_roots) {
  return guard("adhroll_cylinder_solve_load_ex", [&] {
    require_handle(c, "cylinder");
    require_roots(capacity, c_roots, n_roots);
    write_roots(c->cylinder.solve_load(P, evaluation(c, sigma_over_R, phase_average)), capacity, c_roots, n_roots);
  });
}

int adhroll_cylinder_phase_range(const adhroll_cylinder* c, double P, int* reached, double* c_min, double* c_max,
                                 double* phase_at_min, double* phase_at_max) {
  return guard("adhroll_cylinder_phase_range", [&] {
    require_handle(c, "cylinder");
    require_out(reached, "reached");
    const adhroll::PhaseRange r = c->cylinder.phase_range(P);
    *reached = r.reached ? 1 : 0;
    if (!r.reached) return;
    put(c_min, r.c_min_over_R);
    put(c_max, r.c_max_over_R);
    put(phase_at_min, r.phase_at_min);
    put(phase_at_max, r.phase_at_max);
  });
}

int adhroll_cylinder_warnings(const adhroll_cylinder* c, double c_over_R, double sigma_over_R, char* buf,
                              size_t capacity, size_t* length) {
  return guard("adhroll_cylinder_warnings", [&] {
    require_handle(c, "cylinder");
    require_text(buf, capacity);
    write_text(c->cylinder.warnings(c_over_R, evaluation(c, sigma_over_R)), buf, capacity, length);
  });
}

int adhroll_sphere_new(const adhroll_asperity* a, double rho_over_R, double density, adhroll_sphere** out) {
  return guard("adhroll_sphere_new", [&] {
    require_out(out, "out");
    require_handle(a, "asperity");
    *out = new adhroll_sphere{adhroll::RoughSphere(a->model, adhroll::SphereGeometry{rho_over_R, density})};
  });
}

void adhroll_sphere_free(adhroll_sphere* s) { delete s; }

int adhroll_sphere_limits(const adhroll_sphere* s, double* c_r, double* c_l, double* max_c, double* dw) {
  return guard("adhroll_sphere_limits", [&] {
    require_handle(s, "sphere");
    put(c_r, s->sphere.c_r_over_R());
    put(c_l, s->sphere.c_l_over_R());
    put(max_c, s->sphere.max_c_over_R());
    put(dw, s->sphere.dw_over_EstarR3());
  });
}

int adhroll_sphere_state(const adhroll_sphere* s, double c_over_R, const adhroll_sphere_motion* motion,
                         double sigma_over_R, adhroll_sphere_point* out) {
  return guard("adhroll_sphere_state", [&] {
    require_handle(s, "sphere");
    require_out(out, "out");
    const adhroll::SphereState st = s->sphere.state(c_over_R, motion_of(motion), sphere_evaluation(sigma_over_R));
    *out = adhroll_sphere_point{st.c_over_R, st.load_over_EstarR2, st.moment_over_EstarR3, st.real_area_over_R2,
                                st.N,        st.mu_r ? 1 : 0,      st.mu_r.value_or(0.0)};
  });
}

int adhroll_sphere_solve_load(const adhroll_sphere* s, double P, const adhroll_sphere_motion* motion,
                              double sigma_over_R, size_t capacity, double* c_roots, size_t* n_roots) {
  return guard("adhroll_sphere_solve_load", [&] {
    require_handle(s, "sphere");
    require_roots(capacity, c_roots, n_roots);
    write_roots(s->sphere.solve_load(P, motion_of(motion), sphere_evaluation(sigma_over_R)), capacity, c_roots,
                n_roots);
  });
}

int adhroll_sphere_warnings(const adhroll_sphere* s, double c_over_R, const adhroll_sphere_motion* motion,
                            double sigma_over_R, char* buf, size_t capacity, size_t* length) {
  return guard("adhroll_sphere_warnings", [&] {
    require_handle(s, "sphere");
    require_text(buf, capacity);
    write_text(s->sphere.warnings(c_over_R, motion_of(motion), sphere_evaluation(sigma_over_R)), buf, capacity, length);
  });
}

}  // extern "C"
