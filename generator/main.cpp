// adhroll-generate [--spec FILE] --out FILE [--threads N]   |   adhroll-generate [--spec FILE] --print-spec
// Builds the asperity tables from the exact model, verifies them, and writes them atomically:
// a temporary file in the target directory, renamed over --out only when complete.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

#include "adhroll/detail/check.hpp"
#include "build.hpp"
#include "table_data.hpp"

namespace {

std::string g_tmp;  // the temporary file, removed on SIGINT/SIGTERM

extern "C" void on_signal(int sig) {
  if (!g_tmp.empty()) ::unlink(g_tmp.c_str());
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) adhroll::detail::fail(adhroll::ErrorKind::bad_argument, "--spec " + path + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

int usage(const std::string& msg) {
  std::cerr << "adhroll-generate: error: " << msg << "\nusage: adhroll-generate [--spec FILE] --out FILE [--threads N]\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace adhroll;
  std::string spec_path, out;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(std::string(flag) + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--spec") spec_path = value("--spec");
      else if (a == "--out") out = value("--out");
      else if (a == "--threads") {
        const std::string v = value("--threads");
        char* end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (*end != '\0' || n < 1 || n > 256) return usage("--threads = '" + v + "' must be a whole number in [1, 256]");
        threads = static_cast<int>(n);
      } else if (a == "--print-spec") {
        // The canonical text of the spec that would be used (the default, or --spec's).
        std::cout << (spec_path.empty() ? gen::Spec{} : gen::parse_spec(read_file(spec_path), spec_path)).canonical();
        return 0;
      } else if (a == "--help" || a == "-h") {
        std::cout << "usage: adhroll-generate [--spec FILE] --out FILE [--threads N]\n       adhroll-generate [--spec FILE] --print-spec\n";
        return 0;
      } else return usage("unknown argument '" + a + "'");
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }
  if (out.empty()) return usage("missing --out FILE");

  try {
    const gen::Spec spec = spec_path.empty() ? gen::Spec{} : gen::parse_spec(read_file(spec_path), spec_path);
    const auto t0 = std::chrono::steady_clock::now();
    const gen::Progress progress = [](const std::string& stage, std::size_t done, std::size_t total) {
      static std::mutex m;
      std::lock_guard<std::mutex> lock(m);
      // About 10 lines per stage, whatever the size (the order of completion varies by thread).
      const std::size_t step = std::max<std::size_t>(1, total / 10);
      if (done % step == 0 || done == total)
        std::fprintf(stderr, "adhroll-generate: %-7s %zu/%zu\n", stage.c_str(), done, total);
    };
    const detail::CurveFamily fam = gen::build_family(spec, threads, progress);
    const gen::GridScalars grid = gen::build_grid(spec, threads, progress);
    const gen::VerifyReport rep = gen::verify_family(fam, threads, spec.verify_tolerance, progress);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "adhroll-generate: %s; %.1f s on %d threads\n", gen::summary(fam, rep).c_str(), secs, threads);

    // Atomic write: temporary file beside --out, renamed when complete.
    const std::size_t slash = out.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : out.substr(0, slash);
    g_tmp = dir + "/.adhroll-generate." + std::to_string(::getpid()) + ".tmp";
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    {
      h5::File f = h5::File::create(g_tmp);
      detail::GridDatasets g{grid.gamma_bar, grid.p0_bar, grid.lambda, grid.c_r, grid.c_l, grid.dw, grid.pull_off, grid.c_contact};
      detail::write_table(f, fam, g, spec.canonical(), utc_now(), spec.c_max_over_rho);
    }
    // Re-open and validate what was written, exactly as the runtime will.
    (void)detail::load_table(h5::File::open_read(g_tmp));
    if (std::rename(g_tmp.c_str(), out.c_str()) != 0) {
      ::unlink(g_tmp.c_str());
      throw Error(ErrorKind::bad_argument, "--out " + out + ": cannot rename the finished table into place");
    }
    g_tmp.clear();
    std::fprintf(stderr, "adhroll-generate: wrote %s\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    if (!g_tmp.empty()) ::unlink(g_tmp.c_str());
    std::cerr << "adhroll-generate: error: " << e.what() << '\n';
    return 1;
  }
}
