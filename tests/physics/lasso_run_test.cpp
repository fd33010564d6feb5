// Lasso plans on Box2D: the prefix, then laps of the cycle, in closed loop; the keep-out guard
// that keeps the world's own moves (stepping aside) within every spec's safety parts.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/keep_out.hpp"
#include "physics/lasso_run.hpp"
#include "tests/physics/physical_checks.hpp"
#include "tests/support/lasso_checker.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::physics {
namespace {

core::Problem fullLtl(const std::string& yaml) {
  return maps::loadScenarioFromString(yaml, "lasso.yaml", ".", {.fullLtl = true});
}

core::Problem library(const char* file) {
  return maps::loadScenario(testing::libraryFile(file), {.fullLtl = true});
}

core::RegionId region(const core::Problem& p, const char* name) {
  return *p.workspace.findRegion(name);
}

// The team state after `events` from the start.
core::TeamState after(const core::Problem& p, const std::vector<core::Event>& events) {
  core::TeamState s = core::TeamState::initial(p);
  for (const core::Event& e : events) EXPECT_FALSE(core::applyEvent(p, s, e)) << describe(p, e);
  return s;
}

// The independent checker on `run` (what happened physically) followed by the cycle of `plan`
// forever: legal, the cycle closes, every spec holds; empty when all do.
std::string checkRunThenCycle(const core::Problem& p, const core::PlanResult& plan,
                              const std::vector<core::Event>& run) {
  core::PlanResult lasso = plan;
  lasso.events = run;
  core::scoreRun(p, lasso);
  lasso.satisfied = true;
  lasso.robotSatisfied.assign(p.robots.size(), true);
  return testing::checkLasso(p, lasso);
}

TEST(LassoSchedule, UnrollsThePrefixThenTheLapsEachEventWithItsLap) {
  const core::Problem p = library("patrol.yaml");
  const core::PlanResult plan = core::baseline::planCentralized(p);
  ASSERT_TRUE(plan.satisfied && plan.lasso) << plan.reason;
  ASSERT_EQ(plan.events.size(), 4u);
  ASSERT_EQ(plan.cycle.size(), 8u);
  const LassoSchedule s = unrollLasso(plan, 3);
  EXPECT_EQ(s.cycles, 3u);
  ASSERT_EQ(s.events.size(), 4u + 3 * 8u);
  for (std::size_t k = 0; k < s.events.size(); ++k) {
    const std::uint32_t lap = k < 4 ? 0 : static_cast<std::uint32_t>((k - 4) / 8 + 1);
    EXPECT_EQ(s.lap[k], lap) << k;
    EXPECT_EQ(s.events[k], k < 4 ? plan.events[k] : plan.cycle[(k - 4) % 8]) << k;
  }
  // The cycle closes: every lap ends where the prefix did.
  EXPECT_EQ(after(p, s.events), after(p, plan.events));
}

TEST(LassoSchedule, APlanWithoutACycleHasNoLaps) {
  const core::Problem p = library("keepout.yaml");
  const core::PlanResult plan = core::baseline::planCentralized(p);
  ASSERT_TRUE(plan.satisfied && plan.lasso) << plan.reason;
  const LassoSchedule s = unrollLasso(plan, 2);
  EXPECT_EQ(s.cycles, 0u);
  EXPECT_EQ(s.events, plan.events);
  EXPECT_TRUE(std::all_of(s.lap.begin(), s.lap.end(), [](std::uint32_t l) { return l == 0; }));
}

TEST(LassoSchedule, ExtraMovesTakeTheLapTheRunIsIn) {
  const core::Problem p = library("patrol.yaml");
  const core::PlanResult plan = core::baseline::planCentralized(p);
  const LassoSchedule s = unrollLasso(plan, 2);
  // r2 (done after the prefix) steps from p4 to p5 and back during r1's first lap.
  std::vector<core::Event> run(s.events.begin(), s.events.begin() + 6);
  const core::Event aside{
      core::RobotId::fromIndex(1), core::ActionKind::Move, region(p, "p4"), region(p, "p5"), {}};
  run.push_back(aside);
  run.push_back({aside.robot, core::ActionKind::Move, aside.to, aside.from, {}});
  run.insert(run.end(), s.events.begin() + 6, s.events.end());
  const std::vector<std::uint32_t> laps = lapsOf(s, run);
  ASSERT_EQ(laps.size(), run.size());
  EXPECT_EQ(laps[3], 0u) << "r2's drop: the prefix";
  EXPECT_EQ(laps[5], 1u);
  EXPECT_EQ(laps[6], 1u) << "r2's move aside comes in r1's first lap";
  EXPECT_EQ(laps[7], 1u);
  EXPECT_EQ(laps.back(), 2u);
}

TEST(LassoClosedLoop, ThePatrolRunsThePrefixAndEveryLapAndEndsWhereThePrefixDid) {
  const core::Problem p = library("patrol.yaml");
  const core::PlanResult plan = core::baseline::planCentralized(p);
  const LassoSchedule s = unrollLasso(plan, 2);
  const ClosedLoopResult r = runLassoClosedLoop(p, s);
  ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
  EXPECT_EQ(r.simulation.events, r.plan.events);
  expectValidPhysicalLassoRun(p, r.simulation);
  // Nobody had to get out of the way (r1 passes r2 inside p4): exactly the scheduled events,
  // each robot's in the schedule's order.
  ASSERT_EQ(r.plan.events.size(), s.events.size());
  for (std::size_t robot = 0; robot < p.robots.size(); ++robot) {
    std::vector<core::Event> planned, done;
    for (const auto& e : s.events)
      if (e.robot.index() == robot) planned.push_back(e);
    for (const auto& e : r.plan.events)
      if (e.robot.index() == robot) done.push_back(e);
    EXPECT_EQ(done, planned) << p.robots[robot].name;
  }
  EXPECT_EQ(after(p, r.plan.events), after(p, plan.events)) << "two laps end at s_k";
  EXPECT_EQ(checkRunThenCycle(p, plan, r.plan.events), "");
  const std::vector<std::uint32_t> laps = lapsOf(s, r.simulation.events);
  EXPECT_EQ(std::count(laps.begin(), laps.end(), 1u), 8);
  EXPECT_EQ(std::count(laps.begin(), laps.end(), 2u), 8);
}

// r1 patrols the corridor p6 ... p10 through p8, where r2 stands; robots too wide to pass
// (0.4 m in 1 m cells), so r2 must step out into one of the pockets p3 (above) and p13
// (below) each time r1 comes by. r2 must never enter `keepOut`.
core::Problem pocketPatrol(const char* keepOut) {
  return fullLtl(std::string(R"yaml(
map: {grid: "##.##\n.....\n##.##"}
physics: {robot_radius: 0.4}
robots:
  - {name: r1, start: p6, spec: "G F at(p6) & G F at(p10)"}
  - {name: r2, start: p8, spec: "G !at()yaml") +
                 keepOut + ")\"}\n");
}

// How often r2 entered `cell` in the run.
long entries(const core::Problem& p, const core::PlanResult& run, const char* cell) {
  return std::count_if(run.events.begin(), run.events.end(), [&](const core::Event& e) {
    return e.robot.index() == 1 && e.kind == core::ActionKind::Move && e.to == region(p, cell);
  });
}

TEST(LassoClosedLoop, ARobotSteppingAsideNeverEntersItsKeepOutRegion) {
  // Which pocket r2 would take does not matter: with either one kept out, it takes the other,
  // every time, and comes back to p8 (the cycle closes).
  for (const auto& [out, other] : {std::pair{"p3", "p13"}, std::pair{"p13", "p3"}}) {
    SCOPED_TRACE(std::string("keep-out ") + out);
    const core::Problem p = pocketPatrol(out);
    const core::PlanResult plan = core::baseline::planCentralized(p);
    ASSERT_TRUE(plan.satisfied && plan.lasso) << plan.reason;
    const LassoSchedule s = unrollLasso(plan, 2);
    const ClosedLoopResult r = runLassoClosedLoop(p, s);
    ASSERT_TRUE(r.plan.satisfied) << r.plan.reason;
    expectValidPhysicalLassoRun(p, r.simulation);
    EXPECT_EQ(entries(p, r.plan, out), 0) << "r2 entered its keep-out region";
    EXPECT_GE(entries(p, r.plan, other), 2) << "r2 steps aside once per pass of r1";
    EXPECT_EQ(after(p, r.plan.events), after(p, plan.events)) << "r2 is back in p8 at the end";
    EXPECT_EQ(checkRunThenCycle(p, plan, r.plan.events), "");
  }
}

TEST(KeepOutGuard, RefusesAMoveIntoARegionASafetyPartForbidsNow) {
  const core::Problem p = fullLtl(R"yaml(
map: {grid: "...\n..."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p3) & G (carry(o1) -> !at(p2))"}
  - {name: r2, start: p5, spec: "F at(p6)"}
objects:
  - {name: o1, start: p1}
)yaml");
  core::TeamState s = core::TeamState::initial(p);
  KeepOutGuard guard(p, s);
  EXPECT_TRUE(guard.active());
  const core::RobotId r1 = core::RobotId::fromIndex(0), r2 = core::RobotId::fromIndex(1);
  EXPECT_TRUE(guard.allows(s, r1, region(p, "p2"))) << "empty-handed, p2 is fine";
  const core::Event pick{r1, core::ActionKind::Pick, region(p, "p1"), region(p, "p1"),
                         core::ObjectId::fromIndex(0)};
  ASSERT_FALSE(core::applyEvent(p, s, pick));
  guard.advance(s);
  EXPECT_FALSE(guard.allows(s, r1, region(p, "p2"))) << "carrying o1, p2 is kept out";
  EXPECT_TRUE(guard.allows(s, r1, region(p, "p4")));
  EXPECT_TRUE(guard.allows(s, r2, region(p, "p2"))) << "r2's spec is co-safe: not followed";
  EXPECT_FALSE(guard.allows(s, r1, region(p, "p3"))) << "not a neighbour of p1: no such move";
  EXPECT_FALSE(guard.broken(r1));
}

TEST(KeepOutGuard, AllowsEverythingWhenEverySpecIsCoSafe) {
  const core::Problem p = fullLtl(R"yaml(
map: {grid: "..."}
robots:
  - {name: r1, start: p1, spec: "!at(p2) U at(p3)"}
)yaml");
  const core::TeamState s = core::TeamState::initial(p);
  KeepOutGuard guard(p, s);
  EXPECT_FALSE(guard.active()) << "co-safe specs keep their robots' own checks";
  EXPECT_TRUE(guard.allows(s, core::RobotId::fromIndex(0), region(p, "p2")));
}

}  // namespace
}  // namespace lockstep::physics
