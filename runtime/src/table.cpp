#include <cmath>
#include <mutex>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/schema.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/version.hpp"
#include "table_data.hpp"

namespace adhroll {

namespace sc = detail::schema;
using detail::CurveFamily;
using detail::TableData;

namespace detail {

namespace {
[[noreturn]] void bad(const h5::File& f, const std::string& what) { fail(ErrorKind::bad_table, f.name() + ": " + what); }

void require_finite_all(const h5::File& f, const std::string& name, const std::vector<double>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) bad(f, "dataset '" + name + "' has a non-finite value at flat index " + std::to_string(i));
}

void require_increasing(const h5::File& f, const std::string& name, const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) bad(f, "dataset '" + name + "' is not strictly increasing at index " + std::to_string(i));
}

std::vector<double> read_1d(const h5::File& f, const char* name) {
  h5::Array a = f.read_doubles(name);
  if (a.dims.size() != 1) bad(f, std::string("dataset '") + name + "' must be 1-D");
  require_finite_all(f, name, a.data);
  return a.data;
}
}  // namespace

TableData load_table(const h5::File& f) {
  TableData t;
  TableInfo& in = t.info;
  in.source = f.name();
  in.format = f.read_string_attr("/", sc::attr_format);
  if (in.format != sc::format_name) bad(f, "attribute 'format' is '" + in.format + "', not an adhroll table ('" + sc::format_name + "')");
  in.format_version = f.read_int_attr("/", sc::attr_format_version);
  if (in.format_version == 1)
    bad(f, "format_version 1 is not supported: it is the old format (Fletcher-32 filters, exact zone near lambda = "
           "0.938); regenerate the table with this library's adhroll-generate (format_version " +
               std::to_string(sc::format_version) + ")");
  if (in.format_version != sc::format_version)
    bad(f, "format_version " + std::to_string(in.format_version) + " is not supported (this library reads version " +
               std::to_string(sc::format_version) + ")");
  in.model = f.read_string_attr("/", sc::attr_model);
  in.library_version = f.read_string_attr("/", sc::attr_library_version);
  in.spec = f.read_string_attr("/", sc::attr_spec);
  in.spec_hash = f.read_string_attr("/", sc::attr_spec_hash);
  in.created = f.read_string_attr("/", sc::attr_created);
  if (xxh3_64_hex(in.spec) != in.spec_hash)
    bad(f, "spec_hash " + in.spec_hash + " does not match the stored spec (hash " + xxh3_64_hex(in.spec) + ")");

  // The user's grid.
  t.gamma_bar = read_1d(f, sc::grid_gamma);
  t.p0_bar = read_1d(f, sc::grid_p0);
  require_increasing(f, sc::grid_gamma, t.gamma_bar);
  require_increasing(f, sc::grid_p0, t.p0_bar);
  for (const auto& [name, axis] : {std::pair<const char*, const std::vector<double>*>{sc::grid_gamma, &t.gamma_bar}, {sc::grid_p0, &t.p0_bar}})
    if (!(axis->front() > 0))
      bad(f, std::string("dataset '") + name + "' starts at " + format_double(axis->front()) + ": grid axes must be > 0");
  in.n_gamma = t.gamma_bar.size();
  in.n_p0 = t.p0_bar.size();
  for (const char* name : {sc::grid_lambda, sc::grid_c_r, sc::grid_c_l, sc::grid_dw, sc::grid_pull_off, sc::grid_c_contact}) {
    h5::Array a = f.read_doubles(name);
    if (a.dims.size() != 2 || a.dims[0] != in.n_gamma || a.dims[1] != in.n_p0)
      bad(f, std::string("dataset '") + name + "' must have shape [" + std::to_string(in.n_gamma) + "][" + std::to_string(in.n_p0) + "]");
    require_finite_all(f, name, a.data);
  }

  // The lambda family.
  CurveFamily& fam = t.family;
  fam.lambda = read_1d(f, sc::family_lambda);
  if (!(fam.lambda.front() > 0)) bad(f, "dataset '/family/lambda' starts at " + format_double(fam.lambda.front()) + ": it must be > 0");
  std::vector<hsize_t> pd;
  const std::vector<long long> pieces = f.read_ints(sc::family_pieces, pd);
  if (pd.size() != 2 || pd[1] != 2 || pd[0] < 1) bad(f, "dataset '/family/lambda_pieces' must have shape [n][2]");
  std::size_t expect_first = 0;
  for (std::size_t p = 0; p < pd[0]; ++p) {
    const long long first = pieces[2 * p], count = pieces[2 * p + 1];
    if (first != static_cast<long long>(expect_first) || count < detail::kLambdaStencil || first + count > static_cast<long long>(fam.lambda.size()))
      bad(f, "dataset '/family/lambda_pieces' row " + std::to_string(p) + " is inconsistent with '/family/lambda'");
    const auto fi = static_cast<std::size_t>(first), ci = static_cast<std::size_t>(count);
    // Strictly increasing within a piece; a piece starts at or above the previous one's end (pieces
    // meeting at the landing switch share that lambda; around the fold switch they leave a gap).
    require_increasing(f, sc::family_lambda, std::vector<double>(fam.lambda.begin() + first, fam.lambda.begin() + first + count));
    if (fi > 0 && !(fam.lambda[fi] >= fam.lambda[fi - 1]))
      bad(f, "dataset '/family/lambda' decreases between pieces at index " + std::to_string(fi));
    fam.pieces.push_back({std::log(fam.lambda[fi]), std::log(fam.lambda[fi + ci - 1]), fi, ci});
    // Uniform in log(lambda), so that the index is computed, not searched.
    const double du = (fam.pieces.back().log_lambda_hi - fam.pieces.back().log_lambda_lo) / static_cast<double>(ci - 1);
    for (std::size_t i = 0; i < ci; ++i)
      if (std::fabs(std::log(fam.lambda[fi + i]) - (fam.pieces.back().log_lambda_lo + du * static_cast<double>(i))) > 1e-9 * (1 + std::fabs(du * i)))
        bad(f, "dataset '/family/lambda' is not uniform in log(lambda) within piece " + std::to_string(p));
    expect_first += ci;
  }
  if (expect_first != fam.lambda.size()) bad(f, "dataset '/family/lambda_pieces' does not cover '/family/lambda'");
  h5::Array curves = f.read_doubles(sc::family_curves);
  if (curves.dims.size() != 3 || curves.dims[0] != fam.lambda.size() || curves.dims[2] != detail::kComponents || curves.dims[1] < 8)
    bad(f, "dataset '/family/curves' must have shape [n_lambda][n_x][4] with n_x >= 8");
  require_finite_all(f, sc::family_curves, curves.data);
  // Scaled values are O(1) (they tend to constants in the Hertz tail); a bound far above that keeps
  // every evaluation finite: Hermite, Lagrange weights and the Hertz scale (1 + w)^3 <= 1e12 cannot
  // overflow from 1e100.
  for (std::size_t i = 0; i < curves.data.size(); ++i)
    if (!(std::fabs(curves.data[i]) <= 1e100))
      bad(f, "dataset '/family/curves' has the implausible value " + format_double(curves.data[i]) + " at flat index " + std::to_string(i));
  fam.n_x = static_cast<std::size_t>(curves.dims[1]);
  fam.nodes = std::move(curves.data);
  // A scalar attribute of /family/curves, checked against its valid range.
  const auto curve_attr = [&](const char* name, double lo, double hi, bool open_lo) {
    const double v = f.read_double_attr(sc::family_curves, name);
    if (!(std::isfinite(v) && (open_lo ? v > lo : v >= lo) && v <= hi))
      bad(f, std::string("attribute '") + name + "' on '/family/curves' = " + format_double(v) + " is outside " +
                 (open_lo ? "(" : "[") + format_double(lo) + ", " + format_double(hi) + "]");
    return v;
  };
  fam.x_step = curve_attr(sc::attr_x_step, 0.0, 1.0, true);
  fam.fold_band = curve_attr(sc::attr_fold_band, 1.0, 2.0, false);
  fam.exact_zone_band = curve_attr(sc::attr_exact_zone_band, 1.0, 4.0, false);
  fam.exact_zone_x = curve_attr(sc::attr_exact_zone_x, 0.0, 2.0, false);
  fam.delta_max = std::pow(fam.x_step * static_cast<double>(fam.n_x - 1), 6);
  in.n_lambda = fam.lambda.size();
  in.n_x = fam.n_x;
  in.bytes = fam.nodes.size() * sizeof(double);

  TableDomain& d = t.domain;
  d.gamma_bar_min = t.gamma_bar.front();
  d.gamma_bar_max = t.gamma_bar.back();
  d.p0_bar_min = t.p0_bar.front();
  d.p0_bar_max = t.p0_bar.back();
  d.lambda_min = maugis_lambda(d.gamma_bar_max, d.p0_bar_min);
  d.lambda_max = maugis_lambda(d.gamma_bar_min, d.p0_bar_max);
  d.c_max_over_rho = f.read_double_attr("/", sc::attr_c_max);
  if (!(d.c_max_over_rho > 0 && d.c_max_over_rho <= ExactAsperity::max_c_over_rho))
    bad(f, "attribute 'c_max_over_rho' = " + format_double(d.c_max_over_rho) + " is outside (0, 10]");
  // The family must cover the domain: lambda range, and c_max at the smallest D.
  if (fam.lambda.front() > d.lambda_min * (1 + 1e-12) || fam.lambda.back() < d.lambda_max * (1 - 1e-12))
    bad(f, "dataset '/family/lambda' does not cover the grid's lambda range");
  const Material corner(d.gamma_bar_min, d.p0_bar_min);
  if (d.c_max_over_rho / corner.scales().D_over_rho > fam.delta_max)
    bad(f, "dataset '/family/curves' does not reach c_max_over_rho at the grid's smallest scale D");
  return t;
}

