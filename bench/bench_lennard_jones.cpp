// adhroll-bench: the Lennard-Jones law's rows (bench/README.md), in the same run as BM_Floor and
// BM_AsperityTable so that their ratios are measured together: a state of a bound material from the default
// Lennard-Jones table (BM_LJTable, BM_LJTableApproach, BM_LJTableBatch), binding one (BM_LJTableBind), and the
// exact model's state (BM_LJExact: a Newton solve of the discretised integral equation).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <vector>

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

const LJInputs& lj_inputs() {
  static const LJInputs in = [] {
    LJTableAsperity t = LJTable::embedded().asperity(kGammaBar, kP0Bar);
    Rng r(0xA5BE7171);
    std::vector<double> c(kPoints);
    for (double& x : c) x = bench::draw_c_mixed(r, *t.c_l(), *t.c_r(), 1.0);
    return LJInputs{std::move(t), std::move(c)};
  }();
  return in;
}

void BM_LJTable(benchmark::State& state) {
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
  const LJTable t = LJTable::embedded();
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
  const LJInputs& in = lj_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = exact.withdrawal(in.c_over_rho[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LJExact)->Unit(benchmark::kMillisecond)->Iterations(8);

}  // namespace
