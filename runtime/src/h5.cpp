#include "h5.hpp"

#include <hdf5_hl.h>
#include <xxhash.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <mutex>

#include "adhroll/detail/check.hpp"
#include "adhroll/detail/schema.hpp"

namespace adhroll::h5 {

namespace {
// HDF5 prints its error stack by default; adhroll reports errors as exceptions instead. The thread-safe
// HDF5 keeps one error stack (and its auto-print setting) per thread, so each thread turns it off.
void silence_hdf5() {
  thread_local bool silenced = false;
  if (!silenced) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    silenced = true;
  }
}
// The checksums hash the values as little-endian bytes, which is the memory layout on this host.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "adhroll's table checksums assume a little-endian host");
}  // namespace

void File::fail(const std::string& what) const {
  H5Eclear2(H5E_DEFAULT);  // drop this thread's HDF5 error records: the exception carries the message
  detail::fail(ErrorKind::bad_table, name_ + ": " + what);
}

File File::open_read(const std::string& path) {
  silence_hdf5();
  File f;
  f.name_ = path;
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) f.fail("does not exist");
  if (S_ISDIR(st.st_mode)) f.fail("is a directory, not a table file");
  if (::access(path.c_str(), R_OK) != 0) f.fail("is not readable");
  if (H5Fis_hdf5(path.c_str()) <= 0) f.fail("is not an HDF5 file");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) f.fail("cannot be opened as an HDF5 file");
  f.file_ = Handle(id, H5Fclose);
  f.require_checksummed_format();
  return f;
}

void File::require_checksummed_format() const {
  // adhroll writes the HDF5 1.8+ file format (superblock >= 2), whose metadata carry checksums, so HDF5
  // rejects corrupt headers instead of walking them. Older files use local heaps that HDF5 1.10 can
  // follow without end when corrupt (a fuzz finding: 7.8 GB in 60 s), so they are refused up front.
  H5F_info2_t info;
  if (H5Fget_info2(file_.get(), &info) < 0) fail("cannot read the superblock");
  if (info.super.version < 2)
    fail("superblock version " + std::to_string(info.super.version) +
         " is not an adhroll table's (adhroll-generate writes version >= 2, with metadata checksums)");
}

File File::open_image(const void* data, std::size_t size, const std::string& name, ImageBytes bytes) {
  silence_hdf5();
  File f;
  f.name_ = name;
  if (data == nullptr || size == 0) f.fail("empty file image");
  // Read-only, and without a copy unless asked: HDF5 then reads the caller's bytes and never writes or frees them.
  const unsigned flags = bytes == ImageBytes::copy ? 0u : (H5LT_FILE_IMAGE_DONT_COPY | H5LT_FILE_IMAGE_DONT_RELEASE);
  const hid_t id = H5LTopen_file_image(const_cast<void*>(data), size, flags);
  if (id < 0) f.fail("is not a valid HDF5 file image");
  f.file_ = Handle(id, H5Fclose);
  f.require_checksummed_format();
  if (bytes == ImageBytes::persistent) {
    f.image_ = static_cast<const unsigned char*>(data);
    f.image_size_ = size;
  }
  return f;
}

File File::create(const std::string& path) {
  silence_hdf5();
  File f;
  f.name_ = path;
  // The 1.8+ format (superblock 2+, checksummed metadata, no local heaps): see require_checksummed_format.
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (fapl.get() < 0 || H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_LATEST) < 0)
    f.fail("cannot set the file format version");
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) f.fail("cannot be created");
  f.file_ = Handle(id, H5Fclose);
  return f;
}

