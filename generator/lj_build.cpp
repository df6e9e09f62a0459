#include "lj_build.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

#include "adhroll/detail/check.hpp"
#include "adhroll/lennard_jones.hpp"

namespace adhroll::gen {

namespace lj = detail::lj;

namespace {

std::string num(double v) {
  char b[40];
  if (std::floor(v) == v && std::fabs(v) < 1e15) {
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
  }
  for (int prec = 1; prec <= 17; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, v);
    if (std::strtod(b, nullptr) == v) break;
  }
  return b;
}

std::string trim(const std::string& t) {
  const auto a = t.find_first_not_of(" \t\r"), b = t.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
}

/// The octaves of piece C: to 2^V with V = ceil(log2 delta_max) + 1 (delta < sigma in deep contact).
int v_octaves(const LJSpec& s) { return static_cast<int>(std::ceil(std::log2(s.delta_max))) + 1; }

/// The nodes: uniform in ln mu, kMuStencil/2 beyond the domain's ends (a centred stencil everywhere inside).
void node_grid(const LJSpec& s, lj::Family& f) {
  f.log_mu_step = std::log(10.0) / s.mu_nodes_per_decade;
  const int margin = lj::kMuStencil / 2;
  f.log_mu_lo = std::log(s.mu_min) - margin * f.log_mu_step;
  const int n = static_cast<int>(std::ceil((std::log(s.mu_max) - f.log_mu_lo) / f.log_mu_step)) + margin + 1;
  f.mu.clear();
  for (int j = 0; j < n; ++j) f.mu.push_back(std::exp(f.log_mu_lo + j * f.log_mu_step));
}

/// kappa (the curve coordinate, lj_family.hpp) at piece coordinate x of stored panel p of a piece (N and T are
/// crossed from their far ends).
double kappa_of(const lj::Layout& l, int piece, std::size_t panel, double x) {
  const std::vector<double>& b = l.bounds[static_cast<std::size_t>(piece)];
  const double s = (x - b[panel]) / (b[panel + 1] - b[panel]);  // in [0, 1] along the stored panel
  if (piece == 2) return static_cast<double>(l.offset(2) + panel) + s;
  return static_cast<double>(l.offset(piece) + (l.panels(piece) - 1 - panel)) + (1.0 - s);
}

struct Sample {
  double x;  // the piece coordinate
  int piece;
  std::size_t panel;
  int k;  // Chebyshev index
};

/// Every panel's Chebyshev points, per piece, in curve order (N and T: falling coordinate; C: rising).
std::array<std::vector<Sample>, lj::kPieces> samples(const lj::Layout& l, int degree) {
  std::array<std::vector<Sample>, lj::kPieces> out;
  const int n = degree + 1;
  for (int p = 0; p < lj::kPieces; ++p) {
    for (std::size_t i = 0; i < l.panels(p); ++i)
      for (int k = 0; k < n; ++k)
        out[static_cast<std::size_t>(p)].push_back(
            {lj::coordinate_of(l, p, i, detail::chebyshev_point(n, k)), p, i, k});
    std::sort(out[static_cast<std::size_t>(p)].begin(), out[static_cast<std::size_t>(p)].end(),
              [p](const Sample& a, const Sample& b) { return p == 2 ? a.x < b.x : a.x > b.x; });
  }
  return out;
}

/// The exact states at samples of every piece (N at sigma = -u, T at centre gap 1 + u, C at sigma = sigma_a + v).
std::vector<LJPoint> solve_samples(const LennardJonesCurve& c, const std::array<std::vector<Sample>, lj::kPieces>& smp,
                                   double sigma_a) {
  std::vector<double> sn, gt, sc;
  for (const Sample& x : smp[0]) sn.push_back(-x.x);
  for (const Sample& x : smp[1]) gt.push_back(1.0 + x.x);
  for (const Sample& x : smp[2]) sc.push_back(sigma_a + x.x);
  std::vector<LJPoint> out = c.at_parameters(sn);
  for (const auto* part : {&gt, &sc}) {
    const std::vector<LJPoint> p = part == &gt ? c.at_centre_gaps(gt) : c.at_parameters(sc);
    out.insert(out.end(), p.begin(), p.end());
  }
  return out;
}

double trace_to(const LJSpec& s) { return std::ldexp(1.0, v_octaves(s)) + 100.0; }

std::uint64_t splitmix(std::uint64_t& seed) {
  std::uint64_t z = (seed += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

std::string LJSpec::canonical() const {
  std::ostringstream s;
  s << "law = lj\n"
    << "mu_min = " << num(mu_min) << "\n"
    << "mu_max = " << num(mu_max) << "\n"
    << "mu_nodes_per_decade = " << mu_nodes_per_decade << "\n"
    << "delta_max = " << num(delta_max) << "\n"
    << "octave_degree = " << octave_degree << "\n"
    << "verify_tolerance = " << num(verify_tolerance) << "\n"
    << "verify_every = " << verify_every << "\n";
  return s.str();
}

bool is_lj_spec(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    const auto eq = line.find('=');
    if (eq != std::string::npos && trim(line.substr(0, eq)) == "law" && trim(line.substr(eq + 1)) == "lj") return true;
  }
  return false;
}

LJSpec parse_lj_spec(const std::string& text, const std::string& origin) {
  LJSpec s;
  struct Field {
    std::function<void(double)> set;
    double lo, hi;
    bool integer;
  };
  const std::map<std::string, Field> fields = {
      {"mu_min", {[&](double v) { s.mu_min = v; }, 0.05, 10, false}},
      {"mu_max", {[&](double v) { s.mu_max = v; }, 0.05, 10, false}},
      {"mu_nodes_per_decade", {[&](double v) { s.mu_nodes_per_decade = static_cast<int>(v); }, 6, 200, true}},
      {"delta_max", {[&](double v) { s.delta_max = v; }, 16, 1048576, false}},
      {"octave_degree", {[&](double v) { s.octave_degree = static_cast<int>(v); }, 6, 20, true}},
      {"verify_tolerance", {[&](double v) { s.verify_tolerance = v; }, 1e-12, 1, false}},
      {"verify_every", {[&](double v) { s.verify_every = static_cast<int>(v); }, 1, 1000, true}},
  };
  std::istringstream in(text);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    const std::string at = origin + ":" + std::to_string(n) + ": ";
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    if (trim(line).empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      detail::fail(ErrorKind::bad_argument, at + "expected 'key = value', got '" + line + "'");
    const std::string key = trim(line.substr(0, eq)), val = trim(line.substr(eq + 1));
    if (key == "law") {
      if (val != "lj") detail::fail(ErrorKind::bad_argument, at + "law = '" + val + "': this spec is read as law = lj");
      continue;
    }
    auto it = fields.find(key);
    if (it == fields.end()) detail::fail(ErrorKind::bad_argument, at + "unknown key '" + key + "' for law = lj");
    char* end = nullptr;
    const double v = std::strtod(val.c_str(), &end);
    if (val.empty() || *end != '\0' || !std::isfinite(v))
      detail::fail(ErrorKind::bad_argument, at + key + " = '" + val + "' is not a finite number");
    if (v < it->second.lo || v > it->second.hi || (it->second.integer && std::floor(v) != v))
      detail::fail(ErrorKind::bad_argument, at + key + " = " + val + " is outside the valid range [" +
                                                num(it->second.lo) + ", " + num(it->second.hi) + "]" +
                                                (it->second.integer ? " (a whole number)" : ""));
    it->second.set(v);
  }
  if (!(s.mu_min < s.mu_max)) detail::fail(ErrorKind::bad_argument, origin + ": mu_min must be below mu_max");
  return s;
}

void build_lj_family(const LJSpec& s, int threads, const Progress& progress, lj::Family& f, lj::NodeScalars& nodes) {
  node_grid(s, f);
  f.mu_min = s.mu_min;
  f.mu_max = s.mu_max;
  f.delta_max = s.delta_max;
  f.degree = s.octave_degree;
  f.layout = lj::default_layout(v_octaves(s));
  const std::size_t n = f.mu.size();
  f.sigma_a.assign(n, 0.0);
  f.coeffs.assign(n * f.layout.panels() * f.stride(), 0.0);
  for (auto* v : {&nodes.dw, &nodes.pull_off, &nodes.delta_r, &nodes.delta_l}) v->assign(n, 0.0);
  nodes.turning_points.assign(n, 0);
  std::vector<double> cut(n);
  std::atomic<std::size_t> done{0};
  parallel_for(n, threads, [&](std::size_t j) {
    const LennardJonesCurve c(f.mu[j], trace_to(s));
    cut[j] = c.delta_cut();
    const double sa = c.parameter_at_centre_gap(1.0);
    f.sigma_a[j] = sa;
    const auto smp = samples(f.layout, f.degree);
    if (!(sa + smp[2].back().x <= c.points().back().sigma))
      detail::fail(ErrorKind::internal, "mu = " + detail::format_double(f.mu[j]) + ": the curve is traced to sigma = " +
                                            detail::format_double(c.points().back().sigma) + ", short of " +
                                            detail::format_double(sa + smp[2].back().x));
    const std::vector<LJPoint> pts = solve_samples(c, smp, sa);
    // Per panel: the values at its Chebyshev points, then their monomial coefficients in tau.
    const int m = f.degree + 1;
    std::vector<double> vals(f.layout.panels() * static_cast<std::size_t>(lj::kTableFunctions * m));
    std::size_t i = 0;
    for (const auto& piece : smp)
      for (const Sample& x : piece) {
        const std::size_t panel = f.layout.offset(x.piece) + x.panel;
        double* v = vals.data() + panel * static_cast<std::size_t>(lj::kTableFunctions * m);
        v[x.k] = pts[i].delta;
        v[m + x.k] = pts[i].P;
        v[2 * m + x.k] = x.piece == 2 ? pts[i].A * pts[i].A : 0.0;  // A = 0 before sigma_a
        ++i;
      }
    double tau[detail::kMaxOctaveDegree + 1];
    for (int k = 0; k < m; ++k) tau[k] = detail::chebyshev_point(m, k);
    for (std::size_t p = 0; p < f.layout.panels(); ++p)
      for (int fn = 0; fn < lj::kTableFunctions; ++fn)
        detail::interpolate_monomial(m, tau, vals.data() + (p * lj::kTableFunctions + fn) * m, f.at(j, p) + fn * m);
    nodes.dw[j] = c.dw();
    nodes.pull_off[j] = c.pull_off();
    nodes.delta_r[j] = c.delta_r().value_or(0.0);
    nodes.delta_l[j] = c.delta_l().value_or(0.0);
    nodes.turning_points[j] = static_cast<long long>(c.turning_points().size());
    if (progress) progress("curves", ++done, n);
  });
  f.delta_cut = cut.front();
}

LJVerifyReport verify_lj_family(const LJSpec& s, const lj::Family& f, int threads, const Progress& progress) {
  // The mu checked: the midpoints after every verify_every-th node inside the domain, and its two ends.
  std::vector<double> mus = {s.mu_min, s.mu_max};
  for (std::size_t j = 0; j + 1 < f.mu.size(); j += static_cast<std::size_t>(s.verify_every)) {
    const double mid = std::exp(f.log_mu_lo + (static_cast<double>(j) + 0.5) * f.log_mu_step);
    if (mid > s.mu_min && mid < s.mu_max) mus.push_back(mid);
  }
  std::vector<LJVerifyReport> per(mus.size());
  std::atomic<std::size_t> done{0};
  parallel_for(mus.size(), threads, [&](std::size_t i) {
    LJVerifyReport& r = per[i];
    const double mu = mus[i];
    const LennardJonesCurve exact(mu, trace_to(s));
    const double sa = exact.parameter_at_centre_gap(1.0);
    const lj::Curve c = lj::interpolate(f, mu);
    // Two seeded points per panel, at the same piece coordinate on both curves.
    std::uint64_t seed = 0x5EEDull * (i + 1);
    std::array<std::vector<Sample>, lj::kPieces> probes;
    for (int p = 0; p < lj::kPieces; ++p) {
      for (std::size_t k = 0; k < f.layout.panels(p); ++k)
        for (int q = 0; q < 2; ++q) {
          const double tau = 2.0 * static_cast<double>(splitmix(seed) >> 11) * 0x1.0p-53 - 1.0;
          probes[static_cast<std::size_t>(p)].push_back({lj::coordinate_of(f.layout, p, k, tau), p, k, 0});
        }
      std::sort(probes[static_cast<std::size_t>(p)].begin(), probes[static_cast<std::size_t>(p)].end(),
                [p](const Sample& a, const Sample& b) { return p == 2 ? a.x < b.x : a.x > b.x; });
    }
    const std::vector<LJPoint> ex = solve_samples(exact, probes, sa);
    std::size_t k = 0;
    for (const auto& piece : probes)
      for (const Sample& x : piece) {
        const lj::CurvePoint t = lj::point_at(c, kappa_of(f.layout, x.piece, x.panel, x.x));
        const double e = std::max({std::fabs(t.delta - ex[k].delta) / std::max(1.0, std::fabs(ex[k].delta)),
                                   std::fabs(t.P - ex[k].P) / std::max(1.0, std::fabs(ex[k].P)),
                                   std::fabs(t.A - ex[k].A) / std::max(1.0, ex[k].A)});
        if (e > r.max_err) {
          r.max_err = e;
          r.worst_mu = mu;
          r.worst_sigma = ex[k].sigma;
        }
        ++r.checks;
        ++k;
      }
    // The bound analysis's scalars against the exact model's (next to mu ~ 0.70 a turning-point pair may be
    // too small, < 1e-6 in dw, for one of the two to see: then only dw and the pull-off are compared).
    const lj::Analysis an = lj::analyse(c);
    const auto rel = [](double a, double b) { return std::fabs(a - b) / std::max(1.0, std::fabs(b)); };
    double se = std::max(rel(an.dw, exact.dw()), rel(an.pull_off.P, exact.pull_off()));
    if (an.delta_r.has_value() == exact.delta_r().has_value()) {
      if (an.delta_r) se = std::max({se, rel(*an.delta_r, *exact.delta_r()), rel(*an.delta_l, *exact.delta_l())});
    } else if (!(exact.dw() < 1e-6)) {
      se = HUGE_VAL;
    }
    r.max_scalar_err = se;
    r.worst_scalar_mu = mu;
    r.curves = 1;
    if (progress) progress("verify", ++done, mus.size());
  });
  LJVerifyReport total;
  for (const LJVerifyReport& r : per) {
    if (r.max_err > total.max_err) {
      total.max_err = r.max_err;
      total.worst_mu = r.worst_mu;
      total.worst_sigma = r.worst_sigma;
    }
    if (r.max_scalar_err >= total.max_scalar_err) {
      total.max_scalar_err = r.max_scalar_err;
      total.worst_scalar_mu = r.worst_scalar_mu;
    }
    total.checks += r.checks;
    total.curves += r.curves;
  }
  if (!(total.max_err <= s.verify_tolerance) || !(total.max_scalar_err <= s.verify_tolerance))
    detail::fail(ErrorKind::internal, "Lennard-Jones spot checks: error " + detail::format_double(total.max_err) +
                                          " (at mu = " + detail::format_double(total.worst_mu) +
                                          ", sigma = " + detail::format_double(total.worst_sigma) + "), scalars " +
                                          detail::format_double(total.max_scalar_err) +
                                          " (at mu = " + detail::format_double(total.worst_scalar_mu) +
                                          "), above the tolerance " + detail::format_double(s.verify_tolerance));
  return total;
}

std::string lj_summary(const lj::Family& f, const LJVerifyReport& r) {
  char b[400];
  std::snprintf(b, sizeof b,
                "%zu mu nodes x %zu panels (degree %d); %ld spot checks on %d exact curves, max error %.2e "
                "(normalised; worst at mu = %.6g, sigma = %.4g), scalars %.2e",
                f.mu.size(), f.layout.panels(), f.degree, r.checks, r.curves, r.max_err, r.worst_mu, r.worst_sigma,
                r.max_scalar_err);
  return b;
}

}  // namespace adhroll::gen
