#include "adhroll/asperity.hpp"

#include <cmath>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/family.hpp"

namespace adhroll {

namespace {
constexpr double half_pi = 1.570796326794896619231321691639751442;
}

Asperity::Asperity(const Material& m, std::shared_ptr<const std::vector<double>> nodes, std::size_t n_x,
                   double x_step, double y_max, double y_exact)
    : material_(m), curve_(m.lambda()), nodes_(std::move(nodes)), n_x_(n_x), y_max_(-1.0) {
  const MaugisScales& s = m.scales();
  D_ = s.D_over_rho;
  inv_D_ = 1.0 / s.D_over_rho;
  F_ = s.F_over_Estar_rho2;
  L_ = s.L_over_rho;
  delta_s_ = detail::piece_start(curve_).delta_s;
  delta_onset_ = curve_.delta_onset();
  delta_l_ = curve_.delta_l();
  c_l_ = delta_l_ * D_;
  beta_star_ = curve_.beta_star();
  half_pi_lambda_ = half_pi * curve_.lambda();
  no_contact_piece_ = curve_.fold_on_no_contact();
  if (nodes_) {
    node_data_ = nodes_->data();
    inv_x_step_ = 1.0 / x_step;
    y_max_ = y_max;
    y_exact_ = y_exact;
  }
}

AsperityState Asperity::landing() const noexcept {
  const MaugisPoint& p = curve_.landing();
  return AsperityState{c_r(), p.P * F_, p.A * L_, p.B * L_, p.branch};
}

Asperity::PA Asperity::stable(double delta) const {
  if (no_contact_piece_ && delta <= delta_onset_) {
    // No-contact branch, closed form (GM2007 (2.10)): beta = beta* + sqrt(2 (delta - delta_l)), A = 0.
    const double b = beta_star_ + std::sqrt(2.0 * (delta - delta_l_));
    return {-half_pi_lambda_ * b * b, 0.0};
  }
  const double y = delta - delta_s_;
  if (y >= y_exact_ && y <= y_max_) {  // y_max_ < 0 without a table (exact fallback)
    const detail::PA v = detail::eval_curve(node_data_, n_x_, inv_x_step_, y);
    return {v.P, v.A};
  }
  const MaugisPoint p = curve_.stable(delta);  // exact fallback, or the exact zone near lambda_1
  return {p.P, p.A};
}

void Asperity::check_c(double c) const {
  if (!std::isfinite(c) || c > max_c_over_rho)
    detail::fail(ErrorKind::bad_argument, "c/rho = " + detail::format_double(c) + " is outside the supported range (-inf, " +
                                              detail::format_double(max_c_over_rho) + "]");
}

AsperityState Asperity::state(double c, double delta) const {
  const PA v = stable(delta);
  return AsperityState{c, v.P * F_, v.A * L_, 0.0, v.A > 0.0 ? Branch::contact : Branch::no_contact};
}

AsperityState Asperity::approach(double c) const {
  check_c(c);
  if (c < c_r()) return AsperityState{c, 0, 0, 0, Branch::none};
  return state(c, delta_of(c));
}

AsperityState Asperity::withdrawal(double c) const {
  check_c(c);
  if (c < c_l_) return AsperityState{c, 0, 0, 0, Branch::none};
  return state(c, delta_of(c));
}

void Asperity::check_batch(const double* c, std::size_t n) const {
  if (n > 0 && c == nullptr) detail::fail(ErrorKind::bad_argument, "batch call: c is null with n > 0");
  for (std::size_t i = 0; i < n; ++i) check_c(c[i]);
}

void Asperity::approach(const double* c, std::size_t n, double* q, double* a) const {
  check_batch(c, n);
  const double cr = c_r();
  for (std::size_t i = 0; i < n; ++i) {
    PA v{0.0, 0.0};
    if (c[i] >= cr) v = stable(delta_of(c[i]));
    if (q) q[i] = v.P * F_;
    if (a) a[i] = v.A * L_;
  }
}

void Asperity::withdrawal(const double* c, std::size_t n, double* q, double* a) const {
  check_batch(c, n);
  for (std::size_t i = 0; i < n; ++i) {
    PA v{0.0, 0.0};
    if (c[i] >= c_l_) v = stable(delta_of(c[i]));
    if (q) q[i] = v.P * F_;
    if (a) a[i] = v.A * L_;
  }
}

}  // namespace adhroll
