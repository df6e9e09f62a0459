// The loaded contents of a Lennard-Jones table (internal). Immutable once built by load_lj_table().
#pragma once
#include <string>
#include <vector>

#include "adhroll/detail/lj_family.hpp"
#include "adhroll/lj_table.hpp"
#include "h5.hpp"

namespace adhroll::detail::lj {

/// What the generator records of each node's exact curve (LJ units), for reference and the spot checks.
struct NodeScalars {
  std::vector<double> dw, pull_off, delta_r, delta_l;  ///< delta_r, delta_l are 0 where there is no turning point
  std::vector<long long> turning_points;
};

struct TableData {
  LJTableInfo info;
  LJTableDomain domain;
  Family family;
  NodeScalars nodes;
};

/// Reads and validates everything; throws Error(bad_table) naming the file and dataset.
TableData load_table(const h5::File& f);
/// Writes a table (the generator's job; here so that reader and writer share one schema).
void write_table(h5::File& f, const Family& family, const NodeScalars& nodes, const std::string& spec,
                 const std::string& created);

}  // namespace adhroll::detail::lj
