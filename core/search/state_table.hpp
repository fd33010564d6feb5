#pragma once

#include <algorithm>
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
/// their best cost g, heuristic and parent link, indexed by an open-addressing hash table of
/// 8-byte slots (linear probing, power-of-two capacity, load at most 0.7 up to 2^17 slots and 0.5
/// beyond, at most 2^32 slots). Indices are dense and stable. The action leading to a state is not
/// stored: it is the difference between the state's key and its parent's.
///
/// When a one-word key, the index and a few more bits fit in a slot, the slot holds the key
/// itself and an upper bound of g (*inline* slots): most duplicate checks then read nothing
/// but the slot. Otherwise a slot holds half the hash and the index, and a check also reads
/// the key and g, which are stored side by side.
class StateTable {
 public:
  static constexpr std::uint32_t kNoParent = 0xffffffffu;

  /// A table of keys of `words` words that use `keyBits` bits in all, for at most
  /// `maxStates` states; without `withHeuristic` no heuristic is stored and h() is 0.
  StateTable(std::size_t words, std::size_t keyBits, std::size_t maxStates, bool withHeuristic)
      : words_(words), stride_(words + 1), withH_(withHeuristic), maxStates_(maxStates) {
    assert(keyBits <= 64 * words && maxStates < kNoParent && "indices fit 32 bits");
    const auto indexBits = static_cast<unsigned>(std::bit_width(maxStates + 1));
    if (words == 1 && keyBits + indexBits + kMinBoundBits <= 64) {
      inline_ = true;
      indexBits_ = indexBits;
      keyShift_ = 64 - static_cast<unsigned>(keyBits);
      boundMask_ = (std::uint64_t{1} << (keyShift_ - indexBits_)) - 1;
    }
    slots_.assign(std::size_t{1} << kInitialBits, kEmpty);
    setCapacityBits(kInitialBits);
    keys_.setLimit((maxStates + 1) * stride_);
    h_.setLimit(withHeuristic ? maxStates + 1 : 0);
    parent_.setLimit(maxStates + 1);
  }
  /// A table for keys of `words` full words and up to 2^32 - 2 states, with heuristic.
  explicit StateTable(std::size_t words) : StateTable(words, 64 * words, kNoParent - 1, true) {}

  /// Where a key was found or added.
  struct Found {
    std::uint32_t idx;
    bool inserted;
    std::size_t slot;  // position in the hash index; valid until the next insert
  };

  /// Finds `key` (words() words) or adds it; returns its index and whether it was added.
  std::pair<std::uint32_t, bool> insert(const std::uint64_t* key) {
    const Found f = find(key, hashOf(key));
    return {f.idx, f.inserted};
  }

  /// Finds `key` or adds it (with `h == hashOf(key)` computed beforehand).
  [[gnu::always_inline]] Found find(const std::uint64_t* key, std::uint64_t h) {
    if (count_ >= growAt_) [[unlikely]]
      grow();
    const auto tag = static_cast<std::uint32_t>(h >> 32);
    const std::uint64_t* slots = slots_.data();
    std::size_t i = tag >> shift_;
    if (inline_) {
      const std::uint64_t want = key[0];
      while (true) {
        const std::uint64_t slot = slots[i];
        if (slot == kEmpty) return {add(i, tag, key), true, i};
        if ((slot >> keyShift_) == want) return {indexOf(slot), false, i};
        i = (i + 1) & mask_;
      }
    }
    while (true) {
      const std::uint64_t slot = slots[i];
      if (slot == kEmpty) return {add(i, tag, key), true, i};
      if (static_cast<std::uint32_t>(slot >> 32) == tag) {
        const auto idx = static_cast<std::uint32_t>(slot);
        if (equal(this->key(idx), key)) return {idx, false, i};
      }
      i = (i + 1) & mask_;
    }
  }

  /// Whether a path of cost `g` to the state `f` found is no better than its stored one (for
  /// states given a path with setPath; a new state has g = 0).
  [[nodiscard]] bool noBetter(const Found& f, double g) const {
    if (inline_) {
      const std::uint64_t bound = (slots_[f.slot] >> indexBits_) & boundMask_;
      if (bound != boundMask_ && g >= static_cast<double>(bound)) return true;
    }
    return g >= this->g(f.idx);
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
  /// Hints the memory system that slots are about to be read: `prefetcher().prefetch(h)` for
  /// the slot of hash `h`. A copy of what it needs, for tight loops; valid until the next
  /// insert.
  struct Prefetcher {
    const std::uint64_t* slots;
    unsigned shift;
    void prefetch(std::uint64_t h) const {
      __builtin_prefetch(slots + (static_cast<std::uint32_t>(h >> 32) >> shift));
    }
  };
  [[nodiscard]] Prefetcher prefetcher() const { return {slots_.data(), shift_}; }

  /// Whether a duplicate check reads more than the slot (prefetchEntry() helps).
  [[nodiscard]] bool readsEntries() const { return !inline_; }
  /// Second stage: once the slot of `h` is cached, prefetches the key and cost it points to.
  void prefetchEntry(std::uint64_t h) const {
    const std::uint64_t slot = slots_[static_cast<std::uint32_t>(h >> 32) >> shift_];
    if (slot == kEmpty) return;
    __builtin_prefetch(keys_.data() + indexOf(slot) * stride_);
  }

  /// Prefetches what popping and expanding state `i` reads: its key, cost, heuristic and
  /// parent link.
  void prefetchState(std::uint32_t i) const {
    __builtin_prefetch(keys_.data() + i * stride_);
    __builtin_prefetch(parent_.data() + i);
    if (withH_) __builtin_prefetch(h_.data() + i);
  }

  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] std::size_t words() const { return words_; }
  [[nodiscard]] bool inlineSlots() const { return inline_; }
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

