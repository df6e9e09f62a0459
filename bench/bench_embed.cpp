// adhroll-bench-embed: what the embedding surfaces cost beside the C++ calls they wrap, in one run. The same
// bound asperity and the same points go through the C++ batch call, the C API's batch call and the Python
// module's array call (in an interpreter embedded with pybind11::embed, calling the built module), for n
// points per call; single states through each surface's scalar call; and the SI functions of adhroll.si
// (si.Cylinder's rolling_resistance, at_load, state, ..., si.Sphere.force, si.maugis_parameter) through one
// array call against a Python loop of scalar calls over the same 256 points. Items/s is points (or calls) per
// second of CPU time; bench/README.md lists the benchmarks.
#include <benchmark/benchmark.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <string>
#include <vector>

#include "adhroll/adhroll.h"
#include "adhroll/contact.hpp"
#include "adhroll/table.hpp"
#include "build_info.hpp"
#include "machine.hpp"
#include "sampling.hpp"

namespace py = pybind11;
using namespace adhroll;

namespace {

constexpr std::size_t kMaxPoints = 65536;

// The paper's asperity (gamma/(p0 rho) = 0.01, p0/E* = 0.1). Its points are drawn as adhroll-bench's (half in the
// hysteresis band, half on the tail), every one a table lookup, so the surfaces' own costs are not hidden under
// root solves.
struct Inputs {
  TableAsperity table = AsperityTable::embedded().asperity(0.01, 0.1);
  std::vector<double> c;
  Inputs() {
    const ExactAsperity e(Material(0.01, 0.1));
    bench::Rng r(0xE3BED);
    while (c.size() < kMaxPoints) {
      const double v = bench::draw_c_mixed(r, e.c_l(), e.c_r(), 1.0);
      if (!table.solved_exactly(v)) c.push_back(v);  // every default-table state is a lookup
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

void BM_EmbedCxxBatch(benchmark::State& state) {
  const Inputs& in = inputs();
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  std::vector<double> q(n);
  for (auto _ : state) {
    in.table.withdrawal(in.c.data(), n, q.data(), nullptr);
    benchmark::DoNotOptimize(q.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void BM_EmbedCBatch(benchmark::State& state) {
  const Inputs& in = inputs();
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  adhroll_table* t = nullptr;
  adhroll_asperity* a = nullptr;
  if (adhroll_table_open(nullptr, &t) != ADHROLL_OK || adhroll_asperity_bind(t, 0.01, 0.1, 0, &a) != ADHROLL_OK) {
    state.SkipWithError(adhroll_last_error());
    return;
  }
  std::vector<double> q(n);
  for (auto _ : state) {
    if (adhroll_asperity_eval(a, ADHROLL_WITHDRAWAL, n, in.c.data(), q.data(), nullptr) != ADHROLL_OK)
      state.SkipWithError(adhroll_last_error());
    benchmark::DoNotOptimize(q.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  adhroll_asperity_free(a);
  adhroll_table_free(t);
}

/// The module's Asperity for the same material, bound in the embedded interpreter. Kept as a raw reference:
/// a static py::object would be released after main() has finalized the interpreter.
py::object python_asperity() {
  static PyObject* const asp =
      py::object(py::module_::import("adhroll").attr("Table")().attr("asperity")(0.01, 0.1)).release().ptr();
  return py::reinterpret_borrow<py::object>(asp);
}

void BM_EmbedPythonArray(benchmark::State& state) {
  const Inputs& in = inputs();
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  py::array_t<double> c(static_cast<py::ssize_t>(n), in.c.data());
  const py::object q = python_asperity().attr("q");
  const py::str branch("withdrawal");
  for (auto _ : state) {
    py::object out = q(c, branch);  // asp.q(c, "withdrawal"): a new float64 array of n points
    benchmark::DoNotOptimize(out.ptr());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void sizes(benchmark::internal::Benchmark* b) { b->Arg(1)->Arg(64)->Arg(4096)->Arg(kMaxPoints); }
BENCHMARK(BM_EmbedCxxBatch)->Apply(sizes);
BENCHMARK(BM_EmbedCBatch)->Apply(sizes);
BENCHMARK(BM_EmbedPythonArray)->Apply(sizes);

// --- scalar calls: one state per call -------------------------------------------------------------------

void BM_EmbedCxxScalar(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(in.table.q_l(in.c[i]));
    i = (i + 1) % 4096;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EmbedCxxScalar);

void BM_EmbedCContactStep(benchmark::State& state) {
  const Inputs& in = inputs();
  adhroll_table* t = nullptr;
  adhroll_asperity* a = nullptr;
  if (adhroll_table_open(nullptr, &t) != ADHROLL_OK || adhroll_asperity_bind(t, 0.01, 0.1, 0, &a) != ADHROLL_OK) {
    state.SkipWithError(adhroll_last_error());
    return;
  }
  adhroll_contact h = {{0.0, 0.0}};
  std::size_t i = 0;
  double q = 0;
  for (auto _ : state) {
    adhroll_contact_step(a, &h, in.c[i], &q, nullptr);
    benchmark::DoNotOptimize(q);
    i = (i + 1) % 4096;
  }
  state.SetItemsProcessed(state.iterations());
  adhroll_asperity_free(a);
  adhroll_table_free(t);
}
BENCHMARK(BM_EmbedCContactStep);

void BM_EmbedCxxContactStep(benchmark::State& state) {
  const Inputs& in = inputs();
  ContactHistory h;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(step(in.table, h, in.c[i]));
    i = (i + 1) % 4096;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EmbedCxxContactStep);

/// A Python loop of 1000 calls, run as Python code (what a Python user's loop costs per call), against the same
/// loop calling the builtin abs (the interpreter's own cost of a loop iteration and a call).
void python_loop(benchmark::State& state, const char* call) {
  const Inputs& in = inputs();
  py::dict scope;
  scope["asp"] = python_asperity();
  scope["xs"] = py::cast(std::vector<double>(in.c.begin(), in.c.begin() + 1000));
  py::exec(std::string("def run():\n    for x in xs:\n        ") + call + "\n", scope);
  const py::object run = scope["run"];
  for (auto _ : state) run();
  state.SetItemsProcessed(state.iterations() * 1000);
}
void BM_EmbedPythonScalar(benchmark::State& state) { python_loop(state, "asp.q(x, 'withdrawal')"); }
void BM_EmbedPythonLoopBaseline(benchmark::State& state) { python_loop(state, "abs(x)"); }
BENCHMARK(BM_EmbedPythonScalar);
BENCHMARK(BM_EmbedPythonLoopBaseline);

// --- the SI functions: an array call against a Python loop of scalar calls, per point -------------------------

/// Fig. 4's cylinder in SI units (rho = 1 um, E* = 1 GPa, p0 = 0.1 GPa, w = 1 J/m^2: gamma/(p0 rho) = 0.01,
/// p0/E* = 0.1; R = 100 um, N = 5000), and 256 inputs of each kind: loads per length 2e3..2e4 N/m (P/(E* R^2)
/// 2.5e-5..2.5e-4), penetrations of the cylinder 50..140 nm, of one asperity -10..100 nm, cohesive stresses.
const char* const kSiSetup = R"(
import numpy as np
from adhroll import si
sph = si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=1.0, cohesive_stress=1e8)
cyl = si.Cylinder(sph, radius=1e-4, N=5000)
inputs = {"W": np.linspace(2e3, 2e4, 256), "pen": np.linspace(5e-8, 1.4e-7, 256),
          "tip": np.linspace(-1e-8, 1e-7, 256), "p0": np.linspace(1e7, 1e9, 256)}
lists = {k: v.tolist() for k, v in inputs.items()}
)";

constexpr int kSiPoints = 256;

/// f(X) for the 256 inputs `x` in one call (array) or in a Python loop of 256 calls (loop); items = points.
void si_call(benchmark::State& state, const std::string& f, const std::string& x, bool loop) {
  py::dict scope;
  py::exec(kSiSetup, scope);
  const std::string call = f.find("X") == std::string::npos ? f + "(X)" : f;
  const std::string body =
      loop ? "[" + std::string(call).replace(call.find('X'), 1, "v") + " for v in lists['" + x + "']]"
           : std::string(call).replace(call.find('X'), 1, "inputs['" + x + "']");
  py::exec("def run():\n    return " + body + "\n", scope);
  const py::object run = scope["run"];
  for (auto _ : state) {
    py::object out = run();
    benchmark::DoNotOptimize(out.ptr());
  }
  state.SetItemsProcessed(state.iterations() * kSiPoints);
}

void BM_EmbedSiArray(benchmark::State& state, const char* f, const char* x) { si_call(state, f, x, false); }
void BM_EmbedSiLoop(benchmark::State& state, const char* f, const char* x) { si_call(state, f, x, true); }
#define ADHROLL_SI_BENCH(name, f, x)              \
  BENCHMARK_CAPTURE(BM_EmbedSiArray, name, f, x); \
  BENCHMARK_CAPTURE(BM_EmbedSiLoop, name, f, x)
ADHROLL_SI_BENCH(rolling_resistance, "cyl.rolling_resistance", "W");
ADHROLL_SI_BENCH(at_load, "cyl.at_load", "W");
ADHROLL_SI_BENCH(state, "cyl.state", "pen");
ADHROLL_SI_BENCH(load_per_length, "cyl.load_per_length", "pen");
ADHROLL_SI_BENCH(sphere_force, "sph.force", "tip");
ADHROLL_SI_BENCH(maugis_parameter, "si.maugis_parameter(1e-6, 1e9, 1.0, X)", "p0");
#undef ADHROLL_SI_BENCH

}  // namespace

int main(int argc, char** argv) {
  py::scoped_interpreter python;
  py::module_::import("sys").attr("path").attr("insert")(0, ADHROLL_PYTHON_DIR);  // the built module
  benchmark::AddCustomContext("cpu_model", bench::cpu_model());
  benchmark::AddCustomContext("compiler", ADHROLL_BENCH_COMPILER);
  benchmark::AddCustomContext("cxx_flags", ADHROLL_BENCH_CXX_FLAGS);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
