#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "core/coord/ordering.hpp"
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

DecentralizedOptions strict() {
  DecentralizedOptions o;
  o.strictThesis = true;
  return o;
}

TEST(Decentralized, ThesisExample1CostsSixBothWays) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  for (const auto& opt : {DecentralizedOptions{}, strict()}) {
    const auto r = planDecentralized(p, opt);
    ASSERT_TRUE(r.satisfied) << r.reason;
    EXPECT_EQ(r.cost, 6.0) << "r1 brings the vacuum cleaner on its way (Section 6)";
    testing::expectValidRun(p, r);
  }
}

TEST(Decentralized, ThesisExample2StrictGivesNineDefaultReachesEight) {
  const auto p = maps::loadScenario(testing::libraryFile("example-2.yaml"));
  const auto s = planDecentralized(p, strict());
  ASSERT_TRUE(s.satisfied) << s.reason;
  EXPECT_EQ(s.cost, 9.0) << "the thesis' robot 2 stops helping once its spec holds";
  testing::expectValidRun(p, s);
  const auto d = planDecentralized(p);
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.cost, 8.0) << "a satisfied robot that keeps helping reaches the optimum";
  testing::expectValidRun(p, d);
}

TEST(Decentralized, HelpOfferLowersTheCost) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  DecentralizedOptions alone;
  alone.helping = false;
  const auto a = planDecentralized(p, alone);
  const auto h = planDecentralized(p);
  ASSERT_TRUE(a.satisfied && h.satisfied);
  EXPECT_EQ(a.cost, 11.0) << "r2 fetches the object itself";
  EXPECT_LT(h.cost, a.cost);
}

TEST(Decentralized, RobotsExchangeDeliveriesWhenThatIsCheaper) {
  // Each robot's object lies next to the other robot.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "......."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5)"}
  - {name: r2, start: p7, spec: "F in(o2, p3)"}
objects:
  - {name: o1, start: p6}
  - {name: o2, start: p2}
)yaml");
  DecentralizedOptions alone;
  alone.helping = false;
  EXPECT_EQ(planDecentralized(p, alone).cost, 16.0);
  const auto r = planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 8.0) << "r1 takes o2 and r2 takes o1";
  testing::expectValidRun(p, r);
}

TEST(Decentralized, ABusyRobotTakesOnAnotherDeliveryAfterItsOwn) {
  // In the small warehouse r1 can fetch tote_2 after its own delivery; r2 need not leave its
  // dock, where its spec wants it in the end.
  const auto p = maps::loadScenario(testing::libraryFile("warehouse-small.yaml"));
  const auto r = planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 29.0) << "the optimum";
  EXPECT_EQ(r.robotCost[1], 0.0);
  testing::expectValidRun(p, r);
  EXPECT_EQ(planDecentralized(p, strict()).cost, 43.0) << "thesis helpers only help when free";
}

TEST(Decentralized, EveryTestVectorRunIsValidAndCloseToTheOptimum) {
  const auto dir = testing::sharedDir() / "testvectors";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no shared test vectors";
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

TEST(Ordering, BranchAndBoundFindsTheCheaperOrder) {
  // Example 2 in numbers: act1 = 6 then act2 = 7, or act2 = 5 then act1 = 4.
  core::coord::ObjectRequests req;
  req.who = {{core::RobotId::fromIndex(0), 1}, {core::RobotId::fromIndex(1), 1}};
  req.cost0 = {6, 5};
  req.after = {{0, 7}, {4, 0}};
  double cost = 0;
  const auto order = core::coord::orderRequests(req, 4, &cost);
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(cost, 9.0);
}

TEST(Ordering, AShortHorizonCommitsGreedilyWindowByWindow) {
  core::coord::ObjectRequests req;
  req.who = {{core::RobotId::fromIndex(0), 1},
             {core::RobotId::fromIndex(1), 1},
             {core::RobotId::fromIndex(2), 1}};
  req.cost0 = {2, 1, 9};
  req.after = {{0, 1, 1}, {5, 0, 5}, {9, 1, 0}};
  double cost = 0;
  EXPECT_EQ(core::coord::orderRequests(req, 3, &cost), (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_EQ(cost, 4.0);
  EXPECT_EQ(core::coord::orderRequests(req, 1, &cost), (std::vector<std::size_t>{1, 0, 2}));
  EXPECT_EQ(cost, 7.0) << "each window continues from the request committed before it";
}

TEST(Ordering, KeepsEachRobotsOwnOrder) {
  core::coord::ObjectRequests req;
  const auto r0 = core::RobotId::fromIndex(0);
  req.who = {{r0, 1}, {r0, 2}};
  req.cost0 = {5, 1};
  req.after = {{0, 1}, {1, 0}};
  EXPECT_EQ(core::coord::orderRequests(req, 4), (std::vector<std::size_t>{0, 1}));
}

TEST(Deadlocks, ASequenceThatWouldDeadlockIsPermuted) {
  // r0: one action on o1, locking o2 until it is done. r1: an action on o2, then one on o1.
  // Alg. 2 put r1 first on o1, which waits for r1's o2 action, which waits for r0's lock.
  const core::ObjectId o1 = core::ObjectId::fromIndex(0), o2 = core::ObjectId::fromIndex(1);
  const auto r0 = core::RobotId::fromIndex(0), r1 = core::RobotId::fromIndex(1);
  std::vector<core::coord::RobotSchedule> robots(2);
  robots[0].object = {o1};
  robots[0].locks = {{o2}, {}};
  robots[1].object = {o2, o1};
  robots[1].locks = {{}, {}, {}};
  const std::vector<std::vector<std::pair<core::RobotId, std::size_t>>> seqs = {{{r1, 1}, {r0, 0}},
                                                                                {{r1, 0}}};
  const auto res = core::coord::removeDeadlocks(robots, seqs);
  ASSERT_TRUE(res.ok) << res.reason;
  EXPECT_EQ(res.sequences[0],
            (std::vector<std::pair<core::RobotId, std::size_t>>{{r0, 0}, {r1, 1}}));
  EXPECT_EQ(res.sequences[1], (std::vector<std::pair<core::RobotId, std::size_t>>{{r1, 0}}));
}

TEST(Deadlocks, LocksThatBlockEachOtherAreReported) {
  const core::ObjectId o1 = core::ObjectId::fromIndex(0), o2 = core::ObjectId::fromIndex(1);
  const auto r0 = core::RobotId::fromIndex(0), r1 = core::RobotId::fromIndex(1);
  std::vector<core::coord::RobotSchedule> robots(2);
  robots[0].object = {o1};
  robots[0].locks = {{o2}, {}};
  robots[1].object = {o2};
  robots[1].locks = {{o1}, {}};
  const auto res = core::coord::removeDeadlocks(robots, {{{r0, 0}}, {{r1, 0}}});
  EXPECT_FALSE(res.ok);
  EXPECT_FALSE(res.reason.empty());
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

}  // namespace
}  // namespace lockstep