bool File::exists(const std::string& path) const {
  // Check each link along the path (H5Lexists requires the parents to exist).
  std::size_t pos = 0;
  while ((pos = path.find('/', pos + 1)) != std::string::npos)
    if (H5Lexists(file_.get(), path.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(file_.get(), path.c_str(), H5P_DEFAULT) > 0;
}

Handle File::open_object(const std::string& path) const {
  if (path != "/" && !exists(path)) fail("missing object '" + path + "'");
  const hid_t id = H5Oopen(file_.get(), path.c_str(), H5P_DEFAULT);
  if (id < 0) fail("cannot open object '" + path + "'");
  return Handle(id, H5Oclose);
}

void File::verify_checksum(const std::string& name, const void* data, std::size_t bytes) const {
  // XXH3-64 of the values read, against the dataset's `xxh3_64` attribute (written by write_dataset): a
  // flipped bit anywhere in the data is an error, not a wrong number.
  const std::string stored = read_string_attr(name, detail::schema::attr_checksum);
  const std::string actual = detail::xxh3_64_hex(data, bytes);
  if (stored != actual)
    fail("dataset '" + name + "' fails its checksum (xxh3_64 stored " + stored + ", computed " + actual +
         "): the file is corrupt");
}

Array File::read_doubles(const std::string& name, bool in_place) const {
  if (!exists(name)) fail("missing dataset '" + name + "'");
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (ds.get() < 0) fail("cannot open dataset '" + name + "'");
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  // Exactly a 64-bit float: a corrupt type (e.g. a 13-gigabit "float") would make HDF5's conversion
  // allocate without bound (a fuzz finding).
  if (type.get() < 0 || H5Tget_class(type.get()) != H5T_FLOAT || H5Tget_size(type.get()) != sizeof(double) ||
      H5Tequal(type.get(), H5T_IEEE_F64LE) <= 0)
    fail("dataset '" + name + "' is not a 64-bit IEEE float dataset");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = space.get() < 0 ? -1 : H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 4) fail("dataset '" + name + "' has an unexpected rank");
  Array a;
  a.dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), a.dims.data(), nullptr);
  // At most 2^25 values (256 MB; the default table's largest dataset has 1.3 million), checked as the
  // product grows so that it cannot overflow, and never more than the bytes the dataset can hold.
  constexpr hsize_t max_values = hsize_t(1) << 25;
  hsize_t n = 1;
  for (hsize_t d : a.dims) {
    if (d == 0 || d > max_values / n) fail("dataset '" + name + "' has an unexpected size");
    n *= d;
  }
  // A corrupt header can claim far more values than the file holds: compare with the stored bytes before
  // allocating (adhroll writes every dataset in full, uncompressed, checksummed).
  if (H5Dget_storage_size(ds.get()) < n * sizeof(double))
    fail("dataset '" + name + "' claims " + std::to_string(n) + " values but stores only " +
         std::to_string(H5Dget_storage_size(ds.get())) + " bytes (corrupt or truncated file)");
  const std::size_t bytes = static_cast<std::size_t>(n) * sizeof(double);
  if (const double* p = in_place ? in_place_data(ds.get(), bytes) : nullptr) {
    a.data = detail::DoubleArray::view(p, static_cast<std::size_t>(n));
  } else {
    a.data = detail::DoubleArray(static_cast<std::size_t>(n));  // every value written by H5Dread
    if (H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data.mutable_data()) < 0)
      fail("cannot read dataset '" + name + "' (corrupt or truncated file)");
  }
  verify_checksum(name, a.data.data(), bytes);
  return a;
}

const double* File::in_place_data(hid_t ds, std::size_t bytes) const {
  // Where a dataset's values lie in a persistent image, or null: stored contiguously and unfiltered (as
  // adhroll-generate writes them) as little-endian doubles (read_doubles checked the type; so is this host), and at an
  // address inside the image that a double may be read from. HDF5 offsets are from the start of the file, which the
  // image is.
  if (!image_) return nullptr;
  Handle dcpl(H5Dget_create_plist(ds), H5Pclose);
  if (dcpl.get() < 0 || H5Pget_layout(dcpl.get()) != H5D_CONTIGUOUS || H5Pget_nfilters(dcpl.get()) != 0) return nullptr;
  const haddr_t offset = H5Dget_offset(ds);
  if (offset == HADDR_UNDEF || offset > image_size_ || bytes > image_size_ - offset) return nullptr;
  const unsigned char* p = image_ + offset;
  if (reinterpret_cast<std::uintptr_t>(p) % alignof(double) != 0) return nullptr;
  return reinterpret_cast<const double*>(p);
}

