#include <gtest/gtest.h>

#include "core/model/workspace.hpp"

namespace lockstep::core {
namespace {

Workspace sample() {
  // ..#
  // .
  // ...
  return Workspace("w", {{true, true, false}, {true}, {true, true, true}}, 0.5, {{"dock", {2, 2}}});
}

TEST(Workspace, NamesCellsRowMajorOverTheLongestRow) {
  const Workspace w = sample();
  EXPECT_EQ(w.rows(), 3);
  EXPECT_EQ(w.cols(), 3);
  EXPECT_EQ(w.regionCount(), 6u);
  EXPECT_EQ(w.regionName(*w.regionAt({0, 0})), "p1");
  EXPECT_EQ(w.regionName(*w.regionAt({1, 0})), "p4");
  EXPECT_EQ(w.regionName(*w.regionAt({2, 1})), "p8");
  EXPECT_FALSE(w.regionAt({1, 1}).has_value()) << "missing cells of short rows are walls";
  EXPECT_FALSE(w.regionAt({0, 2}).has_value());
}

TEST(Workspace, AliasReplacesTheDefaultName) {
  const Workspace w = sample();
  EXPECT_EQ(w.regionName(*w.regionAt({2, 2})), "dock");
  EXPECT_EQ(w.findRegion("dock"), w.regionAt({2, 2}));
  EXPECT_FALSE(w.findRegion("p9").has_value());
  EXPECT_EQ(w.findReplacedDefault("p9"), w.regionAt({2, 2}));
}

TEST(Workspace, FindsDefaultNamesOnlyInTheirExactSpelling) {
  const Workspace w = sample();
  EXPECT_EQ(w.findRegion("p4"), w.regionAt({1, 0}));
  EXPECT_FALSE(w.findRegion("p04").has_value());
  EXPECT_FALSE(w.findRegion("p5").has_value()) << "p5 is a wall";
  EXPECT_FALSE(w.findRegion("p10").has_value()) << "beyond the grid";
  EXPECT_FALSE(w.findRegion("p").has_value());
  EXPECT_FALSE(w.findRegion("q1").has_value());
  EXPECT_FALSE(w.findRegion("p1x").has_value());
}

TEST(Workspace, IsFourConnected) {
  const Workspace w = sample();
  const RegionId p1 = *w.findRegion("p1");
  std::vector<std::string> n;
  for (RegionId r : w.neighbours(p1)) n.push_back(w.regionName(r));
  EXPECT_EQ(n, (std::vector<std::string>{"p2", "p4"}));
  const auto d = w.bfs(p1);
  EXPECT_EQ(d[w.findRegion("dock")->index()], 4u);
}

TEST(Workspace, MapsCellsToWorldCoordinatesWithYUp) {
  const Workspace w = sample();
  const Eigen::Vector2d c = w.centre(*w.findRegion("p1"));
  EXPECT_DOUBLE_EQ(c.x(), 0.25);
  EXPECT_DOUBLE_EQ(c.y(), 1.25);
  EXPECT_DOUBLE_EQ(w.bounds().maxX, 1.5);
}

TEST(Workspace, CountsComponents) {
  const Workspace w("w", {{true, false, true}}, 1.0);
  const auto c = w.components();
  EXPECT_NE(c[0], c[1]);
  EXPECT_EQ(w.bfs(RegionId(0))[1], Workspace::kUnreachable);
}

TEST(Workspace, BlockedRegionCanBeLeftButNotEntered) {
  // A corridor p1 .. p5 with p3 closed (a stalled robot stands in it).
  Workspace w("c", {{true, true, true, true, true}}, 1.0);
  const RegionId p2 = *w.findRegion("p2"), p3 = *w.findRegion("p3"), p4 = *w.findRegion("p4");
  w.block(p3);
  EXPECT_TRUE(w.blocked(p3));
  EXPECT_FALSE(w.blocked(p2));
  for (RegionId n : w.neighbours(p2)) EXPECT_NE(n, p3);
  EXPECT_EQ(w.neighbours(p3).size(), 2u) << "a robot inside may still leave";
  DistanceCache d(w);
  const RegionId p1 = *w.findRegion("p1"), p5 = *w.findRegion("p5");
  EXPECT_EQ(d.distance(p1, p5), Workspace::kUnreachable) << "the corridor is cut";
  EXPECT_EQ(d.distance(p1, p3), Workspace::kUnreachable);
  EXPECT_EQ(d.distance(p3, p1), 2u);
  EXPECT_EQ(d.distance(p3, p5), 2u);
  EXPECT_EQ(d.distance(p3, p3), 0u);
  EXPECT_EQ(d.distance(p4, p5), 1u);
}

TEST(Workspace, BlockingKeepsOtherWaysOpen) {
  // A ring around a wall: closing one side leaves the other.
  //   ...
  //   .#.
  //   ...
  Workspace w("ring", {{true, true, true}, {true, false, true}, {true, true, true}}, 1.0);
  const RegionId top = *w.regionAt({0, 1}), bottom = *w.regionAt({2, 1});
  const RegionId left = *w.regionAt({1, 0}), right = *w.regionAt({1, 2});
  DistanceCache before(w);
  EXPECT_EQ(before.distance(left, right), 4u);
  w.block(top);
  DistanceCache after(w);
  EXPECT_EQ(after.distance(left, right), 4u) << "around the bottom";
  w.block(bottom);
  DistanceCache cut(w);
  EXPECT_EQ(cut.distance(left, right), Workspace::kUnreachable);
}

}  // namespace
// Both table widths answer what a breadth-first search answers, unreachable regions included.
void expectCacheAgreesWithBfs(const Workspace& w) {
  DistanceCache cache(w);
  const std::size_t n = w.regionCount();
  for (std::size_t a : {std::size_t{0}, n / 3, n - 1}) {
    const RegionId from = RegionId::fromIndex(a);
    const std::vector<std::uint32_t> bfs = w.bfs(from);
    for (std::size_t b = 0; b < n; b += 1 + n / 97) {
      const RegionId to = RegionId::fromIndex(b);
      ASSERT_EQ(cache.distance(to, from), bfs[b]);  // computes from's table
      ASSERT_EQ(cache.distance(from, to), bfs[b]);  // answered by it
      ASSERT_EQ(cache.table(from)[b], bfs[b]);
    }
  }
}

TEST(DistanceCache, SixteenBitTablesAgreeWithBreadthFirstSearch) {
  // Two rooms without a door: distances across are unreachable.
  std::vector<std::vector<bool>> rows(20, std::vector<bool>(41, true));
  for (auto& row : rows) row[20] = false;
  const Workspace w("rooms", rows, 1.0, {});
  ASSERT_LT(w.regionCount(), 65535u);
  expectCacheAgreesWithBfs(w);
  DistanceCache cache(w);
  EXPECT_EQ(cache.distance(RegionId::fromIndex(0), RegionId::fromIndex(w.regionCount() - 1)),
            Workspace::kUnreachable);
}

TEST(DistanceCache, MapsOfManyRegionsKeepThirtyTwoBitTables) {
  const Workspace w("large", std::vector<std::vector<bool>>(256, std::vector<bool>(257, true)), 1.0,
                    {});
  ASSERT_GE(w.regionCount(), 65535u);
  expectCacheAgreesWithBfs(w);
}

TEST(DistanceCache, PointToPointAnswersAgreeWithBreadthFirstSearch) {
  // With no memory for tables every distance is found point to point: on a maze of walls
  // (deterministic pattern) and across a wall with no door, it must be what BFS finds.
  std::vector<std::vector<bool>> rows(23, std::vector<bool>(31, true));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c)
      if ((r % 4 == 1 && c % 7 != 3) || (c % 6 == 4 && r % 5 != 2) || c == 30) rows[r][c] = false;
  rows[22][30] = true;  // a cell cut off from the rest
  const Workspace w("maze", rows, 1.0, {});
  DistanceCache cache(w, 0);
  const std::size_t n = w.regionCount();
  for (std::size_t a = 0; a < n; a += 5) {
    const RegionId from = RegionId::fromIndex(a);
    const std::vector<std::uint32_t> bfs = w.bfs(from);
    for (std::size_t b = 0; b < n; b += 3) {
      ASSERT_EQ(cache.distance(from, RegionId::fromIndex(b)), bfs[b]) << a << " -> " << b;
      ASSERT_EQ(cache.distance(RegionId::fromIndex(b), from), bfs[b]) << b << " -> " << a;
    }
  }
  EXPECT_EQ(cache.tableBytes(), 0u);
}

