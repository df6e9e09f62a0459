// Other asperity models: the engine is a template over the model, so a test model binds through the
// implementation header, and a model of one's own plugs into the public API through AsperityModel::custom
// (adhroll/model_concept.hpp). Tags [cylinder].
#include <boost/math/constants/constants.hpp>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <thread>
#include <vector>

#include "adhroll/cylinder.hpp"
#include "adhroll/detail/cylinder_impl.hpp"  // to bind the engine to the tests' own models
#include "adhroll/model.hpp"
#include "adhroll/model_concept.hpp"
#include "adhroll/table.hpp"
#include "cylinder_util.hpp"

using namespace adhroll;
using namespace adhroll::test;

TEST_CASE("a custom model binds through the implementation header: parabola asperities, solved in closed form",
          "[cylinder]") {
  const ParabolaAsperity m;
  const double rho = 0.01;
  const long long N = 2000;
  const BasicCylinder<ParabolaAsperity> cyl(m, Geometry{rho, N});
  const double cr = m.cr * rho, cl = m.cl * rho, c_top = 3e-3;
  REQUIRE(cyl.c_r_over_R() == cr);
  CHECK(cyl.dw_over_EstarR3() == Approx(m.dw() * rho * rho * rho).epsilon(1e-15));
  // On a piece with interacting offsets d_i = s_i + c_m rho (n of them, mean d), GM2007 (2.13) gives
  // P(c) = k sum (c - d_i)^2 + n q_min rho^2 = k n (c - d)^2 + k sum (d_i - d)^2 + n q_min rho^2.
  struct Piece {
    double a, b, d, n, k, base;  // [a, b), mean offset, count, curvature, P at c = d
    double P(double c) const { return k * n * (c - d) * (c - d) + base; }
  };
  const std::vector<double> bp = breakpoints(cr, cl, N, c_top);
  std::vector<Piece> pieces;
  for (std::size_t j = 0; j + 1 < bp.size(); ++j) {
    const double mid = 0.5 * (bp[j] + bp[j + 1]);
    // Right i >= 0 with c_i >= c^r, left i >= 1 with c_i >= c^l (docs/model.md §6).
    std::vector<double> d;
    for (long long i = 0; i <= N / 4; ++i) {
      const double ci = mid - s_of(i, N);
      if (ci >= cr) d.push_back(s_of(i, N) + m.c_m * rho);
      if (i >= 1 && ci >= cl) d.push_back(s_of(i, N) + m.c_m * rho);
    }
    double mean = 0, var = 0;
    for (double x : d) mean += x;
    mean /= static_cast<double>(d.size());
    for (double x : d) var += (x - mean) * (x - mean);
    const double n = static_cast<double>(d.size());
    pieces.push_back(Piece{bp[j], bp[j + 1], mean, n, m.k, m.k * var + n * m.q_min * rho * rho});
  }
  double P_lo = 0, P_hi = 0;
  for (const Piece& p : pieces) {
    P_lo = std::min({P_lo, p.P(p.a), p.P(std::clamp(p.d, p.a, p.b))});
    P_hi = std::max(P_hi, p.P(p.b));
  }
  int roots_checked = 0, gaps_checked = 0;
  double max_err = 0;
  for (int t = 0; t <= 40; ++t) {
    const double T = P_lo + (0.5 * P_hi - P_lo) * (t + 0.37) / 41.0;  // off the grid of round values
    INFO("target " << T);
    std::vector<double> want_roots, want_gaps;
    double prev = 0.0;  // P below c^r
    for (const Piece& p : pieces) {
      const double w = (T - p.base) / (p.k * p.n);
      if (w >= 0)
        for (double c : {p.d - std::sqrt(w), p.d + std::sqrt(w)})
          if (c >= p.a && c < p.b) want_roots.push_back(c);
      const double at = p.P(p.a);
      if ((prev < T && T < at) || (at < T && T < prev)) want_gaps.push_back(p.a);
      prev = p.P(p.b);
    }
    std::sort(want_roots.begin(), want_roots.end());
    const LoadSolutions sol = cyl.solve_load(T);
    std::vector<double> roots, gaps;
    for (double c : sol.c_over_R)
      if (c < bp.back()) roots.push_back(c);
    for (const LoadGap& g : sol.gaps)
      if (g.c_over_R < bp.back()) gaps.push_back(g.c_over_R);
    REQUIRE(roots.size() == want_roots.size());
    for (std::size_t i = 0; i < roots.size(); ++i) {
      // The library stops TOMS 748 at 2e-15 |c| + 1e-16 rho; the closed form carries a few ulps of c and of
      // the mean offset d. The targets stay off tangencies (two roots merging), where c is ill-conditioned.
      CHECK(std::fabs(roots[i] - want_roots[i]) <= 1e-14 * std::fabs(want_roots[i]) + 1e-17);
      max_err = std::max(max_err, std::fabs(roots[i] - want_roots[i]));
      ++roots_checked;
    }
    REQUIRE(gaps.size() == want_gaps.size());
    for (std::size_t i = 0; i < gaps.size(); ++i) {
      CHECK(std::fabs(gaps[i] - want_gaps[i]) <= 1e-14);  // breakpoints, computed two ways: a few ulps of c^l
      ++gaps_checked;
    }
  }
  CHECK(roots_checked >= 40);
  CHECK(gaps_checked >= 5);
  WARN("parabola asperities: " << roots_checked << " roots, max |c - closed form| = " << max_err << " R");
}

