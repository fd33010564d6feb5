#include "core/search/state_table.hpp"

#include "core/search/huge_page_allocator.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <random>
#include <vector>

namespace {

using lockstep::core::search::allocateBlock;
using lockstep::core::search::freeBlock;
using lockstep::core::search::GrowArray;
using lockstep::core::search::StateTable;

// Inserts `count` random keys of `bits` bits (a duplicate every third time) and checks the
// table against a std::map: same indices, same keys, duplicates found.
void checkAgainstMap(std::size_t words, std::size_t bits, bool expectInline) {
  StateTable table(words, bits * words, 1'000'000, false);
  EXPECT_EQ(table.inlineSlots(), expectInline);
  std::mt19937_64 rng(7);
  const std::uint64_t mask = bits >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1;
  std::map<std::vector<std::uint64_t>, std::uint32_t> reference;
  std::vector<std::vector<std::uint64_t>> keys;
  for (int n = 0; n < 60'000; ++n) {
    std::vector<std::uint64_t> key(words);
    if (!keys.empty() && n % 3 == 0) {
      key = keys[rng() % keys.size()];
    } else {
      for (auto& w : key) w = rng() & mask;
    }
    const auto found = table.find(key.data(), table.hashOf(key.data()));
    const auto [it, added] = reference.emplace(key, static_cast<std::uint32_t>(reference.size()));
    ASSERT_EQ(found.inserted, added);
    ASSERT_EQ(found.idx, it->second);
    if (added) keys.push_back(key);
  }
  ASSERT_EQ(table.size(), reference.size());
  for (const auto& [key, idx] : reference)
    for (std::size_t w = 0; w < words; ++w) ASSERT_EQ(table.key(idx)[w], key[w]);
}

TEST(StateTable, InlineSlotsFindEveryKeyAcrossGrowth) {
  checkAgainstMap(1, 24, true);
}

TEST(StateTable, TagSlotsFindEveryKeyAcrossGrowth) {
  checkAgainstMap(1, 60, false);  // 60 key bits + 20 index bits do not fit one slot
  checkAgainstMap(3, 64, false);
}

TEST(StateTable, CostBoundInTheSlotNeverHidesABetterPath) {
  for (std::size_t bits : {20u, 60u}) {
    StateTable table(1, bits, 1000, false);
    const std::uint64_t key = 12345;
    auto f = table.find(&key, table.hashOf(&key));
    ASSERT_TRUE(f.inserted);
    table.setPath(f, 4.5, StateTable::kNoParent);
    f = table.find(&key, table.hashOf(&key));
    ASSERT_FALSE(f.inserted);
    EXPECT_TRUE(table.noBetter(f, 4.5));
    EXPECT_TRUE(table.noBetter(f, 5.0));
    EXPECT_FALSE(table.noBetter(f, 4.25));
    table.setPath(f, 3.0, 0);
    EXPECT_TRUE(table.noBetter(table.find(&key, table.hashOf(&key)), 3.0));
    EXPECT_FALSE(table.noBetter(table.find(&key, table.hashOf(&key)), 2.0));
    EXPECT_EQ(table.g(f.idx), 3.0);
    EXPECT_EQ(table.parent(f.idx), 0u);
  }
}

TEST(StateTable, CostsBeyondTheSlotBoundAreComparedExactly) {
  StateTable table(1, 40, 1000, false);  // 40 + 11 index bits: 13 bits of bound
  ASSERT_TRUE(table.inlineSlots());
  const std::uint64_t key = 99;
  auto f = table.find(&key, table.hashOf(&key));
  table.setPath(f, 1e7 + 0.5, StateTable::kNoParent);
  f = table.find(&key, table.hashOf(&key));
  EXPECT_FALSE(table.noBetter(f, 1e7));
  EXPECT_TRUE(table.noBetter(f, 1e7 + 0.5));
}

TEST(GrowArray, KeepsTheUsedPrefixWhenGrowing) {
  GrowArray<std::uint32_t> a;
  a.reserve(10, 0);
  for (std::uint32_t i = 0; i < 10; ++i) a[i] = i * 3;
  a.reserve(1'000'000, 10);  // a huge-page block
  for (std::uint32_t i = 0; i < 10; ++i) EXPECT_EQ(a[i], i * 3);
  EXPECT_GE(a.capacity(), 1'000'000u);
  GrowArray<std::uint32_t> b = std::move(a);
  EXPECT_EQ(b[9], 27u);
  EXPECT_EQ(a.capacity(), 0u);
}

TEST(GrowArray, WithALimitMovesOnceAndThenGrowsInPlace) {
  GrowArray<std::uint64_t> a;
  a.setLimit(4'000'000);
  a.reserve(1000, 0);
  for (std::uint64_t i = 0; i < 1000; ++i) a[i] = i * i;
  a.reserve(300'000, 1000);  // beyond 2 MiB: into reserved address space
  const std::uint64_t* moved = a.data();
  for (std::uint64_t i = 0; i < 1000; ++i) ASSERT_EQ(a[i], i * i);
  a[299'999] = 7;
  a.reserve(4'000'000, 300'000);
#if defined(__linux__)
  EXPECT_EQ(a.data(), moved);  // no copy
#else
  (void)moved;
#endif
  EXPECT_EQ(a[299'999], 7u);
  EXPECT_EQ(a[999], 999u * 999u);
  a[3'999'999] = 9;
  EXPECT_EQ(a.capacity(), 4'000'000u);
}

TEST(BlockCache, AFreedBlockIsHandedOutAgainForTheSameSize) {
  void* a = allocateBlock(40'000);
  void* b = allocateBlock(40'000);
  freeBlock(a, 40'000);
  void* other = allocateBlock(50'000);  // another size: a fresh block
  EXPECT_NE(other, a);
  EXPECT_EQ(allocateBlock(40'000), a);
  freeBlock(a, 40'000);
  freeBlock(b, 40'000);
  freeBlock(other, 50'000);
}

TEST(BlockCache, KeepsAtMostSixtyFourBlocks) {
  std::vector<void*> blocks;
  for (int i = 0; i < 70; ++i) blocks.push_back(allocateBlock(8192));
  for (void* p : blocks) freeBlock(p, 8192);
  // The 64 freed last are kept (and come back most recent first); the 6 oldest went back.
  std::vector<void*> again;
  for (int i = 0; i < 64; ++i) again.push_back(allocateBlock(8192));
  for (int i = 0; i < 64; ++i)
    EXPECT_EQ(again[static_cast<std::size_t>(i)], blocks[69 - static_cast<std::size_t>(i)]);
  for (void* p : again) freeBlock(p, 8192);
}

}  // namespace
