#include <gtest/gtest.h>

#include <cmath>

#include "maps/scenario_loader.hpp"
#include "physics/actuation.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::physics {
namespace {

// example-1: r1 starts in p5, where o1 lies.
core::Problem exampleOne() {
  return maps::loadScenario(testing::libraryFile("example-1.yaml"));
}

core::Event actionOfR1(const core::Problem& p, core::ActionKind kind) {
  const core::RegionId p5 = *p.workspace.findRegion("p5");
  return core::Event{core::RobotId::fromIndex(0), kind, p5, p5, core::ObjectId::fromIndex(0)};
}

TEST(ProgressWatch, StallsUntilTheDistanceShrinksByMoreThanEpsilon) {
  ProgressWatch w;
  EXPECT_EQ(w.stalled(1.0, 2.0, 0.1), 0.0) << "the first note starts the watch";
  EXPECT_EQ(w.stalled(2.0, 1.95, 0.1), 1.0) << "5 cm closer is no progress at 10 cm";
  EXPECT_EQ(w.stalled(3.0, 1.85, 0.1), 0.0) << "15 cm closer is";
  EXPECT_EQ(w.stalled(4.5, 1.9, 0.1), 1.5);
}

TEST(Actuation, APickNeedsTheRobotWithinReachOfTheObject) {
  const core::Problem p = exampleOne();
  const core::Event pick = actionOfR1(p, core::ActionKind::Pick);
  EXPECT_TRUE(Actuator(p, defaultSimulationDef()).arrived(pick)) << "r1 stands still on o1";
  SimulationDef def;
  def.actuation.reachCells = 0.0;
  EXPECT_FALSE(Actuator(p, def).arrived(pick)) << "no distance is within a reach of 0";
}

TEST(Actuation, AMovingRobotCanDropButNotPick) {
  const core::Problem p = exampleOne();
  Actuator act(p, defaultSimulationDef());
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  const core::Event pick = actionOfR1(p, core::ActionKind::Pick);
  const core::Event drop = actionOfR1(p, core::ActionKind::Drop);
  const double stillSpeed = act.def().actuation.stillSpeed;
  for (int i = 0; i < 60; ++i) {
    const Vec v = act.world().robotVelocity(r1);
    if (std::hypot(v.x(), v.y()) >= 2.0 * stillSpeed) break;
    act.world().drive(r1, {1.0, 0.0});
    act.world().step();
  }
  const Vec v = act.world().robotVelocity(r1);
  ASSERT_GE(std::hypot(v.x(), v.y()), stillSpeed) << "r1 moves";
  ASSERT_LT(act.remaining(drop), act.def().actuation.dropReachCells * p.workspace.cellSize())
      << "still near the centre of p5";
  EXPECT_FALSE(act.arrived(pick)) << "a pick waits until the robot stands still";
  EXPECT_TRUE(act.arrived(drop)) << "a drop near the centre takes effect on the way";
}

TEST(Actuation, TheTimeLimitGrowsWithTheEventsUnlessMaxTimeIsSet) {
  const core::Problem p = exampleOne();
  SimulationDef def;
  EXPECT_DOUBLE_EQ(Actuator(p, def).timeLimit(4), 30.0 + 3.0 * 4);
  def.actuation.timeLimitSecondsPerEvent = 1.0;
  EXPECT_DOUBLE_EQ(Actuator(p, def).timeLimit(4), 34.0);
  def.maxTimeSeconds = 7.0;
  EXPECT_DOUBLE_EQ(Actuator(p, def).timeLimit(4), 7.0);
}

TEST(Actuation, StepsAreSampledEverySampleSeconds) {
  const core::Problem p = exampleOne();
  SimulationDef def;
  def.sampleSeconds = 3 * p.physics.timeStepSeconds;
  Actuator act(p, def);
  const std::vector<std::uint8_t> present(p.robots.size(), 1);
  for (int i = 0; i < 10; ++i) act.step(present);
  const SimulationResult r = act.result(present);
  ASSERT_EQ(r.samples.size(), 4u) << "after steps 3, 6 and 9, and the last one";
  EXPECT_DOUBLE_EQ(r.samples[0].t, 3 * p.physics.timeStepSeconds);
  EXPECT_DOUBLE_EQ(r.simulatedSeconds, 10 * p.physics.timeStepSeconds);
}

TEST(Actuation, TheScenarioSetsTheTimeStepAndTheMasses) {
  const core::Problem p = testing::scenarioFromText(R"yaml(
map: {grid: "...\n"}
robots: [{name: r1, start: p1, spec: "F at(p3)"}]
objects: [{name: o1, start: p1}]
physics: {time_step: 0.01, robot_mass: 30, object_mass: 5}
)yaml");
  Actuator act(p, SimulationDef{});
  EXPECT_EQ(act.world().timeStep(), 0.01);
  const std::vector<std::uint8_t> present(1, 1);
  for (int i = 0; i < 7; ++i) act.step(present);
  EXPECT_DOUBLE_EQ(act.world().time(), 0.07);
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  EXPECT_NEAR(act.world().robotMass(r1), 30.0, 1e-3);
  act.pick(r1, core::ObjectId::fromIndex(0));
  EXPECT_NEAR(act.world().robotMass(r1), 35.0, 1e-3);
}

}  // namespace
}  // namespace lockstep::physics
