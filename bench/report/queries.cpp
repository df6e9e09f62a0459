// The seeded query sets: materials x penetrations on the withdrawal branch, with the exact model's answers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "report.hpp"

namespace adhroll::report {
namespace {

using boost::math::double_constants::pi;

bench::MaterialPoint draw_material(bench::Rng& r, MaterialKind k, const bench::Domain& d, double p0_fixed) {
  const double l1 = lambda_fold_switch(), l2 = lambda_landing_switch();
  const auto p0 = [&] { return p0_fixed > 0 ? p0_fixed : r.log_uniform(d.p0_bar_min, d.p0_bar_max); };
  const auto at_lambda = [&](double lambda_lo, double lambda_hi) {
    for (;;) {
      const double lambda = r.log_uniform(lambda_lo, lambda_hi);
      for (int tries = 0; tries < 64; ++tries) {
        const double p = p0(), g = bench::gamma_bar_for_lambda(lambda, p);
        if (d.contains(g, p)) return bench::MaterialPoint{g, p};
      }
    }
  };
  const auto near = [&](double lambda0, double u_lo, double u_hi) {
    const double u = r.log_uniform(u_lo, u_hi) * (r.uniform() < 0.5 ? -1.0 : 1.0);
    const double lambda = lambda0 * std::exp(u);
    return at_lambda(lambda, lambda);
  };
  switch (k) {
    case MaterialKind::bulk: return {r.log_uniform(d.gamma_bar_min, d.gamma_bar_max), p0()};
    case MaterialKind::landing_switch: return near(l2, 1e-6, 5e-2);
    case MaterialKind::fold_switch: return near(l1, 1e-6, 0.45);
    case MaterialKind::next_to_switch: return near(l1, 1e-11, 1e-7);
    case MaterialKind::corner:
    default: {
      const auto edge = [&](double lo, double hi) {
        const double u = r.uniform() < 0.25 ? 0.0 : r.log_uniform(1e-12, 1e-3);
        return r.uniform() < 0.5 ? lo * (1 + u) : hi * (1 - u);
      };
      const double g = edge(d.gamma_bar_min, d.gamma_bar_max);
      return {g, p0_fixed > 0 ? p0_fixed : edge(d.p0_bar_min, d.p0_bar_max)};
    }
  }
}

/// One material's penetrations: kPointsPerKind of each kind, shuffled (no method may profit from sorted inputs).
std::vector<std::pair<double, PointKind>> draw_points(bench::Rng& r, const ExactAsperity& e) {
  const double cl = e.c_l(), cr = e.c_r(), con = e.c_contact(), D = e.material().scales().D_over_rho;
  const auto small = [&] { return D * r.log_uniform(1e-6, 1e-2); };
  const auto beside = [&](double c0) {
    double c = c0 + (r.uniform() < 0.5 ? -1.0 : 1.0) * small();
    if (c < cl + 1e-6 * D) c = c0 + small();  // the lower side lies below c^l
    return c;
  };
  std::vector<std::pair<double, PointKind>> pts;
  for (int k = 0; k < static_cast<int>(PointKind::count); ++k)
    for (int j = 0; j < kPointsPerKind[static_cast<std::size_t>(k)]; ++j) {
      double c = 0;
      switch (static_cast<PointKind>(k)) {
        case PointKind::mixed: c = bench::draw_c_mixed(r, cl, cr, kCTop_over_rho); break;
        case PointKind::near_c_l: c = cl + small(); break;
        case PointKind::near_c_r: c = beside(cr); break;
        case PointKind::near_onset: c = beside(con); break;
        case PointKind::near_top: c = j == 0 ? kCTop_over_rho : kCTop_over_rho - r.uniform(0, 1e-3); break;
        case PointKind::uniform:
        default: c = r.uniform(cl, kCTop_over_rho); break;
      }
      pts.emplace_back(std::min(c, kCTop_over_rho), static_cast<PointKind>(k));
    }
  for (std::size_t i = pts.size(); i > 1; --i) std::swap(pts[i - 1], pts[r.below(i)]);
  return pts;
}

}  // namespace

const char* const kMaterialKindName[] = {
    "materials log-uniform over the domain", "lambda within 1e-6..5e-2 (log) of 0.65519 (landing switch)",
    "lambda within 1e-6..0.45 (log) of 0.93795 (fold switch, where the fold and onset merge)",
    "lambda within 1e-11..1e-7 (log) of 0.93795 (closer than the family's first node, 1e-8)",
    "the domain's four corners (on them or 1e-12..1e-3 inside)"};

const char* const kPointKindName[] = {"c half uniform over [c^l, c^r], half log-spread over the tail",
                                      "c = c^l + 1e-6..1e-2 D",
                                      "c = c^r +- 1e-6..1e-2 D",
                                      "c = contact onset +- 1e-6..1e-2 D",
                                      "c within 1e-3 rho of 10 rho (and 10 rho itself)",
                                      "c uniform over [c^l, 10 rho]"};

QuerySet make_queries(std::size_t n_materials, std::uint64_t seed, double p0_fixed) {
  bench::Rng r(seed);
  const bench::Domain d;
  // Material mix: half uniform, half where tables are hard.
  const std::array<double, static_cast<int>(MaterialKind::count)> share = {0.5, 0.125, 0.2, 0.075, 0.1};
  QuerySet qs;
  for (std::size_t m = 0; m < n_materials; ++m) {
    // A stratified kind (exact shares), the draw itself random.
    double acc = 0, u = (static_cast<double>(m) + 0.5) / static_cast<double>(n_materials);
    int k = 0;
    for (; k + 1 < static_cast<int>(MaterialKind::count); ++k) {
      acc += share[static_cast<std::size_t>(k)];
      if (u < acc) break;
    }
    qs.material_kind.push_back(static_cast<MaterialKind>(k));
    qs.material.push_back(draw_material(r, static_cast<MaterialKind>(k), d, p0_fixed));
  }
  const auto t0 = Clock::now();
  for (const auto& mp : qs.material) qs.exact.emplace_back(Material(mp.gamma_bar, mp.p0_bar));
  qs.exact_construct_us =
      std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / static_cast<double>(n_materials);

  for (std::size_t m = 0; m < n_materials; ++m) {
    const ExactAsperity& e = qs.exact[m];
    const double w = e.material().work_over_Estar_rho();
    qs.F.push_back(pi * w);
    qs.L.push_back(std::cbrt(0.75 * pi * w));
    qs.first.push_back(qs.size());
    const std::vector<std::pair<double, PointKind>> pts = draw_points(r, e);
    for (const auto& p : pts) {
      qs.c_over_rho.push_back(p.first);
      qs.kind.push_back(p.second);
      qs.owner.push_back(m);
      const AsperityState s = e.withdrawal(p.first);
      qs.q_ref.push_back(s.q_over_Estar_rho2);
      qs.a_ref.push_back(s.a_over_rho);
    }
  }
  qs.first.push_back(qs.size());
  return qs;
}

/// The typical subset of a query set: its log-uniform materials' band-and-tail and uniform points (no
/// hard points), with the same material indexing, so that scenes and interpolants are shared.
QuerySet typical_subset(const QuerySet& qs) {
  QuerySet t;
  t.material = qs.material;
  t.material_kind = qs.material_kind;
  t.exact = qs.exact;
  t.F = qs.F;
  t.L = qs.L;
  t.exact_construct_us = qs.exact_construct_us;
  for (std::size_t m = 0; m + 1 < qs.first.size(); ++m) {
    t.first.push_back(t.size());
    if (qs.material_kind[m] != MaterialKind::bulk) continue;
    for (std::size_t i = qs.first[m]; i < qs.first[m + 1]; ++i)
      if (qs.kind[i] == PointKind::mixed || qs.kind[i] == PointKind::uniform) {
        t.c_over_rho.push_back(qs.c_over_rho[i]);
        t.kind.push_back(qs.kind[i]);
        t.owner.push_back(m);
        t.q_ref.push_back(qs.q_ref[i]);
        t.a_ref.push_back(qs.a_ref[i]);
      }
  }
  t.first.push_back(t.size());
  return t;
}

}  // namespace adhroll::report
