// The rough cylinder engine: BasicCylinder<Model>, a template over the asperity model, with the
// conventions below. The public, non-template adhroll::Cylinder (adhroll/cylinder.hpp) holds one of these per
// model and dispatches to it once per call; tests, benchmarks and the paper's figures use it directly. The
// implementation is in cylinder_impl.hpp (the inverse in cylinder_inverse.hpp, Gaussian heights in
// cylinder_gaussian.hpp, the phase in cylinder_phase.hpp), instantiated once in the library
// (src/cylinder_engine.cpp) for TableAsperity and ExactAsperity.
//
// The rough cylinder (docs/model.md §6-§7; GM2007 sections 2-4): N identical asperities of tip
// radius rho around one cross-section of a rigid cylinder of radius R, rolling on an elastic half-space.
//
// Units. The cylinder works in R units: c/R, x/R, a/R, P/(E* R^2), S/R^2, M/(E* R^3), all per row (one
// pitch l of cylinder length). The asperity model works in rho units; the conversions are
//   c_i/rho = (c_i/R) / (rho/R),  q/(E* R^2) = (q/(E* rho^2)) (rho/R)^2,  a/R = (a/rho)(rho/R),
//   dw/(E* R^3) = (dw/(E* rho^3)) (rho/R)^3.
//
// Index order. Asperity i >= 0 is counted from the central one (i = 0, penetration c). Right (x > 0,
// approaching, q^r) and left (x < 0, leaving, q^l) neighbours both run i = 1, 2, ...; profile() lists them
// by increasing x: left i = N^l..1, centre, right i = 1..N^r.
// Lattice phase phi (Geometry::phase, docs/model.md §8): the asperities sit at t = i + phi pitches from the
// bottom on the approach side (i = 0, 1, ...) and at t = -(i - phi) on the leaving side (i = 1, 2, ...);
// c_i = c - 2R sin^2(pi t/N). At phi = 0 this is the lattice above. At phi > 0 no asperity sits at the
// bottom: N^r counts every approaching one (i >= 0), Side::center does not occur, and S_n = l^2 (N^r + N^l).
// Every asperity still passes the bottom at penetration c, so the moment does not depend on phi.
//
// Choices this file makes (docs/model.md §10 lists every such choice):
//  * c < c^r: no asperity ever jumped in during steady rolling, so nothing interacts: P = 0,
//    N^r = N^l = 0, S_r = S_n = 0 and the single-level moment is 0 (the paper's wording would allow
//    N^l > 0 there; that state cannot be reached).
//  * Domain: c/R is finite and c/R <= max_c_over_R() = min(Model::max_c_over_rho rho/R, 1 + c^l/R).
//    The second bound keeps the interacting arc within 90 degrees of the centre (2 sin^2(i pi/N) <= 1):
//    no asperity is counted on both sides, and 2 sin^2(i pi/N) is convex in i there, which the inverse's
//    stop rule uses. It only bites for rho/R >~ 0.09 (c/R = 1 is the cylinder sunk to its axis).
//  * S_n counts every interacting asperity (a > 0 or not), as the paper's formula does.
//
#pragma once
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/model.hpp"

