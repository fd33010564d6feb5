#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/search/huge_page_allocator.hpp"

namespace lockstep::core::search {

/// Stored joint states of one search: packed keys of a fixed number of 64-bit words, with
/// their best cost (stored next to the key: a duplicate check touches one cache line),
/// heuristic and parent link, indexed by an open-addressing hash table
/// (linear probing, power-of-two capacity, load at most 0.7). Indices are dense and stable.
/// The action leading to a state is not stored: it is the difference between the state's key
/// and its parent's.
class StateTable {
 public:
  static constexpr std::uint32_t kNoParent = 0xffffffffu;

  explicit StateTable(std::size_t words) : words_(words), stride_(words + 1) {
    slots_.assign(1024, 0);
  }

  /// Finds `key` (words() words) or adds it; returns its index and whether it was added.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* key) {
    return insert(key, hashOf(key));
  }

  /// The same with `h == hashOf(key)` computed beforehand.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* key, std::uint64_t h) {
    if ((size() + 1) * 10 > slots_.size() * 7) grow();
    const std::uint32_t tag = static_cast<std::uint32_t>(h >> 32) | 1u;
    std::size_t i = static_cast<std::size_t>(h) & (slots_.size() - 1);
    while (true) {
      const std::uint64_t slot = slots_[i];
      if (slot == 0) break;
      if (static_cast<std::uint32_t>(slot >> 32) == tag) {
        const auto idx = static_cast<std::uint32_t>(slot);
        if (equal(this->key(idx), key)) return {idx, false};
      }
      i = (i + 1) & (slots_.size() - 1);
    }
    const auto idx = static_cast<std::uint32_t>(size());
    slots_[i] = (static_cast<std::uint64_t>(tag) << 32) | idx;
    if (parent_.size() == parent_.capacity()) reserve(parent_.size() + parent_.size() / 2 + 1024);
    if (words_ == 1)
      keys_.push_back(key[0]);
    else
      keys_.insert(keys_.end(), key, key + words_);
    keys_.push_back(0);  // g = +0.0
    h_.push_back(0.0f);
    parent_.push_back(kNoParent);
    return {idx, true};
  }

  /// Hash of a key; stable for the table's lifetime (independent of its capacity).
  [[nodiscard]] std::uint64_t hashOf(const std::uint64_t* key) const { return hash(key); }
  /// Hints the memory system that the slot of hash `h` is about to be read.
  void prefetch(std::uint64_t h) const {
    __builtin_prefetch(slots_.data() + (static_cast<std::size_t>(h) & (slots_.size() - 1)));
  }

  /// Second stage: once the slot of `h` is cached, prefetches the key and cost it points to.
  void prefetchEntry(std::uint64_t h) const {
    const std::uint64_t slot = slots_[static_cast<std::size_t>(h) & (slots_.size() - 1)];
    if (slot == 0) return;
    const auto idx = static_cast<std::uint32_t>(slot);
    __builtin_prefetch(keys_.data() + idx * stride_);
  }

  /// Prefetches what popping state `i` reads: its key, cost and heuristic.
  void prefetchState(std::uint32_t i) const {
    __builtin_prefetch(keys_.data() + i * stride_);
    __builtin_prefetch(h_.data() + i);
  }

  [[nodiscard]] std::size_t size() const { return parent_.size(); }
  [[nodiscard]] std::size_t words() const { return words_; }
  [[nodiscard]] const std::uint64_t* key(std::uint32_t i) const {
    return keys_.data() + i * stride_;
  }
  [[nodiscard]] double g(std::uint32_t i) const {
    return std::bit_cast<double>(keys_[i * stride_ + words_]);
  }
  [[nodiscard]] double h(std::uint32_t i) const { return static_cast<double>(h_[i]); }
  [[nodiscard]] std::uint32_t parent(std::uint32_t i) const { return parent_[i]; }

  void setPath(std::uint32_t i, double g, std::uint32_t parent) {
    keys_[i * stride_ + words_] = std::bit_cast<std::uint64_t>(g);
    parent_[i] = parent;
  }
  /// Heuristics are stored as float, rounded down so that they stay admissible.
  void setH(std::uint32_t i, double h) {
    float f = static_cast<float>(h);
    if (static_cast<double>(f) > h) f = std::nextafter(f, 0.0f);
    h_[i] = f;
  }

  /// Bytes held (capacity, not just size).
  [[nodiscard]] std::size_t bytes() const {
    return keys_.capacity() * sizeof(std::uint64_t) + h_.capacity() * sizeof(float) +
           parent_.capacity() * sizeof(std::uint32_t) + slots_.capacity() * sizeof(std::uint64_t);
  }

 private:
  // Grows by half instead of doubling: less slack in the biggest arrays.
  void reserve(std::size_t states) {
    keys_.reserve(states * stride_);
    h_.reserve(states);
    parent_.reserve(states);
  }

  [[nodiscard]] std::uint64_t hash(const std::uint64_t* key) const {
    std::uint64_t h = 0x243f6a8885a308d3ull;
    for (std::size_t w = 0; w < words_; ++w) {
      h ^= key[w] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      h *= 0xff51afd7ed558ccdull;
      h ^= h >> 33;
    }
    h *= 0xc4ceb9fe1a85ec53ull;
    h ^= h >> 29;
    return h;
  }
  [[nodiscard]] bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
    if (words_ == 1) return a[0] == b[0];
    for (std::size_t w = 0; w < words_; ++w)
      if (a[w] != b[w]) return false;
    return true;
  }
  void grow() {
    Array<std::uint64_t> old(slots_.size() * 2, 0);
    old.swap(slots_);
    const std::size_t mask = slots_.size() - 1;
    for (std::uint64_t slot : old) {
      if (slot == 0) continue;
      const auto idx = static_cast<std::uint32_t>(slot);
      std::size_t i = static_cast<std::size_t>(hash(key(idx))) & mask;
      while (slots_[i] != 0) i = (i + 1) & mask;
      slots_[i] = slot;
    }
  }

  template <class T>
  using Array = std::vector<T, HugePageAllocator<T>>;

  std::size_t words_;
  std::size_t stride_;  // words_ key words, then the cost g as bits
  Array<std::uint64_t> keys_;
  Array<float> h_;
  Array<std::uint32_t> parent_;
  Array<std::uint64_t> slots_;  // (tag << 32 | index), 0 = empty
};

}  // namespace lockstep::core::search
