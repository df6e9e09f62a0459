// adhroll::AsperityModelConcept: what adhroll's rough bodies ask of an asperity model, for models of your own.
//
// The table (TableAsperity) and the exact model (ExactAsperity) meet this concept; a force law of your own
// meets it by deriving from AsperityModelConcept, and enters every adhroll surface that takes an
// AsperityModel (the rough cylinder, contact histories) through AsperityModel::custom (adhroll/model.hpp).
// The library then calls it through one virtual call per asperity state.
//
// Units: rho units (rho = 1, E* = 1): c/rho, q/(E* rho^2) with q > 0 compressive, a/rho, dw/(E* rho^3).
//
// The rules the cylinder relies on (docs/model.md §4 and §6), which an implementation must keep:
//  * approach(c) is the approach branch q^r: no interaction (ContactKind::none, q = a = 0) below c_r(), the
//    stable branch at and above it; withdrawal(c) is the withdrawal branch q^l: none below c_l(), the stable
//    branch at and above it; c_l() < c_r(), and for c >= c_r() both return the same state, bit for bit.
//  * The stable branch f(c) = withdrawal(c).q is unimodal: it falls from c_l() to a negative minimum, then
//    rises without bound (the inverse's bounds prove their completeness from this).
//  * dw() = -(integral of f over [c_l, c_r]) > 0, the loss of one approach-withdrawal cycle (GM2007 (4.1),
//    corrected); pull_off() = the minimum of f; landing() = the state at c_r() right after the jump-in
//    (jump_in_state()); jump_out_state() = the state at the fold c_l().
//  * Every finite c <= AsperityModel::max_c_over_rho is answered; any other c raises adhroll::Error
//    (bad_argument) naming it.
//  * Every call is const and safe from many threads at once.
#pragma once
#include "adhroll/exact.hpp"
#include "adhroll/material.hpp"

namespace adhroll {

class AsperityModelConcept {
 public:
  virtual ~AsperityModelConcept() = default;
  /// The material the model describes (gamma/(p0 rho), p0/E*), which gives lambda and the scales.
  virtual Material material() const = 0;
  virtual AsperityState approach(double c_over_rho) const = 0;    ///< q^r
  virtual AsperityState withdrawal(double c_over_rho) const = 0;  ///< q^l
  virtual double c_r() const = 0;                                 ///< jump-in c^r/rho
  virtual double c_l() const = 0;                                 ///< jump-out c^l/rho
  virtual double dw() const = 0;                                  ///< loss per cycle dw/(E* rho^3)
  virtual double pull_off() const = 0;                            ///< min q/(E* rho^2)
  virtual AsperityState landing() const = 0;                      ///< the state after the jump-in
  /// The state at the fold c^l, the last stable one on withdrawal (c_l(), q, a). By default withdrawal(c_l());
  /// a model that can solve the fold itself should, since an evaluation at a rounded c^l is accurate only to
  /// about the square root of the rounding there.
  virtual AsperityState jump_out_state() const { return withdrawal(c_l()); }
  /// The state where the jump-in at c^r lands on the stable branch. By default landing().
  virtual AsperityState jump_in_state() const { return landing(); }
};

}  // namespace adhroll
