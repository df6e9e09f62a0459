// adhroll::AsperityTable: an immutable, validated asperity table (a file, or the embedded default).
// Loading validates everything once; afterwards nothing touches HDF5. Copies share the data.
#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include "adhroll/asperity.hpp"

namespace adhroll {

namespace detail {
struct TableData;
}

/// The rectangle of (gammabar, p0bar) a table covers, and what it implies.
struct TableDomain {
  double gamma_bar_min, gamma_bar_max;  ///< gamma/(p0 rho)
  double p0_bar_min, p0_bar_max;        ///< p0/E*
  double lambda_min, lambda_max;        ///< lambda over the rectangle's corners
  double c_max_over_rho;                ///< largest supported penetration c/rho
};

/// What the table file says of itself (root attributes).
struct TableInfo {
  std::string source;  ///< file path, or "embedded:default"
  std::string format;  ///< "adhroll-table"
  long long format_version = 0;
  std::string model, library_version, spec, spec_hash, created;
  std::size_t n_gamma = 0, n_p0 = 0;  ///< the user's grid
  std::size_t n_lambda = 0;           ///< lambda nodes of the family
  std::size_t n_octaves = 0;          ///< octaves of y = c/D - c_s/D per curve
  int octave_degree = 0;              ///< polynomial degree per octave and function
  std::size_t n_x = 0;                ///< values per curve and function: n_octaves * (octave_degree + 1)
  std::size_t bytes = 0;              ///< memory held by the tables
};

/// Where a bound model's states come from (a material is bound once, by AsperityModel::bind or
/// AsperityTable::asperity).
enum class ModelSource {
  table,          ///< the table: adhroll::Error(out_of_domain) for a material outside its domain
  exact,          ///< the exact model (root solves)
  table_or_exact  ///< the table, and the exact model for a material outside the table's domain
};

/// "table", "exact" or "table_or_exact".
const char* to_string(ModelSource s) noexcept;

class AsperityTable {
 public:
  /// Opens and validates a table file. Throws adhroll::Error(bad_table) naming the file and dataset.
  static AsperityTable open(const std::string& path);
  /// Opens and validates a table from an HDF5 file image in memory (the bytes are copied).
  static AsperityTable from_image(const void* data, std::size_t size, const std::string& name);
  /// The default table compiled into the library (loaded once, shared, thread-safe).
  static AsperityTable embedded();

  const TableInfo& info() const noexcept;
  const TableDomain& domain() const noexcept;

  /// Binds a material: lambda, the scales, the exact scalars and the material's own 1-D curve. Throws
  /// adhroll::Error for bad parameters, and out_of_domain for a material outside the domain with
  /// ModelSource::table. With table_or_exact such a material evaluates the exact model instead, and with
  /// exact every material does (TableAsperity::uses_exact_fallback()).
  TableAsperity asperity(double gamma_over_p0rho, double p0_over_Estar, ModelSource source = ModelSource::table) const;

  /// The state of a material at c/rho on one branch without binding it, for codes where every contact has
  /// its own material and so its own lambda (polydisperse DEM): the same table and the same accuracy as
  /// asperity(g, p).state(b, c), for the cost of a few lookups instead of a bind plus one
  /// (bench/results/REPORT.md has both). b is not tabulated (b_over_rho = 0). Throws adhroll::Error like
  /// asperity() for the material (solving the exact model where the source says so) and like
  /// TableAsperity::state() for c. Const and thread-safe.
  AsperityState state(Branch b, double gamma_over_p0rho, double p0_over_Estar, double c_over_rho,
                      ModelSource source = ModelSource::table) const;
  AsperityState approach(double gamma_over_p0rho, double p0_over_Estar, double c_over_rho,
                         ModelSource source = ModelSource::table) const {
    return state(Branch::approach, gamma_over_p0rho, p0_over_Estar, c_over_rho, source);
  }
  AsperityState withdrawal(double gamma_over_p0rho, double p0_over_Estar, double c_over_rho,
                           ModelSource source = ModelSource::table) const {
    return state(Branch::withdrawal, gamma_over_p0rho, p0_over_Estar, c_over_rho, source);
  }

 private:
  explicit AsperityTable(std::shared_ptr<const detail::TableData> d) : data_(std::move(d)) {}
  /// A table image whose bytes live as long as the program (embedded()): its large datasets are read in place.
  static AsperityTable from_persistent_image(const void* data, std::size_t size, const std::string& name);
  std::shared_ptr<const detail::TableData> data_;
};

/// Deprecated name of AsperityTable, kept for one version.
using TableSet [[deprecated("use adhroll::AsperityTable")]] = AsperityTable;

}  // namespace adhroll
