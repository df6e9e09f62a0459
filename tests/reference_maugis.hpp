// A 50-digit reference of the Maugis-Dugdale curve's fold and landing (Maugis units), written independently of
// runtime/src/exact.cpp: the closed forms of docs/model.md §3 in alpha = cos(theta) as they stand (no series, no
// rearrangement: 50 digits absorb their cancellations), and every root by plain bisection (the fold as the root of
// a central difference of delta, the landing as the root of delta - delta_r). Slow (milliseconds per curve) and
// simple on purpose.
#pragma once
#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/cpp_bin_float.hpp>

namespace adhroll::reference {

using R50 = boost::multiprecision::cpp_bin_float_50;

struct Point50 {
  R50 delta, P, A;  ///< c/D, q/F, a/L
};

class Curve50 {
 public:
  explicit Curve50(const R50& lambda) : l_(lambda) {}

  /// The contact branch at theta = arccos(a/b) (GM2007 (2.8), corrected (2.9), in Maugis units).
  Point50 contact(const R50& theta) const {
    const R50 al = cos(theta), sq = sin(theta);
    const R50 A1 = al * sq + (1 - 2 * al * al) * theta, A2 = theta * sq - 1 + al;
    const R50 a = l_ / 2 * A1, c = R50(4) / 3 * l_ * l_ * A2;
    const R50 B = (sqrt(c * c + 4 * a) - c) / (2 * a);  // the positive root of a B^2 + c B = 1
    return {al * al * B * B - R50(4) / 3 * l_ * B * sq, al * al * al * B * B * B - l_ * B * B * (al * sq + theta),
            al * B};
  }
  /// The no-contact branch at b/L = beta (GM2007 (2.10)).
  Point50 no_contact(const R50& beta) const {
    return {beta * beta / 2 - beta_star() * beta + delta_r(), -pi() / 2 * l_ * beta * beta, R50(0)};
  }
  R50 beta_star() const { return 8 * l_ / (3 * pi()); }
  R50 delta_r() const { return -2 / (pi() * l_); }
  R50 beta0() const {
    const R50 a = l_ / 2 * (pi() / 2), c = R50(4) / 3 * l_ * l_ * (pi() / 2 - 1);
    return (sqrt(c * c + 4 * a) - c) / (2 * a);
  }
  bool fold_on_no_contact() const { return beta_star() < beta0(); }

  /// theta of the fold on the contact branch: d delta/d theta changes sign there (> 0 above, towards onset).
  R50 theta_fold() const {
    const R50 h("1e-22");
    const auto slope = [&](const R50& t) { return contact(t + h).delta - contact(t - h).delta; };
    R50 lo("1e-12"), hi = pi() / 2 - h;  // slope < 0 at lo (the Hertz tail), > 0 at hi
    for (int i = 0; i < 200; ++i) {
      const R50 m = (lo + hi) / 2;
      (slope(m) < 0 ? lo : hi) = m;
    }
    return (lo + hi) / 2;
  }
  Point50 fold() const { return fold_on_no_contact() ? no_contact(beta_star()) : contact(theta_fold()); }

  /// The first stable state at delta_r: on the no-contact branch at 2 beta* while 2 beta* <= beta0, else on the
  /// stable contact part (theta below onset, or below the fold), where delta falls as theta rises.
  Point50 landing() const {
    if (2 * beta_star() <= beta0()) return no_contact(2 * beta_star());
    R50 lo("1e-12"), hi = fold_on_no_contact() ? pi() / 2 : theta_fold();
    for (int i = 0; i < 200; ++i) {
      const R50 m = (lo + hi) / 2;
      (contact(m).delta > delta_r() ? lo : hi) = m;
    }
    return contact((lo + hi) / 2);
  }

 private:
  static R50 pi() { return boost::math::constants::pi<R50>(); }
  R50 l_;
};

}  // namespace adhroll::reference
