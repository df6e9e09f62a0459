// Section "Speed against error": every method's row (error, ns per call, bytes, setup), the plot's data file,
// the plot (bench/speed_vs_error.gp) and the table, with its wall-clock twin.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll/detail/family.hpp"
#include "adhroll_tools/files.hpp"
#include "adhroll_tools/gnuplot.hpp"
#include "adhroll_tools/io_error.hpp"
#include "build_info.hpp"
#include "machine.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

std::string row_md(const Row& r, double floor_ns) {
  std::ostringstream s;
  const auto ratio = [&](double ns) { return std::isnan(ns) ? std::string("—") : ns3(ns / floor_ns) + "×"; };
  s << "| " << r.group << " | " << r.method << " | " << r.resolution << " | " << sci(r.err.max) << " | "
    << sci(r.err.p99) << " | " << ns3(r.ns_scalar()) << " (" << ratio(r.ns_scalar()) << ") | " << ns3(r.ns_batch())
    << " (" << ratio(r.ns_batch()) << ") | " << bytes_h(r.table_bytes) << " | " << bytes_h(r.scene_bytes) << " | "
    << ns3(r.setup_us) << " |";
  return s.str();
}

/// The plot's colour of a row (a line type of speed_vs_error.gp): 1 the exact model, 2.. the tables coarse to
/// fine, then the table without binding, pchip, the bilinear table. Only the tables go unlabelled: their points
/// cluster, and the legend names them by colour.
constexpr int kNoBindingColour = 8;
int colour_of(const Report& rp, const Row& r) {
  if (r.method.rfind("exact", 0) == 0) return 1;
  if (r.method == "adhroll table")
    for (std::size_t k = 0; k < rp.tables.cases.size(); ++k)
      if (rp.tables.cases[k].label == r.resolution) return 2 + static_cast<int>(k);
  if (r.method.find("no binding") != std::string::npos) return kNoBindingColour;
  if (r.method.find("pchip") != std::string::npos) return kNoBindingColour + 1;
  return kNoBindingColour + 2;
}

Row asperity_row(const Group& g, const MethodRun& run) {
  const AsperityMethod& m = *run.method;
  Row r{g.name,
        m.method,
        m.resolution,
        m.plot_label,
        {},
        &run.scalar,
        m.batch ? &run.batch : nullptr,
        m.setup_us,
        m.table_bytes,
        m.scene_bytes,
        m.reference || g.whole_set ? m.note : ""};
  const PointErrors pe = asperity_errors(*g.q, run.scalar_out);
  r.err = stats_of(pe.e, &pe.e_q, &pe.e_a);
  if (m.batch) {
    const ErrorStats sb = stats_of(asperity_errors(*g.q, run.batch_out).e);
    if (sb.max != r.err.max) r.note = "batch max error " + sci(sb.max) + " differs from scalar";
  }
  return r;
}

}  // namespace

void collect_rows(Report& rp) {
  const auto add_group = [&](const Group& g) {
    for (const auto& r : g.runs) rp.rows.push_back(asperity_row(g, *r));
  };
  add_group(rp.groups[0]);
  rp.floor_row = rp.rows.size();
  rp.rows.push_back(Row{"reference",
                        "bare cubic Hermite lookup (the floor, adhroll-bench's BM_Floor)",
                        "700 nodes",
                        "floor",
                        {},
                        &rp.floor_t,
                        nullptr,
                        nan_v,
                        700 * 2 * sizeof(double),
                        nan_v,
                        "the lookup every hot-path target is a ratio to; no error (it tabulates sin 3x + x^2)"});
  rp.rows.back().err.max = rp.rows.back().err.p99 = nan_v;
  rp.typ_first_row = rp.rows.size();
  add_group(rp.groups[1]);
  rp.slice_first_row = rp.rows.size();
  add_group(rp.groups[2]);
  rp.cyl_first_row = rp.rows.size();
  const std::vector<Row> cyl = cylinder_rows(rp.cs, rp.cyl);
  rp.rows.insert(rp.rows.end(), cyl.begin(), cyl.end());
  rp.inv_first_row = rp.cyl_first_row + rp.cyl.size();
}

