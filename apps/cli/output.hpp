// What a command of the `adhroll` tool prints, in each --format: the JSON object of the contract (json, the
// default: compact, every double in its shortest round-trip form), or the same values for people (table:
// aligned columns under headers that carry their units, the scalars above them, the warnings below) or for
// spreadsheets (csv: the main table, with the scalars as leading columns of every row). A command builds one
// Report; the tool renders it.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace adhroll::cli {

using Json = nlohmann::ordered_json;  // keys in the contract's order

/// One table: a header per column ("c [rho]", "q_r [E* rho^2]", "N_r") and rows of numbers, integers,
/// strings, booleans or nulls; each row may carry notes (its warnings).
struct Table {
  std::string title;  ///< a line above it in --format table ("" for none)
  std::vector<std::string> header;
  std::vector<std::vector<Json>> rows;
  std::vector<std::vector<std::string>> notes;  ///< per row (empty, or one list per row)
};

struct Report {
  Json json;                                          ///< what --format json prints
  std::vector<std::pair<std::string, Json>> scalars;  ///< "lambda", "c_r [rho]", ...: shown above the tables
  std::vector<Table> tables;                          ///< tables[0]: the one --format csv prints
  std::vector<std::string> notes;                     ///< warnings that belong to no row
};

/// The formats, for --format's help and its check.
inline const std::vector<std::string>& formats() {
  static const std::vector<std::string> f = {"json", "table", "csv"};
  return f;
}

/// The report in `format` (one of formats()), without a final newline.
std::string render(const Report& r, const std::string& format);

/// The tool's JSON text: compact, every double in its shortest form that reads back to the same double,
/// bytes that are not UTF-8 (a corrupt table's strings) replaced by U+FFFD.
std::string json_text(const Json& j);

}  // namespace adhroll::cli
