// Explicit tracking of a rough sphere's asperities (docs/model.md §12): discrete asperities at random positions,
// each stepped with its own ContactHistory, the ground truth that tests/test_sphere.cpp holds the continuum and the
// reduced contact state to, and that apps/sphere_figures draws.
#pragma once
#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "adhroll/asperity.hpp"
#include "adhroll/contact.hpp"

namespace adhroll::tracking {

/// Sums over the asperities at one step, R units: P/(E* R^2), M/(E* R^3) (all of them, and the hanging ones alone,
/// d < c^r), S_r/R^2 and the number interacting.
struct Sums {
  double P = 0, M = 0, M_hang = 0, S = 0, N = 0;
};

/// Discrete asperities at random positions on a strip [x0, x1] x [-Y, Y] of the sphere (density eta per R^2):
/// Poisson points, or one uniform point in each cell of a square grid of cell area 1/eta (stratified: the same
/// expectations with a smaller variance), each with its own height (sigma > 0) and its own ContactHistory. The
/// contact centre starts at x = 0 and moves by the rolled distance of each step; every asperity within `reach` of
/// it is stepped (adhroll::step) to its penetration d = c + z - ((x - X)^2 + y^2)/2; one that falls behind the
/// reach is stepped once more there (it jumps out) and dropped.
class Tracker {
 public:
  Tracker(const TableAsperity& m, double k, double eta, double x0, double x1, double Y, std::uint64_t seed,
          bool stratified, double sigma, double reach)
      : m_(m), k_(k), reach_(reach), dw_(m.dw() * k * k * k) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::normal_distribution<double> z(0.0, 1.0);
    const auto add = [&](double x, double y) { a_.push_back(Asp{x, y, sigma > 0.0 ? sigma * z(rng) : 0.0, {}}); };
    if (stratified) {
      const double h = 1.0 / std::sqrt(eta);
      for (double x = x0; x < x1; x += h)
        for (double y = -Y; y < Y; y += h) add(x + h * u01(rng), y + h * u01(rng));
    } else {
      std::poisson_distribution<long> n(eta * (x1 - x0) * 2.0 * Y);
      for (long i = n(rng); i > 0; --i) add(x0 + (x1 - x0) * u01(rng), -Y + 2.0 * Y * u01(rng));
    }
    std::sort(a_.begin(), a_.end(), [](const Asp& p, const Asp& q) { return p.x < q.x; });
  }

  Sums step(double c, double ds) {
    X_ += ds;
    while (hi_ < a_.size() && a_[hi_].x - X_ <= reach_) ++hi_;
    while (lo_ < hi_ && a_[lo_].x - X_ < -reach_) visit(a_[lo_++], c, nullptr);
    Sums s;
    for (std::size_t i = lo_; i < hi_; ++i) visit(a_[i], c, &s);
    s.P *= k_ * k_, s.M *= k_ * k_, s.M_hang *= k_ * k_, s.S *= boost::math::double_constants::pi * k_ * k_;
    return s;
  }
  /// The energy lost so far, E* R^3: dw for every jump-out.
  double lost() const noexcept { return jump_outs_ * dw_; }

 private:
  struct Asp {
    double x, y, z;
    ContactHistory h;
  };
  void visit(Asp& p, double c, Sums* s) {
    const double xr = p.x - X_, d = c + p.z - 0.5 * (xr * xr + p.y * p.y);
    const double before = p.h.detachments;
    const AsperityState st = adhroll::step(m_, p.h, d / k_);
    jump_outs_ += p.h.detachments - before;
    if (!s || st.kind == ContactKind::none) return;
    const double q = st.q_over_Estar_rho2;
    s->P += q, s->M += q * xr, s->S += st.a_over_rho * st.a_over_rho, s->N += 1.0;
    if (d < m_.c_r() * k_) s->M_hang += q * xr;
  }
  const TableAsperity& m_;
  double k_, reach_, dw_, X_ = 0, jump_outs_ = 0;
  std::vector<Asp> a_;
  std::size_t lo_ = 0, hi_ = 0;
};

/// Mean and standard error over seeds.
struct Stat {
  double s = 0, s2 = 0;
  int n = 0;
  void add(double v) { s += v, s2 += v * v, ++n; }
  double mean() const { return s / n; }
  double se() const { return std::sqrt(std::max(s2 / n - mean() * mean(), 0.0) / (n - 1)); }
};

/// One step of a path: the penetration after it and the distance rolled during it.
struct PathStep {
  double c, ds;
};

inline void press(std::vector<PathStep>& p, double from, double to, int n) {
  for (int i = 1; i <= n; ++i) p.push_back({from + (to - from) * i / n, 0.0});
}

}  // namespace adhroll::tracking
