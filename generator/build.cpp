#include "build.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "adhroll/detail/check.hpp"
#include "adhroll/exact.hpp"

namespace adhroll::gen {

namespace {

double log_spaced(double lo, double hi, int n, int i) {
  if (i == 0) return lo;
  if (i == n - 1) return hi;
  return std::exp(std::log(lo) + (std::log(hi) - std::log(lo)) * i / (n - 1));
}

std::string where(double lambda, double y) {
  return "lambda = " + detail::format_double(lambda) + ", y = c/D - c_s/D = " + detail::format_double(y);
}

}  // namespace

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr first;
  std::mutex m;
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
        next = n;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (first) std::rethrow_exception(first);
}

void lambda_range(const Spec& s, double& lo, double& hi) {
  lo = maugis_lambda(s.gamma_bar_max, s.p0_bar_min);
  hi = maugis_lambda(s.gamma_bar_min, s.p0_bar_max);
}

namespace {

// The fold panels (detail::FoldPanels): 0.25 wide in xi, degree 8; measured: within 8 ulps of the exact
// model's delta_l (about its own root-solve noise) and 2e-15 on P and A (tables/README.md).
constexpr double kFoldPanelWidth = 0.25;

// Nodes of one side of lambda_1: from s = gap to 4 steps beyond s_far (at least a full stencil).
std::size_t side_count(const Spec& s, double xi_lo, double s_far) {
  const double xi_far = s_far > s.lambda_switch_gap ? detail::xi_of_s(s_far) : xi_lo;
  const std::size_t n =
      static_cast<std::size_t>(std::ceil((xi_far - xi_lo) / s.lambda_step)) + 1 + detail::kLambdaStencil / 2;
  return std::max<std::size_t>(n, detail::kLambdaStencil);
}

}  // namespace

detail::CurveFamily build_family(const Spec& s, int threads, const Progress& progress) {
  double lmin, lmax;
  lambda_range(s, lmin, lmax);
  detail::CurveFamily f;
  f.lambda_1 = lambda_fold_switch();
  f.log_lambda_1 = std::log(f.lambda_1);
  f.xi_lo = detail::xi_of_s(s.lambda_switch_gap);
  f.xi_step = s.lambda_step;
  f.inv_xi_step = 1.0 / s.lambda_step;
  f.degree = s.octave_degree;
  f.below = {1, side_count(s, f.xi_lo, std::log(f.lambda_1 / lmin))};
  f.above = {1 + f.below.count, side_count(s, f.xi_lo, std::log(lmax / f.lambda_1))};
  f.lambda.push_back(f.lambda_1);
  for (std::size_t j = 0; j < f.below.count; ++j) f.lambda.push_back(f.side_lambda(detail::Lambda1Side::below, j));
  for (std::size_t j = 0; j < f.above.count; ++j) f.lambda.push_back(f.side_lambda(detail::Lambda1Side::above, j));
  // y range: up to c_max/D at the grid's smallest D (smallest gamma and p0), above the lowest piece start.
  const Material corner(s.gamma_bar_min, s.p0_bar_min);
  f.octave_hi = detail::octave_of(detail::y_max_bound(s.c_max_over_rho / corner.scales().D_over_rho, lmin, lmax)) + 1;
  f.coeffs.assign(static_cast<std::size_t>(f.n_octaves()) * f.n_nodes() * f.node_stride(), 0.0);

  // The fold panels (for queries without binding): delta_l, P and A of the fold above lambda_1 at Chebyshev
  // points of each panel in xi, up to the side's last node.
  f.fold.xi_lo = f.xi_lo;
  f.fold.width = kFoldPanelWidth;
  f.fold.inv_width = 1.0 / kFoldPanelWidth;
  f.fold.s_lo = s.lambda_switch_gap;
  const double xi_last = f.xi_lo + f.xi_step * static_cast<double>(f.above.count - 1);
  const std::size_t n_panels = static_cast<std::size_t>(std::ceil((xi_last - f.xi_lo) / kFoldPanelWidth));
  const int np = detail::kFoldDegree + 1;
  f.fold.coeffs.assign(n_panels * 3 * np, 0.0);
  parallel_for(n_panels, threads, [&](std::size_t j) {
    double t[detail::kMaxOctaveDegree + 1], v[3][detail::kMaxOctaveDegree + 1];
    for (int k = 0; k < np; ++k) {
      t[k] = detail::chebyshev_point(np, k);
      const double xi = f.xi_lo + kFoldPanelWidth * (static_cast<double>(j) + 0.5 * (t[k] + 1.0));
      const MaugisCurve c(f.lambda_1 * std::exp(detail::s_of_xi(xi)));
      if (c.fold_on_no_contact())
        detail::fail(ErrorKind::internal,
                     "lambda = " + detail::format_double(c.lambda()) + ": the fold is not on the contact branch");
      v[0][k] = c.delta_l();
      v[1][k] = c.fold().P;
      v[2][k] = c.fold().A;
    }
    for (int q = 0; q < 3; ++q)
      detail::interpolate_monomial(np, t, v[q], f.fold.coeffs.mutable_data() + (j * 3 + q) * np);
  });

  std::atomic<std::size_t> done{0};
  parallel_for(f.n_nodes(), threads, [&](std::size_t i) {
    const MaugisCurve c(f.lambda[i]);
    c.check_single_fold();
    // Throws, naming lambda and y, if the stable branch's parameter is not monotone in c.
    detail::fit_curve(c, f.degree, f.octave_hi, f.at(detail::kOctaveLo, i), f.n_nodes() * f.node_stride());
    if (progress) progress("curves", ++done, f.n_nodes());
  });
  return f;
}

