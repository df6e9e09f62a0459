// Per-contact hysteresis (adhroll/contact.hpp, docs/model.md §4): the history a DEM code keeps, the jump-in
// and jump-out rule along arbitrary paths of c, and the energy it dissipates. Tags [contact].
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "adhroll/contact.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"

using namespace adhroll;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct Case {
  double gamma_bar, p0_bar;
};
// lambda = 1.13 (the paper's: the fold on the contact branch), 0.52 (the loop on the no-contact branch, the
// stable branch has a contact onset inside the path's range), 0.95 (just above the fold switch lambda_1 =
// 0.938, where the fold and the contact onset nearly merge).
const Case kCases[] = {
    {0.01, 0.1}, {0.1, 0.1}, {9.0 * 0.01 / (2.0 * boost::math::double_constants::pi * 0.95 * 0.95 * 0.95), 0.1}};

/// What one integration along a path found.
struct PathResult {
  double work = 0;              // integral of q dc along the path, rho units (E* rho^3)
  double abs_work = 0;          // integral of |q| |dc|: the work moved back and forth
  double detachments = 0;       // the history's count at the end
  int band_turns_attached = 0;  // turnarounds inside [c^l, c^r) while attached
  int turns_above = 0;          // turnarounds above c^r
};

/// Integrates q dc along the piecewise-linear path through `waypoints`, calling step() at every node in path
/// order. Each monotone leg is split at c^l, c^r and the contact onset: q jumps only there (jump-in going up
/// at c^r, jump-out going down below c^l) and has a kink at the onset. A leg reaching a threshold T from
/// below ends at the double just below T and the next piece starts at T; going down, the piece ends at T and
/// the next starts just below it (step() attaches at c >= c^r and detaches at c < c^l), so each jump falls
/// between two nodes one ulp apart and costs at most |q| ulp(T). On a piece with c >= c^l, q has a square-root
/// singularity at the fold c^l (dq/dc ~ (c - c^l)^(-1/2)) but is smooth in t = sqrt(c - c^l): Simpson's rule
/// with `panels` panels in t (f = q dc/dt = 2 t q) converges as h^4 there, and uniformly in c below c^l
/// (where q = 0).
template <class Model>
PathResult integrate_path(const Model& m, const std::vector<double>& waypoints, int panels) {
  ContactHistory h;
  PathResult r;
  const double cl = m.c_l(), cr = m.c_r(), con = m.c_contact();
  std::vector<double> thresholds = {cl, cr};
  if (con > cl) thresholds.push_back(con);
  std::sort(thresholds.begin(), thresholds.end());
  const auto node = [&](double c) { return step(m, h, c).q_over_Estar_rho2; };
  const auto piece = [&](double x0, double x1) {  // Simpson on one smooth piece, in path order
    const bool fold_var = std::min(x0, x1) >= cl;
    const double t0 = fold_var ? std::sqrt(x0 - cl) : x0, t1 = fold_var ? std::sqrt(x1 - cl) : x1;
    const double ht = (t1 - t0) / panels;
    double sum = 0, abs_sum = 0;
    for (int k = 0; k <= panels; ++k) {
      const double t = k == panels ? t1 : t0 + k * ht;
      double c = k == 0 ? x0 : (k == panels ? x1 : (fold_var ? cl + t * t : t));
      const double f = node(c) * (fold_var ? 2.0 * t : 1.0), wk = k == 0 || k == panels ? 1.0 : (k % 2 ? 4.0 : 2.0);
      sum += f * wk;
      abs_sum += std::fabs(f) * wk;
    }
    r.work += sum * ht / 3.0;
    r.abs_work += abs_sum * std::fabs(ht) / 3.0;
  };
  double prev_dir = 0;
  for (std::size_t w = 1; w < waypoints.size(); ++w) {
    const double u = waypoints[w - 1], v = waypoints[w];
    const double dir = v > u ? 1.0 : -1.0;
    if (prev_dir != 0 && dir != prev_dir) {
      if (u >= cl && u < cr && attached(h)) ++r.band_turns_attached;
      if (u > cr) ++r.turns_above;
    }
    prev_dir = dir;
    double a = u;
    if (dir > 0) {
      for (double T : thresholds)
        if (T > u && T < v) {
          piece(a, std::nextafter(T, -inf));
          a = T;
        }
    } else {
      for (auto it = thresholds.rbegin(); it != thresholds.rend(); ++it)
        if (*it<u&& * it> v) {
          piece(a, *it);
          a = std::nextafter(*it, -inf);
        }
    }
    piece(a, v);
  }
  r.detachments = h.detachments;
  return r;
}

