// A reader for LAMMPS text dumps (dump custom), for the checker. Keeps every value both as text (for exact
// comparisons between runs) and as a number.
#pragma once
#include <cstddef>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace adhroll_check {

struct Frame {
  long long step = 0;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> text;  // [row][column]
  std::vector<std::vector<double>> value;      // [row][column]

  std::size_t column(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return k;
    throw std::runtime_error("dump frame at step " + std::to_string(step) + " has no column '" + name + "'");
  }
  bool has(const std::string& name) const {
    for (const auto& c : columns)
      if (c == name) return true;
    return false;
  }
  double at(std::size_t row, const std::string& name) const { return value[row][column(name)]; }
  /// The row of atom `id` (throws if absent).
  std::size_t row_of(long long id) const {
    const std::size_t k = column("id");
    for (std::size_t r = 0; r < value.size(); ++r)
      if (static_cast<long long>(value[r][k]) == id) return r;
    throw std::runtime_error("dump frame at step " + std::to_string(step) + " has no atom " + std::to_string(id));
  }
};

/// Every frame of the file, in file order; a frame repeating the previous one's step is dropped.
inline std::vector<Frame> read_dump(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open dump file '" + path + "'");
  std::vector<Frame> frames;
  std::string line;
  const auto need = [&](const std::string& what) {
    if (!std::getline(in, line)) throw std::runtime_error(path + ": truncated (expected " + what + ")");
  };
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
      throw std::runtime_error(path + ": expected ITEM: TIMESTEP, got '" + line + "'");
    Frame f;
    need("a timestep");
    f.step = std::stoll(line);
    need("ITEM: NUMBER OF ATOMS");
    need("the number of atoms");
    const long long n = std::stoll(line);
    need("ITEM: BOX BOUNDS");
    for (int k = 0; k < 3; ++k) need("a box bound");
    need("ITEM: ATOMS");
    if (line.rfind("ITEM: ATOMS", 0) != 0)
      throw std::runtime_error(path + ": expected ITEM: ATOMS, got '" + line + "'");
    std::istringstream head(line.substr(11));
    for (std::string c; head >> c;) f.columns.push_back(c);
    for (long long r = 0; r < n; ++r) {
      need("an atom row");
      std::istringstream row(line);
      std::vector<std::string> t;
      std::vector<double> v;
      for (std::string w; row >> w;) {
        t.push_back(w);
        v.push_back(std::strtod(w.c_str(), nullptr));
      }
      if (t.size() != f.columns.size())
        throw std::runtime_error(path + ": step " + std::to_string(f.step) + ": a row has " + std::to_string(t.size()) +
                                 " values for " + std::to_string(f.columns.size()) + " columns");
      f.text.push_back(std::move(t));
      f.value.push_back(std::move(v));
    }
    if (!frames.empty() && frames.back().step == f.step) continue;
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw std::runtime_error("dump file '" + path + "' holds no frame");
  return frames;
}

}  // namespace adhroll_check
