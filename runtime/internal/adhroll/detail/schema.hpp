// The HDF5 table schema: every dataset and attribute name, in one place (tables/README.md documents it).
#pragma once
#include <cstddef>
#include <string>

namespace adhroll::detail::schema {

constexpr const char* format_name = "adhroll-table";
/// Version 2: every dataset carries an XXH3-64 checksum of its values (attribute `xxh3_64`), verified at
/// load; version 1 used HDF5's Fletcher-32 filter instead, and is refused.
constexpr int format_version = 2;
constexpr const char* model_name =
    "Maugis-Dugdale asperities on a rough rolling cylinder, after Goryacheva & Makhovskaya (2007), "
    "with the misprints of its eqs. (2.9), (2.11), (2.12) and (4.1) corrected";

// Root attributes.
constexpr const char* attr_format = "format";
constexpr const char* attr_format_version = "format_version";
constexpr const char* attr_model = "model";
constexpr const char* attr_library_version = "library_version";
constexpr const char* attr_spec = "spec";
constexpr const char* attr_spec_hash = "spec_hash";
constexpr const char* attr_created = "created";
// Per-dataset attributes.
constexpr const char* attr_units = "units";
constexpr const char* attr_meaning = "meaning";
constexpr const char* attr_checksum = "xxh3_64";  // XXH3-64 of the values as little-endian bytes, 16 hex digits

// The user's grid, 2-D over [gamma_bar][p0_bar], rho units.
constexpr const char* grid_gamma = "/grid/gamma_bar";
constexpr const char* grid_p0 = "/grid/p0_bar";
constexpr const char* grid_lambda = "/grid/lambda";
constexpr const char* grid_c_r = "/grid/c_r";
constexpr const char* grid_c_l = "/grid/c_l";
constexpr const char* grid_dw = "/grid/dw";
constexpr const char* grid_pull_off = "/grid/pull_off";
constexpr const char* grid_c_contact = "/grid/c_contact";

// The lambda family, Maugis units (detail/family.hpp).
constexpr const char* family_lambda = "/family/lambda";              // [n_nodes]: lambda_1, below, above
constexpr const char* family_coefficients = "/family/coefficients";  // [n_octaves][n_nodes][2][degree + 1]
constexpr const char* family_fold = "/family/fold";                  // [n_panels][3][kFoldDegree + 1]
// Attributes of the group /family.
constexpr const char* family_group = "/family";
constexpr const char* attr_lambda_1 = "lambda_1";
constexpr const char* attr_xi_lo = "xi_lo";
constexpr const char* attr_xi_step = "xi_step";
constexpr const char* attr_nodes_below = "nodes_below";
constexpr const char* attr_nodes_above = "nodes_above";
constexpr const char* attr_octave_lo = "octave_lo";
constexpr const char* attr_octave_hi = "octave_hi";
constexpr const char* attr_fold_width = "fold_panel_width";
constexpr const char* attr_c_max = "c_max_over_rho";

/// XXH3-64 (with a zero seed) of n bytes, as 16 lower-case hex digits: the spec hash and the dataset checksums.
std::string xxh3_64_hex(const void* data, std::size_t n);
inline std::string xxh3_64_hex(const std::string& s) { return xxh3_64_hex(s.data(), s.size()); }

}  // namespace adhroll::detail::schema

namespace adhroll::detail {
using schema::xxh3_64_hex;
}
