#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace lockstep::core::search {

/// The A* open list. With integral priorities a bucket queue (O(1) push and pop), otherwise a
/// binary heap. Ties go to the entry pushed last (depth first among equals), which keeps the
/// order deterministic.
class OpenList {
 public:
  explicit OpenList(bool integral) : integral_(integral) {}

  void push(double f, std::uint32_t idx) {
    ++size_;
    if (integral_) {
      const auto b = static_cast<std::size_t>(f + 0.5);  // f is a whole number
      if (b >= buckets_.size()) buckets_.resize(b + 1);
      buckets_[b].push_back(idx);
      lowest_ = std::min(lowest_, b);
    } else {
      heap_.push_back({f, seq_++, idx});
      std::push_heap(heap_.begin(), heap_.end(), Later{});
    }
  }

  [[nodiscard]] bool empty() const { return size_ == 0; }

  /// Calls `f(index)` for up to `n` of the entries pop() returns next (those of the lowest
  /// bucket; none for the heap), e.g. to prefetch what they point to.
  template <class F>
  void peek(std::size_t n, F&& f) {
    if (!integral_ || size_ == 0) return;
    while (buckets_[lowest_].empty()) ++lowest_;
    const auto& b = buckets_[lowest_];
    for (std::size_t k = 0; k < n && k < b.size(); ++k) f(b[b.size() - 1 - k]);
  }

  /// Removes and returns the entry with the lowest priority: (priority, index).
  std::pair<double, std::uint32_t> pop() {
    --size_;
    if (integral_) {
      while (buckets_[lowest_].empty()) ++lowest_;
      const std::uint32_t idx = buckets_[lowest_].back();
      buckets_[lowest_].pop_back();
      return {static_cast<double>(lowest_), idx};
    }
    std::pop_heap(heap_.begin(), heap_.end(), Later{});
    const Entry e = heap_.back();
    heap_.pop_back();
    return {e.f, e.idx};
  }

  [[nodiscard]] std::size_t bytes() const {
    std::size_t b = heap_.capacity() * sizeof(Entry) + buckets_.capacity() * sizeof(buckets_[0]);
    for (const auto& v : buckets_) b += v.capacity() * sizeof(std::uint32_t);
    return b;
  }

 private:
  struct Entry {
    double f;
    std::uint64_t seq;
    std::uint32_t idx;
  };
  struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
      if (a.f != b.f) return a.f > b.f;
      return a.seq < b.seq;
    }
  };

  bool integral_;
  std::size_t size_ = 0;
  std::vector<std::vector<std::uint32_t>> buckets_;
  std::size_t lowest_ = 0;
  std::vector<Entry> heap_;
  std::uint64_t seq_ = 0;
};

}  // namespace lockstep::core::search