GridScalars build_grid(const Spec& s, int threads, const Progress& progress) {
  GridScalars g;
  for (int i = 0; i < s.gamma_bar_count; ++i)
    g.gamma_bar.push_back(log_spaced(s.gamma_bar_min, s.gamma_bar_max, s.gamma_bar_count, i));
  for (int i = 0; i < s.p0_bar_count; ++i)
    g.p0_bar.push_back(log_spaced(s.p0_bar_min, s.p0_bar_max, s.p0_bar_count, i));
  const std::size_t n = g.gamma_bar.size() * g.p0_bar.size();
  for (auto* v : {&g.lambda, &g.c_r, &g.c_l, &g.dw, &g.pull_off, &g.c_contact}) v->assign(n, 0.0);
  std::atomic<std::size_t> done{0};
  parallel_for(n, threads, [&](std::size_t k) {
    const ExactAsperity e(Material(g.gamma_bar[k / g.p0_bar.size()], g.p0_bar[k % g.p0_bar.size()]));
    g.lambda[k] = e.lambda();
    g.c_r[k] = e.c_r();
    g.c_l[k] = e.c_l();
    g.dw[k] = e.dw();
    g.pull_off[k] = e.pull_off();
    g.c_contact[k] = e.c_contact();
    if (progress && (++done % 64 == 0 || done == n)) progress("grid", done, n);
  });
  return g;
}

