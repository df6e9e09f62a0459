// adhroll-generate: builds the asperity tables from the exact model, verifies them, and writes them
// atomically: a temporary file in the target directory, renamed over --out only when complete and
// re-read. `adhroll-generate --help` lists the flags; tables/README.md documents specs and the schema.
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "adhroll/version.hpp"
#include "adhroll_tools/command_line.hpp"
#include "adhroll_tools/files.hpp"
#include "adhroll_tools/io_error.hpp"
#include "adhroll_tools/time.hpp"
#include "build.hpp"
#include "lj_build.hpp"
#include "second_opinion.hpp"
#include "table_data.hpp"

namespace {

using namespace adhroll;

std::string g_tmp;  // the temporary file, removed on SIGINT/SIGTERM

extern "C" void on_signal(int sig) {
  if (!g_tmp.empty()) ::unlink(g_tmp.c_str());
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

struct Options {
  std::string spec_path, out;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool print_spec = false;
};

const char* const kDescription =
    "adhroll-generate " ADHROLL_VERSION_STRING
    ": builds an asperity table (HDF5) from the exact Maugis-Dugdale "
    "model, spot-checks it against the model, and writes it atomically (a temporary file beside --out, renamed "
    "into place when complete and re-read). Progress goes to stderr. A table that fails a check is never written.";

const char* const kFooter =
    "Exit status: 0 written (or printed); 1 a usage error, a bad spec, a failed check or a write failure "
    "(nothing is left at --out).\n"
    "Examples:\n"
    "  adhroll-generate --out tables/default.h5\n"
    "  adhroll-generate --spec coarse.spec --out coarse.h5 --threads 2\n"
    "  adhroll-generate --spec coarse.spec --print-spec";

/// Parses the command line; returns false (after printing help or the version) when there is nothing to build.
bool parse(int argc, char** argv, Options& o) {
  CLI::App app(kDescription, "adhroll-generate");
  tools::add_help_and_version(app, ADHROLL_VERSION_STRING);
  app.footer(kFooter);
  app.add_option("--spec", o.spec_path,
                 "the table to build, as 'key = value' lines (tables/README.md lists the keys, their ranges and "
                 "defaults; --print-spec without --spec prints the defaults); default: the default table's spec")
      ->type_name("FILE");
  app.add_option("--out", o.out, "the table file to write (required unless --print-spec)")->type_name("FILE");
  app.add_option("--threads", o.threads,
                 "worker threads, in [1, 256] (default: the hardware's, here " + std::to_string(o.threads) +
                     "); the table does not depend on it")
      ->check(CLI::Range(1, 256))
      ->type_name("N");
  app.add_flag("--print-spec", o.print_spec,
               "print the canonical text of the spec that would be "
               "used (the default, or --spec's) and exit");
  if (!tools::parse_command_line(app, argc, argv)) return false;
  if (!o.print_spec && o.out.empty()) throw Error(ErrorKind::bad_argument, "missing --out FILE");
  return true;
}

std::string read_spec_text(const std::string& path) {
  if (path.empty()) return std::string();
  try {
    return tools::read_text(path);
  } catch (const tools::IoError& e) {
    throw tools::IoError(std::string("--spec ") + e.what());
  }
}

/// About 10 lines per stage on stderr, whatever the size (the order of completion varies by thread).
void show_progress(const std::string& stage, std::size_t done, std::size_t total) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  const std::size_t step = std::max<std::size_t>(1, total / 10);
  if (done % step == 0 || done == total)
    std::fprintf(stderr, "adhroll-generate: %-7s %zu/%zu\n", stage.c_str(), done, total);
}

/// Writes the table (write(file)) into a temporary file beside `out`, re-reads and validates it as the runtime will
/// (check(file)), then renames it over `out`. SIGINT and SIGTERM remove the temporary file.
template <class Write, class Check>
void write_atomically(const std::string& out, Write write, Check check) {
  const std::size_t slash = out.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : out.substr(0, slash);
  g_tmp = dir + "/.adhroll-generate." + std::to_string(::getpid()) + ".tmp";
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  {
    h5::File f = h5::File::create(g_tmp);
    write(f);
  }
  check(h5::File::open_read(g_tmp));
  if (std::rename(g_tmp.c_str(), out.c_str()) != 0)
    throw tools::IoError("--out " + out + ": cannot rename the finished table into place");
  g_tmp.clear();
}

/// The Lennard-Jones table (a `law = lj` spec): the family from one exact curve per node, spot-checked.
int generate_lj(const Options& o, const std::string& text) {
  const gen::LJSpec spec = gen::parse_lj_spec(text, o.spec_path);
  if (o.print_spec) {
    std::cout << spec.canonical();
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  detail::lj::Family fam;
  detail::lj::NodeScalars nodes;
  gen::build_lj_family(spec, o.threads, show_progress, fam, nodes);
  const gen::LJVerifyReport rep = gen::verify_lj_family(spec, fam, o.threads, show_progress);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "adhroll-generate: %s; %.1f s on %d threads\n", gen::lj_summary(fam, rep).c_str(), secs,
               o.threads);
  write_atomically(
      o.out, [&](h5::File& f) { detail::lj::write_table(f, fam, nodes, spec.canonical(), tools::utc_now()); },
      [](const h5::File& f) { (void)detail::lj::load_table(f); });
  std::fprintf(stderr, "adhroll-generate: wrote %s\n", o.out.c_str());
  return 0;
}

int generate(const Options& o) {
  const std::string text = read_spec_text(o.spec_path);
  if (gen::is_lj_spec(text)) return generate_lj(o, text);
  const gen::Spec spec = o.spec_path.empty() ? gen::Spec{} : gen::parse_spec(text, o.spec_path);
  if (o.print_spec) {
    std::cout << spec.canonical();
    return 0;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const detail::CurveFamily fam = gen::build_family(spec, o.threads, show_progress);
  const gen::GridScalars grid = gen::build_grid(spec, o.threads, show_progress);
  const gen::VerifyReport rep = gen::verify_family(fam, o.threads, spec.verify_tolerance, show_progress);
  const gen::SecondOpinionReport gsl = gen::check_grid_second_opinion(grid, o.threads);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "adhroll-generate: %s; %.1f s on %d threads\n", gen::summary(fam, rep).c_str(), secs, o.threads);
  std::fprintf(stderr,
               "adhroll-generate: GSL's second opinion at %ld grid points: c^l within %.1e, dw %.1e, pull-off %.1e "
               "(relative)\n",
               gsl.checks, gsl.c_l, gsl.dw, gsl.pull_off);
  write_atomically(
      o.out,
      [&](h5::File& f) {
        detail::GridDatasets g{grid.gamma_bar, grid.p0_bar, grid.lambda,   grid.c_r,
                               grid.c_l,       grid.dw,     grid.pull_off, grid.c_contact};
        detail::write_table(f, fam, g, spec.canonical(), tools::utc_now(), spec.c_max_over_rho);
      },
      [](const h5::File& f) { (void)detail::load_table(f); });
  std::fprintf(stderr, "adhroll-generate: wrote %s\n", o.out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  return tools::tool_main(
      "adhroll-generate", [&] { return parse(argc, argv, o); },
      [&] {
        try {
          return generate(o);
        } catch (...) {
          if (!g_tmp.empty()) ::unlink(g_tmp.c_str());
          throw;
        }
      });
}
