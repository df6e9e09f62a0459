#include "output.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

namespace adhroll::cli {
namespace {

/// A cell for people: numbers to 7 significant digits, null as "-".
std::string human(const Json& v) {
  if (v.is_null()) return "-";
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", v.get<double>());
  return buf;
}

/// A cell for a CSV reader: numbers in their shortest round-trip form, strings quoted when they must be.
std::string exact(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) {
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v.get<double>());
    return std::string(buf, r.ptr);
  }
  if (!v.is_string()) return human(v);
  const std::string s = v.get<std::string>();
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// Rows of cells, each column right-aligned to its widest cell (text columns left-aligned).
void aligned(std::ostream& out, const std::vector<std::vector<std::string>>& rows, const std::vector<bool>& left) {
  std::vector<std::size_t> width(rows.front().size(), 0);
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.size(); ++k) width[k] = std::max(width[k], r[k].size());
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const std::string pad(width[k] - r[k].size(), ' ');
      line += (k ? "  " : "") + (left[k] ? r[k] + pad : pad + r[k]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }
}

void table_text(std::ostream& out, const Table& t) {
  if (!t.title.empty()) out << t.title << '\n';
  if (t.rows.empty()) {
    out << "(none)\n";
    return;
  }
  std::vector<std::vector<std::string>> cells = {t.header};
  std::vector<bool> left(t.header.size(), true);
  for (const auto& row : t.rows) {
    cells.emplace_back();
    for (std::size_t k = 0; k < row.size(); ++k) {
      cells.back().push_back(human(row[k]));
      if (row[k].is_number() || row[k].is_null()) left[k] = false;
    }
  }
  aligned(out, cells, left);
  for (std::size_t i = 0; i < t.notes.size(); ++i)
    for (const std::string& n : t.notes[i]) out << "warning (row " << i + 1 << "): " << n << '\n';
}

std::string as_table(const Report& r) {
  std::ostringstream out;
  if (!r.scalars.empty()) {
    std::vector<std::vector<std::string>> cells;
    for (const auto& [name, value] : r.scalars) {
      std::istringstream lines(human(value));  // a text of several lines (a table's spec): one row each
      std::string line;
      for (bool first = true; std::getline(lines, line) || first; first = false)
        cells.push_back({first ? name : "", line});
    }
    aligned(out, cells, {true, true});
  }
  for (const Table& t : r.tables) {
    if (out.tellp() > 0) out << '\n';
    table_text(out, t);
  }
  for (const std::string& n : r.notes) out << "warning: " << n << '\n';
  std::string s = out.str();
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

std::string as_csv(const Report& r) {
  std::ostringstream out;
  const Table empty;
  const Table& t = r.tables.empty() ? empty : r.tables.front();
  const bool with_notes = !t.notes.empty();
  std::vector<std::string> header;
  for (const auto& s : r.scalars) header.push_back(s.first);
  header.insert(header.end(), t.header.begin(), t.header.end());
  if (with_notes) header.emplace_back("warnings");
  for (std::size_t k = 0; k < header.size(); ++k) out << (k ? "," : "") << exact(Json(header[k]));
  const auto row_out = [&](const std::vector<Json>& row, const std::vector<std::string>* notes) {
    out << '\n';
    std::size_t k = 0;
    for (const auto& s : r.scalars) out << (k++ ? "," : "") << exact(s.second);
    for (const Json& v : row) out << (k++ ? "," : "") << exact(v);
    if (notes) {
      std::string joined;
      for (const std::string& n : *notes) joined += (joined.empty() ? "" : "; ") + n;
      out << (k ? "," : "") << exact(Json(joined));
    }
  };
  for (std::size_t i = 0; i < t.rows.size(); ++i) row_out(t.rows[i], with_notes ? &t.notes[i] : nullptr);
  if (t.rows.empty() && t.header.empty() && !r.scalars.empty()) row_out({}, nullptr);  // scalars only (info)
  return out.str();
}

}  // namespace

std::string json_text(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

std::string render(const Report& r, const std::string& format) {
  if (format == "table") return as_table(r);
  if (format == "csv") return as_csv(r);
  return json_text(r.json);
}

}  // namespace adhroll::cli
