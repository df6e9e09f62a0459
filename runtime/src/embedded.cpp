// The default table compiled into the library as an HDF5 file image (embedded.S, made by the build
// from tables/default.h5), opened with H5LTopen_file_image: the runtime needs no file on disk, and its large
// datasets are read where they lie in the library's read-only data, never copied.
#include <cstddef>
#include <mutex>

#include "adhroll/detail/check.hpp"
#include "adhroll/table.hpp"

extern "C" {
extern const unsigned char adhroll_default_table_begin[];
extern const unsigned char adhroll_default_table_end[];
}

namespace adhroll {

AsperityTable AsperityTable::embedded() {
  // Loaded once (thread-safe static initialisation); every caller shares the immutable data.
  static const AsperityTable table = [] {
    const std::size_t n = static_cast<std::size_t>(adhroll_default_table_end - adhroll_default_table_begin);
    if (n == 0)
      detail::fail(ErrorKind::bad_table,
                   "embedded:default: this build embeds no table (tables/default.h5 was missing at configure time)");
    return AsperityTable::from_persistent_image(adhroll_default_table_begin, n, "embedded:default");
  }();
  return table;
}

}  // namespace adhroll
