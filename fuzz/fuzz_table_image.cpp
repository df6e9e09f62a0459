// libFuzzer target: arbitrary bytes as an HDF5 table file image, through TableSet::from_image (the
// path the embedded default table takes). A table that loads is also bound and evaluated.
//
// Expected: adhroll::Error (any kind) or success. A bug: any other exception (uncaught, so libFuzzer
// reports it), a crash or sanitizer report, or a loaded table that evaluates to a non-finite number
// (the error policy: no silent NaN).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "adhroll/error.hpp"
#include "adhroll/table.hpp"

namespace {

[[noreturn]] void bug(const char* what, double v) {
  std::fprintf(stderr, "fuzz_table_image: BUG: %s (%.17g)\n", what, v);
  std::abort();
}

// ADHROLL_FUZZ_KNOWN_NONFINITE=1: a non-finite result from a loaded table is a known finding
// (fuzz/README.md); count it instead of stopping, so that a long run can look for other bugs.
const bool g_known_nonfinite = [] {
  const char* e = std::getenv("ADHROLL_FUZZ_KNOWN_NONFINITE");
  return e != nullptr && *e == '1';
}();
long g_nonfinite = 0;

void nonfinite(double v) {
  if (!g_known_nonfinite) bug("a loaded table evaluated to a non-finite value", v);
  if (++g_nonfinite == 1 || g_nonfinite % 1000 == 0)
    std::fprintf(stderr, "fuzz_table_image: known finding: non-finite value from a loaded table (%ld so far)\n", g_nonfinite);
}

void exercise(const adhroll::TableSet& t) {
  const adhroll::TableDomain& d = t.domain();
  // A few materials inside the domain: the corners and the geometric centre.
  const double gs[3] = {d.gamma_bar_min, std::sqrt(d.gamma_bar_min * d.gamma_bar_max), d.gamma_bar_max};
  const double ps[3] = {d.p0_bar_min, std::sqrt(d.p0_bar_min * d.p0_bar_max), d.p0_bar_max};
  for (double g : gs)
    for (double p : ps) {
      try {
        const adhroll::Asperity a = t.asperity(g, p);
        for (double x : {-2.0, -1.0, -0.5, 0.0, 0.01, 0.3, 1.0, 3.0, 10.0}) {
          const double c = x < 0 ? x * g : x * d.c_max_over_rho / 10.0;
          const adhroll::AsperityState r = a.approach(c), l = a.withdrawal(c);
          for (double v : {r.q_over_Estar_rho2, r.a_over_rho, l.q_over_Estar_rho2, l.a_over_rho})
            if (!std::isfinite(v)) {
              nonfinite(v);
              return;
            }
        }
      } catch (const adhroll::Error&) {
        // A parameter the table cannot serve: reported as an error, which is the policy.
      }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const adhroll::TableSet t = adhroll::TableSet::from_image(data, size, "fuzz:image");
    exercise(t);
  } catch (const adhroll::Error& e) {
    if (e.kind() != adhroll::ErrorKind::bad_table && e.kind() != adhroll::ErrorKind::internal)
      bug("from_image raised an error that is neither bad_table nor internal", static_cast<double>(e.kind()));
  }
  return 0;
}
