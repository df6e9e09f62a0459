// adhroll-report: the speed-versus-error report (docs/design.md, "Benchmarks"). `adhroll-report --help`
// lists its flags; report.hpp lists its parts, one file per section of REPORT.md.
//
// REPORT.md leads with what users compare (the cost per LAMMPS contact-step against JKR and DMT, and the
// rolling resistance against the load), then sets every method against the exact model over ONE seeded random
// query set: the exact model, adhroll's table at several resolutions, Boost.Math pchip, a naive bilinear table,
// and Fig. 4's cylinder. Errors are normalized per point: q by max(|q_exact|, F), a by max(a_exact, L), where
// F = pi gammabar p0bar and L = (3 pi gammabar p0bar / 4)^(1/3) are the Maugis force and radius scales in rho
// units. Times come from a CPU-time clock over whole passes, the methods run round-robin, and each figure is
// the median over the repetitions.
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "adhroll/version.hpp"
#include "adhroll_tools/command_line.hpp"
#include "adhroll_tools/files.hpp"
#include "adhroll_tools/time.hpp"
#include "build_info.hpp"
#include "lennard_jones.hpp"
#include "machine.hpp"
#include "report.hpp"

namespace adhroll::report {
namespace {

/// Every pass, round-robin; then the exact cylinder's answers become the reference.
void time_all(const Context& cx, Report& rp) {
  std::vector<Timed*> tasks;
  for (Group& g : rp.groups)
    for (auto& r : g.runs) {
      tasks.push_back(&r->scalar);
      if (r->batch.run) tasks.push_back(&r->batch);
    }
  for (auto& c : rp.cyl) {
    tasks.push_back(&c->load);
    tasks.push_back(&c->inverse);
  }
  tasks.push_back(&rp.rolling->table);
  tasks.push_back(&rp.rolling->exact);
  Floor* fl = &rp.floor;
  rp.floor_t = Timed(
      "floor", [fl] { fl->run(); }, static_cast<double>(fl->x.size()));
  tasks.push_back(&rp.floor_t);
  rp.reps = cx.opt.quick ? 3 : cx.opt.reps;
  cx.say("timing " + std::to_string(tasks.size()) + " passes x " + std::to_string(rp.reps) +
         " repetitions, round-robin");
  time_round_robin(tasks, rp.reps);
  rp.cs.P_ref = rp.cyl.front()->P;
  rp.cs.roots_ref = rp.cyl.front()->roots;
  rp.load_after = load_average();
  std::vector<double> ratio;
  for (const Timed* t : tasks) ratio.push_back(t->wall() / t->ns());
  rp.wall_over_cpu = median(ratio);
}

void md_header(std::ostream& md, const Options& opt, const Report& rp, double total_s) {
  md << "# adhroll: what it costs, and how close to the exact model\n\n"
     << "Written by `adhroll-report" << (opt.quick ? " --quick" : "") << " --out " << opt.out_dir
     << "` (bench/README.md) on " << tools::utc_now() << " in " << fixed(total_s, 0) << " s.\n\n"
     << "| | |\n|---|---|\n"
     << "| CPU | " << bench::cpu_model() << " (" << ::sysconf(_SC_NPROCESSORS_ONLN)
     << " logical cores, shared with other builds) |\n"
     << "| load average (1, 5, 15 min) | before " << rp.load_before << ", after " << rp.load_after << " |\n"
     << "| compiler | " << ADHROLL_BENCH_COMPILER << " |\n"
     << "| flags | `" << ADHROLL_BENCH_CXX_FLAGS << "` |\n"
     << "| adhroll | " << ADHROLL_VERSION_STRING << " |\n"
     << "| seed | " << opt.seed << " |\n"
     << "| timing | std::chrono over the whole query set, " << rp.reps
     << " repetitions round-robin over all methods, median; every sample >= 20 ms. The ns columns are this thread's "
        "CPU time "
        "(a std::chrono clock over CLOCK_THREAD_CPUTIME_ID), because other builds share the cores; wall-clock medians "
        "are "
        "listed below (median wall/CPU ratio over all passes: "
     << fixed(rp.wall_over_cpu, 2) << ") |\n\n";
}

void write_markdown(const fs::path& path, const Options& opt, const Report& rp, double total_s) {
  std::ostringstream md;
  md_header(md, opt, rp, total_s);
  // First what users compare: a contact inside LAMMPS, and the rolling resistance; then the lookups.
  md_lammps(md, rp.lammps);
  md_rolling(md, *rp.rolling, rp.floor_t.ns());
  md_speed_vs_error(md, rp);
  md_wall_clock(md, rp);
  md_query_sets(md, rp);
  md_methods(md, opt, rp);
  md_breakdown(md, rp);
  md_worst(md, rp);
  md_embedding(md, rp.embed);
  bench::md_lennard_jones(md, opt.quick, opt.seed);
  md_reading(md, rp);
  tools::write_text(path.string(), md.str());
}

int run(const Options& opt) {
  const Context cx(opt);
  Report rp;
  rp.load_before = load_average();
  fs::create_directories(opt.out_dir);
  rp.tables = make_tables(cx);
  rp.q = make_query_sets(cx);
  rp.methods = asperity_methods(cx, rp.tables, rp.q);
  rp.on_slice = slice_methods(cx, rp.tables, rp.q);
  rp.groups.push_back(make_group("asperity, all points", rp.q.all, rp.methods, true));
  rp.groups.push_back(make_group("asperity, typical points", rp.q.typical, rp.methods, false));
  rp.groups.push_back(make_group("asperity, p̄0 = 0.1 slice", rp.q.slice, rp.on_slice, true));
  rp.cs = make_cylinder_set(opt.seed + 2, opt.quick);
  rp.cyl = cylinder_methods(cx, rp.tables, rp.cs);
  rp.rolling = make_rolling(rp.tables, opt.quick);
  rp.lammps = opt.lammps.empty() ? read_lammps_results(fs::path(ADHROLL_BENCH_SOURCE_DIR) / "results" / "lammps.json",
                                                       "bench/results/lammps.json")
                                 : read_lammps_results(opt.lammps, opt.lammps);
  time_all(cx, rp);
  rp.embed = embed_rows(cx);
  cx.say("errors");
  collect_rows(rp);
  const fs::path dat = fs::path(opt.out_dir) / "speed_vs_error.dat", png = fs::path(opt.out_dir) / "speed_vs_error.png";
  write_plot_data(dat, rp);
  rp.plot_note = plot(cx, rp, dat, png);
  const fs::path report = fs::path(opt.out_dir) / "REPORT.md";
  write_markdown(report, opt, rp, cx.seconds());
  cx.say("wrote " + report.string() + (rp.plot_note.empty() ? " and " + png.string() : ""));
  return rp.plot_note.empty() || !opt.plot ? 0 : 1;
}

const char* const kDescription =
    "adhroll-report " ADHROLL_VERSION_STRING
    ": the speed-versus-error report. Leads with the cost per LAMMPS contact-step against JKR and DMT (from "
    "--lammps FILE) and the rolling resistance against the load; then sets every method (the exact model, "
    "adhroll's table at several resolutions, Boost.Math pchip, a naive bilinear table, and Fig. 4's cylinder) against "
    "the exact model over one seeded random query set, and writes DIR/REPORT.md, DIR/speed_vs_error.dat and "
    "DIR/speed_vs_error.png (gnuplot, bench/speed_vs_error.gp). Errors are normalized (q by max(|q|, F), a by "
    "max(a, L)); times are CPU-time medians in ns per call. Progress goes to stderr. About 15 s (--quick: 2 s).";

const char* const kFooter =
    "Exit status: 0 written; 1 a usage error, a failed table generation or a failed plot.\n"
    "Examples:\n"
    "  adhroll-report --out bench/results\n"
    "  adhroll-report --quick --no-plot --out /tmp/report";

/// Parses the command line into `o`; false (after printing help or the version) when there is nothing to run.
bool parse(int argc, char** argv, Options& o) {
  CLI::App app(kDescription, "adhroll-report");
  tools::add_help_and_version(app, ADHROLL_VERSION_STRING);
  app.footer(kFooter);
  app.add_option("--out", o.out_dir, "the directory to write into (created if missing)")->type_name("DIR")->required();
  app.add_flag("--quick", o.quick,
               "a small run (one generated table, 40 materials, 3 repetitions): the ctest smoke test");
  bool no_plot = false;
  app.add_flag("--no-plot", no_plot, "write no PNG (gnuplot is not run)");
  app.add_option("--seed", o.seed, "the query sets' random seed (default: 5)")->type_name("N");
  app.add_option("--reps", o.reps, "timing repetitions per pass, in [1, 100] (default: 7; --quick: 3)")
      ->check(CLI::Range(1, 100))
      ->type_name("N");
  app.add_option("--generator", o.generator,
                 "the adhroll-generate to make the tables with (default: the one beside "
                 "this program)")
      ->type_name("PATH");
  app.add_option("--lammps", o.lammps,
                 "the LAMMPS benchmark's results, read for the report's first section (default: "
                 "bench/results/lammps.json in the source tree)")
      ->type_name("FILE");
  if (!tools::parse_command_line(app, argc, argv)) return false;
  o.plot = !no_plot;
  return true;
}

}  // namespace
}  // namespace adhroll::report

int main(int argc, char** argv) {
  using namespace adhroll::report;
  Options opt;
  return adhroll::tools::tool_main(
      "adhroll-report", [&] { return parse(argc, argv, opt); }, [&] { return run(opt); });
}
