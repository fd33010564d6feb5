#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include "core/search/huge_page_allocator.hpp"

namespace lockstep::core::search {

/// Uninitialized storage for trivially copyable elements that grows on request; its owner
/// tracks how many elements are in use, and new elements are written once instead of zeroed
/// first. Given a limit (setLimit), an array that outgrows 2 MiB moves once into reserved
/// address space for the limit and never copies again: pages are only backed when touched.
/// Without a limit, or where address space cannot be reserved, growing copies the first
/// `used` elements into a new block.
template <class T>
class GrowArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  GrowArray() = default;
  GrowArray(const GrowArray&) = delete;
  GrowArray& operator=(const GrowArray&) = delete;
  GrowArray(GrowArray&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)),
        capacity_(std::exchange(o.capacity_, 0)),
        limit_(std::exchange(o.limit_, 0)),
        reserved_(std::exchange(o.reserved_, 0)) {}
  GrowArray& operator=(GrowArray&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      capacity_ = std::exchange(o.capacity_, 0);
      limit_ = std::exchange(o.limit_, 0);
      reserved_ = std::exchange(o.reserved_, 0);
    }
    return *this;
  }
  ~GrowArray() { release(); }

  /// The most elements this array will ever be asked to hold (0: unknown).
  void setLimit(std::size_t elements) { limit_ = elements; }

  /// Makes room for at least `n` elements, keeping the first `used`. On the heap the array
  /// grows by at least half its size (less slack than doubling); in reserved address space,
  /// by whole huge pages.
  void reserve(std::size_t n, std::size_t used) {
    if (n <= capacity_) return;
    const std::size_t want = n;
    if (reserved_ == 0) {
      n = std::max(n, capacity_ + capacity_ / 2 + 1024 / sizeof(T));
      if (limit_ != 0) n = std::min(n, std::max(want, limit_));
    }
    if (reserved_ != 0 && n * sizeof(T) <= reserved_) {
      capacity_ = backed(n);
      return;
    }
    if (reserved_ == 0 && limit_ >= want && n * sizeof(T) >= HugePageAllocator<T>::kHuge) {
      const std::size_t bytes = limit_ * sizeof(T);
      if (void* p = reserveAddressSpace(bytes)) {
        if (used) std::memcpy(p, data_, used * sizeof(T));
        release();
        data_ = static_cast<T*>(p);
        reserved_ = bytes;
        capacity_ = backed(n);
        return;
      }
    }
    T* fresh = HugePageAllocator<T>().allocate(n);
    if (used) std::memcpy(fresh, data_, used * sizeof(T));
    release();
    data_ = fresh;
    capacity_ = n;
  }

  [[nodiscard]] T* data() { return data_; }
  [[nodiscard]] const T* data() const { return data_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  /// Elements there is room for (in reserved address space: as far as the huge pages that
  /// hold the first `n` asked for reach).
  [[nodiscard]] std::size_t capacity() const { return capacity_; }

 private:
  // Elements in whole huge pages covering n elements, within the reservation.
  [[nodiscard]] std::size_t backed(std::size_t n) const {
    constexpr std::size_t kPage = HugePageAllocator<T>::kHuge;
    const std::size_t bytes = std::min((n * sizeof(T) + kPage - 1) / kPage * kPage, reserved_);
    return std::max(n, bytes / sizeof(T));
  }

  void release() {
    if (data_ && reserved_)
      releaseAddressSpace(data_, reserved_);
    else if (data_)
      HugePageAllocator<T>().deallocate(data_, capacity_);
    data_ = nullptr;
    capacity_ = 0;
    reserved_ = 0;
  }

  T* data_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t limit_ = 0;
  std::size_t reserved_ = 0;  // bytes of reserved address space, 0 when on the heap
};

}  // namespace lockstep::core::search
