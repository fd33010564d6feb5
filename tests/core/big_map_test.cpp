// Every map the loaders accept plans: grids of 2^20 and 2^22 regions with every planner.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

// The scenario on a small grid, then moved onto an open side x side grid: the names p1, p2, p3
// are the first cells of the top row in both, so the specs keep their meaning.
core::Problem onOpenGrid(const std::string& robotsAndObjects, int side) {
  core::Problem p = testing::scenarioFromText("map: {grid: \".....\"}\n" + robotsAndObjects);
  p.workspace = core::Workspace(
      "open",
      std::vector<std::vector<bool>>(static_cast<std::size_t>(side),
                                     std::vector<bool>(static_cast<std::size_t>(side), true)),
      1.0, {});
  return p;
}

void expectEveryPlannerCosts(const core::Problem& p, double cost) {
  const auto c = core::baseline::planCentralized(p);
  ASSERT_TRUE(c.satisfied) << c.reason;
  EXPECT_EQ(c.cost, cost);
  const auto s = core::baseline::planSelfish(p);
  ASSERT_TRUE(s.satisfied) << s.reason;
  EXPECT_EQ(s.cost, cost);
  const auto d = core::coord::planDecentralized(p);
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.cost, cost);
  testing::expectValidRun(p, d);
}

TEST(BigMaps, EveryPlannerPlansTwoMovesOnAMillionRegions) {
  const auto p = onOpenGrid("robots:\n  - {name: r1, start: p1, spec: \"F at(p3)\"}\n", 1024);
  ASSERT_EQ(p.workspace.regionCount(), std::size_t{1} << 20);
  expectEveryPlannerCosts(p, 2.0);
}

TEST(BigMaps, EveryPlannerDeliversOnAMillionRegions) {
  // r1 walks p1 -> p2 (1), picks (1), carries o1 to p5 (3), drops (1).
  const auto p = onOpenGrid(
      "robots:\n  - {name: r1, start: p1, spec: \"F in(o1, p5)\"}\n"
      "objects:\n  - {name: o1, start: p2}\n",
      1024);
  expectEveryPlannerCosts(p, 6.0);
}

TEST(BigMaps, EveryPlannerPlansOnFourMillionRegions) {
  const auto p = onOpenGrid("robots:\n  - {name: r1, start: p1, spec: \"F at(p3)\"}\n", 2048);
  ASSERT_EQ(p.workspace.regionCount(), std::size_t{1} << 22);
  expectEveryPlannerCosts(p, 2.0);
}

TEST(BigMaps, AStateTooLargeToPackStatesTheRealLimit) {
  // 65 robots on 100 regions: 7 bits of region, 1 of load and 1 of automaton state each
  // (585 bits), 7 robots to a 64-bit word: 10 words, more than the exact planner's 8.
  std::string yaml = "map: {grid: \"" + std::string(100, '.') + "\"}\nrobots:\n";
  for (int i = 1; i <= 65; ++i)
    yaml += "  - {name: r" + std::to_string(i) + ", start: p" + std::to_string(i) +
            ", spec: \"F at(p" + std::to_string(101 - i) + ")\"}\n";
  const auto r = core::baseline::planCentralized(testing::scenarioFromText(yaml));
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.reason,
            "the joint state of 65 robots and 0 movable objects on 100 regions needs 585 bits in "
            "10 words of 64 (a field does not straddle two words), more than the 8 words the "
            "exact planner packs a state into");
}

}  // namespace
}  // namespace lockstep
