// The A* heuristic must be admissible: on random small scenarios, A* and Dijkstra (no
// heuristic) find runs of the same cost, and both runs are valid.
#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "core/search/joint_search.hpp"
#include "core/search/lower_bound.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

struct Case {
  const char* grid;
  std::size_t robots, objects;
};

TEST(Heuristic, AStarAndDijkstraAgreeOnRandomScenarios) {
  const Case cases[] = {{"....\\n.#..\\n....", 2, 1},
                        {"....\\n....\\n..#.", 2, 2},
                        {".....\\n.#.#.", 3, 1},
                        {"...\\n...\\n...", 2, 2},
                        {"......", 3, 2}};
  int checked = 0;
  for (const Case& c : cases) {
    const std::string mapYaml = std::string("grid: \"") + c.grid + "\"\n";
    const core::Workspace ws = maps::loadMapFromString(mapYaml, "m.yaml");
    for (std::uint64_t seed = 0; seed < 24; ++seed) {
      maps::GenerateOptions opt;
      opt.robots = c.robots;
      opt.objects = c.objects;
      opt.mix = true;
      opt.seed = seed;
      std::string yaml = maps::generateScenario(ws, "m.yaml", opt);
      yaml.replace(yaml.find("map: m.yaml"), 11, std::string("map: {grid: \"") + c.grid + "\"}");
      SCOPED_TRACE(yaml);
      // Cost weights vary too, fractional ones included.
      const core::Problem base = maps::loadScenarioFromString(yaml, "h.yaml", ".");
      core::Problem p = base;
      for (std::size_t i = 0; i < p.robots.size(); ++i) {
        p.robots[i].costs.move = 1.0 + static_cast<double>((seed + i) % 3) * 0.5;
        p.robots[i].costs.pick = 1.0 + static_cast<double>(i % 2);
      }
      core::search::SearchOptions dijkstra;
      dijkstra.useHeuristic = false;
      const auto a = core::baseline::planCentralized(p);
      const auto d = core::baseline::planCentralized(p, dijkstra);
      ASSERT_EQ(a.satisfied, d.satisfied) << a.reason << " / " << d.reason;
      if (!a.satisfied) continue;
      EXPECT_NEAR(a.cost, d.cost, 1e-9);
      EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, a.events)).allSatisfied());
      EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, d.events)).allSatisfied());
      ++checked;
    }
  }
  EXPECT_GT(checked, 90);
}

TEST(Heuristic, SequencingBoundAddsTheLegAfterTheFirstTarget) {
  // Alone, r1 must bring o1 from p3 to p5 (2 + 2 moves, pick, drop) and then walk back to p1
  // (4 moves): the bound sees the whole chain, which is also the optimum.
  const auto p = testing::scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F (in(o1, p5) & F at(p1))"}
  - {name: r2, start: p1}
objects:
  - {name: o1, start: p3}
)yaml");
  core::DistanceCache dist(p.workspace);
  const core::TeamState s = core::TeamState::initial(p);
  const core::RobotId r1 = core::RobotId::fromIndex(0), r2 = core::RobotId::fromIndex(1);
  const auto alone = core::search::lowerBound(p, p.formulas, p.robots[0].spec, r1, s, {r1}, dist);
  EXPECT_EQ(alone.team, 10.0);
  // With r2 acting too, r2 might make the drop while r1 waits at p1: no chain through p5.
  const auto team =
      core::search::lowerBound(p, p.formulas, p.robots[0].spec, r1, s, {r1, r2}, dist);
  EXPECT_EQ(team.team, 6.0);
  EXPECT_EQ(core::baseline::planCentralized(p).cost, 6.0);
}

// A* with an inadmissible bound returns a plan, just not the cheapest: compare with Dijkstra
// and with the optimum worked out by hand.
void expectOptimum(const core::Problem& p, double optimum) {
  core::search::SearchOptions dijkstra;
  dijkstra.useHeuristic = false;
  const auto a = core::baseline::planCentralized(p);
  const auto d = core::baseline::planCentralized(p, dijkstra);
  ASSERT_TRUE(a.satisfied) << a.reason;
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.cost, optimum);
  EXPECT_EQ(a.cost, optimum);
  testing::expectValidRun(p, a);
}

