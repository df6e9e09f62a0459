// Inputs shared by adhroll-bench and adhroll-report: seeded random materials inside a table's domain,
// materials at a given lambda, and penetrations on the withdrawal branch. The random draws are
// reproducible from the seed on any standard library (no std::*_distribution, whose output is
// implementation-defined).
#pragma once
#include <cmath>
#include <cstdint>
#include <string>

#include <boost/math/constants/constants.hpp>

#include "adhroll/exact.hpp"

namespace adhroll::bench {

/// splitmix64: tiny, fast, and the same stream everywhere.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() noexcept {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) noexcept { return lo + (hi - lo) * uniform(); }
  double log_uniform(double lo, double hi) noexcept { return std::exp(uniform(std::log(lo), std::log(hi))); }
  /// Integer in [0, n).
  std::uint64_t below(std::uint64_t n) noexcept { return next() % n; }

 private:
  std::uint64_t state_;
};

/// The default table's rectangle of (gammabar = gamma/(p0 rho), p0bar = p0/E*).
struct Domain {
  double gamma_bar_min = 1e-5, gamma_bar_max = 1.0;
  double p0_bar_min = 1e-3, p0_bar_max = 1.0;
  bool contains(double g, double p) const noexcept {
    return g >= gamma_bar_min && g <= gamma_bar_max && p >= p0_bar_min && p <= p0_bar_max;
  }
};

struct MaterialPoint {
  double gamma_bar, p0_bar;
};

/// gammabar giving Maugis parameter lambda at p0bar: lambda = 2 p0bar^(2/3) (9/(16 pi gammabar))^(1/3)
/// (docs/model.md §2) inverted, gammabar = 9 p0bar^2 / (2 pi lambda^3).
inline double gamma_bar_for_lambda(double lambda, double p0_bar) noexcept {
  using boost::math::double_constants::pi;
  return 9.0 * p0_bar * p0_bar / (2.0 * pi * lambda * lambda * lambda);
}

/// Log-uniform over the rectangle.
inline MaterialPoint draw_material(Rng& r, const Domain& d) {
  return {r.log_uniform(d.gamma_bar_min, d.gamma_bar_max), r.log_uniform(d.p0_bar_min, d.p0_bar_max)};
}

/// lambda log-uniform in [lambda_lo, lambda_hi], p0bar log-uniform; rejected until inside the rectangle.
inline MaterialPoint draw_material_at_lambda(Rng& r, const Domain& d, double lambda_lo, double lambda_hi) {
  for (;;) {
    const double lambda = r.log_uniform(lambda_lo, lambda_hi);
    const double p = r.log_uniform(d.p0_bar_min, d.p0_bar_max);
    const double g = gamma_bar_for_lambda(lambda, p);
    if (d.contains(g, p)) return {g, p};
  }
}

/// A penetration c/rho on the withdrawal branch in [c_l, c_max]: half uniform over the hysteresis band
/// [c^l, c^r] (the fold region, where q^l differs from q^r), half log-spread over the tail above c^r
/// (c - c^r from 1e-3 of the band's width up to c_max - c^r).
inline double draw_c_mixed(Rng& r, double c_l, double c_r, double c_max) {
  if (r.uniform() < 0.5) return r.uniform(c_l, c_r);
  const double band = c_r - c_l;
  return std::fmin(c_r + r.log_uniform(1e-3 * band, c_max - c_r), c_max);
}

/// The value of `key` in a spec's "key = value" text (TableInfo::spec), or "" if absent.
inline std::string spec_value(const std::string& spec, const std::string& key) {
  std::size_t pos = 0;
  while (pos < spec.size()) {
    std::size_t end = spec.find('\n', pos);
    if (end == std::string::npos) end = spec.size();
    const std::string line = spec.substr(pos, end - pos);
    pos = end + 1;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const auto trim = [](std::string x) {
      x.erase(0, x.find_first_not_of(" \t"));
      x.erase(x.find_last_not_of(" \t\r") + 1);
      return x;
    };
    if (trim(line.substr(0, eq)) == key) return trim(line.substr(eq + 1));
  }
  return "";
}

}  // namespace adhroll::bench