std::vector<long long> File::read_ints(const std::string& name, std::vector<hsize_t>& dims) const {
  if (!exists(name)) fail("missing dataset '" + name + "'");
  Handle ds(H5Dopen2(file_.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (ds.get() < 0) fail("cannot open dataset '" + name + "'");
  Handle type(H5Dget_type(ds.get()), H5Tclose);
  if (type.get() < 0 || H5Tget_class(type.get()) != H5T_INTEGER || H5Tget_size(type.get()) != sizeof(long long))
    fail("dataset '" + name + "' is not a 64-bit integer dataset");
  Handle space(H5Dget_space(ds.get()), H5Sclose);
  const int rank = space.get() < 0 ? -1 : H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2) fail("dataset '" + name + "' has an unexpected rank");
  dims.resize(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  hsize_t n = 1;
  for (hsize_t d : dims) {
    if (d == 0 || d > (hsize_t(1) << 20) / n) fail("dataset '" + name + "' has an unexpected size");
    n *= d;
  }
  std::vector<long long> v(static_cast<std::size_t>(n));
  if (H5Dread(ds.get(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("cannot read dataset '" + name + "'");
  verify_checksum(name, v.data(), v.size() * sizeof(long long));
  return v;
}

std::string File::read_string_attr(const std::string& object, const std::string& attr) const {
  Handle obj = open_object(object);
  if (H5Aexists(obj.get(), attr.c_str()) <= 0) fail("missing attribute '" + attr + "' on '" + object + "'");
  Handle a(H5Aopen(obj.get(), attr.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (a.get() < 0 || type.get() < 0 || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0)
    fail("attribute '" + attr + "' on '" + object + "' is not a fixed-length string");
  const std::size_t n = H5Tget_size(type.get());
  if (n == 0 || n > (1u << 20)) fail("attribute '" + attr + "' on '" + object + "' has a bad size");
  std::string s(n, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.get(), n);
  H5Tset_strpad(mem.get(), H5T_STR_NULLPAD);
  if (H5Aread(a.get(), mem.get(), s.data()) < 0) fail("cannot read attribute '" + attr + "' on '" + object + "'");
  if (auto z = s.find('\0'); z != std::string::npos) s.resize(z);
  return s;
}

template <class T>
T File::read_scalar_attr(const std::string& object, const std::string& attr, int type_class, hid_t mem_type) const {
  Handle obj = open_object(object);
  if (H5Aexists(obj.get(), attr.c_str()) <= 0) fail("missing attribute '" + attr + "' on '" + object + "'");
  Handle a(H5Aopen(obj.get(), attr.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type(H5Aget_type(a.get()), H5Tclose);
  Handle space(H5Aget_space(a.get()), H5Sclose);
  if (a.get() < 0 || type.get() < 0 || H5Tget_class(type.get()) != type_class || H5Tget_size(type.get()) != sizeof(T) ||
      H5Sget_simple_extent_npoints(space.get()) != 1)
    fail("attribute '" + attr + "' on '" + object + "' is not a scalar of the expected type");
  T v{};
  if (H5Aread(a.get(), mem_type, &v) < 0) fail("cannot read attribute '" + attr + "' on '" + object + "'");
  return v;
}

long long File::read_int_attr(const std::string& object, const std::string& attr) const {
  return read_scalar_attr<long long>(object, attr, H5T_INTEGER, H5T_NATIVE_LLONG);
}

double File::read_double_attr(const std::string& object, const std::string& attr) const {
  return read_scalar_attr<double>(object, attr, H5T_FLOAT, H5T_NATIVE_DOUBLE);
}

void File::create_group(const std::string& path) {
  Handle g(H5Gcreate2(file_.get(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (g.get() < 0) fail("cannot create group '" + path + "'");
}

void File::write_dataset(const std::string& name, const std::vector<hsize_t>& dims, hid_t file_type, hid_t mem_type,
                         const void* data, std::size_t bytes, const std::string& units, const std::string& meaning) {
  // Contiguous and unfiltered, so that reading is a copy; integrity comes from the xxh3_64 attribute
  // (XXH3 checks ~20 GB/s where HDF5's Fletcher-32 filter checked ~100-600 MB/s).
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle ds(H5Dcreate2(file_.get(), name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            H5Dclose);
  if (space.get() < 0 || ds.get() < 0) fail("cannot create dataset '" + name + "'");
  if (H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset '" + name + "'");
  write_string_attr(name, detail::schema::attr_units, units);
  write_string_attr(name, detail::schema::attr_meaning, meaning);
  write_string_attr(name, detail::schema::attr_checksum, detail::xxh3_64_hex(data, bytes));
}

namespace {
std::size_t count(const std::vector<hsize_t>& dims) {
  std::size_t n = 1;
  for (hsize_t d : dims) n *= static_cast<std::size_t>(d);
  return n;
}
}  // namespace

void File::write_doubles(const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                         const std::string& units, const std::string& meaning) {
  write_dataset(name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, count(dims) * sizeof(double), units, meaning);
}

void File::write_ints(const std::string& name, const std::vector<hsize_t>& dims, const long long* data,
                      const std::string& units, const std::string& meaning) {
  write_dataset(name, dims, H5T_STD_I64LE, H5T_NATIVE_LLONG, data, count(dims) * sizeof(long long), units, meaning);
}

void File::write_string_attr(const std::string& object, const std::string& attr, const std::string& value) {
  Handle obj = open_object(object);
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj.get(), attr.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const std::string v = value.empty() ? std::string(1, '\0') : value;
  if (a.get() < 0 || H5Awrite(a.get(), type.get(), v.data()) < 0)
    fail("cannot write attribute '" + attr + "' on '" + object + "'");
}

void File::write_int_attr(const std::string& object, const std::string& attr, long long value) {
  Handle obj = open_object(object);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj.get(), attr.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a.get() < 0 || H5Awrite(a.get(), H5T_NATIVE_LLONG, &value) < 0)
    fail("cannot write attribute '" + attr + "' on '" + object + "'");
}

void File::write_double_attr(const std::string& object, const std::string& attr, double value) {
  Handle obj = open_object(object);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle a(H5Acreate2(obj.get(), attr.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (a.get() < 0 || H5Awrite(a.get(), H5T_NATIVE_DOUBLE, &value) < 0)
    fail("cannot write attribute '" + attr + "' on '" + object + "'");
}

void File::flush() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) fail("cannot flush");
}

}  // namespace adhroll::h5

namespace adhroll::detail::schema {

std::string xxh3_64_hex(const void* data, std::size_t n) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(XXH3_64bits(data, n)));
  return b;
}

}  // namespace adhroll::detail::schema
