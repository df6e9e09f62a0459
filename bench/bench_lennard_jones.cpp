// adhroll-bench: the Lennard-Jones law's rows (bench/README.md), in the same run as BM_Floor and
// BM_AsperityTable so that their ratios are measured together: a state of a bound material from the default
// Lennard-Jones table (BM_LJTable, BM_LJTableApproach, BM_LJTableBatch), binding one (BM_LJTableBind), and the
// exact model's state (BM_LJExact: a Newton solve of the discretised integral equation).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "adhroll/error.hpp"
#include "adhroll/lennard_jones.hpp"
#include "adhroll/lj_table.hpp"
#include "sampling.hpp"

namespace {

using namespace adhroll;
using adhroll::bench::Rng;

constexpr std::size_t kPoints = 4096;
constexpr std::size_t kMask = kPoints - 1;
// The paper's asperity (Fig. 4), as BM_AsperityTable: gamma/(p0 rho) = 0.01, p0/E* = 0.1 (mu = 0.973).
constexpr double kGammaBar = 0.01, kP0Bar = 0.1;

struct LJInputs {
  LJTableAsperity table;
  std::vector<double> c_over_rho;  // as BM_AsperityTable's: half over the loop [c_l, c_r], half above c_r to 1 rho
};

/// The embedded Lennard-Jones table, or empty in a build that embeds none (its benchmarks then skip).
const std::optional<LJTable>& lj_table() {
  static const std::optional<LJTable> t = []() -> std::optional<LJTable> {
    try {
      return LJTable::embedded();
    } catch (const Error&) {
      return std::nullopt;
    }
  }();
  return t;
}

/// False (and the benchmark marked skipped) in a build without a Lennard-Jones table.
bool have_lj_table(benchmark::State& state) {
  if (lj_table()) return true;
  state.SkipWithError("this build embeds no Lennard-Jones table");
  return false;
}

const LJInputs& lj_inputs() {
  static const LJInputs in = [] {
    LJTableAsperity t = lj_table()->asperity(kGammaBar, kP0Bar);
    Rng r(0xA5BE7171);
    std::vector<double> c(kPoints);
    for (double& x : c) x = bench::draw_c_mixed(r, *t.c_l(), *t.c_r(), 1.0);
    return LJInputs{std::move(t), std::move(c)};
  }();
  return in;
}

void BM_LJTable(benchmark::State& state) {
  if (!have_lj_table(state)) return;
  const LJInputs& in = lj_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = in.table.withdrawal(in.c_over_rho[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LJTable);

void BM_LJTableApproach(benchmark::State& state) {
  if (!have_lj_table(state)) return;
  const LJInputs& in = lj_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = in.table.approach(in.c_over_rho[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LJTableApproach);

void BM_LJTableBatch(benchmark::State& state) {
  if (!have_lj_table(state)) return;
  const LJInputs& in = lj_inputs();
  std::vector<double> q(kPoints), a(kPoints);
  for (auto _ : state) {
    in.table.withdrawal(in.c_over_rho.data(), kPoints, q.data(), a.data());
    benchmark::DoNotOptimize(q.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPoints));
}
BENCHMARK(BM_LJTableBatch);

void BM_LJTableBind(benchmark::State& state) {
  if (!have_lj_table(state)) return;
  const LJTable& t = *lj_table();
  Rng r(0xB1D0B1D0);
  for (auto _ : state) {
    // mu log-uniform over the table's domain at p0/E* = 0.1.
    const double mu = r.log_uniform(t.domain().mu_min, t.domain().mu_max);
    const double g = kP0Bar * kP0Bar * std::pow(9.0 * std::sqrt(3.0) / 16.0, 3) / (mu * mu * mu);  // tabor_mu inverted
    LJTableAsperity a = t.asperity(g, kP0Bar);
    benchmark::DoNotOptimize(a);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LJTableBind)->Unit(benchmark::kMillisecond);

void BM_LJExact(benchmark::State& state) {
  // The exact model's construction (the curve traced to c = 1 rho, ~seconds) is outside the timing.
  static const ExactLJAsperity exact(Material(kGammaBar, kP0Bar), 1.0);
  static const std::vector<double> c = [] {
    Rng r(0xA5BE7171);  // as lj_inputs(), over the exact model's own loop
    std::vector<double> v(kPoints);
    for (double& x : v) x = bench::draw_c_mixed(r, *exact.c_l(), *exact.c_r(), 1.0);
    return v;
  }();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = exact.withdrawal(c[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LJExact)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
