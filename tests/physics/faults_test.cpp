// Physical faults (core::Fault): the world injects them at their time; the closed loop notices
// them from what the bodies do, never from the fault list.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/coord/decentralized.hpp"
#include "physics/closed_loop.hpp"
#include "physics/controller.hpp"
#include "physics/follower.hpp"
#include "tests/physics/physical_checks.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::physics {
namespace {

// The small warehouse of the library: aisles one cell wide between shelf blocks.
constexpr const char* kWarehouse = R"yaml(
map:
  grid: "...........\n.##.##.##..\n.##.##.##..\n...........\n.##.##.##..\n.##.##.##..\n...........\n"
  names: {dock_a: [0, 0], dock_b: [6, 0], pack: [3, 10], shelf_1: [1, 3], shelf_2: [5, 6]}
objects:
  - {name: tote_1, start: shelf_1}
  - {name: tote_2, start: shelf_2}
)yaml";

ClosedLoopResult closedLoop(const std::string& robotsAndFaults) {
  const core::Problem p = testing::scenarioFromText(kWarehouse + robotsAndFaults);
  return runClosedLoop(p, core::coord::defaultDecentralizedOptions());
}

std::size_t robotIndex(const core::Problem& p, const char* name) {
  return p.findRobot(name)->index();
}

// r3 drives down the aisle of column 3 (p4 -> shelf_1 -> p26 -> p37 ...) and its drive fails in
// the aisle; r1's shortest way to p37 is that aisle (4 moves), the way around 8 more.
constexpr const char* kStallInAisle = R"yaml(
robots:
  - {name: r1, start: p5, spec: "F at(p37)"}
  - {name: r2, start: dock_b, spec: "F in(tote_2, pack)"}
  - {name: r3, start: p4, spec: "F at(p70)"}
disturbances:
  - {time: 1.5, stall: r3}
)yaml";

TEST(PhysicalFaults, StalledRobotIsNoticedLeavesAndClosesTheAisle) {
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + kStallInAisle);
  const ClosedLoopResult r = runClosedLoop(p, core::coord::defaultDecentralizedOptions());
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  ASSERT_EQ(r.plan.noticed.size(), 1u);
  const core::Disturbance& d = r.plan.noticed[0];
  EXPECT_EQ(d.kind, core::Disturbance::Kind::Stall);
  EXPECT_EQ(d.robot.index(), robotIndex(p, "r3"));
  EXPECT_FALSE(r.plan.robotPresent[robotIndex(p, "r3")]) << "a stalled robot has left";
  // Its body stands in the aisle, where it stalled: closed to everyone.
  const auto shelf1 = *p.workspace.findRegion("shelf_1");
  EXPECT_NE(std::find(r.plan.blocked.begin(), r.plan.blocked.end(), shelf1), r.plan.blocked.end());
  // Nobody moves into a closed region once it is closed.
  for (std::size_t k = d.after; k < r.plan.events.size(); ++k) {
    const core::Event& e = r.plan.events[k];
    if (e.kind != core::ActionKind::Move) continue;
    EXPECT_EQ(std::find(r.plan.blocked.begin(), r.plan.blocked.end(), e.to), r.plan.blocked.end())
        << "event " << k + 1 << ": " << core::describe(p, e);
  }
  testing::expectValidRun(p, r.plan);
  expectValidPhysicalRun(core::withNoticed(p, r.plan.noticed), r.simulation);
  // The log tells when the drive failed and when the team noticed it, after that.
  ASSERT_GE(r.simulation.faultLog.size(), 2u);
  EXPECT_DOUBLE_EQ(r.simulation.faultLog[0].first, 1.5);
  EXPECT_EQ(r.simulation.faultLog[0].second, "r3's drive fails");
  EXPECT_GT(r.simulation.faultLog[1].first, 1.5);
  EXPECT_LT(r.simulation.faultLog[1].first, 1.5 + 3.0) << "noticed within a few seconds";
}

TEST(PhysicalFaults, StalledBodyStaysPutAndOthersKeepClearOfIt) {
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + kStallInAisle);
  const ClosedLoopResult r = runClosedLoop(p, core::coord::defaultDecentralizedOptions());
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  const std::size_t r3 = robotIndex(p, "r3");
  const double noticedAt = r.simulation.faultLog.at(1).first;
  const Sample* first = nullptr;
  for (const Sample& s : r.simulation.samples) {
    if (s.t < noticedAt) continue;
    ASSERT_TRUE(s.present[r3]) << "its body is still on the floor at " << s.t << " s";
    if (!first) first = &s;
    EXPECT_LT(distance(s.robots[r3], first->robots[r3]), 0.02) << "t = " << s.t;
    for (std::size_t j = 0; j < s.robots.size(); ++j) {
      if (j == r3 || !s.present[j]) continue;
      EXPECT_GT(distance(s.robots[j], s.robots[r3]), 2 * p.physics.robotRadius - 0.02)
          << p.robots[j].name << " at " << s.t << " s";
    }
  }
  ASSERT_NE(first, nullptr);
}

TEST(PhysicalFaults, RobotWhoseWayIsClosedGoesAround) {
  // Without the fault r1 takes the aisle: 4 moves. With r3 stalled in it, r1 goes around.
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + kStallInAisle);
  const ClosedLoopResult r = runClosedLoop(p, core::coord::defaultDecentralizedOptions());
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  const std::size_t r1 = robotIndex(p, "r1");
  EXPECT_GE(r.plan.robotCost[r1], 4.0 + 8.0);
}

