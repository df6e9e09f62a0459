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
// This header is the API only. The implementation is in adhroll/detail/cylinder_impl.hpp (the inverse in
// adhroll/detail/cylinder_inverse.hpp), instantiated once in the library for the table (Asperity) and the
// exact model (ExactAsperity); the extern declarations at the end keep users from compiling it again. To
// bind a cylinder to another model, include adhroll/detail/cylinder_impl.hpp (it needs the Boost.Math
// headers) in one translation unit, or in every one that uses BasicCylinder<YourModel>.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/error.hpp"
#include "adhroll/exact.hpp"

namespace adhroll {

/// The cylinder's roughness geometry. Validated by validate(Geometry) (and by every cylinder constructor).
struct Geometry {
  double rho_over_R = 0;  ///< asperity tip radius over cylinder radius, finite, in (0, 1)
  long long N = 0;        ///< asperities around one cross-section, in [1, max_N]; pitch l/R = 2 pi/N
  static constexpr long long max_N = 10'000'000;
};

/// Throws adhroll::Error (bad_argument) naming the value and the valid range unless 0 < rho/R < 1
/// (finite) and 1 <= N <= Geometry::max_N.
void validate(const Geometry& g);

enum class Side { left, center, right };
const char* to_string(Side s) noexcept;

/// Numbers of interacting neighbours: right (approaching) with c_i >= c^r, left (leaving) with c_i >= c^l.
struct Counts {
  long long N_r = 0;
  long long N_l = 0;
};

/// Everything the cylinder sums at one central penetration, in R units.
struct CylinderState {
  double c_over_R = 0;
  double load_over_EstarR2 = 0;     ///< P/(E* R^2), GM2007 (2.13)
  long long N_r = 0, N_l = 0;       ///< GM2007 (2.11)-(2.12), corrected
  double real_area_over_R2 = 0;     ///< S_r/R^2 = pi (a0^2 + sum a_i^2)
  double nominal_area_over_R2 = 0;  ///< S_n/R^2 = (l/R)^2 (1 + N^r + N^l)
};

/// One interacting asperity of the profile.
struct ProfilePoint {
  long long index = 0;          ///< i >= 0 from the central asperity
  Side side = Side::center;
  double x_over_R = 0;          ///< +i l/R on the right (approaching), -i l/R on the left
  double c_over_R = 0;          ///< c_i/R, GM2007 (2.1)
  double q_over_EstarR2 = 0;    ///< force, > 0 compressive
  double a_over_R = 0;          ///< contact radius
  Branch branch = Branch::none;
};

/// How N1 (asperities whose largest penetration per turn exceeds c^r) follows from Gaussian heights.
enum class GaussianN1 {
  shifted_by_c_r,  ///< N1 = N Phi((c - c^r)/sigma): an asperity raised by t reaches c + t (docs/model.md §7)
  paper            ///< N1 = N Phi(c/sigma): the paper's (4.4), which drops c^r
};

/// Asperity heights Gaussian with r.m.s. sigma (GM2007 (4.4)).
struct GaussianHeights {
  double sigma_over_R = 0;  ///< finite, > 0
  GaussianN1 n1 = GaussianN1::shifted_by_c_r;
};

/// A jump of P(c) over the target: P(c-) and P(c+) lie on opposite sides of it.
struct LoadGap {
  double c_over_R = 0;                 ///< where the jump happens (an asperity enters at c^r or c^l)
  double load_below_over_EstarR2 = 0;  ///< P just below c (the limit from the left)
  double load_above_over_EstarR2 = 0;  ///< P at c (P is continuous from the right)
};

/// Every solution of P(c) = target within the supported domain.
struct LoadSolutions {
  double load_over_EstarR2 = 0;   ///< the target
  std::vector<double> c_over_R;   ///< every root, ascending (empty: the target is never reached)
  std::vector<LoadGap> gaps;      ///< every jump over the target, ascending
  /// The target is 0: besides the roots above, every c < c^r (nothing interacts) also gives P = 0.
  bool zero_without_contact = false;
  long long asperity_evaluations = 0;  ///< model calls spent by the solve (a cost diagnostic)
};

/// A rough cylinder bound once to an asperity model and a geometry. Immutable; every evaluation is const,
/// thread-safe, and the scalar calls (counts, loads, areas, moments) allocate nothing.
///
/// Model must provide, in rho units (rho = 1, E* = 1):
///   AsperityState approach(double c_over_rho) const;    // q^r branch, Branch::none below c_r
///   AsperityState withdrawal(double c_over_rho) const;  // q^l branch, Branch::none below c_l
///   double c_r() const; double c_l() const; double dw() const;
///   AsperityState landing() const;                      // the state right after the jump-in at c_r
///   static constexpr double max_c_over_rho;
/// and is copied in. Nothing else of it is used.
namespace detail {
template <class Model>
class LoadInverse;
}  // namespace detail

template <class Model>
class BasicCylinder {
 public:
  using model_type = Model;

