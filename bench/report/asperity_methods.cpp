// The methods that answer asperity queries: the exact model, adhroll's tables (bound and not), Boost.Math
// pchip per material, a naive bilinear table, and the floor every hot-path figure is a ratio to.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>
// Boost 1.74's pchip.hpp calls isnan unqualified; g++ 12 needs it in scope.
using std::isnan;
#include <boost/math/interpolators/pchip.hpp>

#include "report.hpp"

namespace adhroll::report {
namespace {

/// The naive table: one rectangular grid over (log gammabar, c/rho) at fixed p0bar, the withdrawal state at
/// every node (0 below that node's c^l), bilinear with a computed index. It interpolates across the
/// fold's jump and over the Hertz tail's curvature: what docs/design.md's design rules avoid.
struct Bilinear {
  std::size_t n_gamma = 0, n_c = 0;
  double log_g0 = 0, inv_dlog_g = 0, c0 = 0, inv_dc = 0;
  std::vector<double> node;  // [i_gamma][i_c][q, a]

  void eval(double g, double c, double& qo, double& ao) const {
    double s = (std::log(g) - log_g0) * inv_dlog_g, t = (c - c0) * inv_dc;
    std::size_t i = static_cast<std::size_t>(std::max(0.0, s)), j = static_cast<std::size_t>(std::max(0.0, t));
    i = std::min(i, n_gamma - 2);
    j = std::min(j, n_c - 2);
    s -= static_cast<double>(i);
    t -= static_cast<double>(j);
    const double* p00 = node.data() + (i * n_c + j) * 2;
    const double* p10 = p00 + n_c * 2;
    const double w00 = (1 - s) * (1 - t), w01 = (1 - s) * t, w10 = s * (1 - t), w11 = s * t;
    qo = w00 * p00[0] + w01 * p00[2] + w10 * p10[0] + w11 * p10[2];
    ao = w00 * p00[1] + w01 * p00[3] + w10 * p10[1] + w11 * p10[3];
  }
};

std::shared_ptr<Bilinear> build_bilinear(double p0_bar, std::size_t n_gamma, std::size_t n_c) {
  auto br = std::make_shared<Bilinear>();
  const bench::Domain d;
  br->n_gamma = n_gamma;
  br->n_c = n_c;
  br->log_g0 = std::log(d.gamma_bar_min);
  const double dlog = (std::log(d.gamma_bar_max) - br->log_g0) / static_cast<double>(n_gamma - 1);
  br->inv_dlog_g = 1.0 / dlog;
  std::vector<ExactAsperity> rows;
  double c_lo = kCTop_over_rho;
  for (std::size_t i = 0; i < n_gamma; ++i) {
    rows.emplace_back(Material(std::exp(br->log_g0 + dlog * static_cast<double>(i)), p0_bar));
    c_lo = std::min(c_lo, rows.back().c_l());
  }
  br->c0 = c_lo;
  const double dc = (kCTop_over_rho - c_lo) / static_cast<double>(n_c - 1);
  br->inv_dc = 1.0 / dc;
  br->node.assign(n_gamma * n_c * 2, 0.0);
  for (std::size_t i = 0; i < n_gamma; ++i)
    for (std::size_t j = 0; j < n_c; ++j) {
      const double c = j + 1 == n_c ? kCTop_over_rho : c_lo + dc * static_cast<double>(j);
      const AsperityState s = rows[i].withdrawal(c);
      br->node[(i * n_c + j) * 2] = s.q_over_Estar_rho2;
      br->node[(i * n_c + j) * 2 + 1] = s.a_over_rho;
    }
  return br;
}

}  // namespace

AsperityMethod exact_method(const QuerySet& qs) {
  AsperityMethod m;
  m.method = "exact root solve (`ExactAsperity`)";
  m.resolution = "—";
  m.plot_label = "exact (error 0)";
  m.reference = true;
  m.note = "the reference";
  m.setup_us = qs.exact_construct_us;
  m.table_bytes = 0;
  m.scene_bytes = static_cast<double>(sizeof(ExactAsperity));
  m.scalar = [](const QuerySet& q, Outputs& o) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      const AsperityState s = q.exact[q.owner[i]].withdrawal(q.c_over_rho[i]);
      o.q[i] = s.q_over_Estar_rho2;
      o.a[i] = s.a_over_rho;
    }
  };
  return m;
}

/// A table's label on the plot: "lambda step/octave degree", * for the shipped default.
std::string plot_label_of(const TableCase& tc) {
  std::ostringstream s;
  s << tc.lambda_step << "/" << tc.octave_degree << (tc.shipped ? "*" : "");
  return s.str();
}

