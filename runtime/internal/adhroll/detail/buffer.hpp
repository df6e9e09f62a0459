// DoubleArray: the storage of a table's large arrays (the family's octave coefficients, the layout of queries
// without binding, a bound material's cells). Unlike a std::vector<double>, it does not zero-fill memory that is
// about to be written: on a machine where a page fault is expensive, filling a fresh 7 MB buffer with zeros costs
// as much as the write that follows. It either owns its memory, or views memory that outlives it (a dataset read
// in place from the embedded table's image, which lives as long as the program).
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

namespace adhroll::detail {

class DoubleArray {
 public:
  DoubleArray() = default;
  /// n doubles, owned, not initialised: the caller writes every one before reading it.
  explicit DoubleArray(std::size_t n);
  /// A view of n doubles at p, which must outlive every copy of the view.
  static DoubleArray view(const double* p, std::size_t n) noexcept;

  DoubleArray(const DoubleArray& o);
  DoubleArray& operator=(const DoubleArray& o);
  DoubleArray(DoubleArray&& o) noexcept : owned_(std::move(o.owned_)), data_(o.data_), size_(o.size_) {
    o.data_ = nullptr;
    o.size_ = 0;
  }
  DoubleArray& operator=(DoubleArray&& o) noexcept {
    if (this == &o) return *this;
    owned_ = std::move(o.owned_);
    data_ = o.data_;
    size_ = o.size_;
    o.data_ = nullptr;
    o.size_ = 0;
    return *this;
  }

  /// n copies of v (owned).
  void assign(std::size_t n, double v);

  std::size_t size() const noexcept { return size_; }
  bool empty() const noexcept { return size_ == 0; }
  /// True when the array views memory it does not own (read in place).
  bool is_view() const noexcept { return data_ != nullptr && !owned_; }
  const double* data() const noexcept { return data_; }
  /// The owned storage, to write (null for a view, which is read-only).
  double* mutable_data() noexcept { return owned_.get(); }
  const double& operator[](std::size_t i) const noexcept { return data_[i]; }
  const double* begin() const noexcept { return data_; }
  const double* end() const noexcept { return data_ + size_; }
  std::vector<double> to_vector() const { return std::vector<double>(begin(), end()); }

 private:
  struct Free {
    void operator()(double* p) const noexcept;
  };
  std::unique_ptr<double[], Free> owned_;
  const double* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace adhroll::detail
