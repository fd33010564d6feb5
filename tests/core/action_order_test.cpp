// The partial-order reduction of the exact search (core/search/action_order.hpp) must keep an
// optimum: the reduced search finds runs of the cost the full search finds, on generated
// scenarios and on specs where the order of two robots' actions is what matters (Until,
// specs over another robot's objects), and it stores fewer states where robots are independent.
#include <gtest/gtest.h>

#include <string>

#include "core/baseline/centralized.hpp"
#include "core/search/joint_search.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

core::search::SearchOptions options(bool reduce, bool heuristic) {
  core::search::SearchOptions o;
  o.reduceOrders = reduce;
  o.useHeuristic = heuristic;
  o.maxStates = 400'000;
  return o;
}

bool decided(const core::PlanResult& r) {
  return r.satisfied || r.reason.find("--max-states") == std::string::npos;
}

// Plans `p` reduced and in full, with A* and with Dijkstra; every decided pair must agree.
// Returns whether all four were decided.
bool expectReducedMatchesFull(const core::Problem& p) {
  const auto full = core::baseline::planCentralized(p, options(false, true));
  const auto reduced = core::baseline::planCentralized(p, options(true, true));
  const auto reducedDijkstra = core::baseline::planCentralized(p, options(true, false));
  if (!decided(full) || !decided(reduced) || !decided(reducedDijkstra)) return false;
  EXPECT_EQ(full.satisfied, reduced.satisfied) << full.reason << " / " << reduced.reason;
  EXPECT_EQ(full.satisfied, reducedDijkstra.satisfied) << reducedDijkstra.reason;
  if (!full.satisfied) return true;
  EXPECT_NEAR(full.cost, reduced.cost, 1e-9);
  EXPECT_NEAR(full.cost, reducedDijkstra.cost, 1e-9);
  EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, reduced.events)).allSatisfied());
  EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, reducedDijkstra.events)).allSatisfied());
  return true;
}

TEST(ActionOrder, ReducedSearchMatchesTheFullSearchOnSixHundredGeneratedScenarios) {
  const auto dir = testing::campaignLibraryDir();
  std::size_t compared = 0, teams = 0;
  for (std::size_t i = 0; i < 600; ++i) {
    testing::SeededChoices c(testing::scenarioSeed(424242, i));
    const testing::ScenarioShape shape = i % 2 ? testing::tinyShape() : testing::smallShape();
    const testing::RandomScenario s = testing::randomScenario(c, shape, dir);
    const core::Problem p = testing::loadRandomScenario(s.yaml(), dir);
    if (!p.disturbances.empty()) continue;
    bool coSafe = true;
    for (const auto& r : p.robots) coSafe = coSafe && p.formulas.coSafe(r.spec);
    if (!coSafe) continue;
    SCOPED_TRACE(s.yaml());
    if (expectReducedMatchesFull(p)) {
      ++compared;
      if (p.robots.size() >= 2) ++teams;
    }
  }
  EXPECT_GE(compared, 450u);
  EXPECT_GE(teams, 250u);
}

// Generated mixed specs (F in, sequences, !at(b) U in(o, a), F at & F in) on small grids, with
// every robot's spec over objects any robot may carry.
TEST(ActionOrder, ReducedSearchMatchesTheFullSearchOnMixedSpecs) {
  const char* grids[] = {".....\\n.#...\\n.....", "....\\n....\\n....", "......\\n..#..."};
  std::size_t compared = 0;
  for (const char* grid : grids) {
    const core::Workspace ws =
        maps::loadMapFromString(std::string("grid: \"") + grid + "\"\n", "m.yaml");
    for (std::size_t robots = 2; robots <= 3; ++robots) {
      for (std::uint64_t seed = 0; seed < 20; ++seed) {
        maps::GenerateOptions opt;
        opt.robots = robots;
        opt.objects = robots == 2 ? 2 : 1 + seed % 2;
        opt.mix = true;
        opt.seed = seed;
        std::string yaml = maps::generateScenario(ws, "m.yaml", opt);
        yaml.replace(yaml.find("map: m.yaml"), 11, std::string("map: {grid: \"") + grid + "\"}");
        SCOPED_TRACE(yaml);
        if (expectReducedMatchesFull(testing::scenarioFromText(yaml))) ++compared;
      }
    }
  }
  EXPECT_GE(compared, 100u);
}

