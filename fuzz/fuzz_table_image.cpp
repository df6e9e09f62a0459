// libFuzzer target: arbitrary bytes as an HDF5 table file image, through AsperityTable::from_image (the
// path the embedded default table takes). A table that loads is also bound and evaluated
// (entry_points.hpp, shared with the Catch2 replay of saved findings).
//
// Expected: adhroll::Error, or a table whose evaluations are all finite. A bug: any other exception
// (uncaught, so libFuzzer reports it), a crash or sanitizer report, or a loaded table that evaluates to
// a non-finite number (the error policy: no silent NaN).
//
// ADHROLL_FUZZ_KNOWN_NONFINITE=1 counts the non-finite finding instead of stopping (it is known and
// saved in fuzz/regressions/table_image/), so that a long run can look for other bugs.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "entry_points.hpp"

namespace {
const bool g_known_nonfinite = [] {
  const char* e = std::getenv("ADHROLL_FUZZ_KNOWN_NONFINITE");
  return e != nullptr && *e == '1';
}();
long g_nonfinite = 0;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const adhroll::fuzz::TableOutcome o = adhroll::fuzz::load_and_evaluate(data, size);
  if (!o.loaded && o.kind != adhroll::ErrorKind::bad_table) {
    std::fprintf(stderr, "fuzz_table_image: BUG: a rejected image raised ErrorKind %d, not bad_table\n",
                 static_cast<int>(o.kind));
    std::abort();
  }
  if (o.non_finite) {
    if (!g_known_nonfinite) {
      std::fprintf(stderr, "fuzz_table_image: BUG: a loaded table evaluated to %.17g at %s\n", o.value,
                   o.where.c_str());
      std::abort();
    }
    if (++g_nonfinite == 1 || g_nonfinite % 1000 == 0)
      std::fprintf(stderr, "fuzz_table_image: known finding: a loaded table evaluated to %g (%ld so far)\n", o.value,
                   g_nonfinite);
  }
  return 0;
}
