#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/coord/decentralized.hpp"
#include "core/model/run.hpp"
#include "core/plan/delivery_order.hpp"
#include "core/plan/robot_plan.hpp"
#include "maps/kiva.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

namespace ltl = core::ltl;
using core::plan::batchVisits;
using core::plan::exactOrder;
using core::plan::heuristicOrder;
using core::plan::VisitCosts;

// The first `tasks` tasks of the MAPD Kiva benchmark: task i goes to robot i mod 10.
core::Problem kiva(std::size_t tasks) {
  const auto dir = testing::dataDir() / "mapd";
  const std::string text = maps::kivaScenario(dir / "kiva-10-500-5.map", dir / "kiva-1.task", tasks,
                                              "kiva-10-500-5.map");
  return maps::loadScenarioFromString(text, "kiva.yaml", dir);
}

// Robot r's automaton after the initial letter, and its batch's order costs.
struct RobotBatch {
  ltl::FormulaStore store;
  ltl::Dfa dfa;
  ltl::Dfa::State q;
  std::vector<core::plan::Visit> visits;

  RobotBatch(const core::Problem& p, std::size_t r)
      : store(p.formulas), dfa(store, p.robots[r].spec) {
    const core::TeamState s = core::TeamState::initial(p);
    q = dfa.step(ltl::Dfa::kInitial, core::letterOf(store, dfa, core::RobotId::fromIndex(r), s));
    visits = batchVisits(store, dfa.formula(q)).value_or(std::vector<core::plan::Visit>{});
  }
  VisitCosts costs(const core::Problem& p, std::size_t r, core::DistanceCache& dist) const {
    const core::TeamState s = core::TeamState::initial(p);
    return VisitCosts(visits, p.robots[r].costs, s.robotAt[r], core::ObjectId(), s.objectAt, dist);
  }
};

TEST(BatchVisits, AreTheDeliveriesAndVisitsOfAConjunctionOfFinally) {
  const auto p = testing::scenarioFromText(R"y(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5) & F at(p3) & F in(o2, p4)"}
  - {name: r2, start: p1, spec: "F in(o1, p5)"}
  - {name: r3, start: p1, spec: "F (in(o1, p5) & F in(o2, p4))"}
  - {name: r4, start: p1, spec: "F in(o1, p5) & F in(o1, p4)"}
  - {name: r5, start: p1, spec: "!at(p2) U in(o1, p5)"}
  - {name: r6, start: p1, spec: "F carry(o1) & F at(p2)"}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p3}
)y");
  const auto& f = p.formulas;
  const auto b1 = batchVisits(f, p.robots[0].spec);
  ASSERT_TRUE(b1.has_value());
  EXPECT_EQ(b1->size(), 3u);
  ASSERT_TRUE(batchVisits(f, p.robots[1].spec).has_value());
  EXPECT_EQ(batchVisits(f, p.robots[1].spec)->size(), 1u);
  EXPECT_FALSE(batchVisits(f, p.robots[2].spec)) << "sequenced deliveries are no batch";
  EXPECT_FALSE(batchVisits(f, p.robots[3].spec)) << "one object, two places";
  EXPECT_FALSE(batchVisits(f, p.robots[4].spec));
  EXPECT_FALSE(batchVisits(f, p.robots[5].spec));
}

// Held-Karp against every permutation, on the first 7 deliveries of each Kiva robot.
TEST(DeliveryOrder, SubsetOrderIsTheCheapestOfAllPermutations) {
  const auto p = kiva(70);
  core::DistanceCache dist(p.workspace);
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const RobotBatch b(p, r);
    ASSERT_EQ(b.visits.size(), 7u);
    const VisitCosts c = b.costs(p, r, dist);
    std::vector<std::size_t> perm(c.size());
    std::iota(perm.begin(), perm.end(), 0);
    double best = c.cost(perm);
    while (std::next_permutation(perm.begin(), perm.end())) best = std::min(best, c.cost(perm));
    const auto order = exactOrder(c);
    std::vector<std::size_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<std::size_t> all(c.size());
    std::iota(all.begin(), all.end(), 0);
    EXPECT_EQ(sorted, all) << "a permutation";
    EXPECT_DOUBLE_EQ(c.cost(order), best) << "robot " << r;
    EXPECT_LE(best, c.cost(heuristicOrder(c)));
  }
}