// Scenarios where the interleaving of two robots' actions decides what the specs see.
TEST(ActionOrder, ReducedSearchKeepsTheOrdersThatSpecsObserve) {
  const char* scenarios[] = {
      // r2 may deliver o1 to p9 only once r1 has reached p5 (r1's Until reads o1's place).
      R"yaml(
map: {grid: ".....\n.....\n....."}
robots:
  - {name: r1, start: p1, spec: "!in(o1, p9) U at(p5)"}
  - {name: r2, start: p15, spec: "F in(o1, p9)"}
objects:
  - {name: o1, start: p13}
)yaml",
      // r1's spec is over o1 and its own p3; r2 may not stand in p3 itself before o2 lies in
      // p11, and o2 starts in p2, next to r1's way.
      R"yaml(
map: {grid: ".....\n.....\n....."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5) & F at(p3)", costs: {move: 2}}
  - {name: r2, start: p10, spec: "!at(p3) U in(o2, p11)"}
objects:
  - {name: o1, start: p9}
  - {name: o2, start: p2}
)yaml",
      // Three robots, a hand-over in the middle: r1 wants o1 in p8 while it stands in p1.
      R"yaml(
map: {grid: "....\n...."}
robots:
  - {name: r1, start: p1, spec: "F (in(o1, p8) & at(p1))"}
  - {name: r2, start: p5, spec: "!carry(o1) U at(p4)", costs: {move: 3}}
  - {name: r3, start: p6, spec: "F in(o2, p3)"}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p7}
)yaml",
      // Both robots' specs read both objects: a drop of one is seen by the other's automaton.
      R"yaml(
map: {grid: "....\n....\n...."}
robots:
  - {name: r1, start: p1, spec: "!in(o2, p4) U in(o1, p12)"}
  - {name: r2, start: p12, spec: "F in(o2, p4) & !in(o1, p12) U carry(o2)"}
objects:
  - {name: o1, start: p5}
  - {name: o2, start: p8}
)yaml",
  };
  for (const char* yaml : scenarios) {
    SCOPED_TRACE(yaml);
    const core::Problem p = testing::scenarioFromText(yaml);
    EXPECT_TRUE(expectReducedMatchesFull(p));
  }
}

// Two robots with independent deliveries on a 32 x 32 MovingAI map: the full search stores
// the interleavings of their walks, the reduced one lets each walk end in its robot's next
// pick or drop and orders the robots' independent blocks. (Seed 7 was used before the
// heuristic priced the walks to the first picks: its A* now stores few interleavings either
// way; seed 1's does, 27,744 states expanded in full against 664.)
TEST(ActionOrder, IndependentDeliveriesOnARealMapExpandFewerStates) {
  const auto map = testing::dataDir() / "movingai" / "random-32-32-10.map";
  const core::Workspace ws = maps::loadMap(map.string());
  maps::GenerateOptions opt;
  opt.robots = 2;
  opt.objects = 2;
  opt.seed = 1;
  std::string yaml = maps::generateScenario(ws, map.string(), opt);
  SCOPED_TRACE(yaml);
  const core::Problem p = testing::scenarioFromText(yaml);
  const auto full = core::baseline::planCentralized(p, options(false, true));
  const auto reduced = core::baseline::planCentralized(p, options(true, true));
  ASSERT_TRUE(full.satisfied) << full.reason;
  ASSERT_TRUE(reduced.satisfied) << reduced.reason;
  EXPECT_EQ(full.cost, reduced.cost);
  EXPECT_LT(reduced.statesExpanded, 2'000u);
  EXPECT_GT(full.statesExpanded, 5 * reduced.statesExpanded);
}

}  // namespace
}  // namespace lockstep