  /// Records a better path to the state `f` found: cost g, reached from `parent`.
  void setPath(const Found& f, double g, std::uint32_t parent) {
    setPath(f.idx, g, parent);
    if (inline_) {
      const double up = std::ceil(g);
      const std::uint64_t bound =
          up < static_cast<double>(boundMask_) ? static_cast<std::uint64_t>(up) : boundMask_;
      std::uint64_t& slot = slots_[f.slot];
      slot = (slot & ~(boundMask_ << indexBits_)) | (bound << indexBits_);
    }
  }
  /// The same by index; an inline slot keeps its bound, which stays an upper bound only
  /// because costs never grow.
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
  // Tag slots: (tag << 32 | index), the tag being the hash's upper half. Inline slots:
  // key << keyShift_ | bound << indexBits_ | index, the bound an upper bound of g rounded up
  // to a whole number (all ones: unknown). A slot's home position is the top bits of the
  // hash's upper half, so growing keeps the slots' order.
  static constexpr std::uint64_t kEmpty = ~std::uint64_t{0};
  static constexpr unsigned kInitialBits = 10;
  static constexpr unsigned kDenseBits = 17;  // up to 1 MiB of slots
  static constexpr std::size_t kMinBoundBits = 8;

  static std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 32;
    x *= 0xd6e8feb86659fd93ull;
    x ^= x >> 32;
    x *= 0xd6e8feb86659fd93ull;
    x ^= x >> 32;
    return x;
  }

  [[nodiscard]] std::uint32_t indexOf(std::uint64_t slot) const {
    return inline_ ? static_cast<std::uint32_t>(slot & ((std::uint64_t{1} << indexBits_) - 1))
                   : static_cast<std::uint32_t>(slot);
  }

  void setCapacityBits(unsigned bits) {
    shift_ = 32 - bits;
    mask_ = (std::size_t{1} << bits) - 1;
    // Small indexes stay in cache, where longer probes cost little: they fill up to 0.7.
    // Larger ones grow at half load, which keeps probes short and well predicted.
    growAt_ = bits <= kDenseBits ? (std::size_t{1} << bits) / 10 * 7 : (std::size_t{1} << bits) / 2;
  }

  // Appends a new state for `key` in free slot i.
  [[gnu::noinline]] std::uint32_t add(std::size_t i, std::uint32_t tag, const std::uint64_t* key) {
    const std::size_t n = count_++;
    assert(n <= maxStates_ && "the table holds at most maxStates states");
    const auto idx = static_cast<std::uint32_t>(n);
    slots_[i] = inline_ ? (key[0] << keyShift_) | (boundMask_ << indexBits_) | idx
                        : (static_cast<std::uint64_t>(tag) << 32) | idx;
    if (n == capacity_) reserve(n + 1, n);
    std::uint64_t* record = keys_.data() + n * stride_;
    std::copy(key, key + words_, record);
    record[words_] = 0;  // g = +0.0
    if (withH_) h_[n] = 0.0f;
    parent_[n] = kNoParent;
    return idx;
  }

  void reserve(std::size_t states, std::size_t used) {
    states = std::min(states, maxStates_ + 1);
    keys_.reserve(states * stride_, used * stride_);
    if (withH_) h_.reserve(states, used);
    parent_.reserve(states, used);
    capacity_ = std::min(keys_.capacity() / stride_, parent_.capacity());
    if (withH_) capacity_ = std::min(capacity_, h_.capacity());
  }

  [[nodiscard]] bool equal(const std::uint64_t* a, const std::uint64_t* b) const {
    if (words_ == 1) return a[0] == b[0];
    for (std::size_t w = 0; w < words_; ++w)
      if (a[w] != b[w]) return false;
    return true;
  }
  [[gnu::noinline]] void grow() {
    const unsigned bits = 33 - shift_;
    assert(bits <= 32 && "at most 2^32 slots");
    Array<std::uint64_t> old(std::size_t{1} << bits, kEmpty);
    old.swap(slots_);
    setCapacityBits(bits);
    for (std::uint64_t slot : old) {
      if (slot == kEmpty) continue;
      std::uint32_t tag = static_cast<std::uint32_t>(slot >> 32);
      if (inline_) {
        const std::uint64_t key = slot >> keyShift_;
        tag = static_cast<std::uint32_t>(hashOf(&key, 1) >> 32);
      }
      std::size_t i = tag >> shift_;
      while (slots_[i] != kEmpty) i = (i + 1) & mask_;
      slots_[i] = slot;
    }
  }

  template <class T>
  using Array = std::vector<T, HugePageAllocator<T>>;

  std::size_t words_;
  std::size_t stride_;  // words_ key words, then the cost g as bits
  bool withH_;
  std::size_t maxStates_;
  bool inline_ = false;
  unsigned indexBits_ = 32;
  unsigned keyShift_ = 64;
  std::uint64_t boundMask_ = 0;
  std::size_t count_ = 0;
  std::size_t capacity_ = 0;  // states the record arrays hold
  std::size_t growAt_ = 0;
  std::size_t mask_ = 0;
  unsigned shift_ = 32;
  GrowArray<std::uint64_t> keys_;
  GrowArray<float> h_;
  GrowArray<std::uint32_t> parent_;
  Array<std::uint64_t> slots_;  // kEmpty = free
};

}  // namespace lockstep::core::search
