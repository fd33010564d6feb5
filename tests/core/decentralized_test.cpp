#include <gtest/gtest.h>

#include <chrono>

#include <algorithm>
#include <filesystem>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "core/plan/robot_plan.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/disturbance_scenarios.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::coord::DecentralizedOptions;
using core::coord::planDecentralized;
using testing::scenarioFromText;

TEST(Decentralized, EveryTestVectorRunIsValidAndCloseToTheOptimum) {
  const auto dir = testing::dataDir() / "testvectors";
  ASSERT_TRUE(std::filesystem::exists(dir)) << "missing " << dir << " (data/ of the repository)";
  std::vector<double> ratios;
  for (int i = 0; i < 14; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "vector-%02d.yaml", i);
    const auto p = maps::loadScenario(dir / name);
    const auto r = planDecentralized(p);
    ASSERT_TRUE(r.satisfied) << name << ": " << r.reason;
    testing::expectValidRun(p, r);
    const auto c = core::baseline::planCentralized(p);
    ASSERT_TRUE(c.satisfied);
    EXPECT_GE(r.cost, c.cost - 1e-9) << name << ": nothing beats the optimum";
    ratios.push_back(r.cost / c.cost);
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LE(ratios[ratios.size() / 2], 1.10);
}

TEST(Decentralized, GeneratedScenariosAreValidWithMedianCostWithinTenPercent) {
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const auto p = testing::generatedScenario(".....\n.#.#.\n.....\n.#...\n.....", 2 + seed % 2,
                                              1 + seed % 3, seed);
    const auto c = core::baseline::planCentralized(p);
    if (!c.satisfied) continue;
    const auto r = planDecentralized(p);
    ASSERT_TRUE(r.satisfied) << "seed " << seed << ": " << r.reason;
    testing::expectValidRun(p, r);
    ratios.push_back(r.cost / c.cost);
  }
  ASSERT_GE(ratios.size(), 12u);
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LE(ratios[ratios.size() / 2], 1.10);
}

TEST(Decentralized, SameInputGivesTheSameRunAndTrace) {
  const auto p = maps::loadScenario(testing::libraryFile("warehouse-small.yaml"));
  std::string t1, t2;
  DecentralizedOptions o1, o2;
  o1.trace = [&](const std::string& l) { t1 += l + "\n"; };
  o2.trace = [&](const std::string& l) { t2 += l + "\n"; };
  const auto a = planDecentralized(p, o1);
  const auto b = planDecentralized(p, o2);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(t1, t2);
  EXPECT_NE(t1.find("\"type\":\"requests\""), std::string::npos);
  EXPECT_NE(t1.find("\"type\":\"order\""), std::string::npos);
  EXPECT_NE(t1.find("\"type\":\"transition\""), std::string::npos);
}

// The team shares one set of distance tables; what it already holds (here: every table of the
// map, filled by an earlier run) changes no decision.
TEST(Decentralized, SharedDistanceTablesChangeNoPlan) {
  const auto p = maps::loadScenario(testing::libraryFile("warehouse-small.yaml"));
  const auto fresh = planDecentralized(p);
  core::DistanceCache full(p.workspace);
  for (std::size_t r = 0; r < p.workspace.regionCount(); ++r)
    (void)full.table(core::RegionId::fromIndex(r));
  DecentralizedOptions o;
  o.distances = &full;
  const auto warm = planDecentralized(p, o);
  ASSERT_TRUE(fresh.satisfied);
  EXPECT_EQ(fresh.events, warm.events);
  EXPECT_EQ(fresh.statesExpanded, warm.statesExpanded);
}

// r1 needs o2 kept out of p2 until o1 is in p5; r2 wants o2 in p2. Without r1's lock, r2 would
// be free to break r1's spec.
constexpr const char* kLockScenario = R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p3, spec: "F at(p1) & (!in(o2, p2) U in(o1, p5))"}
  - {name: r2, start: p2, spec: "F in(o2, p2)"}
objects:
  - {name: o1, start: p4}
  - {name: o2, start: p1}
)yaml";

TEST(Locks, AnObjectTheSpecNeedsInPlaceIsLocked) {
  const auto p = scenarioFromText(kLockScenario);
  core::ltl::FormulaStore store = p.formulas;
  core::ltl::Dfa dfa(store, p.robots[0].spec);
  const core::TeamState s = core::TeamState::initial(p);
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  const auto q = dfa.step(core::ltl::Dfa::kInitial, core::letterOf(store, dfa, r1, s));
  core::DistanceCache dist(p.workspace);
  auto plan = core::plan::planRobot(p, store, dfa, r1, s, q, dist);
  ASSERT_TRUE(plan.found) << plan.reason;
  core::plan::lockPlan(plan, p, store, dfa, core::ltl::Dfa::kInitial, q);
  const core::ObjectId o2 = core::ObjectId::fromIndex(1);
  bool locked = false;
  for (std::size_t i = 0; i + 1 < plan.states.size(); ++i)
    locked |= std::count(plan.locks[i].begin(), plan.locks[i].end(), o2) > 0;
  EXPECT_TRUE(locked) << "o2 must stay out of p2 until o1 is delivered";
  EXPECT_TRUE(plan.locks.back().empty()) << "Def. 13.3: no locks in the last state";
}

TEST(Locks, TheLockMakesTheOtherRobotWait) {
  const auto p = scenarioFromText(kLockScenario);
  const auto r = planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  testing::expectValidRun(p, r);
}

TEST(Disturbances, ARobotLeavingWithAnObjectDropsItAndTheOthersFinish) {
  const auto p = scenarioFromText(testing::kLeaveWhileCarrying);
  const auto r = planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  testing::expectValidRun(p, r);
  bool dropped = false;
  for (const auto& e : r.events)
    if (e.robot.index() == 0 && e.kind == core::ActionKind::Drop) dropped = true;
  EXPECT_TRUE(dropped) << "r1 puts o1 down when it leaves";
  ASSERT_EQ(r.robotPresent.size(), 2u);
  EXPECT_FALSE(r.robotPresent[0]);
}

TEST(Disturbances, AJoiningRobotIsPlannedForAndSatisfied) {
  const auto p = scenarioFromText(testing::kJoin);
  const auto r = planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  testing::expectValidRun(p, r);
  ASSERT_EQ(r.robotSatisfied.size(), 2u);
  EXPECT_TRUE(r.robotSatisfied[1]);
}

TEST(Disturbances, ADisplacedObjectIsNoticedAndReplannedAround) {
  const auto p = scenarioFromText(testing::kDisplace);
  const auto r = planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  testing::expectValidRun(p, r);
}

TEST(Decentralized, UnsatisfiableSpecEndsWithAReasonNamingTheRobot) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..#.."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5)"}
objects:
  - {name: o1, start: p2}
)yaml");
  const auto r = planDecentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("r1"), std::string::npos) << r.reason;
}

TEST(Decentralized, StopsAtItsDeadlineWithAReason) {
  const auto p = maps::loadScenario(testing::libraryFile("example-2.yaml"));
  core::coord::DecentralizedOptions opt = core::coord::defaultDecentralizedOptions();
  opt.search.deadline = std::chrono::steady_clock::now();
  const auto r = planDecentralized(p, opt);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.reason, "the time limit was reached after 0 events (--time-limit)");
}

}  // namespace
}  // namespace lockstep