void write_table(h5::File& f, const CurveFamily& fam, const GridDatasets& g, const std::string& spec,
                 const std::string& created, double c_max_over_rho) {
  f.write_string_attr("/", sc::attr_format, sc::format_name);
  f.write_int_attr("/", sc::attr_format_version, sc::format_version);
  f.write_string_attr("/", sc::attr_model, sc::model_name);
  f.write_string_attr("/", sc::attr_library_version, ADHROLL_VERSION_STRING);
  f.write_string_attr("/", sc::attr_spec, spec);
  f.write_string_attr("/", sc::attr_spec_hash, xxh3_64_hex(spec));
  f.write_string_attr("/", sc::attr_created, created);
  f.write_double_attr("/", sc::attr_c_max, c_max_over_rho);
  f.create_group("/grid");
  f.create_group("/family");
  const hsize_t ng = g.gamma_bar.size(), np = g.p0_bar.size();
  f.write_doubles(sc::grid_gamma, {ng}, g.gamma_bar.data(), "1", "axis 0 of the grid: gamma/(p0 rho) = h0/rho, log-spaced");
  f.write_doubles(sc::grid_p0, {np}, g.p0_bar.data(), "1", "axis 1 of the grid: p0/E*, log-spaced");
  f.write_doubles(sc::grid_lambda, {ng, np}, g.lambda.data(), "1", "Maugis parameter lambda = 2 p0bar^(2/3) (9/(16 pi gammabar))^(1/3)");
  f.write_doubles(sc::grid_c_r, {ng, np}, g.c_r.data(), "rho", "jump-in penetration c^r/rho = -gamma/(p0 rho)");
  f.write_doubles(sc::grid_c_l, {ng, np}, g.c_l.data(), "rho", "jump-out penetration c^l/rho (the fold, min of c over the curve)");
  f.write_doubles(sc::grid_dw, {ng, np}, g.dw.data(), "E* rho^3", "loss per approach-separation cycle dw/(E* rho^3)");
  f.write_doubles(sc::grid_pull_off, {ng, np}, g.pull_off.data(), "E* rho^2", "pull-off force: min of q/(E* rho^2) over the curve");
  f.write_doubles(sc::grid_c_contact, {ng, np}, g.c_contact.data(), "rho", "contact onset: lowest c/rho on the stable branch with a > 0");
  f.write_doubles(sc::family_lambda, {fam.lambda.size()}, fam.lambda.data(), "1", "lambda nodes of the family; uniform in log(lambda) within each piece");
  std::vector<long long> pieces;
  for (const auto& p : fam.pieces) {
    pieces.push_back(static_cast<long long>(p.first));
    pieces.push_back(static_cast<long long>(p.count));
  }
  f.write_ints(sc::family_pieces, {fam.pieces.size(), 2}, pieces.data(), "1", "lambda pieces: [first node, node count]; split at lambda = 0.65519, with a gap around 0.93795");
  f.write_doubles(sc::family_curves, {fam.lambda.size(), fam.n_x, detail::kComponents}, fam.nodes.data(), "Maugis units",
                  "stable-branch curves [lambda][x][Pt, dPt/dx, At, dAt/dx], x = (c/D - c_s/D)^(1/6) = j x_step, "
                  "Pt = (q/F)/(1+x^3)^3, At = (a/L)/(1+x^3); see tables/README.md");
  f.write_double_attr(sc::family_curves, sc::attr_x_step, fam.x_step);
  f.write_double_attr(sc::family_curves, sc::attr_fold_band, fam.fold_band);
  f.write_double_attr(sc::family_curves, sc::attr_exact_zone_band, fam.exact_zone_band);
  f.write_double_attr(sc::family_curves, sc::attr_exact_zone_x, fam.exact_zone_x);
  f.flush();
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------------
TableSet TableSet::open(const std::string& path) {
  return TableSet(std::make_shared<const TableData>(detail::load_table(h5::File::open_read(path))));
}

TableSet TableSet::from_image(const void* data, std::size_t size, const std::string& name) {
  // load_table copies everything out and closes the image before returning, so HDF5 need not copy the
  // bytes (copying made a 10 MB image take ~100 ms to open instead of ~3 ms).
  return TableSet(std::make_shared<const TableData>(detail::load_table(h5::File::open_image(data, size, name, true))));
}

const TableInfo& TableSet::info() const noexcept { return data_->info; }
const TableDomain& TableSet::domain() const noexcept { return data_->domain; }

Asperity TableSet::asperity(double g, double p, Fallback fallback) const {
  const Material m(g, p);
  const TableDomain& d = data_->domain;
  const CurveFamily& fam = data_->family;
  const bool inside = g >= d.gamma_bar_min && g <= d.gamma_bar_max && p >= d.p0_bar_min && p <= d.p0_bar_max;
  if (!inside) {
    if (fallback == Fallback::exact) return Asperity(m, nullptr, 0, 0, 0, 0);
    detail::fail(ErrorKind::out_of_domain,
                 "gamma/(p0 rho) = " + detail::format_double(g) + ", p0/E* = " + detail::format_double(p) +
                     " is outside the table's domain gamma/(p0 rho) in [" + detail::format_double(d.gamma_bar_min) + ", " +
                     detail::format_double(d.gamma_bar_max) + "], p0/E* in [" + detail::format_double(d.p0_bar_min) + ", " +
                     detail::format_double(d.p0_bar_max) + "] (pass Fallback::exact to use the exact model)");
  }
  const double lambda = m.lambda(), ll = std::log(lambda);
  auto nodes = std::make_shared<std::vector<double>>(fam.n_x * detail::kComponents);
  const std::size_t piece = detail::piece_of(fam, ll);
  if (piece < fam.pieces.size()) {
    detail::interpolate_curve(fam, detail::lambda_stencil(fam, piece, ll), nodes->data());
  } else {
    // The band around the fold switch is not tabulated: bind the material's own exact curve.
    const MaugisCurve c(lambda);
    detail::exact_nodes(c, fam.x_step, 0, fam.n_x, nodes->data());
    for (std::size_t j = 0; j < fam.n_x; ++j) {
      (*nodes)[j * detail::kComponents + detail::kdPt] *= fam.x_step;
      (*nodes)[j * detail::kComponents + detail::kdAt] *= fam.x_step;
    }
  }
  static const double l1 = lambda_fold_switch();
  const bool zone = std::fabs(ll - std::log(l1)) < std::log(fam.exact_zone_band);
  const double y_exact = zone ? std::pow(fam.exact_zone_x, 6) : 0.0;
  return Asperity(m, std::move(nodes), fam.n_x, fam.x_step, fam.delta_max, y_exact);
}

}  // namespace adhroll
