#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/coord/decentralized.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/closed_loop.hpp"
#include "tests/physics/physical_checks.hpp"
#include "tests/support/disturbance_scenarios.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::physics {
namespace {

ClosedLoopResult closedLoop(const core::Problem& p, const SimulationDef& def = {}) {
  return runClosedLoop(p, core::coord::defaultDecentralizedOptions(), def);
}

void expectValidClosedLoop(const core::Problem& p, const ClosedLoopResult& r) {
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  EXPECT_EQ(r.simulation.events, r.plan.events) << "the run is what happened physically";
  EXPECT_EQ(r.simulation.eventTimes.size(), r.simulation.events.size());
  EXPECT_TRUE(std::is_sorted(r.simulation.eventTimes.begin(), r.simulation.eventTimes.end()));
  testing::expectValidRun(p, r.plan);
  expectValidPhysicalRun(p, r.simulation);
}

// Robots too wide to pass each other side by side (0.4 m in 1 m cells), r1 from p1 to p5 and
// r2 from p5 to p1, on the given grid.
core::Problem headOn(const std::string& grid) {
  std::string escaped;
  for (char c : grid) escaped += c == '\n' ? std::string("\\n") : std::string(1, c);
  return testing::scenarioFromText("map: {grid: \"" + escaped + "\"}\n" + R"yaml(
physics: {robot_radius: 0.4}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
  - {name: r2, start: p5, spec: "F at(p1)"}
)yaml");
}

std::size_t movesOf(const core::PlanResult& r, const char* robot, const core::Problem& p) {
  return static_cast<std::size_t>(std::count_if(r.events.begin(), r.events.end(), [&](auto& e) {
    return p.robots[e.robot.index()].name == robot && e.kind == core::ActionKind::Move;
  }));
}

TEST(ClosedLoopPhysics, LibraryScenariosCostWhatTheDiscreteRunCosts) {
  // Idle robots make room inside their cell, so nobody has to step out of the way. The closed
  // loop runs the agents online, as the discrete executor does; the improvement pass that
  // planDecentralized adds after a finished plan is not part of it.
  core::coord::DecentralizedOptions discrete;
  discrete.improve.enabled = false;
  for (const char* f :
       {"example-1.yaml", "example-2.yaml", "example-3.yaml", "warehouse-small.yaml"}) {
    SCOPED_TRACE(f);
    const auto p = maps::loadScenario(testing::libraryFile(f));
    const auto r = closedLoop(p);
    expectValidClosedLoop(p, r);
    EXPECT_EQ(r.plan.cost, core::coord::planDecentralized(p, discrete).cost);
  }
}

TEST(ClosedLoopPhysics, TheSameScenarioTwiceGivesTheSameTrajectory) {
  const auto p = maps::loadScenario(testing::libraryFile("example-3.yaml"));
  const auto a = closedLoop(p), b = closedLoop(p);
  EXPECT_EQ(hashOf(a.simulation), hashOf(b.simulation));
  EXPECT_EQ(a.plan.events, b.plan.events);
}

TEST(ClosedLoopPhysics, GeneratedScenariosSatisfyEverySpec) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto p = testing::generatedScenario(".....\n.#.#.\n.....\n.#...\n.....", 2 + seed % 3,
                                              1 + seed % 3, seed);
    if (!core::coord::planDecentralized(p).satisfied) continue;
    expectValidClosedLoop(p, closedLoop(p));
  }
}

TEST(ClosedLoopPhysics, DisturbancesAreHandledInTheLoop) {
  const auto p = testing::scenarioFromText(testing::kLeaveJoinDisplace);
  expectValidClosedLoop(p, closedLoop(p));
}

// A one-cell corridor with a pocket below its middle; robots too wide to pass side by side.
constexpr const char* kPocket = R"yaml(
map: {grid: ".....\n##.##"}
physics: {robot_radius: 0.4}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
  - {name: r2, start: p3, spec: "true"}
)yaml";

