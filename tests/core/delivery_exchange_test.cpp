#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/coord/delivery_exchange.hpp"
#include "core/model/plan_result.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::ActionKind;
using core::Event;
using core::ObjectId;
using core::RegionId;
using core::RobotId;

// Two robots (r1, r2: start and spec) and two objects (o1, o2: start) on a corridor p1 .. p10.
core::Problem onCorridor(const std::string& r1, const std::string& r1Spec, const std::string& r2,
                         const std::string& r2Spec, const std::string& o1, const std::string& o2) {
  return testing::scenarioFromText(
      "map: {grid: \"..........\"}\nrobots:\n  - {name: r1, start: " + r1 + ", spec: \"" + r1Spec +
      "\"}\n  - {name: r2, start: " + r2 + ", spec: \"" + r2Spec +
      "\"}\nobjects:\n  - {name: o1, start: " + o1 + "}\n  - {name: o2, start: " + o2 + "}\n");
}

// Each robot fetches the object at the far end: r1 walks from p1 to o1 in p9, r2 from p10 to
// o2 in p2, though each starts next to the other's object.
core::Problem corridor(const std::string& r1Spec, const std::string& r2Spec = "F in(o2, p6)") {
  return onCorridor("p1", r1Spec, "p10", r2Spec, "p9", "p2");
}

RegionId region(const core::Problem& p, int k) {
  return *p.workspace.findRegion("p" + std::to_string(k));
}

// Moves of robot r along the corridor from p`from` to p`to`.
void walk(const core::Problem& p, int r, int from, int to, std::vector<Event>& out) {
  const int step = to > from ? 1 : -1;
  for (int k = from; k != to; k += step)
    out.push_back(Event{RobotId::fromIndex(std::size_t(r)), ActionKind::Move, region(p, k),
                        region(p, k + step), ObjectId()});
}

void deliver(const core::Problem& p, int r, int from, int object, int at, int to,
             std::vector<Event>& out) {
  const RobotId id = RobotId::fromIndex(std::size_t(r));
  const ObjectId o = ObjectId::fromIndex(std::size_t(object));
  walk(p, r, from, at, out);
  out.push_back(Event{id, ActionKind::Pick, region(p, at), region(p, at), o});
  walk(p, r, at, to, out);
  out.push_back(Event{id, ActionKind::Drop, region(p, to), region(p, to), o});
}

core::coord::ExchangeStats exchange(const core::Problem& p, core::PlanResult& plan) {
  core::DistanceCache dist(p.workspace);
  return core::coord::exchangeDeliveries(p, plan, dist);
}

// `events` as a plan, which must satisfy every spec at `cost`.
core::PlanResult planOf(const core::Problem& p, std::vector<Event> events, double cost) {
  core::PlanResult plan;
  plan.events = std::move(events);
  core::scoreRun(p, plan);
  EXPECT_TRUE(plan.satisfied);
  EXPECT_DOUBLE_EQ(plan.cost, cost);
  return plan;
}

// Runs the exchange, which must make one that replays and satisfies every spec.
void expectOneExchange(const core::Problem& p, core::PlanResult& plan) {
  EXPECT_EQ(exchange(p, plan).accepted, 1u);
  testing::expectValidRun(p, plan);
}

// Each robot delivers its own object: r1 from p1 via o1 (p9) to p5, r2 from p10 via o2 (p2)
// to p6; 14 actions each.
core::PlanResult farPlan(const core::Problem& p) {
  core::PlanResult plan;
  deliver(p, 0, 1, 0, 9, 5, plan.events);
  deliver(p, 1, 10, 1, 2, 6, plan.events);
  core::scoreRun(p, plan);
  return plan;
}

TEST(DeliveryExchange, GivesEachDeliveryToTheRobotThatReachesItCheapest) {
  const auto p = corridor("F in(o1, p5)");
  core::PlanResult plan = farPlan(p);
  ASSERT_TRUE(plan.satisfied);
  ASSERT_DOUBLE_EQ(plan.cost, 28.0);
  const auto stats = exchange(p, plan);
  EXPECT_EQ(stats.robots, 2u);
  EXPECT_EQ(stats.deliveries, 2u);
  EXPECT_EQ(stats.accepted, 1u);
  testing::expectValidRun(p, plan);
  // r1 takes o2 one cell away to p6, r2 takes o1 one cell away to p5: 7 actions each.
  EXPECT_DOUBLE_EQ(plan.cost, 14.0);
  EXPECT_DOUBLE_EQ(stats.saved, 14.0);
  EXPECT_DOUBLE_EQ(plan.robotCost[0], 7.0);
  for (const Event& e : plan.events) {
    if (e.kind == ActionKind::Pick) {
      EXPECT_EQ(e.object, ObjectId::fromIndex(1 - e.robot.index())) << "each takes the other's";
    }
  }
}