namespace adhroll {

/// Numbers of interacting neighbours: right (approaching) with c_i >= c^r, left (leaving) with c_i >= c^l.
struct Counts {
  long long N_r = 0;
  long long N_l = 0;
};

/// Asperity heights Gaussian with r.m.s. sigma (GM2007 (4.4); docs/model.md §7-§8), independent from one
/// asperity to the next. n1 only chooses the moment's N1; loads, areas and counts always use the heights as
/// they are (an asperity raised by z sits at c_i + z).
struct GaussianHeights {
  double sigma_over_R = 0;  ///< finite, > 0
  GaussianN1 n1 = GaussianN1::shifted_by_c_r;
};

/// A rough cylinder bound once to an asperity model and a geometry. Immutable; every evaluation is const,
/// thread-safe, and the scalar calls (counts, loads, areas, moments) allocate nothing.
///
/// Model must provide, in rho units (rho = 1, E* = 1):
///   AsperityState approach(double c_over_rho) const;    // q^r branch, ContactKind::none below c_r
///   AsperityState withdrawal(double c_over_rho) const;  // q^l branch, ContactKind::none below c_l
///   (for c >= c_r() the two return the same state, bit for bit: both are the stable branch there)
///   double c_r() const; double c_l() const; double dw() const;
///   AsperityState landing() const;                      // the state right after the jump-in at c_r
///   static constexpr double max_c_over_rho;
/// and is copied in. Nothing else of it is used.
namespace detail {
/// Whether a model has the batch call withdrawal(const double* c, size_t n, double* q, double* a).
template <class M, class = void>
struct has_batch_withdrawal : std::false_type {};
template <class M>
struct has_batch_withdrawal<M, std::void_t<decltype(std::declval<const M&>().withdrawal(
                                   static_cast<const double*>(nullptr), std::size_t(0), static_cast<double*>(nullptr),
                                   static_cast<double*>(nullptr)))>> : std::true_type {};

/// Whether a model has withdrawal_slope(const double* c, size_t n, double* q, double* dq_dc) (the table).
template <class M, class = void>
struct has_batch_slope : std::false_type {};
template <class M>
struct has_batch_slope<M, std::void_t<decltype(std::declval<const M&>().withdrawal_slope(
                              static_cast<const double*>(nullptr), std::size_t(0), static_cast<double*>(nullptr),
                              static_cast<double*>(nullptr)))>> : std::true_type {};

/// Throws adhroll::Error (bad_argument) naming the phase unless it is finite and in [0, 1).
void validate_phase(double phase);

template <class Model>
class LoadInverse;
template <class Model>
class ArcIntegrals;
template <class Model>
class PhaseAverageInverse;
template <class Model>
class GaussianSums;
}  // namespace detail

template <class Model>
class BasicCylinder {
 public:
  using model_type = Model;

  /// Validates the geometry, tabulates 2 sin^2(i pi/N) for every i that can interact in the domain, and
  /// finds (with the model's own calls) the fold force, the zero and the minimum of the stable branch
  /// that the inverse's bounds use.
  /// The lattice sits at phase 0 <= phase < 1 (validated): angles (i + phase) 2 pi/N from the bottom.
  BasicCylinder(Model model, const Geometry& geometry, double phase = 0.0);

  /// The same cylinder with its lattice at another phase (validated; the model's scalars are kept).
  BasicCylinder with_phase(double phase) const;

  const Model& model() const noexcept { return model_; }
  const Geometry& geometry() const noexcept { return geom_; }
  double phase() const noexcept { return phase_; }         ///< the lattice phase, [0, 1)
  double pitch_over_R() const noexcept { return pitch_; }  ///< l/R = 2 pi/N
  double c_r_over_R() const noexcept { return cr_; }       ///< jump-in c^r/R
  double c_l_over_R() const noexcept { return cl_; }       ///< jump-out c^l/R
  double max_c_over_R() const noexcept { return c_max_; }  ///< largest supported c/R (see the top)
  double dw_over_EstarR3() const noexcept { return dw_; }  ///< loss per asperity cycle, R units

  /// N^r, N^l at central penetration c/R. O(1): the closed form N = floor((N/pi) arcsin sqrt((c - c*)/(2R)))
  /// (GM2007 (2.11)-(2.12) with its l/(2R) corrected to 2R/l = N/pi), guarded by checking c_i directly.
  Counts counts(double c_over_R) const;
  /// P/(E* R^2) = q0 + sum_{i<=N^r} q^r(c_i) + sum_{i<=N^l} q^l(c_i) (GM2007 (2.13)); only the forces.
  double load_over_EstarR2(double c_over_R) const;
  /// S_r/R^2 = pi (a0^2 + sum a_i^2) (GM2007 section 3); only the contact radii.
  double real_area_over_R2(double c_over_R) const;
  /// S_n/R^2 = (l/R)^2 (1 + N^r + N^l) (GM2007 section 3), 0 when nothing interacts. O(1).
  double nominal_area_over_R2(double c_over_R) const;
  /// Load, counts and both areas from one pass over the asperities (moment_over_EstarR3 is left 0).
  CylinderState state(double c_over_R) const;
  /// Every interacting asperity by increasing x (allocates the returned vector).
  std::vector<ProfilePoint> profile(double c_over_R) const;

