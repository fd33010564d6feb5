#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lockstep::core::search {

/// Reserves `bytes` of address space (rounded up to 2 MiB, aligned to 2 MiB, marked for huge
/// pages) whose pages are backed only when first touched; null where that is not possible.
void* reserveAddressSpace(std::size_t bytes) noexcept;
/// Returns address space from reserveAddressSpace (with the same `bytes`).
void releaseAddressSpace(void* p, std::size_t bytes) noexcept;

/// A block of `bytes` (at least 4 KiB, less than 2 MiB) for a search array, preferably one
/// the calling thread freed before with the same size. Searches run one after another grow
/// their arrays through the same sizes; reusing the blocks spares the system allocator handing
/// the memory back to the kernel and faulting it in again, which costs more than the search
/// itself on small problems. A thread keeps at most 64 blocks and 64 MiB.
void* allocateBlock(std::size_t bytes);
/// Returns a block from allocateBlock (with the same `bytes`).
void freeBlock(void* p, std::size_t bytes) noexcept;

/// Allocator for the search's large, randomly accessed arrays. Blocks of 2 MiB and more are
/// aligned to 2 MiB and, on Linux, marked for transparent huge pages: hash-table probes then
/// miss the TLB far less often and first touches fault once per 2 MiB instead of per 4 KiB.
/// Blocks from 4 KiB to 2 MiB come from allocateBlock (kept and reused per thread), smaller
/// ones from operator new.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHuge = std::size_t{2} << 20;
  static constexpr std::size_t kBlock = std::size_t{4} << 10;

  HugePageAllocator() = default;
  template <class U>
  constexpr HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHuge)
      return static_cast<T*>(bytes >= kBlock ? allocateBlock(bytes) : ::operator new(bytes));
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, rounded);
    if (!p) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    ::madvise(p, rounded, MADV_HUGEPAGE);
#endif
    return static_cast<T*>(p);
  }

  void deallocate(T* p, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kHuge)
      std::free(p);
    else if (bytes >= kBlock)
      freeBlock(p, bytes);
    else
      ::operator delete(p);
  }

  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace lockstep::core::search