/// A seeded random path from below c^l back to below c^l: waypoints drawn from three zones (below c^l, the
/// band [c^l, c^r), above c^r up to three band widths, now and then deep into the Hertz range), so that it
/// turns around inside the band and above c^r, and completes loops only sometimes.
std::vector<double> random_path(std::mt19937_64& rng, double cl, double cr, int n) {
  const double w = cr - cl;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<double> p = {cl - 0.5 * w * u01(rng) - 1e-3 * w};
  for (int i = 0; i < n; ++i) {
    const double z = u01(rng), x = u01(rng);
    double c;
    if (z < 0.2)
      c = cl - w * x;
    else if (z < 0.6)
      c = cl + w * x;
    else if (z < 0.95)
      c = cr + 3.0 * w * x;
    else
      c = cr + 0.3 * x;
    if (c != p.back()) p.push_back(c);
  }
  p.push_back(cl - 0.5 * w * u01(rng) - 1e-3 * w);
  return p;
}

template <class Model>
void check_energy(const Model& m, double table_budget_per_loop, const char* what) {
  std::mt19937_64 rng(0xC0FFEE);
  int band_turns = 0, turns_above = 0;
  double loops_total = 0, max_rel = 0;
  for (int path = 0; path < 12; ++path) {
    const std::vector<double> wp = random_path(rng, m.c_l(), m.c_r(), 24);
    const PathResult r = integrate_path(m, wp, 256);
    const PathResult fine = integrate_path(m, wp, 512);
    REQUIRE(fine.detachments == r.detachments);
    const double loops = r.detachments;
    // Integration error. Simpson's rule errs by O(h^4) on each piece; Richardson's estimate of the 256-panel
    // error is 16/15 |I_256 - I_512|, doubled here for safety (the pieces need not all be asymptotic). The
    // reversible excursions above c^r move far more work than dw (up to |q| ~ 0.2 at c = 0.3 rho against
    // dw ~ 1e-5), so this error scales with the work moved, not with dw. On top: rounding, ~eps per node
    // times the work moved, and the table's own error (below).
    const double quad = 2.0 * 16.0 / 15.0 * std::fabs(r.work - fine.work) + 1e-13 * r.abs_work;
    const double tol = quad + loops * table_budget_per_loop;
    INFO(what << " lambda = " << m.lambda() << " path " << path << ": work = " << r.work << ", loops = " << loops
              << " x dw = " << loops * m.dw() << ", quadrature bound " << quad << ", work moved " << r.abs_work);
    CHECK(std::fabs(r.work - loops * m.dw()) <= tol);
    // The bound itself is small: the integration resolves the curve to 1e-9 of the work moved, so the check
    // above is not vacuous (a wrong dissipation rule, e.g. a missed jump-out, would change the work by dw).
    CHECK(quad <= 1e-9 * r.abs_work);
    CHECK(quad <= 1e-2 * m.dw());
    max_rel = std::max(max_rel, std::fabs(r.work - loops * m.dw()) / m.dw());
    band_turns += r.band_turns_attached;
    turns_above += r.turns_above;
    loops_total += loops;
  }
  // The paths exercised what they are meant to: partial loops and turnarounds in the band and above c^r.
  CHECK(band_turns > 0);
  CHECK(turns_above > 0);
  CHECK(loops_total > 0);
  WARN(what << " lambda = " << m.lambda() << ": max |work - loops dw| / dw = " << max_rel << " over 12 paths, "
            << loops_total << " loops, " << band_turns << " turnarounds in the band while attached");
}