// Asks for `to` from regions spread over the map until it has a table; the questions asked.
std::size_t askUntilTable(DistanceCache& cache, const Workspace& w, RegionId to) {
  const std::vector<std::uint32_t> bfs = w.bfs(to);
  std::size_t k = 0;
  for (; k < 10'000 && !cache.hasTable(to); ++k) {
    const RegionId from = RegionId::fromIndex((k * 7919) % w.regionCount());
    EXPECT_EQ(cache.distance(from, to), bfs[from.index()]);
  }
  return k;
}

TEST(DistanceCache, TablesStayWithinTheirMemoryBound) {
  const Workspace w("open", std::vector<std::vector<bool>>(40, std::vector<bool>(50, true)), 1.0,
                    {});
  const std::size_t perTable = w.regionCount() * 2;
  DistanceCache cache(w, 3 * perTable);
  for (std::size_t to = 0; to < w.regionCount(); to += 97) {
    const std::vector<std::uint32_t> bfs = w.bfs(RegionId::fromIndex(to));
    for (std::size_t b = 0; b < w.regionCount(); b += 3)
      ASSERT_EQ(cache.distance(RegionId::fromIndex(b), RegionId::fromIndex(to)), bfs[b]);
  }
  EXPECT_EQ(cache.tableBytes(), 3 * perTable);
}

