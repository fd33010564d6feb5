#pragma once

#include <cstddef>
#include <cstring>
#include <type_traits>
#include <utility>

#include "core/search/huge_page_allocator.hpp"

namespace lockstep::core::search {

/// Uninitialized storage for trivially copyable elements that grows on request; its owner
/// tracks how many elements are in use. Growing copies the first `used` elements into a new
/// block, and new elements are written once instead of zeroed first.
template <class T>
class GrowArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  GrowArray() = default;
  GrowArray(const GrowArray&) = delete;
  GrowArray& operator=(const GrowArray&) = delete;
  GrowArray(GrowArray&& o) noexcept
      : data_(std::exchange(o.data_, nullptr)), capacity_(std::exchange(o.capacity_, 0)) {}
  GrowArray& operator=(GrowArray&& o) noexcept {
    if (this != &o) {
      release();
      data_ = std::exchange(o.data_, nullptr);
      capacity_ = std::exchange(o.capacity_, 0);
    }
    return *this;
  }
  ~GrowArray() { release(); }

  /// Makes room for `n` elements, keeping the first `used`.
  void reserve(std::size_t n, std::size_t used) {
    if (n <= capacity_) return;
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
  [[nodiscard]] std::size_t capacity() const { return capacity_; }

 private:
  void release() {
    if (data_) HugePageAllocator<T>().deallocate(data_, capacity_);
    data_ = nullptr;
    capacity_ = 0;
  }

  T* data_ = nullptr;
  std::size_t capacity_ = 0;
};

}  // namespace lockstep::core::search
