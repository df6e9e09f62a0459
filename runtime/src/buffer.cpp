#include "adhroll/detail/buffer.hpp"

#include <algorithm>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace adhroll::detail {

namespace {

// Buffers from 2 MB up are allocated on 2 MB boundaries and marked for transparent huge pages where the kernel
// offers them (Linux, madvise mode): a few faults of 2 MB instead of one per 4 KB page. Smaller ones are plain.
constexpr std::size_t kHugePage = std::size_t(1) << 21;

double* allocate(std::size_t bytes) {
  void* p = nullptr;
  if (bytes >= kHugePage) {
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    p = std::aligned_alloc(kHugePage, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p) (void)madvise(p, rounded, MADV_HUGEPAGE);  // advice only: without it the pages are small
#endif
  } else {
    p = std::malloc(std::max<std::size_t>(bytes, 1));
  }
  if (!p) throw std::bad_alloc();
  return static_cast<double*>(p);
}

}  // namespace

void DoubleArray::Free::operator()(double* p) const noexcept { std::free(p); }

DoubleArray::DoubleArray(std::size_t n) : owned_(allocate(n * sizeof(double))), data_(owned_.get()), size_(n) {}

DoubleArray DoubleArray::view(const double* p, std::size_t n) noexcept {
  DoubleArray a;
  a.data_ = p;
  a.size_ = n;
  return a;
}

DoubleArray::DoubleArray(const DoubleArray& o) {
  if (o.is_view()) {
    data_ = o.data_;
    size_ = o.size_;
    return;
  }
  if (o.size_ == 0) return;
  DoubleArray c(o.size_);
  std::copy(o.begin(), o.end(), c.mutable_data());
  *this = std::move(c);
}

DoubleArray& DoubleArray::operator=(const DoubleArray& o) {
  if (this != &o) *this = DoubleArray(o);
  return *this;
}

void DoubleArray::assign(std::size_t n, double v) {
  DoubleArray a(n);
  std::fill(a.mutable_data(), a.mutable_data() + n, v);
  *this = std::move(a);
}

}  // namespace adhroll::detail
