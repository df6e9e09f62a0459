// The thin HDF5 layer: every HDF5 C call of adhroll goes through here, and every failure becomes an
// adhroll::Error(bad_table) naming the file and the object. Internal (not installed).
#pragma once
#include <hdf5.h>

#include <cstddef>
#include <string>
#include <vector>

#include "adhroll/detail/buffer.hpp"

namespace adhroll::h5 {

/// An owned HDF5 identifier, closed with its matching H5*close.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }

 private:
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

struct Array {
  std::vector<hsize_t> dims;
  detail::DoubleArray data;
};

/// Who keeps a file image's bytes: HDF5 (a copy), the caller while the File is open, or the program (a persistent
/// image, the embedded table: its datasets can be read where they lie).
enum class ImageBytes { copy, borrowed, persistent };

/// A file opened for reading (from disk, or from an in-memory file image) or created for writing.
class File {
 public:
  static File open_read(const std::string& path);
  /// Opens a file image (HDF5 copies the bytes only for ImageBytes::copy).
  static File open_image(const void* data, std::size_t size, const std::string& name, ImageBytes bytes);
  static File create(const std::string& path);

  const std::string& name() const { return name_; }

  bool exists(const std::string& path) const;
  /// A dataset of doubles, its checksum verified. With in_place, on a persistent image, a contiguous and aligned
  /// dataset is a view of the image's bytes (no copy); otherwise, and for every other file, it is read into memory.
  Array read_doubles(const std::string& dataset, bool in_place = false) const;
  std::vector<long long> read_ints(const std::string& dataset, std::vector<hsize_t>& dims) const;
  std::string read_string_attr(const std::string& object, const std::string& attr) const;
  long long read_int_attr(const std::string& object, const std::string& attr) const;
  double read_double_attr(const std::string& object, const std::string& attr) const;

  void write_doubles(const std::string& dataset, const std::vector<hsize_t>& dims, const double* data,
                     const std::string& units, const std::string& meaning);
  void write_ints(const std::string& dataset, const std::vector<hsize_t>& dims, const long long* data,
                  const std::string& units, const std::string& meaning);
  void write_string_attr(const std::string& object, const std::string& attr, const std::string& value);
  void write_int_attr(const std::string& object, const std::string& attr, long long value);
  void write_double_attr(const std::string& object, const std::string& attr, double value);
  void create_group(const std::string& path);
  void flush();

 private:
  [[noreturn]] void fail(const std::string& what) const;
  void require_checksummed_format() const;
  template <class T>
  T read_scalar_attr(const std::string& object, const std::string& attr, int type_class, hid_t mem_type) const;
  void write_dataset(const std::string& name, const std::vector<hsize_t>& dims, hid_t file_type, hid_t mem_type,
                     const void* data, std::size_t bytes, const std::string& units, const std::string& meaning);
  void verify_checksum(const std::string& name, const void* data, std::size_t bytes) const;
  const double* in_place_data(hid_t dataset, std::size_t bytes) const;
  Handle open_object(const std::string& path) const;
  std::string name_;
  Handle file_;
  const unsigned char* image_ = nullptr;  // a persistent image's bytes, for in-place reads
  std::size_t image_size_ = 0;
};

}  // namespace adhroll::h5
