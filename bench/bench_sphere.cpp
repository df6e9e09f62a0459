// adhroll-bench, the rough sphere (docs/model.md §12-§13): a rolling state, the inverse at a load, a state over
// Gaussian heights, the reduced DEM contact's step, and binding a material. Registered into adhroll-bench beside
// BM_Floor (bench.cpp), so that the ratios are taken in one run. bench/README.md lists what each one measures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"
#include "sampling.hpp"

namespace {

using namespace adhroll;
using adhroll::bench::Rng;

constexpr std::size_t kPoints = 4096;
constexpr std::size_t kMask = kPoints - 1;
// The paper's material (Fig. 4) on a sphere: gamma/(p0 rho) = 0.01, p0/E* = 0.1, rho/R = 0.01, ETA = eta R^2 = 1e5,
// operated around P/(E* R^2) = 1e-4 (c/R = 5.4e-4, 460 interacting asperities).
constexpr double kGammaBar = 0.01, kP0Bar = 0.1, kRhoOverR = 0.01, kDensity = 1e5;
constexpr double kLoad_over_EstarR2 = 1e-4;

struct Inputs {
  RoughSphere sphere;
  std::vector<double> c_over_R;         // c0 +- 30 %, c0 the rolling root at the load
  std::vector<double> load;             // the load +- 30 %; one in eight negative, between the minimum and 0
  std::vector<double> path_c, path_ds;  // a DEM-like path: rolling with a jittered penetration
};

const Inputs& inputs() {
  static const Inputs in = [] {
    RoughSphere sp(AsperityTable::embedded().asperity(kGammaBar, kP0Bar), SphereGeometry{kRhoOverR, kDensity});
    const double c0 = sp.solve_load(kLoad_over_EstarR2).c_over_R.at(0);
    Rng r(0x5B8E7E57);
    std::vector<double> c(kPoints), P(kPoints), pc(kPoints), pds(kPoints);
    for (double& x : c) x = c0 * r.uniform(0.7, 1.3);
    // Negative loads between 5 % and 30 % of the rolling load's minimum (two roots each).
    double P_min = 0;
    for (int j = 0; j <= 200; ++j)
      P_min = std::min(P_min, sp.state(sp.c_r_over_R() + (c0 - sp.c_r_over_R()) * j / 200.0).load_over_EstarR2);
    for (std::size_t i = 0; i < kPoints; ++i)
      P[i] = i % 8 == 7 ? r.uniform(0.05, 0.3) * P_min : kLoad_over_EstarR2 * r.uniform(0.7, 1.3);
    // Rolling 1e-5 R per step (a 200th of the contact radius) while c wanders by 1 % of c0 per step, kept in
    // c0 +- 30 %.
    double x = c0;
    for (std::size_t i = 0; i < kPoints; ++i) {
      x = std::min(std::max(x + 0.01 * c0 * r.uniform(-1.0, 1.0), 0.7 * c0), 1.3 * c0);
      pc[i] = x, pds[i] = 1e-5;
    }
    return Inputs{std::move(sp), std::move(c), std::move(P), std::move(pc), std::move(pds)};
  }();
  return in;
}

// One rolling state: P, M, S_r, N and mu_r at c (RoughSphere::state).
void BM_SphereState(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    SphereState s = in.sphere.state(in.c_over_R[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereState);

// Every root of the rolling load at a target (RoughSphere::solve_load).
void BM_SphereInverse(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  long long evals = 0, solves = 0;
  for (auto _ : state) {
    LoadSolutions r = in.sphere.solve_load(in.load[i]);
    evals += r.asperity_evaluations, ++solves;
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["evaluations"] = solves ? static_cast<double>(evals) / static_cast<double>(solves) : 0.0;
}
BENCHMARK(BM_SphereInverse);

// One rolling state over Gaussian heights (sigma/R = 2e-5, a fifth of |c^r|).
void BM_SphereStateGaussian(benchmark::State& state) {
  const Inputs& in = inputs();
  const SphereHeights h{2e-5};
  std::size_t i = 0;
  for (auto _ : state) {
    SphereState s = in.sphere.state(in.c_over_R[i], Motion::rolling(), h);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereStateGaussian)->Unit(benchmark::kMicrosecond);

// One step of the reduced DEM contact along a rolling path with a jittered penetration (RoughSphere::step).
void BM_SphereContactStep(benchmark::State& state) {
  const Inputs& in = inputs();
  SphereContactHistory h;
  std::size_t i = 0;
  for (auto _ : state) {
    SphereContactStep r = in.sphere.step(h, in.path_c[i], in.path_ds[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereContactStep);

// Binding a material: sampling the table's stable branch and building the sphere's curves.
void BM_SphereBind(benchmark::State& state) {
  const TableAsperity m = AsperityTable::embedded().asperity(kGammaBar, kP0Bar);
  for (auto _ : state) {
    RoughSphere s(m, SphereGeometry{kRhoOverR, kDensity});
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_SphereBind)->Unit(benchmark::kMillisecond);

}  // namespace
