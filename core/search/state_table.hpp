#pragma once

#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/search/grow_array.hpp"
#include "core/search/huge_page_allocator.hpp"

namespace lockstep::core::search {

/// Stored joint states of one search: packed keys of a fixed number of 64-bit words, with
/// their best cost (stored next to the key: a duplicate check touches one cache line),
/// heuristic and parent link, indexed by an open-addressing hash table
/// (linear probing, power-of-two capacity, load at most 0.7, at most 2^32 slots). Indices are dense
/// and stable. The action leading to a state is not stored: it is the difference between the
/// state's key and its parent's.
class StateTable {
 public:
  static constexpr std::uint32_t kNoParent = 0xffffffffu;

  /// A table of keys of `words` words; without `withHeuristic` no heuristic is stored and
  /// h() is 0.
  explicit StateTable(std::size_t words, bool withHeuristic = true)
      : words_(words), stride_(words + 1), withH_(withHeuristic) {
    slots_.assign(std::size_t{1} << kInitialBits, kEmpty);
    setCapacityBits(kInitialBits);
  }

  /// Finds `key` (words() words) or adds it; returns its index and whether it was added.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* key) {
    return insert(key, hashOf(key));
  }

  /// The same with `h == hashOf(key)` computed beforehand.
  [[gnu::always_inline]] std::pair<std::uint32_t, bool> insert(const std::uint64_t* key,
                                                               std::uint64_t h) {
    if (count_ >= growAt_) [[unlikely]]
      grow();
    const auto tag = static_cast<std::uint32_t>(h >> 32);
    const std::uint64_t* slots = slots_.data();
    std::size_t i = tag >> shift_;
    while (true) {
      const std::uint64_t slot = slots[i];
      if (slot == kEmpty) return {add(i, tag, key), true};
      if (static_cast<std::uint32_t>(slot >> 32) == tag) {
        const auto idx = static_cast<std::uint32_t>(slot);
        if (equal(this->key(idx), key)) return {idx, false};
      }
      i = (i + 1) & mask_;
    }
  }

  /// Hash of a key; stable for the table's lifetime (independent of its capacity).
  [[nodiscard]] std::uint64_t hashOf(const std::uint64_t* key) const { return hashOf(key, words_); }
  /// The same for a key of `words` words (the table's words()).
  static std::uint64_t hashOf(const std::uint64_t* key, std::size_t words) {
    if (words == 1) return mix(key[0] ^ 0x243f6a8885a308d3ull);
    std::uint64_t h = 0x243f6a8885a308d3ull;
    for (std::size_t w = 0; w < words; ++w) h = mix(h ^ key[w]);
    return h;
  }
  /// Hints the memory system that the slot of hash `h` is about to be read.
  void prefetch(std::uint64_t h) const { prefetcher().prefetch(h); }

  /// A copy of what prefetch() reads, for tight loops; valid until the next insert.
  struct Prefetcher {
    const std::uint64_t* slots;
    unsigned shift;
    void prefetch(std::uint64_t h) const {
      __builtin_prefetch(slots + (static_cast<std::uint32_t>(h >> 32) >> shift));
    }
  };
  [[nodiscard]] Prefetcher prefetcher() const { return {slots_.data(), shift_}; }

  /// Second stage: once the slot of `h` is cached, prefetches the key and cost it points to.
  void prefetchEntry(std::uint64_t h) const {
    const std::uint64_t slot = slots_[static_cast<std::uint32_t>(h >> 32) >> shift_];
    if (slot == kEmpty) return;
    const auto idx = static_cast<std::uint32_t>(slot);
    __builtin_prefetch(keys_.data() + idx * stride_);
  }

  /// Prefetches what popping state `i` reads: its key, cost and heuristic.
  void prefetchState(std::uint32_t i) const {
    __builtin_prefetch(keys_.data() + i * stride_);
    if (withH_) __builtin_prefetch(h_.data() + i);
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] std::size_t words() const { return words_; }
  [[nodiscard]] const std::uint64_t* key(std::uint32_t i) const {
    return keys_.data() + i * stride_;
  }
  [[nodiscard]] double g(std::uint32_t i) const {
    return std::bit_cast<double>(keys_[i * stride_ + words_]);
  }
  [[nodiscard]] double h(std::uint32_t i) const {
    return withH_ ? static_cast<double>(h_[i]) : 0.0;
  }
  [[nodiscard]] std::uint32_t parent(std::uint32_t i) const { return parent_[i]; }