TEST(Heuristic, CarryIsNotChargedTheWalkWhenAnotherRobotCanBringTheObject) {
  // r2 fetches o1 (p4 -> p5 -> p10, pick), drops it in p5 (its `U` spec holds), picks it
  // again and carries it p5 -> p10 -> p15 -> p20 -> p19 -> p18, where it drops it: 12. r1
  // picks it there (1) and moves to p17 (2): 15. r1 fetching o1 itself costs 16. The bound
  // charged r1's own walk to o1 (8) to carry(o1), so A* settled for 16.
  const auto p = testing::scenarioFromText(R"yaml(
map: {grid: ".....\n.....\n.....\n.....\n....."}
robots:
  - {name: r1, start: p18, spec: "F carry(o1) & F at(p17)", costs: {move: 2}}
  - {name: r2, start: p4, spec: "!at(p25) U in(o1, p5)"}
objects:
  - {name: o1, start: p10}
)yaml");
  expectOptimum(p, 15.0);
  core::DistanceCache dist(p.workspace);
  const core::TeamState s = core::TeamState::initial(p);
  const core::RobotId r1 = core::RobotId::fromIndex(0), r2 = core::RobotId::fromIndex(1);
  const auto b = core::search::lowerBound(p, p.formulas, p.robots[0].spec, r1, s, {r1, r2}, dist);
  EXPECT_LE(b.own, 3.0) << "r1 itself pays 3 in the optimum";
  EXPECT_LE(b.team, 15.0);
  // Alone, r1 must walk to o1: pick and 4 moves of 2.
  const auto alone = core::search::lowerBound(p, p.formulas, p.robots[0].spec, r1, s, {r1}, dist);
  EXPECT_EQ(alone.own, 9.0);
}

TEST(Heuristic, DeliveryBoundAllowsAHandOverToACheaperRobot) {
  // o1 must go from p1 to p21. r1 (move 3) carries it to p11 (1 + 30 + 1), where r2 (move 2)
  // takes it on to p21 (1 + 20 + 1): 54. Either robot alone pays 62; handing over anywhere
  // else costs more (one cell earlier: 27 + 2 + 2 + 22 + 2 = 55). The bound took one robot
  // for the whole delivery (62), and A* returned 57.
  const auto p = testing::scenarioFromText(R"yaml(
map: {grid: "....................."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p21)", costs: {move: 3}}
  - {name: r2, start: p11, costs: {move: 2}}
objects:
  - {name: o1, start: p1}
)yaml");
  expectOptimum(p, 54.0);
}

// Scenarios where A* and Dijkstra disagreed before the two fixes above (random search over
// small grids with carry atoms, `U` and per-robot costs).
TEST(Heuristic, AStarFindsTheOptimumOnMixedCostScenariosWithCarryAtoms) {
  const struct {
    const char* yaml;
    double optimum;
  } cases[] = {
      {R"yaml(
map: {grid: "....\n....\n..#.\n....\n..#."}
robots:
  - {name: r1, start: p3, spec: "(F in(o1, p8)) | (F in(o1, p3))"}
  - {name: r2, start: p17, spec: "((F in(o1, p7)) | (F in(o1, p17))) & (F carry(o1))", costs: {move: 3, pick: 2, drop: 2}}
  - {name: r3, start: p7, spec: "F (in(o1, p8) & F at(p10))"}
objects:
  - {name: o1, start: p10}
)yaml",
       17.0},
      {R"yaml(
map: {grid: "....\n....\n#...\n...#"}
robots:
  - {name: r1, start: p6, spec: "F (in(o2, p12) & F at(p11))", costs: {move: 1, pick: 1, drop: 1}}
  - {name: r2, start: p3, spec: "((F at(p15)) | (F in(o2, p12))) | (F (at(p3) & F carry(o1)))"}
  - {name: r3, start: p5, spec: "(F (carry(o2) & F in(o2, p11))) | (F in(o1, p1) & !in(o1, p3) U at(p11))", costs: {move: 3, pick: 2, drop: 2}}
objects:
  - {name: o1, start: p3}
  - {name: o2, start: p15}
)yaml",
       22.0},
      {R"yaml(
map: {grid: "...\n...\n..."}
robots:
  - {name: r1, start: p5, spec: "F in(o2, p9)", costs: {move: 1, pick: 1, drop: 2}}
  - {name: r2, start: p5, spec: "F carry(o2)"}
  - {name: r3, start: p7, spec: "F in(o1, p6) & !in(o2, p9) U carry(o2)", costs: {move: 3, pick: 2, drop: 2}}
objects:
  - {name: o1, start: p7}
  - {name: o2, start: p3}
)yaml",
       22.0},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.yaml);
    expectOptimum(testing::scenarioFromText(c.yaml), c.optimum);
  }
}

}  // namespace
}  // namespace lockstep