// Rent or buy: questions about a region are answered point to point until what they cost
// reaches a table's breadth-first search of the map; then the region gets a table.
TEST(DistanceCache, ARegionGetsATableOnceItsQuestionsCostAsMuchAsOne) {
  const Workspace w("open", std::vector<std::vector<bool>>(40, std::vector<bool>(50, true)), 1.0,
                    {});
  DistanceCache cache(w);
  const RegionId dropped = RegionId::fromIndex(1025), target = RegionId::fromIndex(3);
  // A few questions from next door (a robot around a place it just put an object down).
  for (RegionId from : w.neighbours(dropped)) EXPECT_EQ(cache.distance(from, dropped), 1u);
  EXPECT_EQ(cache.distance(dropped, dropped), 0u);
  EXPECT_FALSE(cache.hasTable(dropped));
  EXPECT_EQ(cache.tableBytes(), 0u);
  // Many questions from afar (a target every state asks about).
  const std::size_t asked = askUntilTable(cache, w, target);
  EXPECT_TRUE(cache.hasTable(target));
  EXPECT_GT(asked, 1u);
  EXPECT_LT(asked, 100u);
  EXPECT_FALSE(cache.hasTable(dropped));
}

// Once the bound is reached, a region asked for again and again takes the table of one not
// used lately; a table made by table() stays; every answer is still the breadth-first one.
TEST(DistanceCache, TablesMoveToRegionsAskedForAgainAndAgain) {
  const Workspace w("open", std::vector<std::vector<bool>>(40, std::vector<bool>(50, true)), 1.0,
                    {});
  const std::size_t perTable = w.regionCount() * 2;
  DistanceCache cache(w, 3 * perTable);
  const RegionId pinned = RegionId::fromIndex(5), a = RegionId::fromIndex(900),
                 b = RegionId::fromIndex(1500), target = RegionId::fromIndex(1999);
  (void)cache.table(pinned);
  askUntilTable(cache, w, a);
  askUntilTable(cache, w, b);
  ASSERT_TRUE(cache.hasTable(a) && cache.hasTable(b));
  ASSERT_EQ(cache.tableBytes(), 3 * perTable);
  const std::vector<std::uint32_t> bfs = w.bfs(target);
  for (std::size_t k = 1; k <= 100; ++k) {
    const RegionId from = RegionId::fromIndex(k * 19);
    ASSERT_EQ(cache.distance(from, target), bfs[from.index()]) << k;
  }
  EXPECT_TRUE(cache.hasTable(target));
  EXPECT_TRUE(cache.hasTable(pinned));
  EXPECT_NE(cache.hasTable(a), cache.hasTable(b)) << "one of the two gave its table";
  EXPECT_EQ(cache.tableBytes(), 3 * perTable);
  // Every answer stays exact whichever tables are held.
  for (std::size_t k = 0; k < w.regionCount(); k += 7) {
    const RegionId from = RegionId::fromIndex(k);
    ASSERT_EQ(cache.distance(from, a), w.bfs(a)[k]);
    ASSERT_EQ(cache.distance(from, b), w.bfs(b)[k]);
    ASSERT_EQ(cache.distance(from, target), bfs[k]);
  }
}

}  // namespace lockstep::core