  /// Single-level roughness: M/(E* R^3) = N1 dw/(2 pi) with N1 = N if c >= c^r, else 0 (GM2007 (4.2)-(4.3)).
  double moment_over_EstarR3(double c_over_R) const;
  /// Gaussian heights: N1 = N Phi((c - c^r)/sigma) by default, or the paper's N Phi(c/sigma) (GM2007 (4.4)).
  double moment_over_EstarR3(double c_over_R, const GaussianHeights& heights) const;

  /// Gaussian heights (docs/model.md §8): P, S_r, S_n, N^r and N^l as expectations over independent heights,
  /// by quadrature (heights cut at 8 sigma; error estimate in the result), at this cylinder's phase. Only the
  /// asperities that can reach their threshold within 8 sigma are touched. c/R + 8 sigma/R must lie in the
  /// domain (c/R <= max_c_over_R()).
  CylinderState state(double c_over_R, const GaussianHeights& heights) const;
  double load_over_EstarR2(double c_over_R, const GaussianHeights& heights) const;
  /// Every c with expected P(c) = target. The expected load is smooth, so there are no gaps: each root lies
  /// within 8 sigma of a sign change of the single-level P - target, and there are at most as many roots as
  /// such changes (the Gaussian kernel is variation diminishing), which makes the set complete whenever that
  /// many are found (detail/cylinder_gaussian.hpp).
  LoadSolutions solve_load(double load_over_EstarR2, const GaussianHeights& heights) const;

  /// Averages over the lattice phase at c/R (docs/model.md §8), computed as the continuum integral over the
  /// contact arc (not by sampling), with its quadrature error estimate. The moment does not depend on phi.
  CylinderState phase_average(double c_over_R) const;
  /// Its load alone (half the work: no area integral).
  double phase_average_load_over_EstarR2(double c_over_R) const;
  /// Every c with phase-averaged P(c) = target (continuous above c^r; a gap at c^r when the jump from 0
  /// passes over the target). Roots closer than 1e-8 of |c| are not told apart.
  LoadSolutions solve_load_phase_average(double load_over_EstarR2) const;
  /// Both: the phase average smoothed over Gaussian heights, and its roots (as for solve_load with heights).
  CylinderState phase_average(double c_over_R, const GaussianHeights& heights) const;
  LoadSolutions solve_load_phase_average(double load_over_EstarR2, const GaussianHeights& heights) const;
  /// The range of the roots of P(c) = target over the lattice phase: how much a cylinder rolling under that
  /// load bobs. Each extreme is a root at the phase reported, inside a piece of roots (Brent's method) or the
  /// limit at a piece's end (the last double phase on it): a grid of 32 phases, then per extreme a bisection
  /// for each piece end within a grid cell of the grid's extreme and a Brent search, at most
  /// 32 + 2 (2 * 64 + 60) solves. The method: detail/cylinder_phase.hpp and docs/model.md §8.
  PhaseRange phase_range(double load_over_EstarR2) const;

  /// The assumptions stretched at c/R (empty when none is), at any phase: the spot is the largest one an
  /// asperity reaches, at the bottom of its path (penetration c); with Gaussian heights its r.m.s. radius
  /// sqrt(E[a^2]) there. Allocates the returned list.
  std::vector<Warning> warnings(double c_over_R) const;
  std::vector<Warning> warnings(double c_over_R, const GaussianHeights& heights) const;
  /// The warnings that hold at every c (the geometry's own: a long adhesive range).
  std::vector<Warning> scene_warnings() const { return warnings_for(0.0); }

  /// Every c in the domain with P(c) = target, every jump of P over the target, or nothing: the set is
  /// complete (per-asperity bounds prove that no piece left out can meet the target; the method is
  /// described in adhroll/detail/cylinder_inverse.hpp and docs/model.md §6). Roots are converged to about
  /// 2e-15 relative in c: by Newton steps on the table's slopes (withdrawal_slope) where the model has them,
  /// by TOMS 748 otherwise.
  /// Throws adhroll::Error if the target is not finite.
  LoadSolutions solve_load(double load_over_EstarR2) const;

