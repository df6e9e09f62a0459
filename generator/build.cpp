#include "build.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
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

std::string where(double lambda, double x) {
  return "lambda = " + detail::format_double(lambda) + ", x = " + detail::format_double(x) + " (c/D - c_s/D = " +
         detail::format_double(std::pow(x, 6)) + ")";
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

detail::CurveFamily build_family(const Spec& s, int threads, const Progress& progress) {
  double lmin, lmax;
  lambda_range(s, lmin, lmax);
  const double l2 = lambda_landing_switch(), l1 = lambda_fold_switch();
  // Pieces: split at the landing switch; leave out the band around the fold switch (spec.hpp).
  std::vector<std::pair<double, double>> spans = {{lmin, l2}, {l2, l1 / s.fold_band}, {l1 * s.fold_band, lmax}};
  detail::CurveFamily f;
  f.fold_band = s.fold_band;
  f.exact_zone_band = s.exact_zone_band;
  f.exact_zone_x = s.exact_zone_x;
  for (auto [lo, hi] : spans) {
    lo = std::max(lo, lmin);
    hi = std::min(hi, lmax);
    if (!(hi > lo)) continue;
    const double a = std::log(lo), b = std::log(hi);
    const int n = std::max(detail::kLambdaStencil, static_cast<int>(std::ceil((b - a) / std::log(10.0) * s.lambda_nodes_per_decade)) + 1);
    f.pieces.push_back({a, b, f.lambda.size(), static_cast<std::size_t>(n)});
    for (int i = 0; i < n; ++i) f.lambda.push_back(i == 0 ? lo : i == n - 1 ? hi : std::exp(a + (b - a) * i / (n - 1)));
  }
  // x range: delta up to c_max/D_min, D smallest at the grid's smallest gamma and p0; delta_s >= -2/(pi lambda_min)
  const Material corner(s.gamma_bar_min, s.p0_bar_min);
  const double y_max = s.c_max_over_rho / corner.scales().D_over_rho + 2.0 / (3.141592653589793 * lmin);
  f.n_x = static_cast<std::size_t>(s.curve_nodes);
  f.x_step = std::pow(y_max, 1.0 / 6.0) / static_cast<double>(f.n_x - 1);
  f.delta_max = std::pow(f.x_step * static_cast<double>(f.n_x - 1), 6);
  f.nodes.assign(f.lambda.size() * f.n_x * detail::kComponents, 0.0);

  std::atomic<std::size_t> done{0};
  parallel_for(f.lambda.size(), threads, [&](std::size_t i) {
    const MaugisCurve c(f.lambda[i]);
    c.check_single_fold();
    // Throws, naming lambda and x, if the stable branch's parameter is not monotone in c.
    detail::exact_nodes(c, f.x_step, 0, f.n_x, f.nodes.data() + i * f.n_x * detail::kComponents);
    if (progress) progress("curves", ++done, f.lambda.size());
  });
  return f;
}

GridScalars build_grid(const Spec& s, int threads, const Progress& progress) {
  GridScalars g;
  for (int i = 0; i < s.gamma_bar_count; ++i) g.gamma_bar.push_back(log_spaced(s.gamma_bar_min, s.gamma_bar_max, s.gamma_bar_count, i));
  for (int i = 0; i < s.p0_bar_count; ++i) g.p0_bar.push_back(log_spaced(s.p0_bar_min, s.p0_bar_max, s.p0_bar_count, i));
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

VerifyReport verify_family(const detail::CurveFamily& f, int threads, double tol, const Progress& progress) {
  const std::size_t nl = f.lambda.size();
  std::vector<VerifyReport> per(nl);
  std::atomic<std::size_t> done{0};
  parallel_for(nl, threads, [&](std::size_t i) {
    VerifyReport& r = per[i];
    const double lambda = f.lambda[i];
    // 1. Finite values; the contact radius never shrinks as c grows on the stable branch. (q itself need
    //    not be monotone: near DMT onset dq/dc < 0. The stable branch's monotone parameter is checked
    //    in build_family.)
    for (std::size_t j = 0; j < f.n_x; ++j) {
      const double* a = f.node(i, j);
      for (std::size_t k = 0; k < detail::kComponents; ++k)
        if (!std::isfinite(a[k])) detail::fail(ErrorKind::internal, "non-finite table value at " + where(lambda, f.x_step * j));
      if (j > 0) {
        const double x0 = f.x_step * (j - 1), x1 = f.x_step * j;
        const double A0 = f.node(i, j - 1)[detail::kAt] * detail::hertz_scale_A(x0 * x0 * x0);
        const double A1 = a[detail::kAt] * detail::hertz_scale_A(x1 * x1 * x1);
        if (!(A1 >= A0))
          detail::fail(ErrorKind::internal, "contact radius decreases with c at " + where(lambda, x1));
      }
    }
    // 2. Mid-cell spot checks against the exact model: at this node's lambda (mid-x) and, for all but the
    //    last node of a piece, at the mid-point in log(lambda) to the next node.
    std::vector<double> curve(f.n_x * detail::kComponents);
    const std::size_t p = detail::piece_of(f, std::log(lambda));
    const bool last_in_piece = (i + 1 == f.pieces[p].first + f.pieces[p].count);
    const int n_lambda_checks = last_in_piece ? 1 : 2;
    for (int m = 0; m < n_lambda_checks; ++m) {
      const double ll = m == 0 ? std::log(lambda) : 0.5 * (std::log(lambda) + std::log(f.lambda[i + 1]));
      const double lam = std::exp(ll);
      const detail::LambdaStencil st = detail::lambda_stencil(f, p, ll);
      detail::interpolate_curve(f, st, curve.data());
      const MaugisCurve c(lam);
      if (m == 1) c.check_single_fold();
      const double delta_s = detail::piece_start(c).delta_s;
      // The runtime solves the exact model below this x for lambda near the fold switch (table.cpp).
      const bool zone = std::fabs(ll - std::log(lambda_fold_switch())) < std::log(f.exact_zone_band);
      const double x_exact = zone ? f.exact_zone_x : 0.0;
      for (std::size_t j = 0; j + 1 < f.n_x; ++j) {
        // mid-cell in x, plus a point near the cell's start (denser checks near the fold)
        for (double frac : {0.5, 0.1}) {
          const double x = f.x_step * (static_cast<double>(j) + frac);
          if (x < x_exact) continue;
          const double y = std::pow(x, 6);
          const MaugisPoint ex = c.stable(delta_s + y);
          const detail::PA v = detail::eval_curve(curve.data(), f.n_x, 1.0 / f.x_step, y);
          const double eP = std::fabs(v.P - ex.P) / std::max(std::fabs(ex.P), 1.0);
          const double eA = std::fabs(v.A - ex.A) / std::max(ex.A, 1.0);
          if (!(eP <= tol) || !(eA <= tol))
            detail::fail(ErrorKind::internal, "interpolation error " + detail::format_double(std::max(eP, eA)) +
                                                  " above the tolerance " + detail::format_double(tol) + " at " + where(lam, x));
          r.max_err_P = std::max(r.max_err_P, eP);
          r.max_err_A = std::max(r.max_err_A, eA);
          r.checks += 1;
        }
      }
    }
    if (progress) progress("verify", ++done, nl);
  });
  VerifyReport total;
  for (const auto& r : per) {
    total.max_err_P = std::max(total.max_err_P, r.max_err_P);
    total.max_err_A = std::max(total.max_err_A, r.max_err_A);
    total.checks += r.checks;
  }
  return total;
}

}  // namespace adhroll::gen