TEST(DeliveryExchange, ARobotThatMustVisitARegionStillGoesThereAfterTheExchange) {
  const auto p = corridor("F (in(o1, p5) & F at(p3))");
  core::PlanResult plan = farPlan(p);
  walk(p, 0, 5, 3, plan.events);  // r1's visit of p3 after o1 is in p5, as its last events
  core::scoreRun(p, plan);
  ASSERT_TRUE(plan.satisfied);
  ASSERT_DOUBLE_EQ(plan.cost, 30.0);
  expectOneExchange(p, plan);
  // r1: p1 -> p2, o2 to p6, then to p3 (1 + 1 + 4 + 1 + 3); r2: p10 -> p9, o1 to p5 (7). r2
  // making both deliveries (16) while r1 walks to p3 (2) would cost more.
  EXPECT_DOUBLE_EQ(plan.cost, 17.0);
  EXPECT_EQ(plan.events.back().robot, RobotId::fromIndex(0));
  EXPECT_EQ(plan.events.back().to, region(p, 3));
}

// r1 in p1 and o1 in p2 for p3, o2 (in `o2At`) for r2 far off in p10.
core::Problem shortHops(const char* r2Spec, const char* o2At) {
  return onCorridor("p1", "F in(o1, p3)", "p10", r2Spec, "p2", o2At);
}

TEST(DeliveryExchange, OneRobotMakesTwoDeliveriesWhenItsWayOnIsShorterThanTheOthersWalk) {
  const auto p = shortHops("F in(o2, p5)", "p4");
  std::vector<Event> events;
  deliver(p, 0, 1, 0, 2, 3, events);   // 1 + 1 + 1 + 1
  deliver(p, 1, 10, 1, 4, 5, events);  // 6 + 1 + 1 + 1
  core::PlanResult plan = planOf(p, std::move(events), 13.0);
  expectOneExchange(p, plan);
  // r1: its own 4, then p3 -> p4 and o2 to p5 (4): 8 actions, within the plan's 10 rounds.
  EXPECT_DOUBLE_EQ(plan.cost, 8.0);
  EXPECT_DOUBLE_EQ(plan.robotCost[1], 0.0);
}

// The events of two robots in turns, one of each per round while both act, as the agents'
// executor orders them.
std::vector<Event> inTurns(const std::vector<Event>& a, const std::vector<Event>& b) {
  std::vector<Event> out;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size()) out.push_back(a[i]);
    if (i < b.size()) out.push_back(b[i]);
  }
  return out;
}

TEST(DeliveryExchange, NoRobotIsGivenMoreActionsThanTheRoundsOfThePlan) {
  // o2 in p6: r1 making both (4 + 3 + 1 + 1 + 1 = 10) would be cheaper than r2 walking to it
  // (4 + 1 + 1 + 1 = 7, total 11), but it takes longer than the plan's 7 rounds.
  const auto p = shortHops("F in(o2, p7)", "p6");
  core::PlanResult plan;
  std::vector<Event> r1, r2;
  deliver(p, 0, 1, 0, 2, 3, r1);
  deliver(p, 1, 10, 1, 6, 7, r2);
  plan.events = inTurns(r1, r2);
  core::scoreRun(p, plan);
  ASSERT_TRUE(plan.satisfied);
  ASSERT_DOUBLE_EQ(plan.cost, 11.0);
  const auto before = plan.events;
  const auto stats = exchange(p, plan);
  EXPECT_EQ(stats.accepted, 0u);
  EXPECT_EQ(plan.events, before);
}