TEST(PhysicalFaults, ASpecThatNeedsAClosedCellFailsAndTheOthersFinish) {
  // tote_1 lies in shelf_1, where r3 stalls: r4's delivery can no longer be made. r4 leaves
  // the team with the reason; r1 and r2 finish theirs.
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + R"yaml(
robots:
  - {name: r1, start: p5, spec: "F at(p37)"}
  - {name: r2, start: dock_b, spec: "F in(tote_2, pack)"}
  - {name: r3, start: p4, spec: "F at(p70)"}
  - {name: r4, start: p43, spec: "F in(tote_1, pack)"}
disturbances:
  - {time: 1.5, stall: r3}
)yaml");
  const ClosedLoopResult r = runClosedLoop(p, core::coord::defaultDecentralizedOptions());
  EXPECT_FALSE(r.plan.satisfied);
  EXPECT_NE(r.plan.reason.find("r4"), std::string::npos) << r.plan.reason;
  EXPECT_TRUE(r.plan.robotSatisfied[robotIndex(p, "r1")]) << r.plan.reason;
  EXPECT_TRUE(r.plan.robotSatisfied[robotIndex(p, "r2")]) << r.plan.reason;
  EXPECT_FALSE(r.plan.robotSatisfied[robotIndex(p, "r4")]);
  const core::RunReport rep = core::replay(core::withNoticed(p, r.plan.noticed), r.plan.events);
  EXPECT_TRUE(rep.legal) << rep.error;
}

TEST(PhysicalFaults, SlippedLoadIsNoticedAndPickedUpAgain) {
  const auto r = closedLoop(R"yaml(
robots:
  - {name: r1, start: dock_a, spec: "F in(tote_1, pack)"}
disturbances:
  - {time: 9, slip: r1}
)yaml");
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  ASSERT_EQ(r.plan.noticed.size(), 1u);
  EXPECT_EQ(r.plan.noticed[0].kind, core::Disturbance::Kind::Displace);
  EXPECT_TRUE(r.plan.blocked.empty());
  // r1 picked tote_1 twice: once at the shelf, once where it fell.
  const auto picks =
      std::count_if(r.plan.events.begin(), r.plan.events.end(),
                    [](const core::Event& e) { return e.kind == core::ActionKind::Pick; });
  EXPECT_EQ(picks, 2);
  EXPECT_NE(r.plan.events.back().kind, core::ActionKind::Move);
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + R"yaml(
robots:
  - {name: r1, start: dock_a, spec: "F in(tote_1, pack)"}
)yaml");
  testing::expectValidRun(p, r.plan);
}

TEST(PhysicalFaults, PushedRobotRecoversItsWayAndFinishes) {
  // r2 is thrown about two cells off its row while it drives along it.
  const core::Problem p = testing::scenarioFromText(R"yaml(
map: {grid: ".....\n.....\n.....\n"}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
  - {name: r2, start: p11, spec: "F at(p15)"}
disturbances:
  - {time: 2.0, push: r2, impulse: [-40, 30]}
)yaml");
  const ClosedLoopResult r = runClosedLoop(p, core::coord::defaultDecentralizedOptions());
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  EXPECT_TRUE(r.plan.noticed.empty()) << "a push needs no replanning";
  double farthest = 0.0;  // from the row of r2 (y = 0.5)
  for (const Sample& s : r.simulation.samples) farthest = std::max(farthest, s.robots[1].y() - 0.5);
  EXPECT_GT(farthest, 1.0) << "the push moved r2 out of its row";
  EXPECT_EQ(cellAt(p.workspace, r.simulation.samples.back().robots[1]),
            p.workspace.findRegion("p15"))
      << "and it came back to finish in its row";
  testing::expectValidRun(p, r.plan);
}

TEST(PhysicalFaults, OpenLoopStopsWithTheFaultNamed) {
  // Alone in the aisle: nobody touches r3, so its still body tells of its drive.
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + R"yaml(
robots:
  - {name: r3, start: p4, spec: "F at(p70)"}
disturbances:
  - {time: 1.5, stall: r3}
)yaml");
  const core::PlanResult plan = core::coord::planDecentralized(p);
  ASSERT_TRUE(plan.satisfied) << "planning ignores physical faults";
  const SimulationResult sim = simulatePlan(p, plan.events);
  EXPECT_FALSE(sim.finished);
  EXPECT_EQ(sim.reason, "r3 does not respond to its drive (a stall): the plan cannot go on");
}

TEST(PhysicalFaults, RunWithoutFaultsIsUnchangedByTheFaultWatch) {
  // The same scenario without its fault entry: nothing noticed, nothing logged.
  const core::Problem p = testing::scenarioFromText(std::string(kWarehouse) + R"yaml(
robots:
  - {name: r1, start: p5, spec: "F at(p37)"}
  - {name: r3, start: p4, spec: "F at(p70)"}
)yaml");
  const ClosedLoopResult r = runClosedLoop(p, core::coord::defaultDecentralizedOptions());
  ASSERT_TRUE(r.plan.satisfied);
  EXPECT_TRUE(r.plan.noticed.empty());
  EXPECT_TRUE(r.simulation.faultLog.empty());
  EXPECT_EQ(r.plan.robotCost[0], 4.0) << "r1 takes the aisle";
}

}  // namespace
}  // namespace lockstep::physics