/// speed_vs_error.dat: one block (gnuplot index) per plot series, as bench/speed_vs_error.gp reads them.
void write_plot_data(const fs::path& dat, const Report& rp) {
  std::ostringstream f;
  f << "# adhroll-report: max normalized error (0 drawn at " << kPlotErrorFloor
    << "), ns per call, label, colour (speed_vs_error.gp's line types), label shown (0/1)\n";
  const auto block = [&](const char* title, std::size_t from, std::size_t to, bool batch) {
    f << title;
    for (std::size_t i = from; i < to; ++i) {
      const Row& r = rp.rows[i];
      const double ns = batch ? r.ns_batch() : r.ns_scalar();
      if (std::isnan(ns)) continue;
      const int colour = colour_of(rp, r);
      f << std::max(r.err.max, kPlotErrorFloor) << ' ' << ns << " \"" << r.plot_label << "\" " << colour << ' '
        << (colour == 1 || colour >= kNoBindingColour ? 1 : 0) << "\n";
    }
  };
  block("# index 0: asperity, all points, scalar\n", 0, rp.floor_row, false);
  block("\n\n# index 1: asperity, all points, batch\n", 0, rp.floor_row, true);
  block("\n\n# index 2: asperity, p0bar = 0.1 slice, scalar\n", rp.slice_first_row, rp.cyl_first_row, false);
  block("\n\n# index 3: asperity, typical points, scalar\n", rp.typ_first_row, rp.slice_first_row, false);
  block("\n\n# index 4: asperity, typical points, batch\n", rp.typ_first_row, rp.slice_first_row, true);
  block("\n\n# index 5: cylinder P(c)\n", rp.cyl_first_row, rp.inv_first_row, false);
  block("\n\n# index 6: cylinder inverse\n", rp.inv_first_row, rp.rows.size(), false);
  tools::write_text(dat.string(), f.str());
}

/// speed_vs_error.png through bench/speed_vs_error.gp; "" or why there is no PNG.
std::string plot(const Context& cx, const Report& rp, const fs::path& dat, const fs::path& png) {
  if (!cx.opt.plot) return "run with --no-plot: no PNG was written.";
  cx.say("plotting");
  tools::GnuplotVars vars;
  vars.set("datafile", dat.string()).set("outfile", png.string()).set("floor_ns", rp.floor_t.ns());
  vars.set("machine", bench::cpu_model() + "; hot paths: the " + detail::hot_path_isa() + " clone");
  // The tables' legend entries, coarse to fine (colours 2, 3, ...).
  vars.set("ntables", static_cast<double>(rp.tables.cases.size()));
  for (std::size_t k = 0; k < rp.tables.cases.size(); ++k)
    vars.set("table" + std::to_string(k + 1), "table, " + rp.tables.cases[k].label);
  const std::string script = std::string(ADHROLL_BENCH_SOURCE_DIR) + "/speed_vs_error.gp";
  try {
    const std::string failure = tools::run_gnuplot(vars, script, png.string());
    return failure.empty() ? "" : failure + ": no PNG was written.";
  } catch (const tools::IoError& e) {
    return std::string(e.what()) + ": no PNG was written.";
  }
}

void md_speed_vs_error(std::ostream& md, const Report& rp) {
  md << "## Speed against error\n\n"
     << "Error: per point max(e_q, e_a), e_q = |Δq| / max(|q_exact|, F), e_a = |Δa| / max(a_exact, L), F = π γ̄ p̄0 and "
        "L = (3π γ̄ p̄0/4)^(1/3) (ρ units). Cylinder P(c): |ΔP| / max(|P_exact|, F ρ²/R²). Cylinder inverse: max |Δc| / "
        "D "
        "over the roots of each load (D the asperity's penetration scale, "
     << sci(rp.cs.D_R, 3) << " R), loads with a different number of roots are counted in the notes.\n\n"
     << "ns: per state (asperity), per P(c) (cylinder), per solve (inverse). Setup: per material, the bind (table), "
        "construction (exact) or build (pchip); per cylinder for the cylinder rows. Bytes: the shared table, and what "
        "each "
        "bound scene holds.\n\n"
     << "ns (× floor): each figure also as a multiple of the floor, the bare cubic Hermite lookup timed in the same "
        "run ("
     << ns3(rp.floor_t.ns()) << " ns; its row below). The hot paths run the " << detail::hot_path_isa()
     << " clone on this CPU (function multiversioning; the baseline build has no -march).\n\n"
     << "| query | method | resolution (λ step in ξ, octave degree) | max err | p99 err | ns scalar (× floor) | ns "
        "batch (× floor) | "
        "table bytes | bytes per scene | setup µs |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rp.rows) md << row_md(r, rp.floor_t.ns()) << "\n";
  md << "\n";
  bool any_note = false;
  for (const Row& r : rp.rows)
    if (!r.note.empty() && r.note != "the reference") {
      if (!any_note) md << "Notes:\n";
      any_note = true;
      md << "- " << r.group << ", " << r.method << " " << r.resolution << ": " << r.note << "\n";
    }
  if (any_note) md << "\n";
  if (rp.plot_note.empty())
    md << "![ns per call against max error](speed_vs_error.png)\n\n";
  else
    md << "**Plot:** " << rp.plot_note << "\n\n";
}

void md_wall_clock(std::ostream& md, const Report& rp) {
  md << "## Wall clock (medians, ns per call)\n\n| query | method | resolution | wall scalar | wall batch "
        "|\n|---|---|---|---|---|\n";
  for (const Row& r : rp.rows)
    md << "| " << r.group << " | " << r.method << " | " << r.resolution << " | " << ns3(r.wall_scalar()) << " | "
       << ns3(r.wall_batch()) << " |\n";
  md << "\n";
}

}  // namespace adhroll::report