 private:
  friend class detail::LoadInverse<Model>;
  friend class detail::ArcIntegrals<Model>;
  friend class detail::PhaseAverageInverse<Model>;
  friend class detail::GaussianSums<Model>;

  /// The warnings for a spot of radius a/R at the bottom (a = 0: none), and the geometry's own.
  std::vector<Warning> warnings_for(double a_over_R) const;
  /// Validates sigma and c for the Gaussian calls: c/R + 8 sigma/R <= max_c_over_R().
  void check_gaussian(double c_over_R, const GaussianHeights& heights) const;
  /// The Gaussian domain's ends: below lo nothing reaches c^r; hi is the largest c.
  double gaussian_lo(double sigma) const noexcept;
  double gaussian_hi(double sigma) const noexcept;

  void init_fold();           // fold_: the state at c^l
  void init_branch_bounds();  // q_po_lb_, po_lo_, po_hi_, cz_: the stable branch's minimum and zero
  void check_c(double c_over_R) const;
  /// One side of the lattice: the approach side holds t_i = i + phi (i >= 0: the centre at phi = 0), the
  /// leaving side t_i = i - phi (i >= 1), t in pitches from the bottom.
  struct LatticeSide {
    std::vector<double> s;  // s[i] = 2 sin^2(pi t_i/N) = (c - c_i)/R, increasing; the last entry never interacts
    long long i_min = 0;    // the first index
    long long i_max = 0;    // the last index that can interact anywhere in the domain (s.size() - 2)
    double thr = 0;         // the threshold, c^r/R or c^l/R
  };
  void tabulate(LatticeSide& side, double shift, long long i_min, double thr);
  const LatticeSide& side(bool on_approach) const noexcept { return on_approach ? right_ : left_; }
  /// The last index i >= i_min of the side with c - s_i >= thr, or i_min - 1 if none. O(1).
  long long last_index(const LatticeSide& side, double c, double thr) const noexcept;
  long long last_right(double c) const noexcept { return last_index(right_, c, cr_); }
  long long last_left(double c) const noexcept { return last_index(left_, c, cl_); }
  /// The smallest double c with c - s_i >= thr: asperity i interacts from c on, exactly as last_index says.
  double breakpoint(long long i, bool on_approach) const noexcept;
  /// The state of an asperity at x = c_i/rho, already at or above the side's threshold, on the approach
  /// (q^r) or the withdrawal (q^l) branch, rho units: the model's, or the state at the threshold where the
  /// model's own test rejects x by rounding. from_model (if given) says whether the model itself answered.
  template <Branch B>
  AsperityState branch_state(double x, bool* from_model = nullptr) const;
  [[noreturn]] void empty_branch(double x, Branch b) const;
  /// The same at c_i/R on each side (x = max(c_i/rho, threshold)).
  AsperityState right_state(double ci_over_R, bool* from_model = nullptr) const;
  AsperityState left_state(double ci_over_R) const;
  /// Asperity i's state at central penetration c, on the approach or the withdrawal branch.
  AsperityState state_at(double c, long long i, bool on_approach) const;
  /// Visits the interacting asperities in the library's one summation order: the approach side i = 0..nr
  /// (the centre first at phase 0), then the leaving side i = 1..nl; f(i, on_approach). nr = -1: none.
  template <class F>
  static void for_each_interacting(long long nr, long long nl, F&& f);

