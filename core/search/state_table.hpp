#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace lockstep::core::search {

/// Stored joint states of one search: packed keys of a fixed number of 64-bit words, with
/// their best cost, heuristic and parent link, indexed by an open-addressing hash table
/// (linear probing, power-of-two capacity, load at most 3/4). Indices are dense and stable.
class StateTable {
 public:
  static constexpr std::uint32_t kNoParent = 0xffffffffu;

  explicit StateTable(std::size_t words) : words_(words) { slots_.assign(1024, 0); }

  /// Finds `key` (words() words) or adds it; returns its index and whether it was added.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* key) {
    if ((size() + 1) * 4 > slots_.size() * 3) grow();
    const std::uint64_t h = hash(key);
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
    keys_.insert(keys_.end(), key, key + words_);
    g_.push_back(0.0);
    h_.push_back(0.0f);
    parent_.push_back(kNoParent);
    how_.push_back(0);
    return {idx, true};
  }

  [[nodiscard]] std::size_t size() const { return parent_.size(); }
  [[nodiscard]] std::size_t words() const { return words_; }
  [[nodiscard]] const std::uint64_t* key(std::uint32_t i) const { return keys_.data() + i * words_; }
  [[nodiscard]] double g(std::uint32_t i) const { return g_[i]; }
  [[nodiscard]] double h(std::uint32_t i) const { return static_cast<double>(h_[i]); }
  [[nodiscard]] std::uint32_t parent(std::uint32_t i) const { return parent_[i]; }
  [[nodiscard]] std::uint32_t how(std::uint32_t i) const { return how_[i]; }

  void setPath(std::uint32_t i, double g, std::uint32_t parent, std::uint32_t how) {
    g_[i] = g;
    parent_[i] = parent;
    how_[i] = how;
  }
  /// Heuristics are stored as float, rounded down so that they stay admissible.
  void setH(std::uint32_t i, double h) {
    float f = static_cast<float>(h);
    if (static_cast<double>(f) > h) f = std::nextafter(f, 0.0f);
    h_[i] = f;
  }

  /// Bytes held (capacity, not just size).
  [[nodiscard]] std::size_t bytes() const {
    return keys_.capacity() * sizeof(std::uint64_t) + g_.capacity() * sizeof(double) +
           h_.capacity() * sizeof(float) + parent_.capacity() * sizeof(std::uint32_t) +
           how_.capacity() * sizeof(std::uint32_t) + slots_.capacity() * sizeof(std::uint64_t);
  }

 private:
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
    for (std::size_t w = 0; w < words_; ++w)
      if (a[w] != b[w]) return false;
    return true;
  }
  void grow() {
    std::vector<std::uint64_t> old(slots_.size() * 2, 0);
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

  std::size_t words_;
  std::vector<std::uint64_t> keys_;
  std::vector<double> g_;
  std::vector<float> h_;
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> how_;
  std::vector<std::uint64_t> slots_;  // (tag << 32 | index), 0 = empty
};

}  // namespace lockstep::core::search
