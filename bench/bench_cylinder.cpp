// adhroll-bench, the cylinder's extensions beyond the paper (docs/model.md §8): Gaussian heights in the
// load, and the load averaged over the lattice phase. Registered into adhroll-bench beside BM_CylinderLoad
// (bench.cpp), on the same cylinder and the same seeded penetrations, so that the three compare side by side
// in one run. bench/README.md lists what each one measures.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/table.hpp"
#include "sampling.hpp"

namespace {

using namespace adhroll;
using adhroll::bench::Rng;

constexpr std::size_t kPoints = 4096;
constexpr std::size_t kMask = kPoints - 1;
// Fig. 4's cylinder, as in bench.cpp: gamma/(p0 rho) = 0.01, p0/E* = 0.1, rho/R = 0.01, N = 5000.
constexpr double kGammaBar = 0.01, kP0Bar = 0.1, kRhoOverR = 0.01;
constexpr long long kN = 5000;
constexpr double kLoad_over_EstarR2 = 1.25e-4;
// Heights with sigma = 1e-5 R (0.1 of |c^r| = 1e-4 R): about 80 asperities within 8 sigma of a threshold.
constexpr double kSigmaOverR = 1e-5;

struct Inputs {
  BasicCylinder<TableAsperity> cylinder;
  std::vector<double> c_over_R;  // c0 +- 30 %, c0 the single-level root at the paper's load (bench.cpp's draw)
};

const Inputs& inputs() {
  static const Inputs in = [] {
    BasicCylinder<TableAsperity> cyl(AsperityTable::embedded().asperity(kGammaBar, kP0Bar), Geometry{kRhoOverR, kN});
    const double c0 = cyl.solve_load(kLoad_over_EstarR2).c_over_R.at(0);
    Rng r(0xC711DE75);
    std::vector<double> c(kPoints);
    for (double& x : c) x = c0 * r.uniform(0.7, 1.3);
    return Inputs{std::move(cyl), std::move(c)};
  }();
  return in;
}

// One expected load E[P(c)] over independent Gaussian heights (BasicCylinder::load_over_EstarR2(c, heights)).
void BM_CylinderLoadGaussian(benchmark::State& state) {
  const Inputs& in = inputs();
  const GaussianHeights h{kSigmaOverR};
  std::size_t i = 0;
  for (auto _ : state) {
    double P = in.cylinder.load_over_EstarR2(in.c_over_R[i], h);
    benchmark::DoNotOptimize(P);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylinderLoadGaussian)->Unit(benchmark::kMicrosecond);

// One phase-averaged load: the continuum integral over the contact arc (phase_average_load_over_EstarR2).
void BM_CylinderLoadPhaseAverage(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    double P = in.cylinder.phase_average_load_over_EstarR2(in.c_over_R[i]);
    benchmark::DoNotOptimize(P);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CylinderLoadPhaseAverage)->Unit(benchmark::kMicrosecond);

// The bobbing range at the paper's load: the lowest and the highest root over the lattice phase (phase_range).
void BM_CylinderPhaseRange(benchmark::State& state) {
  const Inputs& in = inputs();
  long long solves = 0;
  for (auto _ : state) {
    PhaseRange r = in.cylinder.phase_range(kLoad_over_EstarR2);
    benchmark::DoNotOptimize(r);
    solves = r.solves;
  }
  state.counters["solves"] = static_cast<double>(solves);
}
BENCHMARK(BM_CylinderPhaseRange)->Unit(benchmark::kMicrosecond);

}  // namespace
