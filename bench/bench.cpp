// adhroll-bench: Google Benchmark timings of the runtime's hot paths (docs/design.md, "Benchmarks").
// Every benchmark cycles through a pre-generated, seeded array of inputs drawn inside the domain (never
// one repeated point, which a branch predictor and the caches would learn), and reports items/s.
// Scripts depend on the benchmark names; bench/README.md lists what each one measures.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_engine.hpp"
#include "adhroll/detail/family.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "build_info.hpp"
#include "h5.hpp"
#include "machine.hpp"
#include "sampling.hpp"
#include "table_data.hpp"

namespace {

using namespace adhroll;
using adhroll::bench::Rng;

constexpr std::size_t kPoints = 4096;  // a power of two: the cycling index is a mask
constexpr std::size_t kMask = kPoints - 1;

// The paper's asperity (Fig. 4): gamma/(p0 rho) = 0.01, p0/E* = 0.1 (lambda = 1.13).
constexpr double kPaperGammaBar = 0.01, kPaperP0Bar = 0.1;
// Fig. 4's cylinder: rho/R = 0.01, N = 5000, operated at P/(E* R^2) = 1.25e-4.
constexpr double kRhoOverR = 0.01;
constexpr long long kN = 5000;
constexpr double kPaperLoad_over_EstarR2 = 1.25e-4;
constexpr double kSigmaOverR = 0.01;

// The band around the fold switch lambda_1 = 0.93795 (x/÷ 1.1), where the curve's singularities close in on
// each other: binding there must cost what it costs elsewhere.
constexpr double kFoldBandLo = 0.853, kFoldBandHi = 1.032;

// --- the lookup floor -----------------------------------------------------------------------------
// The reference every hot-path figure is a ratio to: a bare cubic Hermite lookup. 700 nodes on a uniform
// grid over [0, 1], each storing its value and its derivative times the node spacing h, interleaved;
// queries uniform in [0, 1); one Hermite evaluation per query, no checks, no clamp.

struct FloorTable {
  static constexpr std::size_t kNodes = 700;
  std::vector<double> value_and_slope;  // [kNodes][2]: f(x_j), f'(x_j) h
  double inv_h = 0;
  std::vector<double> x;  // kPoints queries
};

const FloorTable& floor_table() {
  static const FloorTable t = [] {
    FloorTable f;
    const double h = 1.0 / static_cast<double>(FloorTable::kNodes - 1);
    f.inv_h = 1.0 / h;
    for (std::size_t j = 0; j < FloorTable::kNodes; ++j) {
      const double xj = static_cast<double>(j) * h;  // any smooth function will do: sin(3x) + x^2
      f.value_and_slope.push_back(std::sin(3.0 * xj) + xj * xj);
      f.value_and_slope.push_back((3.0 * std::cos(3.0 * xj) + 2.0 * xj) * h);
    }
    Rng r(0xF1002F10);
    for (std::size_t i = 0; i < kPoints; ++i) f.x.push_back(r.uniform());
    return f;
  }();
  return t;
}

inline double floor_lookup(const double* vs, double inv_h, double x) {
  const double s = x * inv_h;
  const std::size_t j = static_cast<std::size_t>(s);
  const double t = s - static_cast<double>(j);
  const double* a = vs + 2 * j;
  const double t2 = t * t, t3 = t2 * t;  // cubic Hermite basis on the cell
  return (2 * t3 - 3 * t2 + 1) * a[0] + (t3 - 2 * t2 + t) * a[1] + (-2 * t3 + 3 * t2) * a[2] + (t3 - t2) * a[3];
}

void BM_Floor(benchmark::State& state) {
  const FloorTable& f = floor_table();
  const double* vs = f.value_and_slope.data();
  std::size_t i = 0;
  for (auto _ : state) {
    double v = floor_lookup(vs, f.inv_h, f.x[i]);
    benchmark::DoNotOptimize(v);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Floor);

void BM_FloorBatch(benchmark::State& state) {
  const FloorTable& f = floor_table();
  const double* vs = f.value_and_slope.data();
  std::vector<double> out(kPoints);
  for (auto _ : state) {
    for (std::size_t i = 0; i < kPoints; ++i) out[i] = floor_lookup(vs, f.inv_h, f.x[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPoints));
}
BENCHMARK(BM_FloorBatch);

// --- asperity states --------------------------------------------------------------------------------

struct AsperityInputs {
  TableAsperity table;
  ExactAsperity exact;
  std::vector<double> c_over_rho;
};

const AsperityInputs& paper_asperity() {
  static const AsperityInputs in = [] {
    TableAsperity t = AsperityTable::embedded().asperity(kPaperGammaBar, kPaperP0Bar);
    ExactAsperity e(Material(kPaperGammaBar, kPaperP0Bar));
    Rng r(0xA5BE7171);
    std::vector<double> c(kPoints);
    for (double& x : c) x = bench::draw_c_mixed(r, e.c_l(), e.c_r(), 1.0);
    return AsperityInputs{std::move(t), std::move(e), std::move(c)};
  }();
  return in;
}

// Share of the inputs that the table answers with the exact solve instead of a lookup (the counter is 0 for
// every material of the default table's domain: it reaches c = 10 rho, and nothing near lambda_1 is solved).
double exact_zone_share(const AsperityInputs& in) {
  double n = 0;
  for (double c : in.c_over_rho) n += in.table.solved_exactly(c) ? 1.0 : 0.0;
  return n / static_cast<double>(in.c_over_rho.size());
}

void BM_AsperityTable(benchmark::State& state) {
  const AsperityInputs& in = paper_asperity();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = in.table.withdrawal(in.c_over_rho[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["exact_zone_share"] = exact_zone_share(in);
}
BENCHMARK(BM_AsperityTable);

void BM_AsperityTableBatch(benchmark::State& state) {
  const AsperityInputs& in = paper_asperity();
  std::vector<double> q(kPoints), a(kPoints);
  for (auto _ : state) {
    in.table.withdrawal(in.c_over_rho.data(), kPoints, q.data(), a.data());
    benchmark::DoNotOptimize(q.data());
    benchmark::DoNotOptimize(a.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kPoints));
  state.counters["exact_zone_share"] = exact_zone_share(in);
}
BENCHMARK(BM_AsperityTableBatch);

void BM_AsperityExact(benchmark::State& state) {
  const AsperityInputs& in = paper_asperity();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = in.exact.withdrawal(in.c_over_rho[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AsperityExact);

// --- states without binding ------------------------------------------------------------------------------

// A polydisperse packing: the paper's material at the reference radius rho0, every contact with its own
// asperity radius rho log-uniform in [rho0/2, 2 rho0] (so gammabar = 0.01 rho0/rho and its own lambda,
// 0.89..1.42), and c drawn as for the bound benchmarks.
struct UnboundInputs {
  std::vector<bench::MaterialPoint> material;
  std::vector<double> c_over_rho;
};

UnboundInputs unbound_inputs(bool whole_domain) {
  UnboundInputs in;
  Rng r(whole_domain ? 0xD0A11D0Aull : 0x9017D15Eull);
  const bench::Domain d;
  for (std::size_t i = 0; i < kPoints; ++i) {
    const bench::MaterialPoint m = whole_domain
                                       ? bench::draw_material(r, d)
                                       : bench::MaterialPoint{kPaperGammaBar / r.log_uniform(0.5, 2.0), kPaperP0Bar};
    const ExactAsperity e{Material(m.gamma_bar, m.p0_bar)};
    in.material.push_back(m);
    in.c_over_rho.push_back(bench::draw_c_mixed(r, e.c_l(), e.c_r(), 1.0));
  }
  return in;
}

void unbound(benchmark::State& state, const UnboundInputs& in) {
  const AsperityTable table = AsperityTable::embedded();
  std::size_t i = 0;
  for (auto _ : state) {
    AsperityState s = table.withdrawal(in.material[i].gamma_bar, in.material[i].p0_bar, in.c_over_rho[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}

// AsperityTable::withdrawal(gammabar, p0bar, c): one state of its own material, without binding (the polydisperse
// packing above: the table's part it touches stays in cache, as it does in a simulation's contact loop).
void BM_AsperityUnbound(benchmark::State& state) {
  static const UnboundInputs in = unbound_inputs(false);
  unbound(state, in);
}
BENCHMARK(BM_AsperityUnbound);

// The same over the whole domain, every state a random material: most lookups miss the caches.
void BM_AsperityUnboundDomain(benchmark::State& state) {
  static const UnboundInputs in = unbound_inputs(true);
  unbound(state, in);
}
BENCHMARK(BM_AsperityUnboundDomain);

// --- binding a scene ----------------------------------------------------------------------------------

enum class BindSet { domain, tabulated, fold_band };

bool in_fold_band(const bench::MaterialPoint& m) {
  const double lambda = maugis_lambda(m.gamma_bar, m.p0_bar);
  return lambda >= kFoldBandLo && lambda <= kFoldBandHi;
}

std::vector<bench::MaterialPoint> materials(BindSet set) {
  Rng r(0xB1ADB1AD + static_cast<std::uint64_t>(set));
  const bench::Domain d;
  std::vector<bench::MaterialPoint> m(kPoints);
  for (auto& x : m) {
    if (set == BindSet::fold_band) {
      x = bench::draw_material_at_lambda(r, d, kFoldBandLo, kFoldBandHi);
      continue;
    }
    do x = bench::draw_material(r, d);
    while (set == BindSet::tabulated && in_fold_band(x));
  }
  return m;
}

void bind_scenes(benchmark::State& state, BindSet set) {
  static const std::vector<bench::MaterialPoint> sets[] = {materials(BindSet::domain), materials(BindSet::tabulated),
                                                           materials(BindSet::fold_band)};
  const std::vector<bench::MaterialPoint>& m = sets[static_cast<int>(set)];
  const AsperityTable table = AsperityTable::embedded();
  std::size_t i = 0;
  for (auto _ : state) {
    TableAsperity a = table.asperity(m[i].gamma_bar, m[i].p0_bar);
    benchmark::DoNotOptimize(a);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
  // Share of the inputs whose lambda lies in the fold band.
  double band = 0;
  for (const auto& x : m) band += in_fold_band(x) ? 1.0 : 0.0;
  state.counters["fold_band_share"] = band / static_cast<double>(kPoints);
}

// Log-uniform over the whole default domain: the mean includes the few materials of the fold band.
void BM_SceneBind(benchmark::State& state) { bind_scenes(state, BindSet::domain); }
BENCHMARK(BM_SceneBind)->Unit(benchmark::kMicrosecond);

// The same draw without the fold band.
void BM_SceneBindTabulated(benchmark::State& state) { bind_scenes(state, BindSet::tabulated); }
BENCHMARK(BM_SceneBindTabulated)->Unit(benchmark::kMicrosecond);

// lambda log-uniform in the fold band [0.853, 1.032].
void BM_SceneBindFoldBand(benchmark::State& state) { bind_scenes(state, BindSet::fold_band); }
BENCHMARK(BM_SceneBindFoldBand)->Unit(benchmark::kMicrosecond);

// --- binding next to the regime switches ------------------------------------------------------------------

// Fine scans around lambda_1 = 0.93795 (the fold leaves the no-contact branch) and lambda_2 = 0.65519 (the landing
// leaves it): lambda = lambda_s (1 + 1e-4 x), x uniform in [-1, 1] on 129 points and log-spaced down to 1e-15 on
// either side, at p0bar = 0.002, 0.02, 0.1 and 0.5 (those inside the default domain).
enum class Switch { fold, landing };

std::vector<bench::MaterialPoint> switch_scan(Switch which) {
  const double ls = which == Switch::fold ? lambda_fold_switch() : lambda_landing_switch();
  std::vector<double> x;
  for (int i = 0; i <= 128; ++i) x.push_back(-1.0 + i / 64.0);
  for (int k = 5; k <= 15; ++k)
    for (const double sign : {-1.0, 1.0}) x.push_back(sign * std::pow(10.0, 4 - k));
  const bench::Domain d;
  std::vector<bench::MaterialPoint> m;
  for (const double p : {0.002, 0.02, 0.1, 0.5})
    for (const double xi : x) {
      const double g = bench::gamma_bar_for_lambda(ls * (1.0 + 1e-4 * xi), p);
      if (d.contains(g, p)) m.push_back({g, p});
    }
  return m;
}

// Each material's cost alone over the scan, the worst and the median: the best of 5 timings (steady clock) of `reps`
// calls each (enough calls for the clock's own cost, ~20 ns, not to count).
template <class Bind>
void scan_counters(benchmark::State& state, const std::vector<bench::MaterialPoint>& m, int reps, Bind bind) {
  std::vector<double> t;
  for (const auto& x : m) {
    double best = HUGE_VAL;
    for (int r = 0; r < 5; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < reps; ++k) bind(x);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / reps);
    }
    t.push_back(best);
  }
  const double worst = *std::max_element(t.begin(), t.end());
  std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(t.size() / 2), t.end());
  const double median = t[t.size() / 2];
  state.counters["worst_us"] = worst * 1e6;
  state.counters["median_us"] = median * 1e6;
  state.counters["worst_over_median"] = worst / median;
}

template <class Bind>
void bind_switch_scan(benchmark::State& state, Switch which, int reps, Bind bind) {
  static const std::vector<bench::MaterialPoint> scans[] = {switch_scan(Switch::fold), switch_scan(Switch::landing)};
  const std::vector<bench::MaterialPoint>& m = scans[static_cast<int>(which)];
  std::size_t i = 0;
  for (auto _ : state) {
    bind(m[i]);
    i = i + 1 == m.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
  scan_counters(state, m, reps, bind);
}

// AsperityTable::asperity(gammabar, p0bar) over the scan around one switch.
void BM_SceneBindSwitch(benchmark::State& state, Switch which) {
  const AsperityTable table = AsperityTable::embedded();
  bind_switch_scan(state, which, 1, [&](const bench::MaterialPoint& x) {
    TableAsperity a = table.asperity(x.gamma_bar, x.p0_bar);
    benchmark::DoNotOptimize(a);
  });
}
BENCHMARK_CAPTURE(BM_SceneBindSwitch, fold, Switch::fold)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SceneBindSwitch, landing, Switch::landing)->Unit(benchmark::kMicrosecond);

// ExactAsperity(Material(gammabar, p0bar)) over the same scans.
void BM_ExactBindSwitch(benchmark::State& state, Switch which) {
  bind_switch_scan(state, which, 1, [](const bench::MaterialPoint& x) {
    ExactAsperity e{Material(x.gamma_bar, x.p0_bar)};
    benchmark::DoNotOptimize(e);
  });
}
BENCHMARK_CAPTURE(BM_ExactBindSwitch, fold, Switch::fold)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ExactBindSwitch, landing, Switch::landing)->Unit(benchmark::kMicrosecond);

// One state without binding (AsperityTable::withdrawal(gammabar, p0bar, c) at c = c^r/2) over the same scans.
void BM_AsperityUnboundSwitch(benchmark::State& state, Switch which) {
  const AsperityTable table = AsperityTable::embedded();
  bind_switch_scan(state, which, 64, [&](const bench::MaterialPoint& x) {
    AsperityState s = table.withdrawal(x.gamma_bar, x.p0_bar, -0.5 * x.gamma_bar);
    benchmark::DoNotOptimize(s);
  });
}
BENCHMARK_CAPTURE(BM_AsperityUnboundSwitch, fold, Switch::fold);
BENCHMARK_CAPTURE(BM_AsperityUnboundSwitch, landing, Switch::landing);

// --- the cylinder -------------------------------------------------------------------------------------

struct CylinderInputs {
  BasicCylinder<TableAsperity> cylinder;
  double c0_over_R;              // P(c0) = 1.25e-4
  std::vector<double> c_over_R;  // c0 +- 30 %
  std::vector<double> loads;     // 1.25e-4 +- 30 %, one in eight negative
};

const CylinderInputs& paper_cylinder() {
  static const CylinderInputs in = [] {
    BasicCylinder<TableAsperity> cyl(AsperityTable::embedded().asperity(kPaperGammaBar, kPaperP0Bar),
                                     Geometry{kRhoOverR, kN});
    const LoadSolutions op = cyl.solve_load(kPaperLoad_over_EstarR2);
    if (op.c_over_R.empty())
      throw Error(ErrorKind::internal, "adhroll-bench: P = 1.25e-4 has no solution on Fig. 4's cylinder");
    const double c0 = op.c_over_R.front();
    Rng r(0xC711DE75);
    std::vector<double> c(kPoints), p(kPoints);
    for (double& x : c) x = c0 * r.uniform(0.7, 1.3);
    // Negative loads: a few times smaller than the operating load, where P(c) has several roots or none.
    for (double& x : p)
      x = r.uniform() < 0.125 ? -r.log_uniform(1e-7, 1e-5) : kPaperLoad_over_EstarR2 * r.uniform(0.7, 1.3);
    return CylinderInputs{std::move(cyl), c0, std::move(c), std::move(p)};
  }();
  return in;
}

void BM_CylinderLoad(benchmark::State& state) {
  const CylinderInputs& in = paper_cylinder();
  std::size_t i = 0;
  double asperities = 0;
  for (auto _ : state) {
    double P = in.cylinder.load_over_EstarR2(in.c_over_R[i]);
    benchmark::DoNotOptimize(P);
    i = (i + 1) & kMask;
  }
  for (double c : in.c_over_R) {
    const Counts n = in.cylinder.counts(c);
    asperities += static_cast<double>(1 + n.N_r + n.N_l);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["asperities_per_call"] = asperities / static_cast<double>(kPoints);
}
BENCHMARK(BM_CylinderLoad);

void BM_CylinderInverse(benchmark::State& state) {
  const CylinderInputs& in = paper_cylinder();
  std::size_t i = 0;
  double roots = 0, calls = 0, n = 0;
  for (auto _ : state) {
    LoadSolutions s = in.cylinder.solve_load(in.loads[i]);
    benchmark::DoNotOptimize(s);
    roots += static_cast<double>(s.c_over_R.size());
    calls += static_cast<double>(s.asperity_evaluations);
    n += 1;
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["roots_per_call"] = roots / n;
  state.counters["model_calls_per_call"] = calls / n;
}
BENCHMARK(BM_CylinderInverse)->Unit(benchmark::kMicrosecond);

void BM_Moment(benchmark::State& state) {
  const CylinderInputs& in = paper_cylinder();
  std::size_t i = 0;
  for (auto _ : state) {
    double M = in.cylinder.moment_over_EstarR3(in.c_over_R[i]);
    benchmark::DoNotOptimize(M);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Moment);

void BM_MomentGaussian(benchmark::State& state) {
  const CylinderInputs& in = paper_cylinder();
  const GaussianHeights h{kSigmaOverR, GaussianN1::shifted_by_c_r};
  std::size_t i = 0;
  for (auto _ : state) {
    double M = in.cylinder.moment_over_EstarR3(in.c_over_R[i], h);
    benchmark::DoNotOptimize(M);
    i = (i + 1) & kMask;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MomentGaussian);

// --- loading a table ------------------------------------------------------------------------------------

enum class TableSource { file, image, embedded };

const std::vector<char>& default_table_bytes() {
  static const std::vector<char> bytes = [] {
    std::ifstream f(ADHROLL_DEFAULT_TABLE_PATH, std::ios::binary);
    if (!f) throw Error(ErrorKind::bad_table, std::string("adhroll-bench: cannot read ") + ADHROLL_DEFAULT_TABLE_PATH);
    return std::vector<char>(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }();
  return bytes;
}

// One load: file, AsperityTable::open on tables/default.h5 (the OS page cache keeps it warm); image,
// AsperityTable::from_image on the same bytes in memory (copied out); embedded, the code path of
// AsperityTable::embedded() on the same bytes (read in place: they live as long as the program, as the embedded
// image does), which cannot be timed itself because it loads once and caches.
std::shared_ptr<const void> load_once(TableSource source) {
  const std::vector<char>& bytes = default_table_bytes();
  switch (source) {
    case TableSource::file: return std::make_shared<AsperityTable>(AsperityTable::open(ADHROLL_DEFAULT_TABLE_PATH));
    case TableSource::image:
      return std::make_shared<AsperityTable>(AsperityTable::from_image(bytes.data(), bytes.size(), "bench:image"));
    case TableSource::embedded:
      return std::make_shared<const detail::TableData>(detail::load_table(
          h5::File::open_image(bytes.data(), bytes.size(), "bench:embedded", h5::ImageBytes::persistent), true));
  }
  return nullptr;
}

// This process's resident memory in bytes (/proc/self/statm, Linux; 0 elsewhere).
double resident_bytes() {
  std::ifstream f("/proc/self/statm");
  double size = 0, resident = 0;
  if (!(f >> size >> resident)) return 0;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

void BM_TableLoad(benchmark::State& state, TableSource source) {
  const std::vector<char>& bytes = default_table_bytes();
  // What one loaded table keeps resident: the process's resident memory before and after a load that is kept
  // (its image's bytes were read, so they are resident already), measured before the timed loads.
  const double before = resident_bytes();
  const std::shared_ptr<const void> kept = load_once(source);
  state.counters["resident_MB"] = (resident_bytes() - before) / 1e6;
  for (auto _ : state) {
    std::shared_ptr<const void> t = load_once(source);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK_CAPTURE(BM_TableLoad, file, TableSource::file)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TableLoad, image, TableSource::image)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_TableLoad, embedded, TableSource::embedded)->Unit(benchmark::kMillisecond);

// The first query without binding on a freshly loaded table builds the layout those queries read (7 MB, once per
// table); the load itself does not.
void BM_TableFirstUnboundQuery(benchmark::State& state) {
  const std::vector<char>& bytes = default_table_bytes();
  for (auto _ : state) {
    state.PauseTiming();
    const AsperityTable t = AsperityTable::from_image(bytes.data(), bytes.size(), "bench:image");
    state.ResumeTiming();
    AsperityState s = t.withdrawal(kPaperGammaBar, kPaperP0Bar, 0.0);
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_TableFirstUnboundQuery)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // The figures only mean something next to the machine and build that produced them.
  benchmark::AddCustomContext("cpu_model", bench::cpu_model());
  benchmark::AddCustomContext("compiler", ADHROLL_BENCH_COMPILER);
  benchmark::AddCustomContext("cxx_flags", ADHROLL_BENCH_CXX_FLAGS);
  const TableInfo& info = AsperityTable::embedded().info();
  benchmark::AddCustomContext("table", info.source + ": " + std::to_string(info.n_lambda) + " lambda nodes x " +
                                           std::to_string(info.n_octaves) + " octaves of degree " +
                                           std::to_string(info.octave_degree) + ", " + std::to_string(info.bytes) +
                                           " bytes");
  // The hot paths are multiversioned (detail/family.hpp): which clone this CPU runs.
  benchmark::AddCustomContext("hot_path_isa", detail::hot_path_isa());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