template <class Model>
void check_history_rules(const Model& m) {
  const double cl = m.c_l(), cr = m.c_r(), mid = 0.5 * (cl + cr);
  ContactHistory h;  // all zero: never touched
  REQUIRE(h.attached == 0.0);
  REQUIRE(h.detachments == 0.0);
  // Never touched: nothing in the band, however often it is visited; nothing just below c^r.
  for (double c : {mid, cl, std::nextafter(cr, -inf), mid}) {
    const AsperityState s = step(m, h, c);
    CHECK(s.q_over_Estar_rho2 == 0.0);
    CHECK(s.kind == ContactKind::none);
    CHECK_FALSE(attached(h));
  }
  // Jump-in at c^r exactly: the landing state, which the approach branch gives.
  AsperityState s = step(m, h, cr);
  CHECK(attached(h));
  CHECK(s.q_over_Estar_rho2 == m.approach(cr).q_over_Estar_rho2);
  // Back into the band: the withdrawal branch, down to c^l inclusive.
  s = step(m, h, mid);
  CHECK(s.q_over_Estar_rho2 == m.withdrawal(mid).q_over_Estar_rho2);
  CHECK(s.q_over_Estar_rho2 < 0.0);
  s = step(m, h, cl);
  CHECK(attached(h));
  CHECK(s.q_over_Estar_rho2 == m.withdrawal(cl).q_over_Estar_rho2);
  // Jump-out just below c^l: one loop completed.
  s = step(m, h, std::nextafter(cl, -inf));
  CHECK_FALSE(attached(h));
  CHECK(h.detachments == 1.0);
  CHECK(s.q_over_Estar_rho2 == 0.0);
  CHECK(step(m, h, mid).q_over_Estar_rho2 == 0.0);  // from below, the band carries nothing again

  // Invalid histories and c are refused, and nothing changes.
  const ContactHistory bad[] = {{0.5, 0.0},  {-1.0, 0.0},         {std::nan(""), 0.0}, {2.0, 0.0},
                                {0.0, -1.0}, {1.0, std::nan("")}, {0.0, inf}};
  for (ContactHistory b : bad) {
    const ContactHistory before = b;
    REQUIRE_THROWS_AS(step(m, b, 0.0), Error);
    CHECK(std::memcmp(&b, &before, sizeof b) == 0);
  }
  for (double c : {std::nan(""), inf, -inf, 10.5}) {
    ContactHistory g{1.0, 3.0};
    REQUIRE_THROWS_AS(step(m, g, c), Error);
    CHECK(g.attached == 1.0);
    CHECK(g.detachments == 3.0);
  }
  try {
    ContactHistory b{0.5, 0.0};
    step(m, b, 0.0);
  } catch (const Error& e) {
    CHECK(e.kind() == ErrorKind::bad_argument);
    CHECK(std::string(e.what()).find("attached = 0.5") != std::string::npos);
  }
}

}  // namespace

TEST_CASE("contact history: all zero is never touched, jumps at c^r and below c^l, bad values refused", "[contact]") {
  for (const Case& k : kCases) {
    INFO("gamma_bar = " << k.gamma_bar << ", p0_bar = " << k.p0_bar);
    check_history_rules(ExactAsperity(Material(k.gamma_bar, k.p0_bar)));
    check_history_rules(AsperityTable::embedded().asperity(k.gamma_bar, k.p0_bar));
  }
}

TEST_CASE("contact: the energy dissipated along random paths is the completed loops times dw (exact model)",
          "[contact]") {
  // The exact model's dw is its own Gauss-Kronrod integral of the stable branch (~1e-13 relative): no budget
  // beyond the path integration's.
  for (const Case& k : kCases) check_energy(ExactAsperity(Material(k.gamma_bar, k.p0_bar)), 0.0, "exact");
}

TEST_CASE("contact: the energy dissipated along random paths is the completed loops times dw (table)", "[contact]") {
  // The table's dw is solved exactly at bind time, but its q is interpolated: |q - q_exact| <= 1e-7 max(|q|, F)
  // (the runtime's bound), and |q| <= 2F on the band (the pull-off lies between -2F, DMT, and -1.5F, JKR), so
  // each completed loop may differ from dw by up to 2e-7 F (c^r - c^l).
  for (const Case& k : kCases) {
    const TableAsperity a = AsperityTable::embedded().asperity(k.gamma_bar, k.p0_bar);
    const double F = a.material().scales().F_over_Estar_rho2;
    check_energy(a, 2e-7 * F * (a.c_r() - a.c_l()), "table");
  }
}