  /// What gather() computes for each asperity beside its force q (rho units).
  enum class Second { none, contact_radius, slope };
  /// A run of gathered asperities: the slots first .. first + n - 1 of the summation order (slot i for the
  /// approach side's i, slot nr + i for the leaving side's), their forces q, the Second output (null for
  /// none) and their state kinds (null unless asked for).
  struct Gathered {
    long long first, n;
    const double* q;
    const double* second;
    const ContactKind* kind;
  };
  /// The one traversal every sum reads: the interacting asperities at c (nr, nl from last_right/last_left),
  /// evaluated into contiguous buffers and passed to sink(const Gathered&) run by run, in summation order.
  /// A model with the batch call withdrawal(const double* c, size_t n, double* q, double* a) (the table) is
  /// asked in batches (withdrawal_slope for Second::slope, which needs it); above c^r its withdrawal state
  /// is the approach state, and the batch never falls back to a threshold state. kinds asks for the state
  /// kinds, which only the scalar calls give. At phase 0 a leaving asperity i reuses its approaching twin's
  /// state (the same c_i; above c^r both branches are the stable state), which halves the model calls and
  /// changes no value. Returns the number of model evaluations.
  template <Second S, bool Kinds, class Sink>
  long long gather(double c, long long nr, long long nl, Sink&& sink) const;
  /// gather()'s batch path for sides shorter than detail::kChunk: both sides in one model call.
  template <Second S, class Sink>
  long long gather_once(double c, long long nr, long long nl, Sink&& sink) const;
  /// gather()'s general path: each side in chunks of detail::kChunk.
  template <Second S, bool Kinds, class Sink>
  long long gather_sides(double c, long long nr, long long nl, Sink&& sink) const;
  /// Whether gather<S, Kinds> asks the model's batch call (the scalar calls otherwise).
  template <Second S, bool Kinds>
  static constexpr bool batched() {
    return !Kinds && detail::has_batch_withdrawal<Model>::value &&
           (S != Second::slope || detail::has_batch_slope<Model>::value);
  }
  /// n states at x (clamped to the side's threshold) into q, s (the Second output) and kind (Kinds), by the
  /// batch call when batched(), else by branch_state, whose from_model it writes.
  template <Second S, bool Kinds, Branch Side>
  void evaluate(const double* x, long long n, double* q, double* s, ContactKind* kind, bool* from_model) const;
  /// The forces (and contact radii, if a is not null) gathered into q[0..nr + nl], a[0..nr + nl].
  long long qa_array(double c, long long nr, long long nl, double* q, double* a) const;
  /// With a model that has withdrawal_slope (the table): the sum of q and of dq/dc over the fixed set (rho
  /// units; q bit for bit sum_q's), true; false (nothing written) without one or for sides of kChunk or more.
  bool sum_q_slope(double c, long long nr, long long nl, double& q, double& dq_dc, long long* calls) const;
  /// Sums of q and a^2 (rho units) over a fixed set of asperities, in the summation order, added to q and a2.
  /// Returns the number of model evaluations.
  template <bool Areas>
  long long sum_fixed(double c, long long nr, long long nl, double& q, double& a2) const;
  double sum_q(double c, long long nr, long long nl, long long* calls = nullptr) const;

  Model model_;
  Geometry geom_;
  double phase_ = 0;
  double rho_, rho2_;             // rho/R and (rho/R)^2
  double pitch_;                  // l/R
  double cr_rho_, cl_rho_;        // thresholds, rho units
  double cr_, cl_;                // thresholds, R units
  double c_max_;                  // R units
  double dw_;                     // R units
  AsperityState landing_, fold_;  // states at the thresholds, rho units
  double cz_;                     // R units: f >= 0 and increasing for c_i >= cz_ (+inf if never)
  double po_lo_, po_hi_;          // R units: the minimum of f lies in [po_lo_, po_hi_]
  double q_po_lb_;                // rho units: a lower bound of f on the stable branch (< 0)
  double c_on_;                   // R units: contact onset on the stable branch (c^l when the fold has contact)
  LatticeSide right_, left_;      // the approach and the leaving side of the lattice
};

using ExactCylinder = BasicCylinder<ExactAsperity>;
using TableCylinder = BasicCylinder<TableAsperity>;

// Instantiated once, in the library (src/cylinder.cpp).
extern template class BasicCylinder<ExactAsperity>;
extern template class BasicCylinder<TableAsperity>;
extern template class BasicCylinder<CustomAsperity>;
extern template class BasicCylinder<LJAsperity>;

/// What the public adhroll::Cylinder holds: the model and the engine bound to it, at phase 0.
struct Cylinder::Engine {
  AsperityModel model;
  std::variant<TableCylinder, ExactCylinder, BasicCylinder<CustomAsperity>, BasicCylinder<LJAsperity>> cylinder;
};

}  // namespace adhroll
