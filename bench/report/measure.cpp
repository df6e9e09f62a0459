// Errors against the exact model, and the round-robin timing in this thread's CPU time (report.hpp).
#include <time.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "report.hpp"

namespace adhroll::report {
namespace {

double p99_of(std::vector<double> e) {
  if (e.empty()) return nan_v;
  const std::size_t k = static_cast<std::size_t>(std::floor(0.99 * static_cast<double>(e.size() - 1)));
  std::nth_element(e.begin(), e.begin() + static_cast<long>(k), e.end());
  return e[k];
}

/// This thread's CPU time as a std::chrono clock. The machine is shared: wall time also counts the slices
/// other processes hold the core, CPU time does not (cache pollution by them stays in). Both are recorded.
struct ThreadCpuClock {
  using rep = long long;
  using period = std::nano;
  using duration = std::chrono::nanoseconds;
  using time_point = std::chrono::time_point<ThreadCpuClock>;
  static constexpr bool is_steady = true;
  static time_point now() noexcept {
    timespec ts{};
    ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return time_point(duration(static_cast<rep>(ts.tv_sec) * 1000000000LL + ts.tv_nsec));
  }
};

}  // namespace

PointErrors asperity_errors(const QuerySet& qs, const Outputs& o) {
  const std::vector<double>& q = o.q;
  const std::vector<double>& a = o.a;
  PointErrors pe;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const std::size_t m = qs.owner[i];
    double eq = std::fabs(q[i] - qs.q_ref[i]) / std::max(std::fabs(qs.q_ref[i]), qs.F[m]);
    double ea = std::fabs(a[i] - qs.a_ref[i]) / std::max(qs.a_ref[i], qs.L[m]);
    if (!std::isfinite(eq)) eq = std::numeric_limits<double>::infinity();
    if (!std::isfinite(ea)) ea = std::numeric_limits<double>::infinity();
    pe.e_q.push_back(eq);
    pe.e_a.push_back(ea);
    pe.e.push_back(std::max(eq, ea));
  }
  return pe;
}

ErrorStats stats_of(const std::vector<double>& e, const std::vector<double>* e_q, const std::vector<double>* e_a) {
  ErrorStats s;
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (!std::isfinite(e[i])) ++s.non_finite;
    if (e[i] > s.max || i == 0) {
      s.max = e[i];
      s.worst = i;
    }
    if (e_q) s.max_q = std::max(s.max_q, (*e_q)[i]);
    if (e_a) s.max_a = std::max(s.max_a, (*e_a)[i]);
  }
  s.p99 = p99_of(e);
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return nan_v;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void time_round_robin(std::vector<Timed*>& tasks, int reps) {
  constexpr double kMinSample_s = 0.02;  // well above the clock's resolution and a scheduler tick
  for (Timed* t : tasks) {               // warm-up pass: fills the outputs, the caches, and calibrates
    const auto t0 = ThreadCpuClock::now();
    t->run();
    const double s = std::chrono::duration<double>(ThreadCpuClock::now() - t0).count();
    t->inner = std::max(1, static_cast<int>(std::ceil(kMinSample_s / std::max(s, 1e-9))));
  }
  for (int r = 0; r < reps; ++r)
    for (Timed* t : tasks) {
      const auto w0 = Clock::now();
      const auto c0 = ThreadCpuClock::now();
      for (int k = 0; k < t->inner; ++k) t->run();
      const double cpu = std::chrono::duration<double>(ThreadCpuClock::now() - c0).count();
      const double wall = std::chrono::duration<double>(Clock::now() - w0).count();
      t->cpu_ns.push_back(cpu * 1e9 / (t->calls * t->inner));
      t->wall_ns.push_back(wall * 1e9 / (t->calls * t->inner));
    }
}

}  // namespace adhroll::report