/// adhroll's table: one bound scene per material of `materials` (shared by its query sets).
AsperityMethod table_method(const AsperityTable& ts, const TableCase& tc, const QuerySet& materials) {
  auto scenes = std::make_shared<std::vector<TableAsperity>>();
  const auto t0 = Clock::now();
  for (const auto& mp : materials.material) scenes->push_back(ts.asperity(mp.gamma_bar, mp.p0_bar));
  AsperityMethod m;
  m.method = "adhroll table";
  m.resolution = tc.label;
  m.plot_label = plot_label_of(tc);
  m.breakdown_name = "table " + tc.label;
  m.setup_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count() /
               static_cast<double>(materials.material.size());
  m.table_bytes = static_cast<double>(ts.info().bytes);
  double bytes = 0;
  for (const TableAsperity& a : *scenes) bytes += static_cast<double>(a.memory_bytes());
  m.scene_bytes = bytes / static_cast<double>(scenes->size());
  m.scalar = [scenes](const QuerySet& q, Outputs& o) {
    for (std::size_t k = 0; k + 1 < q.first.size(); ++k) {
      const TableAsperity& a = (*scenes)[k];
      for (std::size_t i = q.first[k]; i < q.first[k + 1]; ++i) {
        const AsperityState s = a.withdrawal(q.c_over_rho[i]);
        o.q[i] = s.q_over_Estar_rho2;
        o.a[i] = s.a_over_rho;
      }
    }
  };
  m.batch = [scenes](const QuerySet& q, Outputs& o) {
    for (std::size_t k = 0; k + 1 < q.first.size(); ++k) {
      const std::size_t i0 = q.first[k], n = q.first[k + 1] - i0;
      (*scenes)[k].withdrawal(q.c_over_rho.data() + i0, n, o.q.data() + i0, o.a.data() + i0);
    }
  };
  return m;
}

/// adhroll's table without binding: AsperityTable::withdrawal(gammabar, p0bar, c), every call its own material.
AsperityMethod unbound_method(const AsperityTable& ts, const TableCase& tc) {
  AsperityMethod m;
  m.method = "adhroll table, no binding";
  m.resolution = tc.label;
  m.plot_label = "no bind " + plot_label_of(tc);
  m.breakdown_name = "no binding " + plot_label_of(tc);
  m.note = "`AsperityTable::withdrawal(γ̄, p̄0, c)`: no scene, nothing set up";
  m.setup_us = 0;
  m.table_bytes = static_cast<double>(ts.info().bytes);
  m.scene_bytes = 0;
  m.scalar = [ts](const QuerySet& q, Outputs& o) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      const bench::MaterialPoint& mp = q.material[q.owner[i]];
      const AsperityState s = ts.withdrawal(mp.gamma_bar, mp.p0_bar, q.c_over_rho[i]);
      o.q[i] = s.q_over_Estar_rho2;
      o.a[i] = s.a_over_rho;
    }
  };
  return m;
}

// 700 nodes of value and derivative x h interleaved on a uniform grid over [0, 1], 4096 queries uniform in
// [0, 1), in a plain loop (adhroll-bench's BM_Floor/BM_FloorBatch).
Floor::Floor() {
  for (int j = 0; j < 700; ++j) {
    const double xj = j / 699.0;
    vs.push_back(std::sin(3.0 * xj) + xj * xj);
    vs.push_back((3.0 * std::cos(3.0 * xj) + 2.0 * xj) / 699.0);
  }
  bench::Rng r(0xF1002F10);
  for (int i = 0; i < 4096; ++i) x.push_back(r.uniform());
  out.assign(x.size(), 0.0);
}

void Floor::run() {
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double s = x[i] * inv_h;
    const std::size_t j = static_cast<std::size_t>(s);
    const double t = s - static_cast<double>(j), t2 = t * t, t3 = t2 * t;
    const double* a = vs.data() + 2 * j;
    out[i] = (2 * t3 - 3 * t2 + 1) * a[0] + (t3 - 2 * t2 + t) * a[1] + (-2 * t3 + 3 * t2) * a[2] + (t3 - t2) * a[3];
  }
}

