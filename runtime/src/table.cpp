#include <algorithm>
#include <cfloat>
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
[[noreturn]] void bad(const h5::File& f, const std::string& what) {
  fail(ErrorKind::bad_table, f.name() + ": " + what);
}

template <class Values>
void require_finite_all(const h5::File& f, const std::string& name, const Values& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      bad(f, "dataset '" + name + "' has a non-finite value at flat index " + std::to_string(i));
}

void require_increasing(const h5::File& f, const std::string& name, const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) bad(f, "dataset '" + name + "' is not strictly increasing at index " + std::to_string(i));
}

std::vector<double> read_1d(const h5::File& f, const char* name) {
  h5::Array a = f.read_doubles(name);
  if (a.dims.size() != 1) bad(f, std::string("dataset '") + name + "' must be 1-D");
  require_finite_all(f, name, a.data);
  return a.data.to_vector();
}
// An integer attribute of '/family', refused outside [lo, hi] (sizes and octaves index arrays).
long long family_int_attr(const h5::File& f, const char* name, long long lo, long long hi) {
  const long long v = f.read_int_attr(sc::family_group, name);
  if (v < lo || v > hi)
    bad(f, std::string("attribute '") + name + "' on '/family' = " + std::to_string(v) + " is outside [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

// A real attribute of '/family', refused outside (lo, hi] (steps and widths are divided by).
double family_double_attr(const h5::File& f, const char* name, double lo, double hi) {
  const double v = f.read_double_attr(sc::family_group, name);
  if (!(std::isfinite(v) && v > lo && v <= hi))
    bad(f, std::string("attribute '") + name + "' on '/family' = " + format_double(v) + " is outside (" +
               format_double(lo) + ", " + format_double(hi) + "]");
  return v;
}

// Coefficients far above O(|q/F|) (about 1e10 at the top octave) are refused, so that every evaluation stays
// finite: Lagrange weights, the cell map and the scales cannot overflow from 1e100.
void require_plausible(const h5::File& f, const std::string& quoted_name, const detail::DoubleArray& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(std::fabs(v[i]) <= 1e100))
      bad(f, "dataset " + quoted_name + " has the implausible value " + format_double(v[i]) + " at flat index " +
                 std::to_string(i));
}

// The root attributes: a format and version this library reads, and a spec that matches its hash.
void read_header(const h5::File& f, TableInfo& in) {
  in.format = f.read_string_attr("/", sc::attr_format);
  if (in.format != sc::format_name)
    bad(f, "attribute 'format' is '" + in.format + "', not an adhroll table ('" + sc::format_name + "')");
  in.format_version = f.read_int_attr("/", sc::attr_format_version);
  if (in.format_version == 1)
    bad(f,
        "format_version 1 is not supported: it is the old format (Fletcher-32 filters, exact zone near lambda = "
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
}

// The user's grid: positive, increasing axes, and every per-material dataset finite and of the grid's shape.
void read_grid(const h5::File& f, TableData& t) {
  TableInfo& in = t.info;
  t.gamma_bar = read_1d(f, sc::grid_gamma);
  t.p0_bar = read_1d(f, sc::grid_p0);
  require_increasing(f, sc::grid_gamma, t.gamma_bar);
  require_increasing(f, sc::grid_p0, t.p0_bar);
  for (const auto& [name, axis] :
       {std::pair<const char*, const std::vector<double>*>{sc::grid_gamma, &t.gamma_bar}, {sc::grid_p0, &t.p0_bar}})
    if (!(axis->front() > 0))
      bad(f,
          std::string("dataset '") + name + "' starts at " + format_double(axis->front()) + ": grid axes must be > 0");
  in.n_gamma = t.gamma_bar.size();
  in.n_p0 = t.p0_bar.size();
  for (const char* name :
       {sc::grid_lambda, sc::grid_c_r, sc::grid_c_l, sc::grid_dw, sc::grid_pull_off, sc::grid_c_contact}) {
    h5::Array a = f.read_doubles(name);
    if (a.dims.size() != 2 || a.dims[0] != in.n_gamma || a.dims[1] != in.n_p0)
      bad(f, std::string("dataset '") + name + "' must have shape [" + std::to_string(in.n_gamma) + "][" +
                 std::to_string(in.n_p0) + "]");
    require_finite_all(f, name, a.data);
  }
}

// The lambda axis: node 0 is lambda_1, and every side node lies where xi puts it (uniform in xi = ln s + s,
// tables/README.md), so that the stencil is computed, not searched.
void read_lambda_axis(const h5::File& f, CurveFamily& fam) {
  fam.lambda_1 = family_double_attr(f, sc::attr_lambda_1, 0.0, 10.0);
  fam.log_lambda_1 = std::log(fam.lambda_1);
  static const double l1 = lambda_fold_switch();
  if (std::fabs(fam.lambda_1 / l1 - 1.0) > 1e-14 || fam.lambda.front() != fam.lambda_1)
    bad(f, "attribute 'lambda_1' = " + format_double(fam.lambda_1) +
               " (and node 0 of '/family/lambda') must be the fold switch lambda_1 = " + format_double(l1));
  fam.xi_lo = family_double_attr(f, sc::attr_xi_lo, -60.0, 0.0);
  fam.xi_step = family_double_attr(f, sc::attr_xi_step, 0.0, 2.0);
  fam.inv_xi_step = 1.0 / fam.xi_step;
  fam.below = {1, static_cast<std::size_t>(family_int_attr(f, sc::attr_nodes_below, kLambdaStencil, 1 << 20))};
  fam.above = {1 + fam.below.count,
               static_cast<std::size_t>(family_int_attr(f, sc::attr_nodes_above, kLambdaStencil, 1 << 20))};
  if (1 + fam.below.count + fam.above.count != fam.lambda.size())
    bad(f, "dataset '/family/lambda' has " + std::to_string(fam.lambda.size()) +
               " nodes, not 1 + nodes_below + nodes_above = " + std::to_string(1 + fam.below.count + fam.above.count));
  for (const bool above : {false, true}) {
    const LambdaSide& side = above ? fam.above : fam.below;
    for (std::size_t j = 0; j < side.count; ++j) {
      const double lam = fam.lambda[side.first + j], s = std::log(lam / fam.lambda_1) * (above ? 1.0 : -1.0);
      const double xi = fam.xi_lo + fam.xi_step * static_cast<double>(j);
      if (!(s > 0) || !(std::fabs(xi_of_s(s) - xi) <= 1e-9 * (1.0 + std::fabs(xi))))
        bad(f, "dataset '/family/lambda' node " + std::to_string(side.first + j) + " = " + format_double(lam) +
                   " is not at xi = " + format_double(xi) + (above ? " above" : " below") + " lambda_1");
    }
  }
}

// The octave polynomials [octave][lambda][P, A][degree + 1]: the octave range, the shape, finite and plausible.
void read_octaves(const h5::File& f, h5::Array co, CurveFamily& fam) {
  const std::string on = std::string("'") + sc::family_coefficients + "'";
  const long long olo = family_int_attr(f, sc::attr_octave_lo, kOctaveLo, kOctaveLo);
  fam.octave_hi = static_cast<int>(family_int_attr(f, sc::attr_octave_hi, olo + 1, 1000));
  if (co.dims.size() != 4 || co.dims[0] != static_cast<hsize_t>(fam.n_octaves()) || co.dims[1] != fam.lambda.size() ||
      co.dims[2] != static_cast<hsize_t>(kFunctions) || co.dims[3] < 5 ||
      co.dims[3] > static_cast<hsize_t>(kMaxOctaveDegree + 1))
    bad(f, "dataset " + on + " must have shape [octave_hi - octave_lo = " + std::to_string(fam.n_octaves()) +
               "][n_lambda = " + std::to_string(fam.lambda.size()) + "][2][degree + 1], degree in [4, " +
               std::to_string(kMaxOctaveDegree) + "]");
  fam.degree = static_cast<int>(co.dims[3]) - 1;
  require_finite_all(f, sc::family_coefficients, co.data);
  require_plausible(f, on, co.data);
  fam.coeffs = std::move(co.data);
}

// The fold panels above lambda_1 (what the unbound path needs for delta_s), from xi_lo to the last node.
void read_fold(const h5::File& f, bool in_place, CurveFamily& fam) {
  h5::Array fo = f.read_doubles(sc::family_fold, in_place);
  const std::string fn = std::string("'") + sc::family_fold + "'";
  fam.fold.xi_lo = fam.xi_lo;
  fam.fold.s_lo = s_of_xi(fam.xi_lo);
  fam.fold.width = family_double_attr(f, sc::attr_fold_width, 0.0, 10.0);
  fam.fold.inv_width = 1.0 / fam.fold.width;
  const double xi_last = fam.xi_lo + fam.xi_step * static_cast<double>(fam.above.count - 1);
  if (fo.dims.size() != 3 || fo.dims[1] != 3 || fo.dims[2] != static_cast<hsize_t>(kFoldDegree + 1) ||
      !(static_cast<double>(fo.dims[0]) * fam.fold.width >= xi_last - fam.xi_lo))
    bad(f, "dataset " + fn + " must have shape [n_panels][3][" + std::to_string(kFoldDegree + 1) +
               "], its panels reaching the last node above lambda_1 (xi = " + format_double(xi_last) + ")");
  require_finite_all(f, sc::family_fold, fo.data);
  require_plausible(f, fn, fo.data);
  fam.fold.coeffs = std::move(fo.data);
}

// The domain the grid promises, and the family covering it: the lambda range with a centred stencil on either
// side (4 nodes to spare), and c_max at the smallest D.
void read_domain(const h5::File& f, TableData& t) {
  const CurveFamily& fam = t.family;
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
  for (const double lam : {d.lambda_min, d.lambda_max}) {
    const bool above = lam > fam.lambda_1;
    const LambdaSide& side = above ? fam.above : fam.below;
    const double s = std::fabs(std::log(lam / fam.lambda_1));
    if (s > 0 && (xi_of_s(s) - fam.xi_lo) / fam.xi_step > static_cast<double>(side.count) - 1.0 - kLambdaStencil / 2)
      bad(f, "dataset '/family/lambda' does not cover the grid's lambda range (lambda = " + format_double(lam) + ")");
  }
  const Material corner(d.gamma_bar_min, d.p0_bar_min);
  if (!(y_max_bound(d.c_max_over_rho / corner.scales().D_over_rho, d.lambda_min, d.lambda_max) <
        std::ldexp(1.0, fam.octave_hi)))
    bad(f, "dataset '" + std::string(sc::family_coefficients) +
               "' does not reach c_max_over_rho at the grid's smallest scale D (attribute 'octave_hi' = " +
               std::to_string(fam.octave_hi) + ")");
}
}  // namespace

// Every step validates what it reads, in the file's order, so that the first problem found is the one named.
TableData load_table(const h5::File& f, bool in_place) {
  TableData t;
  t.info.source = f.name();
  read_header(f, t.info);
  read_grid(f, t);
  CurveFamily& fam = t.family;
  fam.lambda = read_1d(f, sc::family_lambda);
  h5::Array co = f.read_doubles(sc::family_coefficients, in_place);
  read_lambda_axis(f, fam);
  read_octaves(f, std::move(co), fam);
  t.cell_map = make_cell_map(fam.degree);
  read_fold(f, in_place, fam);
  TableInfo& in = t.info;
  in.n_lambda = fam.lambda.size();
  in.n_octaves = static_cast<std::size_t>(fam.n_octaves());
  in.octave_degree = fam.degree;
  in.n_x = in.n_octaves * static_cast<std::size_t>(fam.degree + 1);
  in.bytes = fam.coeffs.size() * sizeof(double);
  read_domain(f, t);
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
  f.write_doubles(sc::grid_gamma, {ng}, g.gamma_bar.data(), "1",
                  "axis 0 of the grid: gamma/(p0 rho) = h0/rho, log-spaced");
  f.write_doubles(sc::grid_p0, {np}, g.p0_bar.data(), "1", "axis 1 of the grid: p0/E*, log-spaced");
  f.write_doubles(sc::grid_lambda, {ng, np}, g.lambda.data(), "1",
                  "Maugis parameter lambda = 2 p0bar^(2/3) (9/(16 pi gammabar))^(1/3)");
  f.write_doubles(sc::grid_c_r, {ng, np}, g.c_r.data(), "rho", "jump-in penetration c^r/rho = -gamma/(p0 rho)");
  f.write_doubles(sc::grid_c_l, {ng, np}, g.c_l.data(), "rho",
                  "jump-out penetration c^l/rho (the fold, min of c over the curve)");
  f.write_doubles(sc::grid_dw, {ng, np}, g.dw.data(), "E* rho^3", "loss per approach-separation cycle dw/(E* rho^3)");
  f.write_doubles(sc::grid_pull_off, {ng, np}, g.pull_off.data(), "E* rho^2",
                  "pull-off force: min of q/(E* rho^2) over the curve");
  f.write_doubles(sc::grid_c_contact, {ng, np}, g.c_contact.data(), "rho",
                  "contact onset: lowest c/rho on the stable branch with a > 0");
  f.write_doubles(sc::family_lambda, {fam.lambda.size()}, fam.lambda.data(), "1",
                  "lambda nodes of the family: lambda_1, then nodes_below below it, then nodes_above above it, each "
                  "side uniform in "
                  "xi = ln s + s, s = |ln(lambda/lambda_1)|");
  f.write_doubles(
      sc::family_coefficients,
      {static_cast<hsize_t>(fam.n_octaves()), fam.lambda.size(), static_cast<hsize_t>(kFunctions),
       static_cast<hsize_t>(fam.degree + 1)},
      fam.coeffs.data(), "Maugis units",
      "stable-branch curves [octave e][lambda][P = q/F, A = a/L][power k]: on the contact piece at y = c/D - c_s/D in "
      "[2^e, 2^(e+1)), P - P_s or A - A_s (relative to the exact values P_s, A_s at the piece start c_s) = sum_k "
      "coefficient t^k with t = 2 y / 2^e - 3; see tables/README.md");
  f.write_doubles(
      sc::family_fold, {fam.fold.n_panels(), 3, static_cast<hsize_t>(kFoldDegree + 1)}, fam.fold.coeffs.data(),
      "Maugis units",
      "the fold above lambda_1 [panel j][delta_l, P, A][power k]: at xi in [xi_lo + j w, xi_lo + (j+1) w), w = "
      "fold_panel_width, value = sum_k coefficient t^k with t = 2 (xi - xi_lo)/w - 2 j - 1");
  f.write_double_attr(sc::family_group, sc::attr_fold_width, fam.fold.width);
  f.write_double_attr(sc::family_group, sc::attr_lambda_1, fam.lambda_1);
  f.write_double_attr(sc::family_group, sc::attr_xi_lo, fam.xi_lo);
  f.write_double_attr(sc::family_group, sc::attr_xi_step, fam.xi_step);
  f.write_int_attr(sc::family_group, sc::attr_nodes_below, static_cast<long long>(fam.below.count));
  f.write_int_attr(sc::family_group, sc::attr_nodes_above, static_cast<long long>(fam.above.count));
  f.write_int_attr(sc::family_group, sc::attr_octave_lo, kOctaveLo);
  f.write_int_attr(sc::family_group, sc::attr_octave_hi, fam.octave_hi);
  f.flush();
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------------
AsperityTable AsperityTable::open(const std::string& path) {
  return AsperityTable(std::make_shared<const TableData>(detail::load_table(h5::File::open_read(path))));
}

AsperityTable AsperityTable::from_image(const void* data, std::size_t size, const std::string& name) {
  // load_table copies everything out and closes the image before returning, so HDF5 need not copy the bytes.
  return AsperityTable(std::make_shared<const TableData>(
      detail::load_table(h5::File::open_image(data, size, name, h5::ImageBytes::borrowed))));
}

AsperityTable AsperityTable::from_persistent_image(const void* data, std::size_t size, const std::string& name) {
  return AsperityTable(std::make_shared<const TableData>(
      detail::load_table(h5::File::open_image(data, size, name, h5::ImageBytes::persistent), true)));
}

const TableInfo& AsperityTable::info() const noexcept { return data_->info; }
const TableDomain& AsperityTable::domain() const noexcept { return data_->domain; }

const char* to_string(ModelSource s) noexcept {
  switch (s) {
    case ModelSource::table: return "table";
    case ModelSource::exact: return "exact";
    case ModelSource::table_or_exact: return "table_or_exact";
  }
  return "?";
}

TableAsperity AsperityTable::asperity(double g, double p, ModelSource source) const {
  detail::require_positive("gamma/(p0 rho)", g);
  detail::require_positive("p0/E*", p);
  const TableDomain& d = data_->domain;
  const bool inside = g >= d.gamma_bar_min && g <= d.gamma_bar_max && p >= d.p0_bar_min && p <= d.p0_bar_max;
  if (!inside && source == ModelSource::table)  // the table's refusal first, as every surface documents it
    detail::fail(ErrorKind::out_of_domain,
                 "gamma/(p0 rho) = " + detail::format_double(g) + ", p0/E* = " + detail::format_double(p) +
                     " is outside the table's domain gamma/(p0 rho) in [" + detail::format_double(d.gamma_bar_min) +
                     ", " + detail::format_double(d.gamma_bar_max) + "], p0/E* in [" +
                     detail::format_double(d.p0_bar_min) + ", " + detail::format_double(d.p0_bar_max) + "]" +
                     (ModelDomain::contains(g, p) ? std::string() : detail::outside_the_model(g, p)));
  const Material m(g, p);
  TableAsperity a(m);  // the exact scalars: fold, landing, loss, pull-off
  if (inside && source != ModelSource::exact) a.bind(data_->family, data_->cell_map);
  return a;
}

AsperityState AsperityTable::state(Branch b, double g, double p, double c, ModelSource source) const {
  const bool approach = b == Branch::approach;
  const TableDomain& d = data_->domain;
  const bool inside = g >= d.gamma_bar_min && g <= d.gamma_bar_max && p >= d.p0_bar_min && p <= d.p0_bar_max;
  // One named result, returned from every path: unbound_state writes the caller's object itself (a copy of a
  // just-written state would wait for its stores, on the query's critical path).
  AsperityState out;
  if (!inside || source == ModelSource::exact || !(c <= TableAsperity::max_c_over_rho && c >= -DBL_MAX)) {
    // Every error (and the exact model) through the bound path's checks and messages.
    const TableAsperity a = asperity(g, p, source);
    out = approach ? a.approach(c) : a.withdrawal(c);
  } else if (!detail::unbound_state(data_->family, data_->unbound(), g, p, c, b, out)) {
    const ExactAsperity e{Material(g, p)};  // beyond a table that stops short of max_c_over_rho
    out = approach ? e.approach(c) : e.withdrawal(c);
  }
  return out;
}

}  // namespace adhroll
