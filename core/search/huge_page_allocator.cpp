#include "core/search/huge_page_allocator.hpp"

#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lockstep::core::search {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

std::size_t rounded(std::size_t bytes) {
  return (bytes + kHuge - 1) / kHuge * kHuge;
}

}  // namespace

void* reserveAddressSpace(std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MAP_NORESERVE)
  const std::size_t size = rounded(bytes);
  // Map one huge page more than needed and trim both ends to 2 MiB alignment.
  void* raw = ::mmap(nullptr, size + kHuge, PROT_READ | PROT_WRITE,
                     MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (raw == MAP_FAILED) return nullptr;
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (start + kHuge - 1) / kHuge * kHuge;
  if (aligned > start) ::munmap(raw, aligned - start);
  const std::uintptr_t end = start + size + kHuge;
  if (end > aligned + size) ::munmap(reinterpret_cast<void*>(aligned + size), end - aligned - size);
  void* p = reinterpret_cast<void*>(aligned);
#if defined(MADV_HUGEPAGE)
  ::madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
#else
  (void)bytes;
  return nullptr;
#endif
}

void releaseAddressSpace(void* p, std::size_t bytes) noexcept {
#if defined(__linux__) && defined(MAP_NORESERVE)
  ::munmap(p, rounded(bytes));
#else
  (void)p;
  (void)bytes;
#endif
}

}  // namespace lockstep::core::search