/// Boost.Math pchip over a dense c grid per material: what a user might build from the exact model.
/// Nodes: c^l, then c^l + d with d log-spaced from 1e-9 (1 rho - c^l) to 1 rho - c^l (the fold's sqrt
/// needs nodes crowded at c^l).
AsperityMethod pchip_method(const QuerySet& qs, int nodes) {
  using Interp = boost::math::interpolators::pchip<std::vector<double>>;
  struct Pchips {
    std::vector<Interp> q_of_c, a_of_c;
  };
  auto pr = std::make_shared<Pchips>();
  const auto t0 = Clock::now();
  for (const ExactAsperity& e : qs.exact) {
    const double cl = e.c_l(), span = kCTop_over_rho - cl;
    std::vector<double> x(static_cast<std::size_t>(nodes)), yq(x.size()), ya(x.size());
    x[0] = cl;
    const AsperityState fold = e.to_rho_units(e.curve().fold());
    yq[0] = fold.q_over_Estar_rho2;
    ya[0] = fold.a_over_rho;
    for (int k = 1; k < nodes; ++k) {
      const double f = static_cast<double>(k - 1) / static_cast<double>(nodes - 2);
      x[static_cast<std::size_t>(k)] = k == nodes - 1 ? kCTop_over_rho : cl + span * std::pow(1e-9, 1.0 - f);
      const AsperityState s = e.withdrawal(x[static_cast<std::size_t>(k)]);
      yq[static_cast<std::size_t>(k)] = s.q_over_Estar_rho2;
      ya[static_cast<std::size_t>(k)] = s.a_over_rho;
    }
    std::vector<double> x2 = x;
    pr->q_of_c.emplace_back(std::move(x), std::move(yq));
    pr->a_of_c.emplace_back(std::move(x2), std::move(ya));
  }
  AsperityMethod m;
  m.method = "Boost.Math `pchip` per material";
  m.resolution = std::to_string(nodes) + " c nodes";
  m.plot_label = "pchip " + m.resolution;
  m.breakdown_name = "pchip";
  m.note = "no batch call; its binary search is included";
  m.setup_us =
      std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / static_cast<double>(qs.exact.size());
  m.table_bytes = 0;
  m.scene_bytes = 2.0 * 3.0 * nodes * sizeof(double);  // x, y, dy/dx for q and for a
  m.scalar = [pr](const QuerySet& q, Outputs& o) {
    for (std::size_t i = 0; i < q.size(); ++i) {
      o.q[i] = pr->q_of_c[q.owner[i]](q.c_over_rho[i]);
      o.a[i] = pr->a_of_c[q.owner[i]](q.c_over_rho[i]);
    }
  };
  return m;
}

AsperityMethod bilinear_method(double p0_bar, std::size_t n_gamma, std::size_t n_c) {
  const auto t0 = Clock::now();
  const std::shared_ptr<Bilinear> br = build_bilinear(p0_bar, n_gamma, n_c);
  const double build_s = std::chrono::duration<double>(Clock::now() - t0).count();
  AsperityMethod m;
  m.method = "naive bilinear over (log γ̄, c)";
  m.resolution = std::to_string(n_gamma) + " × " + std::to_string(n_c);
  m.plot_label = "bilinear " + m.resolution;
  m.note = "built in " + fixed(build_s, 1) + " s for this one p̄0";
  m.table_bytes = static_cast<double>(br->node.size() * sizeof(double));
  m.scene_bytes = 0;
  m.scalar = [br](const QuerySet& q, Outputs& o) {
    for (std::size_t i = 0; i < q.size(); ++i)
      br->eval(q.material[q.owner[i]].gamma_bar, q.c_over_rho[i], o.q[i], o.a[i]);
  };
  return m;
}

/// The methods on the p0bar = 0.1 slice: the default table and the naive bilinear table.
/// The naive bilinear table's nodes: gammabar x c.
std::pair<std::size_t, std::size_t> bilinear_nodes(bool quick) {
  return quick ? std::make_pair(64, 1024) : std::make_pair(256, 4096);
}

Group make_group(const std::string& name, const QuerySet& q, const std::vector<AsperityMethod>& methods,
                 bool whole_set) {
  Group g{name, &q, whole_set, {}};
  const double n = static_cast<double>(q.size());
  for (const AsperityMethod& m : methods) {
    auto r = std::make_unique<MethodRun>();
    MethodRun* p = r.get();
    p->method = &m;
    p->scalar_out.resize(q.size());
    p->scalar = Timed(
        name + "/" + m.method + "/scalar", [p, &q] { p->method->scalar(q, p->scalar_out); }, n);
    if (m.batch) {
      p->batch_out.resize(q.size());
      p->batch = Timed(
          name + "/" + m.method + "/batch", [p, &q] { p->method->batch(q, p->batch_out); }, n);
    }
    g.runs.push_back(std::move(r));
  }
  return g;
}

}  // namespace adhroll::report
