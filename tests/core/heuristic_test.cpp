// The A* heuristic must be admissible: on random small scenarios, A* and Dijkstra (no
// heuristic) find runs of the same cost, and both runs are valid.
#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "core/search/joint_search.hpp"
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

}  // namespace
}  // namespace lockstep
