// The Lennard-Jones solver: residual, Jacobian, Newton and pseudo-arc-length steps (adhroll/detail/lj_solver.hpp;
// docs/model.md §15).
#include <algorithm>
#include <cmath>

#include "adhroll/detail/lj_solver.hpp"

namespace adhroll::detail::lj {

namespace {
int ceil_log2(double v) { return static_cast<int>(std::ceil(std::log2(v))); }

/// A solve has converged when its last correction is below 1e-12 (relative), or no longer shrinking and below
/// the rounding floor of the residual: ~1e-15 times its largest terms (c/eps and x^2/2, which cancel to a gap of
/// order eps in the contact), so 1e-10 + 1e-14 |c/eps| (measured: ~1e-12 at c/eps = 1500). The floor is capped at
/// 1e-7, its value at the largest c/eps traced (delta_limit), so that a diverging iterate, whose c/eps is huge,
/// never passes for a stalled one.
bool converged(double change, double previous, double delta) {
  const double floor = std::min(1e-10 + 1e-14 * std::fabs(delta), 1e-7);
  return change < 1e-12 || (change < floor && change > 0.5 * previous);
}
}  // namespace

// ---- mesh scale ----------------------------------------------------------------------------------------

double Mesh::L(double sigma) const noexcept {
  if (kind > 0) return std::sqrt(sigma);  // the edge radius
  if (sigma >= 0) return L0;
  // Far away the attraction spreads over sqrt(2 H0): the centre design scales with it (H0 = kEdgeGap - sigma/2).
  const double H0 = kEdgeGap - 0.5 * sigma;
  return H0 > big ? L0 * std::sqrt(H0 / big) : L0;
}

double Mesh::dL(double sigma) const noexcept {
  if (kind > 0) return 0.5 / std::sqrt(sigma);
  if (sigma >= 0) return 0.0;
  const double H0 = kEdgeGap - 0.5 * sigma;
  return H0 > big ? -0.25 * L0 / std::sqrt(H0 * big) : 0.0;
}

double State::dDelta_dsigma() const noexcept {
  // tD and ts are per unit arc in asinh units: d asinh(v) = dv/sqrt(1 + v^2).
  return (tD * std::sqrt(1.0 + Delta * Delta)) / (ts * std::sqrt(1.0 + sigma * sigma));
}
double State::dQ_dsigma() const noexcept { return dQ_dtau / (ts * std::sqrt(1.0 + sigma * sigma)); }

// ---- solver ---------------------------------------------------------------------------------------------

Solver::Solver(double mu, const Numerics& n) : mu_(mu), m_(std::pow(mu, 1.5)), n_(n) {
  // The zone's width scales like 1/m for m > 1 (docs/model.md §15); the finest panel follows it, rounded down to a
  // power of 2 so that neighbouring mu share their designs.
  lt_ = std::exp2(std::floor(std::log2(n.edge_cell * std::min(1.0, 1.0 / m_))));
}

std::shared_ptr<const Design> Solver::keep(std::shared_ptr<const Design> d) const {
  std::lock_guard<std::mutex> lock(keep_mutex_);
  if (std::find(kept_.begin(), kept_.end(), d) == kept_.end()) kept_.push_back(d);
  return d;
}

double Solver::hat(double v) noexcept { return std::asinh(v); }
double Solver::dhat(double v) noexcept { return 1.0 / std::sqrt(1.0 + v * v); }
double Solver::unhat(double h) noexcept { return std::sinh(h); }

Mesh Solver::mesh_for(double sigma) const {
  const double H0 = sigma < 0 ? kEdgeGap - 0.5 * sigma : kEdgeGap;
  const double reach = n_.reach * std::max({1.0, std::sqrt(2.0 * H0), sigma > 0 ? std::sqrt(sigma) : 0.0});  // absolute
  Mesh me;
  if (sigma < 0 || std::sqrt(sigma) < 4.0 * lt_) {
    // The centre design: 8 panels of lt on [0, 8 lt], the edge (if any) inside them.
    me.kind = 0;
    me.L0 = 8.0 * lt_;
    const double L = me.L(sigma);
    const int en = std::max(3, ceil_log2(n_.near_field / L)), eo = std::max(en + 1, ceil_log2(reach / L));
    me.d = keep(design(n_, 0, en, eo));
    return me;
  }
  // An edge design with finest panel sqrt(sigma) 2^-k in (lt/2, lt].
  const double a = std::sqrt(sigma);
  me.kind = ceil_log2(a / lt_);
  const double a_min = lt_ * std::ldexp(1.0, me.kind - 1);  // the smallest edge radius this design serves
  const int en = std::max(2, ceil_log2(n_.near_field / a_min)), eo = std::max(en + 1, ceil_log2(reach / a_min));
  me.d = keep(design(n_, me.kind, en, eo));
  return me;
}

double Solver::tail_shift(const Mesh& me, double L) const noexcept {
  // Beyond x_out the gap is ~x^2/2, so P ~ -(64/3) x^-6; its displacement inside is nearly uniform (the ring
  // kernel is 2 + O((x/s)^2) for s >> x): 2 m integral_xout^inf P ds = -(128/15) m x_out^-5.
  return -(128.0 / 15.0) * m_ * std::pow(L * me.d->xi_out(), -5);
}

void Solver::outputs(State& s) const {
  const Design& d = *s.mesh.d;
  const double L = s.mesh.L(s.sigma);
  double q = 0.0, h0 = 0.0;
  for (int j = 0; j < d.size(); ++j) {
    const double P = pressure(s.H[j]);
    q += d.w[j] * d.xi[j] * P;
    h0 += d.w[j] * P;
  }
  q *= L * L;
  h0 *= L;
  // The analytic tail's force: 2 integral_xout^inf P(H) x dx with H = x^2/2 + const and H(x_out) from the
  // point-force displacement m Q/x: (2/3)(H_out^-8 - 4 H_out^-2).
  const double xo = L * d.xi_out();
  const double Hout = 1.0 - s.Delta + 0.5 * xo * xo + 2.0 * m_ * q / xo;
  s.Q = 2.0 * q + (2.0 / 3.0) * (std::pow(Hout, -8) - 4.0 * std::pow(Hout, -2));
  // The centre gap by the Nystrom formula (the kernel at x = 0 is 2).
  s.H0 = 1.0 - s.Delta + 2.0 * m_ * h0 + tail_shift(s.mesh, L);
  // The traction's sign change (H = 1), by bisection on the panel interpolant, if the centre is compressed.
  s.A = 0.0;
  if (s.H0 < 1.0) {
    int j = 0;
    while (j < d.size() && s.H[j] < 1.0) ++j;
    double lo = j > 0 ? d.xi[j - 1] : 0.0, hi = j < d.size() ? d.xi[j] : d.xi_out();
    double l[32];
    for (int it = 0; it < 200 && hi - lo > 1e-16 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      const int p = d.panel_of(mid);
      d.basis(p, mid, l, nullptr);
      double v = 0.0;
      for (int k = 0; k < d.order; ++k) v += l[k] * s.H[p * d.order + k];
      (v < 1.0 ? lo : hi) = mid;
    }
    s.A = 0.5 * (lo + hi) * L;
  }
}

void Solver::assemble(const State& s, const Target& t, Eigen::MatrixXd& J, Eigen::VectorXd& F) const {
  const Design& d = *s.mesh.d;
  const int N = d.size();
  const double L = s.mesh.L(s.sigma), dL = s.mesh.dL(s.sigma);
  J.resize(N + 2, N + 2);
  F.resize(N + 2);
  Eigen::VectorXd P(N), dP(N);
  for (int j = 0; j < N; ++j) {
    P(j) = pressure(s.H[j]);
    dP(j) = pressure_slope(s.H[j]);
  }
  const Eigen::VectorXd WP = d.W * P;
  const double shift = tail_shift(s.mesh, L);
  // G_i = H_i - (1 - Delta + x_i^2/2) - m L (W P)_i - shift = 0 (the discrete integral equation).
  for (int i = 0; i < N; ++i) {
    const double x = L * d.xi[i];
    F(i) = s.H[i] - (1.0 - s.Delta + 0.5 * x * x) - m_ * L * WP(i) - shift;
  }
  J.topLeftCorner(N, N).noalias() = (-m_ * L) * d.W * dP.asDiagonal();
  J.topLeftCorner(N, N).diagonal().array() += 1.0;
  J.col(N).head(N).setOnes();
  // d/d sigma at fixed xi: the scale moves (x_i = L xi_i, W(L) = L W(1)).
  for (int i = 0; i < N; ++i) J(i, N + 1) = -dL * (L * d.xi[i] * d.xi[i] + m_ * WP(i));
  // The parameter's row.
  J.row(N).setZero();
  if (s.sigma < 0) {
    // sigma = -2 (H0 - kEdgeGap), H0 = 1 - Delta + 2 m L sum w P + shift.
    const double h0 = d.w.empty() ? 0.0 : Eigen::Map<const Eigen::VectorXd>(d.w.data(), N).dot(P);
    F(N) = 2.0 * (1.0 - s.Delta + 2.0 * m_ * L * h0 + shift - kEdgeGap) + s.sigma;
    for (int j = 0; j < N; ++j) J(N, j) = 4.0 * m_ * L * d.w[j] * dP(j);
    J(N, N) = -2.0;
    J(N, N + 1) = 1.0 + 4.0 * m_ * dL * h0;
  } else {
    // H(r_e) = kEdgeGap at r_e = sqrt(sigma): xi = 1 on an edge design, sqrt(sigma)/L on the centre design.
    const double xi = s.mesh.kind > 0 ? 1.0 : std::sqrt(s.sigma) / L;
    const int p = d.panel_of(xi);
    double l[32], dl[32];
    d.basis(p, xi, l, dl);
    double v = 0.0, dv = 0.0;
    for (int k = 0; k < d.order; ++k) {
      v += l[k] * s.H[p * d.order + k];
      dv += dl[k] * s.H[p * d.order + k];
      J(N, p * d.order + k) = l[k];
    }
    F(N) = v - kEdgeGap;
    if (s.mesh.kind == 0) {
      // d xi/d sigma = 1/(2 xi L^2); dH/dxi ~ H''(0) xi next to the centre, so the ratio has a finite limit.
      double slope = dv / (2.0 * xi * L * L);
      if (xi < 1e-3) {
        const double xs = 1e-3;
        const int ps = d.panel_of(xs);
        double ls[32], dls[32];
        d.basis(ps, xs, ls, dls);
        double dvs = 0.0;
        for (int k = 0; k < d.order; ++k) dvs += dls[k] * s.H[ps * d.order + k];
        slope = dvs / (2.0 * xs * L * L);
      }
      J(N, N + 1) = slope;
    } else {
      J(N, N + 1) = 0.0;
    }
  }
  J.row(N + 1).setZero();
  switch (t.row) {
    case Row::arc:  // pseudo-arc-length: the step's component along the tangent, in asinh units
      F(N + 1) = t.tD * (hat(s.Delta) - t.hD) + t.ts * (hat(s.sigma) - t.hS);
      J(N + 1, N) = t.tD * dhat(s.Delta);
      J(N + 1, N + 1) = t.ts * dhat(s.sigma);
      break;
    case Row::sigma:
      F(N + 1) = s.sigma - t.value;
      J(N + 1, N + 1) = 1.0;
      break;
    case Row::delta:
      F(N + 1) = s.Delta - t.value;
      J(N + 1, N) = 1.0;
      break;
    case Row::gap: {  // H0 = 1 - Delta + 2 m L sum w P + shift (the Nystrom formula at x = 0)
      const double h0 = Eigen::Map<const Eigen::VectorXd>(d.w.data(), N).dot(P);
      F(N + 1) = 1.0 - s.Delta + 2.0 * m_ * L * h0 + shift - t.value;
      for (int j = 0; j < N; ++j) J(N + 1, j) = 2.0 * m_ * L * d.w[j] * dP(j);
      J(N + 1, N) = -1.0;
      J(N + 1, N + 1) = 2.0 * m_ * dL * h0;
      break;
    }
  }
}

bool Solver::newton(State& s, const Target& t, int max_iterations, int* iterations,
                    Eigen::PartialPivLU<Eigen::MatrixXd>* last) const {
  const int N = s.mesh.d->size();
  Eigen::MatrixXd J;
  Eigen::VectorXd F;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  double previous = HUGE_VAL;
  for (int it = 0; it < max_iterations; ++it) {
    assemble(s, t, J, F);
    lu.compute(J);
    const Eigen::VectorXd dx = lu.solve(-F);
    if (!dx.allFinite()) return false;
    // Damping: gaps stay positive (the law is singular at H = 0), and sigma does not cross 0 inside a solve
    // (the parameter's form switches there) nor reach 0 on an edge design (whose scale is sqrt(sigma)).
    double lam = 1.0;
    for (int j = 0; j < N; ++j)
      if (s.H[j] + dx(j) < 0.3 * s.H[j]) lam = std::min(lam, 0.7 * s.H[j] / -dx(j));
    const double ds = dx(N + 1);
    if (s.sigma != 0.0 && ((s.sigma < 0) != (s.sigma + lam * ds < 0))) lam = std::min(lam, -s.sigma / ds);
    if (s.mesh.kind > 0 && s.sigma + lam * ds <= 0.0) lam = std::min(lam, 0.5 * s.sigma / -ds);
    for (int j = 0; j < N; ++j) s.H[j] += lam * dx(j);
    s.Delta += lam * dx(N);
    s.sigma += lam * ds;
    if (s.sigma < 0 && t.row == Row::sigma && t.value >= 0) s.sigma = t.value;
    double change = 0.0;
    for (int j = 0; j < N; ++j) change = std::max(change, std::fabs(dx(j)) / std::max(1.0, std::fabs(s.H[j])));
    change = std::max({change, std::fabs(dx(N)) / std::max(1.0, std::fabs(s.Delta)),
                       std::fabs(ds) / std::max(1.0, std::fabs(s.sigma))});
    if (!(change == change)) return false;
    if (converged(change, previous, s.Delta) && lam == 1.0) {
      outputs(s);
      if (iterations) *iterations = it + 1;
      if (last) *last = std::move(lu);
      return true;
    }
    previous = change;
  }
  return false;
}

void Solver::tangent_from(State& s, const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) const {
  // The tangent solves [G_z; C_z; (tD, ts) . d(asinh)] t = e_last: the last row orients and scales it. The LU
  // passed is the last Newton iteration's: its Jacobian is within the last correction (< 1e-12) of the exact one,
  // except for its last row, which must be the orientation row (Row::arc with this direction).
  const int N = s.mesh.d->size();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(N + 2);
  rhs(N + 1) = 1.0;
  const Eigen::VectorXd t = lu.solve(rhs);
  const double hD = t(N) * dhat(s.Delta), hS = t(N + 1) * dhat(s.sigma);
  const double norm = std::sqrt(hD * hD + hS * hS);
  s.tH.resize(static_cast<std::size_t>(N));
  for (int j = 0; j < N; ++j) s.tH[static_cast<std::size_t>(j)] = t(j) / norm;
  s.tD = hD / norm;
  s.ts = hS / norm;
  // dQ along the tangent at fixed xi: Q = 2 L^2 sum w xi P(H) (+ the tail, negligible in a derivative).
  const Design& d = *s.mesh.d;
  const double L = s.mesh.L(s.sigma), dL = s.mesh.dL(s.sigma);
  double a = 0.0, b = 0.0;
  for (int j = 0; j < N; ++j) {
    a += d.w[j] * d.xi[j] * pressure_slope(s.H[j]) * s.tH[static_cast<std::size_t>(j)];
    b += d.w[j] * d.xi[j] * pressure(s.H[j]);
  }
  const double dsigma = s.ts / dhat(s.sigma);
  s.dQ_dtau = 2.0 * (L * L * a + 2.0 * L * dL * dsigma * b);
}

void Solver::tangent(State& s, double tD, double ts) const {
  Eigen::MatrixXd J;
  Eigen::VectorXd F;
  assemble(s, Target{Row::arc, 0.0, 0.0, 0.0, tD, ts}, J, F);
  tangent_from(s, Eigen::PartialPivLU<Eigen::MatrixXd>(J));
}

State Solver::predict(const State& s, double h) const {
  State n;
  n.Delta = unhat(hat(s.Delta) + h * s.tD);
  n.sigma = unhat(hat(s.sigma) + h * s.ts);
  n.mesh = mesh_for(n.sigma);
  std::vector<double> Hp(s.H.size());
  for (std::size_t j = 0; j < Hp.size(); ++j) Hp[j] = s.H[j] + h * s.tH[j];
  if (n.mesh.d == s.mesh.d && n.mesh.kind == s.mesh.kind && n.mesh.L0 == s.mesh.L0) {
    n.H = std::move(Hp);
    return n;
  }
  // Another design: interpolate the prediction (on the old design at the new scale) at the new nodes in x.
  const Design& od = *s.mesh.d;
  const Design& nd = *n.mesh.d;
  const double Lo = s.mesh.L(n.sigma), Ln = n.mesh.L(n.sigma);
  n.H.resize(static_cast<std::size_t>(nd.size()));
  double l[32];
  for (int j = 0; j < nd.size(); ++j) {
    const double xi = Ln * nd.xi[j] / Lo;
    if (xi < od.xi_out()) {
      const int p = od.panel_of(xi);
      od.basis(p, xi, l, nullptr);
      double v = 0.0;
      for (int k = 0; k < od.order; ++k) v += l[k] * Hp[static_cast<std::size_t>(p * od.order + k)];
      n.H[static_cast<std::size_t>(j)] = v;
    } else {  // beyond the old mesh: the rigid gap with the point-force displacement
      const double x = Ln * nd.xi[j];
      n.H[static_cast<std::size_t>(j)] = 1.0 - n.Delta + 0.5 * x * x + m_ * s.Q / x;
    }
  }
  return n;
}

State Solver::predict_sigma(const State& s, double sigma) const {
  // The arc length whose sigma is exactly the target (predict maps sigma through asinh and back).
  const double h = s.ts != 0.0 ? (hat(sigma) - hat(s.sigma)) / s.ts : 0.0;
  State n = predict(s, h);
  n.sigma = sigma;
  return n;
}

State Solver::start(double G) const {
  State s;
  s.sigma = -2.0 * (G - kEdgeGap);
  s.mesh = mesh_for(s.sigma);
  s.Delta = 1.0 - G;
  const double L = s.mesh.L(s.sigma);
  s.H.resize(static_cast<std::size_t>(s.mesh.d->size()));
  for (int j = 0; j < s.mesh.d->size(); ++j) {
    const double x = L * s.mesh.d->xi[j];
    s.H[static_cast<std::size_t>(j)] = G + 0.5 * x * x;
  }
  return s;
}

bool Solver::solve_sigma(State& s, double sigma, bool with_tangent) const {
  s.sigma = sigma;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  int it = 0;
  if (!newton(s, Target{Row::sigma, sigma, 0.0, 0.0, 0.0, 0.0}, 30, &it, &lu)) return false;
  // With the sigma row last, the tangent solve gives d(state)/d sigma: oriented along rising sigma.
  if (with_tangent) tangent_from(s, lu);
  return true;
}

bool Solver::chord(State& s, const Target& t, Factor& f) const {
  // Chord iterations x <- x - J0^-1 F(x) with J0 a nearby state's Jacobian: linear convergence at the rate
  // |J0^-1 J - I|; more than 8 iterations, a step that does not contract or a new design refactorises (a Newton step).
  const int N = s.mesh.d->size();
  Eigen::MatrixXd J;
  Eigen::VectorXd F;
  double prev = HUGE_VAL;
  const auto done = [&] {
    outputs(s);
    tangent_from(s, f.lu);  // from the kept factorisation: an approximate tangent, for the next prediction
    return true;
  };
  for (int it = 0, since = 0; it < 60; ++it, ++since) {
    const bool refactor = !f.valid || f.d != s.mesh.d || since >= 8;
    assemble(s, t, J, F);
    if (refactor) {
      f.lu.compute(J);
      f.d = s.mesh.d;
      f.valid = true;
      since = 0;
      prev = HUGE_VAL;
    }
    const Eigen::VectorXd dx = f.lu.solve(-F);
    if (!dx.allFinite()) return false;
    double change = 0.0;
    for (int j = 0; j < N; ++j) change = std::max(change, std::fabs(dx(j)) / std::max(1.0, std::fabs(s.H[j])));
    change = std::max({change, std::fabs(dx(N)) / std::max(1.0, std::fabs(s.Delta)),
                       std::fabs(dx(N + 1)) / std::max(1.0, std::fabs(s.sigma))});
    if (!(change < 0.5 * prev) && !refactor) {
      if (converged(change, prev, s.Delta)) return done();  // stalled at the rounding floor (as in newton)
      f.valid = false;                                      // not contracting: take a Newton step instead
      continue;
    }
    const double prev_change = prev;
    prev = change;
    double lam = 1.0;
    for (int j = 0; j < N; ++j)
      if (s.H[j] + dx(j) < 0.3 * s.H[j]) lam = std::min(lam, 0.7 * s.H[j] / -dx(j));
    if (s.mesh.kind > 0 && s.sigma + lam * dx(N + 1) <= 0.0) lam = std::min(lam, 0.5 * s.sigma / -dx(N + 1));
    for (int j = 0; j < N; ++j) s.H[j] += lam * dx(j);
    s.Delta += lam * dx(N);
    s.sigma += lam * dx(N + 1);
    if (t.row == Row::sigma) s.sigma = t.value;
    if (s.sigma < 0 && t.row == Row::gap) return false;  // the gap row is for sigma >= 0
    if (converged(change, prev_change, s.Delta) && lam == 1.0) return done();
  }
  return false;
}

bool Solver::solve_sigma_chord(State& s, double sigma, Factor& f) const {
  s.sigma = sigma;
  return chord(s, Target{Row::sigma, sigma, 0.0, 0.0, 0.0, 0.0}, f);
}

bool Solver::solve_gap_chord(State& s, double H0, Factor& f) const {
  return chord(s, Target{Row::gap, H0, 0.0, 0.0, 0.0, 0.0}, f);
}

bool Solver::solve_delta(State& s, double Delta) const {
  int it = 0;
  return newton(s, Target{Row::delta, Delta, 0.0, 0.0, 0.0, 0.0}, 30, &it, nullptr);
}

bool Solver::step(const State& s, double h, State& out, int& iterations) const {
  State n = predict(s, h);
  const Target t{Row::arc, 0.0, hat(s.Delta) + h * s.tD, hat(s.sigma) + h * s.ts, s.tD, s.ts};
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  if (!newton(n, t, 15, &iterations, &lu)) return false;
  // The last LU's final row is the arc row along (s.tD, s.ts): exactly the orientation row of the tangent.
  tangent_from(n, lu);
  out = std::move(n);
  return true;
}

}  // namespace adhroll::detail::lj
