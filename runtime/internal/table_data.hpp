// The loaded contents of a table (internal). Immutable once built by load_table().
#pragma once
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
};

/// Reads and validates everything; throws Error(bad_table) naming the file and dataset.
TableData load_table(const h5::File& f);

/// Writes a table (the generator's job; here so that reader and writer share one schema).
struct GridDatasets {
  std::vector<double> gamma_bar, p0_bar, lambda, c_r, c_l, dw, pull_off, c_contact;
};
void write_table(h5::File& f, const CurveFamily& family, const GridDatasets& grid, const std::string& spec,
                 const std::string& created, double c_max_over_rho);

}  // namespace adhroll::detail