// The heuristic against the cheapest order on the Kiva batches of 10 to 16 deliveries.
TEST(DeliveryOrder, HeuristicIsWithinAFewPercentOfTheCheapestOnKivaBatches) {
  double sum = 0.0, worst = 1.0;
  int count = 0;
  for (std::size_t tasks : {100, 120, 140, 160}) {
    const auto p = kiva(tasks);
    core::DistanceCache dist(p.workspace);
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      const RobotBatch b(p, r);
      const VisitCosts c = b.costs(p, r, dist);
      const double ratio = c.cost(heuristicOrder(c)) / c.cost(exactOrder(c));
      EXPECT_GE(ratio, 1.0 - 1e-12);
      sum += ratio;
      worst = std::max(worst, ratio);
      ++count;
    }
  }
  std::printf("heuristic / cheapest over %d batches: mean %.4f, worst %.4f\n", count, sum / count,
              worst);
  EXPECT_LE(sum / count, 1.02);
  EXPECT_LE(worst, 1.08);
}

// The ordered run costs what the search of T' finds (both exact) and is a legal plan.
TEST(BatchPlan, CostsWhatTheSearchOfTheExtendedSystemCosts) {
  const auto p = kiva(50);
  const core::TeamState s = core::TeamState::initial(p);
  core::DistanceCache dist(p.workspace);
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    RobotBatch b(p, r);
    const core::RobotId id = core::RobotId::fromIndex(r);
    core::plan::PlanOptions searched;
    searched.maxSearchedVisits = 100;
    const auto search = core::plan::planRobot(p, b.store, b.dfa, id, s, b.q, dist, searched);
    const auto ordered = core::plan::planBatch(p, b.store, b.dfa, id, s, b.q, dist);
    ASSERT_TRUE(search.found) << search.reason;
    ASSERT_TRUE(ordered.found) << ordered.reason;
    EXPECT_EQ(search.order, core::plan::RobotPlan::Order::Searched);
    EXPECT_EQ(ordered.order, core::plan::RobotPlan::Order::Subsets);
    EXPECT_DOUBLE_EQ(ordered.cost, search.cost) << "robot " << r;
    EXPECT_EQ(ordered.actions.size(), b.visits.size());
    EXPECT_EQ(ordered.states.size(), ordered.actions.size() + 1);
  }
}

// A robot that already carries one of its batch's objects delivers it first, without a pick.
TEST(BatchPlan, AnObjectInHandIsDeliveredFirst) {
  const auto p = testing::scenarioFromText(R"y(
map: {grid: "......."}
robots:
  - {name: r1, start: p4, spec: "F in(o1, p7) & F in(o2, p1) & F in(o3, p6)"}
objects:
  - {name: o1, start: p4}
  - {name: o2, start: p2}
  - {name: o3, start: p3}
)y");
  ltl::FormulaStore store = p.formulas;
  ltl::Dfa dfa(store, p.robots[0].spec);
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  core::TeamState s = core::TeamState::initial(p);
  s.carrying[0] = core::ObjectId::fromIndex(0);
  s.objectAt[0] = core::RegionId();
  const auto q = dfa.step(ltl::Dfa::kInitial, core::letterOf(store, dfa, r1, s));
  core::DistanceCache dist(p.workspace);
  const auto plan = core::plan::planBatch(p, store, dfa, r1, s, q, dist);
  ASSERT_TRUE(plan.found) << plan.reason;
  ASSERT_EQ(plan.actions.size(), 3u);
  EXPECT_EQ(plan.actions[0].object, core::ObjectId::fromIndex(0));
  EXPECT_EQ(plan.actions[0].kind, core::plan::StepKind::Deliver);
  // o1: 3 moves and a drop (4). Then o2 (walk 5, carry 1, pick, drop: 8) and o3 (walk 2,
  // carry 3: 7) cost 15; o3 first (walk 4, carry 3: 9) and o2 (walk 4, carry 1: 7) cost 16.
  EXPECT_EQ(plan.actions[1].object, core::ObjectId::fromIndex(1));
  EXPECT_EQ(plan.actions[2].object, core::ObjectId::fromIndex(2));
  EXPECT_DOUBLE_EQ(plan.cost, 4.0 + 15.0);
}

// Before: every robot's search stopped at 200,000 states and the team was not satisfied.
TEST(BatchPlan, TeamsWithFourteenDeliveriesPerRobotAreSatisfied) {
  const auto p = kiva(140);
  const auto r = core::coord::planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  testing::expectValidRun(p, r);
  ASSERT_EQ(r.robotPlanOrder.size(), p.robots.size());
  EXPECT_EQ(std::count(r.robotPlanOrder.begin(), r.robotPlanOrder.end(), "heuristic"), 10);
}

TEST(BatchPlan, SmallBatchesAreStillSearched) {
  const auto p = kiva(50);
  const auto r = core::coord::planDecentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_TRUE(r.robotPlanOrder.empty()) << "five deliveries each: every plan searched";
}

}  // namespace
}  // namespace lockstep