namespace {

// The shape of node i's stored curve: finite coefficients, and a contact radius that never shrinks as c
// grows beyond the tolerance (A - A_s at five points of every octave, in rising y). q itself need not be monotone (near
// DMT onset dq/dc < 0); the stable branch's own monotone parameter is checked in fit_curve.
void check_node(const detail::CurveFamily& f, std::size_t i, double tol) {
  const int n = f.degree + 1;
  double a_prev = -HUGE_VAL;
  for (int e = detail::kOctaveLo; e < f.octave_hi; ++e) {
    const double* c = f.at(e, i);
    for (int k = 0; k < detail::kFunctions * n; ++k)
      if (!std::isfinite(c[k]))
        detail::fail(ErrorKind::internal, "non-finite table value at lambda = " + detail::format_double(f.lambda[i]) +
                                              ", octave " + std::to_string(e) + " of y = c/D - c_s/D");
    for (const double t : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
      double a = 0.0;
      for (int k = n - 1; k >= 0; --k) a = a * t + c[n + k];
      // A dip is allowed up to the fits' own error, the tolerance (the spot checks bound it), and their
      // rounding (1e-14) where A - A_s is flat (it is ~y^(1/2) down to y = 2^-60).
      if (!(a >= a_prev - tol - 1e-14))
        detail::fail(ErrorKind::internal,
                     "contact radius decreases with c at " + where(f.lambda[i], detail::y_at(e, t)));
      a_prev = a;
    }
  }
}

// The lambdas checked: on each side, every node and the mid-point to the next one (in xi), and two points
// between lambda_1 and the side's first node.
std::vector<double> checked_lambdas(const detail::CurveFamily& f) {
  std::vector<double> lambdas = {f.lambda_1};
  for (const bool above : {false, true}) {
    const detail::LambdaSide& side = above ? f.above : f.below;
    const double sign = above ? 1.0 : -1.0;
    const double s0 = std::fabs(std::log(f.lambda[side.first] / f.lambda_1));
    for (double frac : {0.5, 1e-3}) lambdas.push_back(f.lambda_1 * std::exp(sign * s0 * frac));
    // The last kLambdaStencil/2 nodes are beyond the table's domain (build_family): they are not checked.
    for (std::size_t j = 0; j + detail::kLambdaStencil / 2 < side.count; ++j) {
      lambdas.push_back(f.lambda[side.first + j]);
      lambdas.push_back(f.lambda_1 *
                        std::exp(sign * detail::s_of_xi(f.xi_lo + f.xi_step * (static_cast<double>(j) + 0.5))));
    }
  }
  return lambdas;
}

// The piece start as queries without binding compute it (the fold panels above lambda_1, closed forms below)
// against the exact curve's: delta_s to 32 ulps (the exact fold's own root-solve noise is ~8), P and A to 1e-12.
void check_piece_start(const detail::CurveFamily& f, const MaugisCurve& c, const detail::PieceStart& ps,
                       VerifyReport& r) {
  const double lambda = c.lambda(), delta_s = ps.delta_s;
  const detail::CurveStart cs = detail::curve_start(f, lambda, detail::lambda_pos(f, lambda));
  const MaugisPoint start = c.contact(ps.theta);
  const double ulp = std::nextafter(std::fabs(delta_s), HUGE_VAL) - std::fabs(delta_s);
  const double ulps = std::fabs(cs.delta_s - delta_s) / ulp,
               dpa = std::max(std::fabs(cs.P_s - start.P), std::fabs(cs.A_s - start.A));
  r.max_start_ulps = std::max(r.max_start_ulps, ulps);
  if (cs.no_contact_piece != c.fold_on_no_contact() || !(ulps <= 32) || !(dpa <= 1e-12) ||
      (cs.no_contact_piece && !(std::fabs(cs.delta_l - c.delta_l()) <= 32 * ulp)))
    detail::fail(ErrorKind::internal, "lambda = " + detail::format_double(lambda) +
                                          ": the piece start without binding is " + detail::format_double(ulps) +
                                          " ulps and " + detail::format_double(dpa) + " off the exact curve's");
}

// splitmix64 in [0, 1): the same spot checks on every platform.
class SpotDraw {
 public:
  explicit SpotDraw(std::size_t i) : seed_(0x9E3779B97F4A7C15ull * (i + 1)) {}
  double operator()() {
    std::uint64_t z = (seed_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t seed_;
};

// Three seeded spot checks per octave of the bound cells against the exact curve (errors normalized by
// max(|P|, 1) and max(A, 1)): within tol above y = 1e-10, and within tol plus the fold floor below it.
void spot_check_cells(const detail::CurveFamily& f, const MaugisCurve& c, const detail::DoubleArray& cells,
                      double delta_s, SpotDraw& uniform, double tol, VerifyReport& r) {
  const auto error = [&](double delta) {
    const double y = std::max(delta - delta_s, detail::kYMin);
    const detail::QA v = detail::eval_cells<detail::HotClone::baseline>(cells.data(), y);
    const MaugisPoint e = c.stable(delta);
    return std::array<double, 2>{std::fabs(v.q - e.P) / std::max(std::fabs(e.P), 1.0),
                                 std::fabs(v.a - e.A) / std::max(e.A, 1.0)};
  };
  for (int e = -50; e < f.octave_hi; ++e)
    for (int k = 0; k < 3; ++k) {
      const double delta = delta_s + detail::y_at(e, 2.0 * uniform() - 1.0), y = delta - delta_s;
      if (!(y > 0)) continue;
      const std::array<double, 2> err = error(delta);
      double allowed = tol;
      if (y < 1e-10) {
        // The fold floor: the state's sensitivity to 8 ulps of delta_s, the rounding of the fold's own
        // position (and the exact solve's resolution there), which no table can beat.
        const MaugisPoint p = c.stable(delta);
        const double floor = detail::fold_floor(p, delta_s);
        allowed += floor;
        r.max_floor_excess = std::max(r.max_floor_excess, std::max(err[0], err[1]) - floor);
      } else {
        if (std::max(err[0], err[1]) > std::max(r.max_err_P, r.max_err_A)) {
          r.worst_lambda = c.lambda();
          r.worst_y = y;
        }
        r.max_err_P = std::max(r.max_err_P, err[0]);
        r.max_err_A = std::max(r.max_err_A, err[1]);
      }
      if (!(err[0] <= allowed) || !(err[1] <= allowed))
        detail::fail(ErrorKind::internal, "interpolation error " + detail::format_double(std::max(err[0], err[1])) +
                                              " above the tolerance " + detail::format_double(allowed) + " at " +
                                              where(c.lambda(), y));
      r.checks += 1;
    }
}

// One checked lambda (the i-th, which seeds its spot checks): bound as a material would be, then compared.
VerifyReport verify_lambda(const detail::CurveFamily& f, const detail::CellMap& map, double lambda, std::size_t i,
                           double tol) {
  VerifyReport r;
  const MaugisCurve c(lambda);
  c.check_single_fold();
  const detail::PieceStart ps = detail::piece_start(c);
  const detail::Lambda1Side side = c.fold_on_no_contact() ? detail::Lambda1Side::below : detail::Lambda1Side::above;
  const detail::DoubleArray cells =
      detail::bind_cells(f, map, detail::lambda_stencil(f, lambda, side), f.octave_hi, c.contact(ps.theta), 1.0, 1.0);
  check_piece_start(f, c, ps, r);
  SpotDraw uniform(i);
  spot_check_cells(f, c, cells, ps.delta_s, uniform, tol, r);
  return r;
}

// The worst of the per-lambda reports (and where it was), the total count.
VerifyReport merge(const std::vector<VerifyReport>& per) {
  VerifyReport total;
  for (const auto& r : per) {
    if (std::max(r.max_err_P, r.max_err_A) > std::max(total.max_err_P, total.max_err_A)) {
      total.worst_lambda = r.worst_lambda;
      total.worst_y = r.worst_y;
    }
    total.max_err_P = std::max(total.max_err_P, r.max_err_P);
    total.max_err_A = std::max(total.max_err_A, r.max_err_A);
    total.max_floor_excess = std::max(total.max_floor_excess, r.max_floor_excess);
    total.max_start_ulps = std::max(total.max_start_ulps, r.max_start_ulps);
    total.checks += r.checks;
  }
  return total;
}

}  // namespace

// The stored curves' shape at every node, then spot checks of bound cells at and between the nodes.
VerifyReport verify_family(const detail::CurveFamily& f, int threads, double tol, const Progress& progress) {
  parallel_for(f.n_nodes(), threads, [&](std::size_t i) { check_node(f, i, tol); });
  const std::vector<double> lambdas = checked_lambdas(f);
  const detail::CellMap map = detail::make_cell_map(f.degree);
  std::vector<VerifyReport> per(lambdas.size());
  std::atomic<std::size_t> done{0};
  parallel_for(lambdas.size(), threads, [&](std::size_t i) {
    per[i] = verify_lambda(f, map, lambdas[i], i, tol);
    if (progress) progress("verify", ++done, lambdas.size());
  });
  return merge(per);
}

std::string summary(const detail::CurveFamily& f, const VerifyReport& r) {
  char b[512];
  std::snprintf(
      b, sizeof b,
      "%zu lambda nodes x %d octaves (degree %d); %ld spot checks, max error q %.2e, a %.2e (normalized, y >= 1e-10; "
      "worst at lambda = %.6g, y = %.3g), below y = 1e-10 at most %.2e above the fold floor; unbound piece start "
      "within %.0f ulps",
      f.n_nodes(), f.n_octaves(), f.degree, r.checks, r.max_err_P, r.max_err_A, r.worst_lambda, r.worst_y,
      r.max_floor_excess, r.max_start_ulps);
  return b;
}

}  // namespace adhroll::gen
