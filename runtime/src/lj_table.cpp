// The Lennard-Jones table file: schema, validation at load, writer (tables/README.md, "The Lennard-Jones table").
#include <cmath>
#include <string>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/schema.hpp"
#include "adhroll/version.hpp"
#include "lj_table_data.hpp"

namespace adhroll::detail::lj {

namespace {

// The schema: every name in one place.
constexpr const char* kFormat = "adhroll-lj-table";
constexpr long long kFormatVersion = 1;
constexpr const char* kModel =
    "self-consistent Lennard-Jones (Derjaguin 3-9) asperities: rigid paraboloid tip on an elastic half-space, "
    "the Maugis-Dugdale law's work of adhesion and peak tension, curves in Tabor's mu";
constexpr const char* kMuMin = "mu_min";
constexpr const char* kMuMax = "mu_max";
constexpr const char* kDeltaMax = "delta_max";
constexpr const char* kDeltaCut = "delta_cut";
constexpr const char* kTailTolerance = "tail_tolerance";
constexpr const char* kGroup = "/family";
constexpr const char* kLogMuLo = "log_mu_lo";
constexpr const char* kLogMuStep = "log_mu_step";
constexpr const char* kStencil = "mu_stencil";
constexpr const char* kMu = "/family/mu";
constexpr const char* kSigmaA = "/family/sigma_a";
constexpr const char* kBounds[kPieces] = {"/family/bounds_N", "/family/bounds_T", "/family/bounds_C"};
constexpr const char* kCoefficients = "/family/coefficients";
constexpr const char* kNodeDw = "/nodes/dw";
constexpr const char* kNodePullOff = "/nodes/pull_off";
constexpr const char* kNodeDeltaR = "/nodes/delta_r";
constexpr const char* kNodeDeltaL = "/nodes/delta_l";
constexpr const char* kNodeTurning = "/nodes/turning_points";

[[noreturn]] void bad(const h5::File& f, const std::string& what) {
  fail(ErrorKind::bad_table, f.name() + ": " + what);
}

std::vector<double> read_1d(const h5::File& f, const char* name, std::size_t n = 0) {
  h5::Array a = f.read_doubles(name);
  if (a.dims.size() != 1 || (n && a.dims[0] != n))
    bad(f, std::string("dataset '") + name + "' must be 1-D" + (n ? " with " + std::to_string(n) + " values" : ""));
  for (std::size_t i = 0; i < a.data.size(); ++i)
    if (!std::isfinite(a.data[i]) || !(std::fabs(a.data[i]) <= 1e100))
      bad(f, std::string("dataset '") + name + "' has the implausible value " + format_double(a.data[i]) +
                 " at index " + std::to_string(i));
  return a.data.to_vector();
}

double attr(const h5::File& f, const char* object, const char* name, double lo, double hi) {
  const double v = f.read_double_attr(object, name);
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    bad(f, std::string("attribute '") + name + "' on '" + object + "' = " + format_double(v) + " is outside [" +
               format_double(lo) + ", " + format_double(hi) + "]");
  return v;
}

void check_bounds(const h5::File& f, const char* name, const std::vector<double>& b) {
  if (b.size() < 2 || b.front() != 0.0) bad(f, std::string("dataset '") + name + "' must start at 0");
  for (std::size_t i = 1; i < b.size(); ++i)
    if (!(b[i] > b[i - 1]))
      bad(f, std::string("dataset '") + name + "' is not strictly increasing at " + std::to_string(i));
}

void read_info(const h5::File& f, LJTableInfo& in) {
  in.source = f.name();
  in.format = f.read_string_attr("/", schema::attr_format);
  if (in.format != kFormat)
    bad(f, "attribute 'format' is '" + in.format + "', not a Lennard-Jones table ('" + kFormat + "')");
  in.format_version = f.read_int_attr("/", schema::attr_format_version);
  if (in.format_version != kFormatVersion)
    bad(f, "format_version " + std::to_string(in.format_version) + " is not supported (this library reads version " +
               std::to_string(kFormatVersion) + ")");
  in.model = f.read_string_attr("/", schema::attr_model);
  in.library_version = f.read_string_attr("/", schema::attr_library_version);
  in.spec = f.read_string_attr("/", schema::attr_spec);
  in.spec_hash = f.read_string_attr("/", schema::attr_spec_hash);
  in.created = f.read_string_attr("/", schema::attr_created);
  if (xxh3_64_hex(in.spec) != in.spec_hash)
    bad(f, "spec_hash " + in.spec_hash + " does not match the stored spec (hash " + xxh3_64_hex(in.spec) + ")");
}

}  // namespace

TableData load_table(const h5::File& f) {
  TableData t;
  read_info(f, t.info);
  Family& fam = t.family;
  LJTableDomain& d = t.domain;
  d.mu_min = attr(f, "/", kMuMin, 0.02, 20.0);
  d.mu_max = attr(f, "/", kMuMax, d.mu_min, 20.0);
  d.delta_max = attr(f, "/", kDeltaMax, 1.0, LennardJonesCurve::delta_limit / 2);
  d.delta_cut = attr(f, "/", kDeltaCut, -1e4, -1.0);
  (void)attr(f, "/", kTailTolerance, 1e-12, 1e-2);
  fam.mu_min = d.mu_min;
  fam.mu_max = d.mu_max;
  fam.delta_max = d.delta_max;
  fam.delta_cut = d.delta_cut;
  fam.log_mu_lo = attr(f, kGroup, kLogMuLo, std::log(0.02) - 1e-9, std::log(20.0));
  fam.log_mu_step = attr(f, kGroup, kLogMuStep, 1e-3, 1.0);
  if (f.read_int_attr(kGroup, kStencil) != kMuStencil)
    bad(f, "attribute 'mu_stencil' on '/family' must be " + std::to_string(kMuStencil));
  fam.mu = read_1d(f, kMu);
  const std::size_t n = fam.mu.size();
  if (n < static_cast<std::size_t>(kMuStencil)) bad(f, "dataset '/family/mu' has fewer nodes than a stencil");
  // Every node where the uniform grid in ln mu puts it, and a centred stencil for every mu of the domain.
  for (std::size_t j = 0; j < n; ++j) {
    const double want = std::exp(fam.log_mu_lo + fam.log_mu_step * static_cast<double>(j));
    if (!(std::fabs(fam.mu[j] / want - 1.0) <= 1e-12))
      bad(f, "dataset '/family/mu' node " + std::to_string(j) + " = " + format_double(fam.mu[j]) +
                 " is not at exp(log_mu_lo + j log_mu_step) = " + format_double(want));
  }
  const double r_lo = (std::log(d.mu_min) - fam.log_mu_lo) / fam.log_mu_step;
  const double r_hi = (std::log(d.mu_max) - fam.log_mu_lo) / fam.log_mu_step;
  if (r_lo < kMuStencil / 2 - 1 || r_hi > static_cast<double>(n) - 1.0 - kMuStencil / 2)
    bad(f, "dataset '/family/mu' does not cover [mu_min, mu_max] with a centred stencil");
  fam.sigma_a = read_1d(f, kSigmaA, n);
  for (double s : fam.sigma_a)
    if (!(s > 0)) bad(f, "dataset '/family/sigma_a' must be > 0");
  for (int p = 0; p < kPieces; ++p) {
    fam.layout.bounds[static_cast<std::size_t>(p)] = read_1d(f, kBounds[p]);
    check_bounds(f, kBounds[p], fam.layout.bounds[static_cast<std::size_t>(p)]);
  }
  if (fam.layout.bounds[1].back() != 0.5) bad(f, "dataset '/family/bounds_T' must end at 0.5 (the centre gap 1.5 eps)");
  h5::Array co = f.read_doubles(kCoefficients);
  if (co.dims.size() != 4 || co.dims[0] != n || co.dims[1] != fam.layout.panels() || co.dims[2] != kTableFunctions ||
      co.dims[3] < 5 || co.dims[3] > 21)
    bad(f, std::string("dataset '") + kCoefficients + "' must have shape [n_mu = " + std::to_string(n) +
               "][n_panels = " + std::to_string(fam.layout.panels()) + "][3][degree + 1], degree in [4, 20]");
  fam.degree = static_cast<int>(co.dims[3]) - 1;
  for (std::size_t i = 0; i < co.data.size(); ++i)
    if (!std::isfinite(co.data[i]) || !(std::fabs(co.data[i]) <= 1e100))
      bad(f, std::string("dataset '") + kCoefficients + "' has the implausible value " + format_double(co.data[i]) +
                 " at flat index " + std::to_string(i));
  fam.coeffs = co.data.to_vector();
  // Every curve reaches from beyond the cut to delta_max.
  for (std::size_t j = 0; j < n; ++j) {
    Curve c;
    c.degree = fam.degree;
    c.layout = &fam.layout;
    c.sigma_a = fam.sigma_a[j];
    c.coeffs.assign(fam.at(j, 0), fam.at(j, 0) + fam.layout.panels() * fam.stride());
    if (!(point_at(c, 0.0).delta < d.delta_cut) ||
        !(point_at(c, std::nextafter(static_cast<double>(fam.layout.panels()), 0.0)).delta >= d.delta_max))
      bad(f, std::string("dataset '") + kCoefficients + "': the curve at node " + std::to_string(j) +
                 " does not reach from c/eps = delta_cut to delta_max");
  }
  NodeScalars& s = t.nodes;
  s.dw = read_1d(f, kNodeDw, n);
  s.pull_off = read_1d(f, kNodePullOff, n);
  s.delta_r = read_1d(f, kNodeDeltaR, n);
  s.delta_l = read_1d(f, kNodeDeltaL, n);
  std::vector<hsize_t> dims;
  s.turning_points = f.read_ints(kNodeTurning, dims);
  if (dims.size() != 1 || dims[0] != n) bad(f, std::string("dataset '") + kNodeTurning + "' must have n_mu values");
  LJTableInfo& in = t.info;
  in.n_mu = n;
  in.n_panels = fam.layout.panels();
  in.degree = fam.degree;
  in.bytes = fam.coeffs.size() * sizeof(double);
  return t;
}

void write_table(h5::File& f, const Family& fam, const NodeScalars& s, const std::string& spec,
                 const std::string& created) {
  f.write_string_attr("/", schema::attr_format, kFormat);
  f.write_int_attr("/", schema::attr_format_version, kFormatVersion);
  f.write_string_attr("/", schema::attr_model, kModel);
  f.write_string_attr("/", schema::attr_library_version, ADHROLL_VERSION_STRING);
  f.write_string_attr("/", schema::attr_spec, spec);
  f.write_string_attr("/", schema::attr_spec_hash, xxh3_64_hex(spec));
  f.write_string_attr("/", schema::attr_created, created);
  f.write_double_attr("/", kMuMin, fam.mu_min);
  f.write_double_attr("/", kMuMax, fam.mu_max);
  f.write_double_attr("/", kDeltaMax, fam.delta_max);
  f.write_double_attr("/", kDeltaCut, fam.delta_cut);
  f.write_double_attr("/", kTailTolerance, LennardJonesCurve::tail_tolerance);
  f.create_group(kGroup);
  f.create_group("/nodes");
  f.write_double_attr(kGroup, kLogMuLo, fam.log_mu_lo);
  f.write_double_attr(kGroup, kLogMuStep, fam.log_mu_step);
  f.write_int_attr(kGroup, kStencil, kMuStencil);
  const hsize_t n = fam.mu.size();
  f.write_doubles(kMu, {n}, fam.mu.data(), "1", "Tabor's mu at the nodes, uniform in ln mu");
  f.write_doubles(kSigmaA, {n}, fam.sigma_a.data(), "1",
                  "curve parameter sigma where the traction's sign change appears (end of piece T)");
  const char* what[kPieces] = {"piece N: u = -sigma = 2 (h(0)/eps - 1.5) (centre gap above 1.5 eps)",
                               "piece T: u = h(0)/eps - 1 (centre gap from 1.5 to 1 eps)",
                               "piece C: v = sigma - sigma_a (traction compressive at the centre)"};
  for (int p = 0; p < kPieces; ++p) {
    const std::vector<double>& b = fam.layout.bounds[static_cast<std::size_t>(p)];
    f.write_doubles(kBounds[p], {b.size()}, b.data(), "1", std::string("panel boundaries of ") + what[p]);
  }
  f.write_doubles(kCoefficients,
                  {n, fam.layout.panels(), static_cast<hsize_t>(kTableFunctions), static_cast<hsize_t>(fam.degree + 1)},
                  fam.coeffs.data(), "LJ units",
                  "curves [mu node][panel: N, T, C][Delta = c/eps, P = q/(pi w rho), A^2 = (a/sqrt(rho eps))^2][power "
                  "k]: on panel [b_i, b_(i+1)] of its piece, value = sum_k coefficient tau^k at piece variable b_i + "
                  "(tau + 1)(b_(i+1) - b_i)/2; see tables/README.md");
  f.write_doubles(kNodeDw, {n}, s.dw.data(), "pi w rho eps", "loss per cycle of the exact curve at the node");
  f.write_doubles(kNodePullOff, {n}, s.pull_off.data(), "pi w rho", "pull-off: min q of the exact curve");
  f.write_doubles(kNodeDeltaR, {n}, s.delta_r.data(), "eps", "first approach jump c^r/eps (0 if none)");
  f.write_doubles(kNodeDeltaL, {n}, s.delta_l.data(), "eps", "last withdrawal jump c^l/eps (0 if none)");
  f.write_ints(kNodeTurning, {n}, s.turning_points.data(), "1", "turning points of the exact curve");
  f.flush();
}

}  // namespace adhroll::detail::lj
