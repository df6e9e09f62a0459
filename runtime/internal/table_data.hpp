// The loaded contents of a table (internal). Immutable once built by load_table().
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "adhroll/detail/family.hpp"
#include "adhroll/table.hpp"
#include "h5.hpp"

namespace adhroll::detail {

struct TableData {
  TableInfo info;
  TableDomain domain;
  CurveFamily family;
  CellMap cell_map;                       // octave polynomial -> a bound material's cells (family's degree)
  std::vector<double> gamma_bar, p0_bar;  // the user's grid axes

  /// What queries without binding read: built from the family by the first such query (once, thread-safe), so
  /// that a table only bound, as most are, never pays for its 7 MB.
  const UnboundLayout& unbound() const {
    if (const UnboundLayout* u = lazy_->ready.load(std::memory_order_acquire)) return *u;  // one load once built
    std::call_once(lazy_->once, [this] {
      lazy_->layout = make_unbound_layout(family);
      lazy_->ready.store(&lazy_->layout, std::memory_order_release);
    });
    return lazy_->layout;
  }

 private:
  struct Lazy {
    std::once_flag once;
    UnboundLayout layout;
    std::atomic<const UnboundLayout*> ready{nullptr};
  };
  std::unique_ptr<Lazy> lazy_ = std::make_unique<Lazy>();
};

/// Reads and validates everything; throws Error(bad_table) naming the file and dataset. With in_place, the file
/// must be an image whose bytes outlive the table (the embedded one): its large datasets are then read where they
/// lie, not copied.
TableData load_table(const h5::File& f, bool in_place = false);

/// Writes a table (the generator's job; here so that reader and writer share one schema).
struct GridDatasets {
  std::vector<double> gamma_bar, p0_bar, lambda, c_r, c_l, dw, pull_off, c_contact;
};
void write_table(h5::File& f, const CurveFamily& family, const GridDatasets& grid, const std::string& spec,
                 const std::string& created, double c_max_over_rho);

}  // namespace adhroll::detail