  void setPath(std::uint32_t i, double g, std::uint32_t parent) {
    keys_[i * stride_ + words_] = std::bit_cast<std::uint64_t>(g);
    parent_[i] = parent;
  }
  /// Heuristics are stored as float, rounded down so that they stay admissible.
  void setH(std::uint32_t i, double h) {
    assert(withH_ && "a table without heuristic");
    float f = static_cast<float>(h);
    if (static_cast<double>(f) > h) f = std::nextafter(f, 0.0f);
    h_[i] = f;
  }

  /// Bytes held (capacity, not just size).
  [[nodiscard]] std::size_t bytes() const {
    return keys_.capacity() * sizeof(std::uint64_t) + h_.capacity() * sizeof(float) +
           parent_.capacity() * sizeof(std::uint32_t) + slots_.size() * sizeof(std::uint64_t);
  }

 private:
  // A slot is (tag << 32 | index) where the tag is the hash's upper half; its home position is
  // the tag's top bits, so growing moves slots without rehashing keys and keeps their order.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr unsigned kInitialBits = 10;

  static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 32;
    x *= 0xd6e8feb86659fd93ull;
    x ^= x >> 32;
    x *= 0xd6e8feb86659fd93ull;
    x ^= x >> 32;
    return x;
  }

  void setCapacityBits(unsigned bits) {
    shift_ = 32 - bits;
    mask_ = (std::size_t{1} << bits) - 1;
    growAt_ = (std::size_t{1} << bits) / 10 * 7;
  }

  // Appends a new state for `key` in free slot i.
  [[gnu::noinline]] std::uint32_t add(std::size_t i, std::uint32_t tag, const std::uint64_t* key) {
    const std::size_t n = count_++;
    const auto idx = static_cast<std::uint32_t>(n);
    slots_[i] = (static_cast<std::uint64_t>(tag) << 32) | idx;
    // Grows by half instead of doubling: less slack in the biggest arrays.
    if (n == capacity_) reserve(n + n / 2 + 1024, n);
    std::uint64_t* record = keys_.data() + n * stride_;
    std::copy(key, key + words_, record);
    record[words_] = 0;  // g = +0.0
    if (withH_) h_[n] = 0.0f;
    parent_[n] = kNoParent;
    return idx;
  }

  void reserve(std::size_t states, std::size_t used) {
    keys_.reserve(states * stride_, used * stride_);
    if (withH_) h_.reserve(states, used);
    parent_.reserve(states, used);
    capacity_ = states;
  }

  [[nodiscard]] bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
    if (words_ == 1) return a[0] == b[0];
    for (std::size_t w = 0; w < words_; ++w)
      if (a[w] != b[w]) return false;
    return true;
  }
  void grow() {
    const unsigned bits = 33 - shift_;
    assert(bits <= 32 && "at most 2^32 slots");
    Array<std::uint64_t> old(std::size_t{1} << bits, kEmpty);
    old.swap(slots_);
    setCapacityBits(bits);
    for (std::uint64_t slot : old) {
      if (slot == kEmpty) continue;
      std::size_t i = static_cast<std::uint32_t>(slot >> 32) >> shift_;
      while (slots_[i] != kEmpty) i = (i + 1) & mask_;
      slots_[i] = slot;
    }
  }

  template <class T>
  using Array = std::vector<T, HugePageAllocator<T>>;

  std::size_t words_;
  std::size_t stride_;  // words_ key words, then the cost g as bits
  bool withH_;
  std::size_t count_ = 0;
  std::size_t capacity_ = 0;  // states the record arrays hold
  std::size_t growAt_ = 0;
  std::size_t mask_ = 0;
  unsigned shift_ = 32;
  GrowArray<std::uint64_t> keys_;
  GrowArray<float> h_;
  GrowArray<std::uint32_t> parent_;
  Array<std::uint64_t> slots_;  // (tag << 32 | index), kEmpty = free
};

}  // namespace lockstep::core::search