  /// Validates the geometry, tabulates 2 sin^2(i pi/N) for every i that can interact in the domain, and
  /// finds (with the model's own calls) the fold force, the zero and the minimum of the stable branch
  /// that the inverse's bounds use.
  BasicCylinder(Model model, const Geometry& geometry);

  const Model& model() const noexcept { return model_; }
  const Geometry& geometry() const noexcept { return geom_; }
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
  /// Load, counts and both areas from one pass over the asperities.
  CylinderState state(double c_over_R) const;
  /// Every interacting asperity by increasing x (allocates the returned vector).
  std::vector<ProfilePoint> profile(double c_over_R) const;

  /// Single-level roughness: M/(E* R^3) = N1 dw/(2 pi) with N1 = N if c >= c^r, else 0 (GM2007 (4.2)-(4.3)).
  double moment_over_EstarR3(double c_over_R) const;
  /// Gaussian heights: N1 = N Phi((c - c^r)/sigma) by default, or the paper's N Phi(c/sigma) (GM2007 (4.4)).
  double moment_over_EstarR3(double c_over_R, const GaussianHeights& heights) const;

  /// Every c in the domain with P(c) = target, every jump of P over the target, or nothing: the set is
  /// complete (per-asperity bounds prove that no piece left out can meet the target; the method is
  /// described in adhroll/detail/cylinder_inverse.hpp and docs/model.md §6). Roots are converged to about
  /// 2e-15 relative in c. Cost: ~16 sums at Fig. 4, 20-55 sums for N from 5e3 to 1e6.
  /// Throws adhroll::Error if the target is not finite.
  LoadSolutions solve_load(double load_over_EstarR2) const;

 private:
  friend class detail::LoadInverse<Model>;

  void init_fold();           // fold_: the state at c^l
  void init_branch_bounds();  // q_po_lb_, po_lo_, po_hi_, cz_: the stable branch's minimum and zero
  void check_c(double c_over_R) const;
  /// #{i >= 1 : c - s_i >= thr}, O(1).
  long long count_side(double c, double thr) const noexcept;
  /// The smallest double c with c - s_i >= thr: asperity i interacts from c on, exactly as count_side says.
  double breakpoint(double thr, long long i) const noexcept;
  /// The state of an asperity at c_i/R on the approach (q^r) or the withdrawal (q^l) branch, rho units.
  AsperityState right_state(double ci_over_R) const;
  AsperityState left_state(double ci_over_R) const;
  /// Asperity i's state at central penetration c, on the approach or the withdrawal branch.
  AsperityState state_at(double c, long long i, bool on_approach) const;
  /// Visits the interacting asperities in the library's one summation order: the centre and the right ones
  /// i = 0..nr on the approach branch, then the left ones i = 1..nl on the withdrawal branch; f(i, on_approach).
  template <class F>
  static void for_each_interacting(long long nr, long long nl, F&& f);
  /// Sums of q and a^2 (rho units) over a fixed set of asperities, in for_each_interacting's order.
  template <bool Areas>
  void sum_fixed(double c, long long nr, long long nl, double& q, double& a2) const;
  double sum_q(double c, long long nr, long long nl) const;

  Model model_;
  Geometry geom_;
  double rho_, rho2_;           // rho/R and (rho/R)^2
  double pitch_;                // l/R
  double cr_rho_, cl_rho_;      // thresholds, rho units
  double cr_, cl_;              // thresholds, R units
  double c_max_;                // R units
  double dw_;                   // R units
  AsperityState landing_, fold_;  // states at the thresholds, rho units
  double cz_;                   // R units: f >= 0 and increasing for c_i >= cz_ (+inf if never)
  double po_lo_, po_hi_;        // R units: the minimum of f lies in [po_lo_, po_hi_]
  double q_po_lb_;              // rho units: a lower bound of f on the stable branch (< 0)
  std::vector<double> s_;       // s_[i] = 2 sin^2(i pi/N), i = 0..i_max_+1 (the last one never interacts)
  long long i_max_;
};

using ExactCylinder = BasicCylinder<ExactAsperity>;
using TableCylinder = BasicCylinder<Asperity>;

// Instantiated once, in the library (src/cylinder.cpp).
extern template class BasicCylinder<ExactAsperity>;
extern template class BasicCylinder<Asperity>;

}  // namespace adhroll