TEST(ClosedLoopPhysics, AnIdleRobotInTheWayYieldsWithARealMove) {
  const auto p = testing::scenarioFromText(kPocket);
  const auto r = closedLoop(p);
  expectValidClosedLoop(p, r);
  EXPECT_GE(movesOf(r.plan, "r2", p), 1u) << "r2 steps into the pocket: an event of the run";
  EXPECT_GT(r.plan.cost, 4.0) << "the yield move counts in the team cost";
  EXPECT_EQ(r.plan.robotCost[1], static_cast<double>(movesOf(r.plan, "r2", p)));
}

TEST(ClosedLoopPhysics, AHeadOnStandoffIsResolvedByTheRobotThatCanStepAside) {
  // Both robots drive toward each other and cannot pass; r1, beside the pocket, gives way.
  const auto p = headOn(".....\n##.##");
  const auto r = closedLoop(p);
  expectValidClosedLoop(p, r);
  const bool pocket = std::any_of(r.plan.events.begin(), r.plan.events.end(), [&](auto& e) {
    return e.robot.index() == 0 && e.kind == core::ActionKind::Move &&
           p.workspace.regionName(e.to) == "p8";
  });
  EXPECT_TRUE(pocket) << "r1 backs off into the pocket p8";
  EXPECT_EQ(r.plan.cost, 10.0) << "8 planned moves and the two of the detour";
}

TEST(ClosedLoopPhysics, ARobotThatGivesWayGoesAroundWhenThereIsAnotherWay) {
  // Head on in the top corridor, nowhere to step aside; the bottom corridor is a way around.
  const auto p = headOn(".....\n.###.\n.....");
  const auto r = closedLoop(p);
  expectValidClosedLoop(p, r);
  const bool around = std::any_of(r.plan.events.begin(), r.plan.events.end(), [&](auto& e) {
    return e.robot.index() == 1 && p.workspace.regionName(e.to) == "p13";
  });
  EXPECT_TRUE(around) << "r2, of lower priority, takes the bottom corridor";
  EXPECT_EQ(movesOf(r.plan, "r1", p), 4u) << "r1 keeps its way";
}

TEST(ClosedLoopPhysics, ThirtyRobotsOnAnOpenMapFinishAndNoStartedActionIsLost) {
  // Regression: a robot given up while stepping aside lost the action its agent had started
  // meanwhile; the agent waited for it forever and the team ended in a deadlock.
  const auto file = testing::dataDir() / "movingai" / "empty-32-32.map";
  ASSERT_TRUE(std::filesystem::exists(file)) << "missing " << file << " (data/ of the repository)";
  const core::Workspace ws = maps::loadMap(file);
  maps::GenerateOptions g;
  g.robots = 30;
  g.objects = 30;
  g.mix = true;
  g.seed = 1;
  const auto p = maps::loadScenarioFromString(maps::generateScenario(ws, file.string(), g),
                                              "crowd.yaml", file.parent_path());
  const auto r = closedLoop(p);
  expectValidClosedLoop(p, r);
  // The closed loop commits events as they happen, so it runs no improvement pass: it costs
  // about what the agents' plan costs before that pass.
  core::coord::DecentralizedOptions agentsOnly;
  agentsOnly.improve.enabled = false;
  EXPECT_LE(r.plan.cost, 1.01 * core::coord::planDecentralized(p, agentsOnly).cost);
}

TEST(ClosedLoopPhysics, AStandoffThatCannotBeResolvedEndsWithAReason) {
  // No pocket: neither robot can get out of the other's way.
  const auto p = headOn(".....");
  SimulationDef def;
  def.stuckSeconds = 4.0;
  const auto r = closedLoop(p, def);
  EXPECT_FALSE(r.plan.satisfied);
  EXPECT_NE(r.plan.reason.find("blocked"), std::string::npos) << r.plan.reason;
  EXPECT_LT(r.simulation.simulatedSeconds, 60.0) << "found early, not at the time limit";
}

}  // namespace
}  // namespace lockstep::physics
