// adhroll::LJTable: an immutable, validated table of the Lennard-Jones curve family in mu (tables/README.md,
// "The Lennard-Jones table"), and LJTableAsperity: one material bound to it, evaluated in nanoseconds.
// Loading validates everything once; afterwards nothing touches HDF5. Copies share the data.
// Units: rho units, as ExactLJAsperity (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "adhroll/lennard_jones.hpp"

namespace adhroll {

namespace detail::lj {
struct TableData;
}

/// What a Lennard-Jones table covers: every material with mu in [mu_min, mu_max], at c/eps up to delta_max.
struct LJTableDomain {
  double mu_min, mu_max;  ///< Tabor's mu
  double delta_max;       ///< largest c/eps of every curve (c_max_over_rho = min(10, delta_max eps/rho))
  double delta_cut;       ///< c/eps below which the tail is cut (q = 0)
};

/// What the table file says of itself (root attributes).
struct LJTableInfo {
  std::string source;  ///< file path, or "embedded:lennard_jones"
  std::string format;  ///< "adhroll-lj-table"
  long long format_version = 0;
  std::string model, library_version, spec, spec_hash, created;
  std::size_t n_mu = 0;      ///< mu nodes of the family
  std::size_t n_panels = 0;  ///< panels per curve
  int degree = 0;            ///< polynomial degree per panel and function
  std::size_t bytes = 0;     ///< memory held by the family
};

class LJTable;

/// One material bound to a Lennard-Jones table: its curve interpolated in mu, analysed (turning points, paths,
/// loss, pull-off), and each piece of its approach and withdrawal paths tabulated in c. Immutable; copies share
/// the cells; every query is const, allocation-free and thread-safe.
class LJTableAsperity {
 public:
  static constexpr double max_c_over_rho = ExactLJAsperity::max_c_over_rho;

  const Material& material() const noexcept { return material_; }
  double mu() const noexcept { return mu_; }
  /// Largest c/rho this material's cells reach: min(max_c_over_rho, delta_max eps/rho).
  double c_max_over_rho() const noexcept { return c_max_; }
  /// Bytes of this material's cells (shared by its copies).
  std::size_t memory_bytes() const noexcept { return cells_ ? cells_->size() * sizeof(double) : 0; }

  // Scalars, from the interpolated curve at bind time (turning points by root finding, the loss by exact
  // quadrature of P d delta on its polynomials).
  std::optional<double> c_r() const noexcept { return c_r_; }
  std::optional<double> c_l() const noexcept { return c_l_; }
  double c_cut() const noexcept { return delta_cut_ * eps_; }
  double dw() const noexcept { return dw_; }
  double pull_off() const noexcept { return pull_off_; }
  std::optional<AsperityState> jump_in_state() const noexcept { return jump_in_; }
  std::optional<AsperityState> jump_out_state() const noexcept { return jump_out_; }

  /// Approach (withdrawal) state at c/rho: free below c_cut, else the tabulated path. b_over_rho is 0. Throws
  /// adhroll::Error if c is not finite or above c_max_over_rho().
  AsperityState approach(double c_over_rho) const;
  AsperityState withdrawal(double c_over_rho) const;
  AsperityState state(Branch b, double c_over_rho) const {
    return b == Branch::approach ? approach(c_over_rho) : withdrawal(c_over_rho);
  }
  /// Batch calls: n states into q and a (either may be null); checks every c first and throws before writing.
  void approach(const double* c_over_rho, std::size_t n, double* q, double* a) const;
  void withdrawal(const double* c_over_rho, std::size_t n, double* q, double* a) const;

 private:
  friend class LJTable;
  LJTableAsperity(const Material& m, const detail::lj::TableData& t);
  /// One monotone piece of a path in cells: c/eps from lo, cells in y = dir (c/eps - anchor).
  struct Piece {
    double lo, anchor, dir;
    std::uint64_t offset, cells;  // into cells_, in cells
  };
  [[noreturn]] void bad_c(double c) const;
  AsperityState lookup(double c, const Piece* pieces, std::size_t n) const;
  void check_batch(const double* c, std::size_t n) const;

  Material material_;
  double mu_, eps_, inv_eps_, delta_cut_, c_max_;
  std::optional<double> c_r_, c_l_;
  double dw_ = 0, pull_off_ = 0;
  std::optional<AsperityState> jump_in_, jump_out_;
  std::shared_ptr<const std::vector<double>> cells_;
  const double* cell_data_ = nullptr;
  std::vector<Piece> approach_, withdrawal_;
};

class LJTable {
 public:
  /// Opens and validates a table file. Throws adhroll::Error(bad_table) naming the file and dataset.
  static LJTable open(const std::string& path);
  /// Opens and validates a table from an HDF5 file image in memory.
  static LJTable from_image(const void* data, std::size_t size, const std::string& name);
  /// The default Lennard-Jones table compiled into the library (loaded once, shared, thread-safe).
  static LJTable embedded();

  const LJTableInfo& info() const noexcept;
  const LJTableDomain& domain() const noexcept;

  /// Binds a material (~ms). Throws adhroll::Error for bad parameters, or out_of_domain naming the domain if
  /// mu = tabor_mu(gammabar, p0bar) is outside it (ExactLJAsperity solves any mu in its own wider range).
  LJTableAsperity asperity(double gamma_over_p0rho, double p0_over_Estar) const;

 private:
  explicit LJTable(std::shared_ptr<const detail::lj::TableData> d) : data_(std::move(d)) {}
  std::shared_ptr<const detail::lj::TableData> data_;
};

}  // namespace adhroll
