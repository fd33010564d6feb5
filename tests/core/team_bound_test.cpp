#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/baseline/centralized.hpp"
#include "core/search/team_bound.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"

namespace lockstep {
namespace {

using core::search::teamLowerBound;

double boundOf(const core::Problem& p) {
  core::DistanceCache dist(p.workspace);
  const auto b = teamLowerBound(p, dist);
  EXPECT_TRUE(b.has_value()) << "no disturbances: a bound is claimed";
  return b.value_or(0.0);
}

TEST(TeamBound, NeverExceedsATestVectorOptimum) {
  const auto dir = testing::dataDir() / "testvectors";
  ASSERT_TRUE(std::filesystem::exists(dir / "optimal.json"))
      << "missing " << dir << " (data/ of the repository)";
  int count = 0, tight = 0;
  for (const auto& [file, optimum] : testing::testVectorOptima()) {
    SCOPED_TRACE(file);
    const double b = boundOf(maps::loadScenario(dir / file));
    EXPECT_LE(b, optimum);
    EXPECT_EQ(b, std::floor(b)) << "an integer";
    EXPECT_GT(b, 0.0) << "every vector needs work";
    tight += b == optimum;
    ++count;
  }
  EXPECT_EQ(count, 14);
  std::printf("bound equals the optimum on %d of %d test vectors\n", tight, count);
}

// The exact planner is the reference: a bound above its cost, or an infinite bound where it
// finds a run, would be a false certificate.
TEST(TeamBound, NeverExceedsTheExactOptimumOnGeneratedScenarios) {
  const auto dir = testing::campaignLibraryDir();
  testing::ScenarioShape shape = testing::smallShape();
  shape.maxRobots = 3;
  int solved = 0, tight = 0;
  double ratio = 0.0;
  // Many random specs are infeasible; the seeds go on until 200 scenarios have an optimum.
  for (std::uint64_t seed = 1; seed <= 1000 && solved < 200; ++seed) {
    testing::SeededChoices c(seed);
    const testing::RandomScenario s = testing::randomScenario(c, shape, dir);
    const auto p = testing::loadRandomScenario(s.yaml(), dir);
    const double b = boundOf(p);
    core::search::SearchOptions o = core::search::defaultSearchOptions();
    o.maxStates = 2'000'000;
    const auto r = core::baseline::planCentralized(p, o);
    if (!r.satisfied) continue;  // infeasible (any bound is right) or too large
    ++solved;
    EXPECT_LE(b, r.cost + 1e-9) << "seed " << seed << "\n" << s.yaml();
    tight += b >= r.cost - 1e-9;
    ratio += r.cost > 0 && b > 0 ? r.cost / b : 1.0;
  }
  std::printf("%d scenarios solved exactly, bound tight on %d, mean optimum / bound %.3f\n", solved,
              tight, solved ? ratio / solved : 0.0);
  EXPECT_EQ(solved, 200) << "enough scenarios are compared";
}

// Teams with several deliveries on open grids, where the walks to the objects' first picks
// (the assignment part of the bound) matter, and hand-overs could undercut a careless bound.
TEST(TeamBound, NeverExceedsTheExactOptimumOfGeneratedDeliveryTeams) {
  const std::string grids[] = {"......\n......\n......", ".....\n.#.#.\n.....\n.#.#.",
                               "........\n........"};
  int solved = 0, tight = 0;
  for (const std::string& grid : grids)
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const std::size_t robots = 2 + seed % 2, objects = 2 + (seed / 2) % 2;
      const auto p = testing::generatedScenario(grid, robots, objects, seed);
      const double b = boundOf(p);
      core::search::SearchOptions o = core::search::defaultSearchOptions();
      o.maxStates = 3'000'000;
      const auto r = core::baseline::planCentralized(p, o);
      if (!r.satisfied) continue;
      ++solved;
      EXPECT_LE(b, r.cost) << "seed " << seed << " on\n" << grid;
      tight += b == r.cost;
    }
  std::printf("%d generated teams solved exactly, bound tight on %d\n", solved, tight);
  EXPECT_GE(solved, 24);
}

// Example 1 of the thesis: r2 needs o1 (in p5) in p1; the object costs a pick, a drop and four
// moves, and the first pick needs a walk of a robot to p5: r1 stands there, so the bound is
// 6, the optimum.
TEST(TeamBound, ReachesTheOptimumOfThesisExample1) {
  EXPECT_EQ(boundOf(maps::loadScenario(testing::libraryFile("example-1.yaml"))), 6.0);
}

TEST(TeamBound, CountsTheWalkToTheFirstPick) {
  const auto p = testing::scenarioFromText(R"y(
map: {grid: "......"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p4)"}
objects:
  - {name: o1, start: p6}
)y");
  // 5 moves to o1, a pick, 2 moves back, a drop: the optimum 9, and the bound finds it.
  EXPECT_EQ(boundOf(p), 9.0);
}

TEST(TeamBound, IsInfiniteWhenARegionCannotBeReached) {
  const auto p = testing::scenarioFromText(R"y(
map: {grid: "..#.."}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
)y");
  EXPECT_TRUE(std::isinf(boundOf(p)));
}

TEST(TeamBound, RoundsDownWithFractionalWeights) {
  const auto p = testing::scenarioFromText(R"y(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F at(p4)", costs: {move: 0.5}}
)y");
  EXPECT_EQ(boundOf(p), 1.0);  // 1.5 moves' worth, and no fractional run costs less than 1.5
}

TEST(TeamBound, ClaimsNoBoundWhenTheScenarioHasDisturbances) {
  const auto p = testing::scenarioFromText(R"y(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p2)"}
objects:
  - {name: o1, start: p5}
disturbances:
  - {after: 0, displace: {object: o1, to: p2}}
)y");
  core::DistanceCache dist(p.workspace);
  EXPECT_FALSE(teamLowerBound(p, dist).has_value());
}

}  // namespace
}  // namespace lockstep