TEST_CASE("a second instantiation of the template gives the library's results bit for bit", "[cylinder]") {
  const ExactAsperity e(Material(0.01, 0.1));
  const ExactCylinder lib(e, Geometry{0.01, 5000});
  const BasicCylinder<WrappedExact> own(WrappedExact{e}, Geometry{0.01, 5000});
  for (double c : {-5e-5, 1e-4, 9.27e-4, 2e-3}) {
    CHECK(own.load_over_EstarR2(c) == lib.load_over_EstarR2(c));
    CHECK(own.real_area_over_R2(c) == lib.real_area_over_R2(c));
  }
  for (double T : {1.25e-4, -1e-6}) {
    const LoadSolutions a = own.solve_load(T), b = lib.solve_load(T);
    CHECK(a.c_over_R == b.c_over_R);
    CHECK(a.asperity_evaluations == b.asperity_evaluations);
  }
}

// ---------------------------------------------------------------------------------------------------

namespace {

// The exact model as a model of one's own (adhroll/model_concept.hpp), reached through virtual calls.
class ExactAsOwn : public AsperityModelConcept {
 public:
  explicit ExactAsOwn(double g, double p) : e_(Material(g, p)) {}
  Material material() const override { return e_.material(); }
  AsperityState approach(double c) const override { return e_.approach(c); }
  AsperityState withdrawal(double c) const override { return e_.withdrawal(c); }
  double c_r() const override { return e_.c_r(); }
  double c_l() const override { return e_.c_l(); }
  double dw() const override { return e_.dw(); }
  double pull_off() const override { return e_.pull_off(); }
  AsperityState landing() const override { return e_.landing(); }

 private:
  ExactAsperity e_;
};

// A model that breaks the concept's rules: c_l above c_r.
class Inverted : public ExactAsOwn {
 public:
  using ExactAsOwn::ExactAsOwn;
  double c_l() const override { return 1.0; }
};

}  // namespace

TEST_CASE("a model of one's own plugs in through AsperityModel::custom: the exact model's results bit for bit",
          "[cylinder]") {
  const AsperityModel own = AsperityModel::custom(std::make_shared<ExactAsOwn>(0.01, 0.1));
  const AsperityModel exact = AsperityModel::bind(ModelSource::exact, 0.01, 0.1);
  REQUIRE(own.custom_model() != nullptr);
  CHECK((own.lambda() == exact.lambda() && own.c_l() == exact.c_l() && own.dw() == exact.dw()));
  const Geometry g{0.01, 5000};
  const Cylinder a(own, g), b(exact, g);
  Evaluation gaussian;
  gaussian.heights = Heights::gaussian;
  gaussian.sigma_over_R = 2e-5;
  for (double c : {-2e-4, 2e-4, 9.27e-4}) {
    CHECK(a.state(c).load_over_EstarR2 == b.state(c).load_over_EstarR2);
    CHECK(a.state(c).real_area_over_R2 == b.state(c).real_area_over_R2);
    CHECK(a.load_over_EstarR2(c, gaussian) == b.load_over_EstarR2(c, gaussian));
  }
  CHECK(a.solve_load(1.25e-4).c_over_R == b.solve_load(1.25e-4).c_over_R);
  // The contact history follows the same rule on it.
  ContactHistory h1, h2;
  for (double c : {-0.02, 0.01, -0.015, -0.02, 0.0}) {
    CHECK(own.step(h1, c).q_over_Estar_rho2 == exact.step(h2, c).q_over_Estar_rho2);
    CHECK(h1.detachments == h2.detachments);
  }
  // Its queries are checked before they reach it; a model that breaks the rules is refused at once.
  REQUIRE_THROWS_AS(own.approach(std::nan("")), Error);
  REQUIRE_THROWS_AS(own.withdrawal(11.0), Error);
  REQUIRE_THROWS_AS(AsperityModel::custom(nullptr), Error);
  CHECK_THROWS_WITH(AsperityModel::custom(std::make_shared<Inverted>(0.01, 0.1)), Catch::Contains("c_l < c_r"));
}
