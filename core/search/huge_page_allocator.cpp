#include "core/search/huge_page_allocator.hpp"

#include <cstdint>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lockstep::core::search {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

std::size_t rounded(std::size_t bytes) {
  return (bytes + kHuge - 1) / kHuge * kHuge;
}

constexpr std::size_t kMaxKeptBlocks = 64;
constexpr std::size_t kMaxKeptBytes = std::size_t{64} << 20;

struct Block {
  void* p;
  std::size_t bytes;
};

// Set once the thread's kept blocks are destroyed; blocks freed later go straight back.
thread_local bool keptGone = false;

// The blocks a thread freed, oldest first.
struct Kept {
  std::vector<Block> blocks;
  std::size_t bytes = 0;

  Kept() { blocks.reserve(kMaxKeptBlocks); }
  ~Kept() {
    for (const Block& b : blocks) ::operator delete(b.p);
    keptGone = true;
  }
};

Kept& kept() {
  thread_local Kept k;
  return k;
}

}  // namespace

void* allocateBlock(std::size_t bytes) {
  if (!keptGone) {
    Kept& k = kept();
    for (std::size_t i = k.blocks.size(); i-- > 0;) {
      if (k.blocks[i].bytes != bytes) continue;
      void* p = k.blocks[i].p;
      k.blocks.erase(k.blocks.begin() + static_cast<std::ptrdiff_t>(i));
      k.bytes -= bytes;
      return p;
    }
  }
  return ::operator new(bytes);
}

void freeBlock(void* p, std::size_t bytes) noexcept {
  if (keptGone) {
    ::operator delete(p);
    return;
  }
  Kept& k = kept();
  while (!k.blocks.empty() &&
         (k.blocks.size() >= kMaxKeptBlocks || k.bytes + bytes > kMaxKeptBytes)) {
    ::operator delete(k.blocks.front().p);
    k.bytes -= k.blocks.front().bytes;
    k.blocks.erase(k.blocks.begin());
  }
  k.blocks.push_back({p, bytes});  // within the reserved capacity: does not allocate
  k.bytes += bytes;
}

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
