// The edit distance the surfaces' "did you mean" suggestions rank names by (the command line's flags, Python's
// keyword arguments). Header-only, so that the Python module needs none of the tools' other code.
#pragma once
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace adhroll::tools {

/// Levenshtein distance between a and b: the fewest insertions, deletions and substitutions turning a into b.
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace adhroll::tools
