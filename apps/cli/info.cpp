// `adhroll info`: a table's metadata and domain.
#include "commands.hpp"
#include "flags.hpp"

namespace adhroll::cli {
namespace {

/// The object's leaves as "a.b" -> value, in order (the table and CSV formats' scalars).
void flatten(const Json& j, const std::string& prefix, std::vector<std::pair<std::string, Json>>& out) {
  for (const auto& item : j.items()) {
    const std::string key = prefix.empty() ? item.key() : prefix + "." + item.key();
    if (item.value().is_object())
      flatten(item.value(), key, out);
    else
      out.emplace_back(key, item.value());
  }
}

Report info_report(const Args& a) {
  const AsperityTable t = table_of(a);
  const TableInfo& i = t.info();
  const TableDomain& d = t.domain();
  const auto size = [](std::size_t n) { return static_cast<long long>(n); };
  Report r;
  r.json = Json{{"source", i.source},
                {"format", i.format},
                {"format_version", i.format_version},
                {"model", i.model},
                {"library_version", i.library_version},
                {"created", i.created},
                {"spec_hash", i.spec_hash},
                {"spec", i.spec},
                {"grid", Json{{"n_gamma", size(i.n_gamma)}, {"n_p0", size(i.n_p0)}}},
                {"family", Json{{"n_lambda", size(i.n_lambda)}, {"n_x", size(i.n_x)}, {"bytes", size(i.bytes)}}},
                {"domain", Json{{"gamma_min", d.gamma_bar_min},
                                {"gamma_max", d.gamma_bar_max},
                                {"p0_min", d.p0_bar_min},
                                {"p0_max", d.p0_bar_max},
                                {"lambda_min", d.lambda_min},
                                {"lambda_max", d.lambda_max},
                                {"c_max", d.c_max_over_rho}}}};
  flatten(r.json, "", r.scalars);
  return r;
}

}  // namespace

Command info_command() {
  Command c;
  c.name = "info";
  c.summary =
      "A table's metadata (source, format, model, library version, creation time, the spec it was built from and "
      "its hash), its sizes, and its domain: the ranges of gamma/(p0 rho), p0/E*, lambda and c/rho it serves.";
  c.example = "adhroll info --table tables/default.h5";
  c.add_flags = [](CLI::App& s) { add_table_flag(s); };
  c.run = info_report;
  return c;
}

}  // namespace adhroll::cli