TEST(DeliveryExchange, ARobotsBatchOfDeliveriesGoesToTheRobotNextToIt) {
  // r1 in p10 must bring o1 (p2) to p3 and o2 (p4) to p5; r2 waits in p1, its spec holding.
  const auto p = onCorridor("p10", "F in(o1, p3) & F in(o2, p5)", "p1", "F at(p1)", "p2", "p4");
  std::vector<Event> events;
  deliver(p, 0, 10, 0, 2, 3, events);  // 8 + 1 + 1 + 1
  deliver(p, 0, 3, 1, 4, 5, events);   // 1 + 1 + 1 + 1
  core::PlanResult plan = planOf(p, std::move(events), 15.0);
  expectOneExchange(p, plan);
  // r2 makes both (4 actions each) and walks back to p1, the region its spec names (4).
  EXPECT_DOUBLE_EQ(plan.cost, 12.0);
  EXPECT_DOUBLE_EQ(plan.robotCost[0], 0.0);
  EXPECT_EQ(plan.events.back().to, region(p, 1));
}

TEST(DeliveryExchange, ARobotAloneMakesItsOwnDeliveriesInACheaperOrder) {
  // r1 in p5 fetches o1 (p9, for p10) first and o2 (p4, for p3) after: nearest first is cheaper.
  const auto p = onCorridor("p5", "F in(o1, p10) & F in(o2, p3)", "p1", "F at(p1)", "p9", "p4");
  std::vector<Event> events;
  deliver(p, 0, 5, 0, 9, 10, events);  // 4 + 1 + 1 + 1
  deliver(p, 0, 10, 1, 4, 3, events);  // 6 + 1 + 1 + 1
  core::PlanResult plan = planOf(p, std::move(events), 16.0);
  expectOneExchange(p, plan);
  EXPECT_DOUBLE_EQ(plan.cost, 13.0);  // o2 first (1 + 3), then p3 -> p9 and o1 (6 + 3)
  EXPECT_DOUBLE_EQ(plan.robotCost[1], 0.0);
}

TEST(DeliveryExchange, KeepsThePlanWhenTheExchangeWouldBreakASpec) {
  // r2 may not enter p9 before o1 is in p5: fetching o1 from p9 breaks its spec.
  const auto p = corridor("F in(o1, p5)", "(!at(p9) U in(o1, p5)) & F in(o2, p6)");
  core::PlanResult plan = farPlan(p);
  ASSERT_TRUE(plan.satisfied);
  const auto before = plan.events;
  const auto stats = exchange(p, plan);
  EXPECT_GE(stats.replays, 1u);  // each distribution that was cheaper, replayed and refused
  EXPECT_EQ(stats.accepted, 0u);
  EXPECT_EQ(plan.events, before);
  EXPECT_DOUBLE_EQ(plan.cost, 28.0);
}

TEST(DeliveryExchange, TheExchangedDeliveriesKeepTheirOrderInThePlan) {
  // o2 may not be in p6 before o1 is in p5; the plan delivers o1 first and so does the
  // exchange, though r1, which now delivers o2, comes first among the robots.
  const auto p = corridor("!in(o2, p6) U in(o1, p5)");
  core::PlanResult plan = farPlan(p);
  ASSERT_TRUE(plan.satisfied);
  expectOneExchange(p, plan);
  EXPECT_DOUBLE_EQ(plan.cost, 14.0);
  EXPECT_EQ(plan.events[0].robot, RobotId::fromIndex(1));
}

TEST(DeliveryExchange, LeavesAPlanWhoseDeliveriesAreAlreadyWithTheNearestRobots) {
  const auto p = corridor("F in(o1, p5)");
  core::PlanResult plan;
  deliver(p, 0, 1, 1, 2, 6, plan.events);   // r1 takes o2, next to it
  deliver(p, 1, 10, 0, 9, 5, plan.events);  // r2 takes o1, next to it
  core::scoreRun(p, plan);
  ASSERT_TRUE(plan.satisfied);
  const auto before = plan.events;
  const auto stats = exchange(p, plan);
  EXPECT_EQ(stats.groups, 0u);
  EXPECT_EQ(stats.replays, 0u);
  EXPECT_EQ(plan.events, before);
}

TEST(DeliveryExchange, RobotsThatCarryTwiceOrMustCarryAreLeftAlone) {
  // r1 must hold o1 at some point: its spec is about carrying, so its delivery is its own.
  const auto p = corridor("F (carry(o1) & F in(o1, p5))");
  core::PlanResult plan = farPlan(p);
  ASSERT_TRUE(plan.satisfied);
  const auto stats = exchange(p, plan);
  EXPECT_EQ(stats.robots, 1u);
  EXPECT_EQ(stats.accepted, 0u);
}

}  // namespace
}  // namespace lockstep
