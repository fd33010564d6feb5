// The decentralized and selfish planners on full-LTL teams: every lasso they return is replayed
// by the independent checker (tests/support/lasso_checker), and compared with the exact least
// lasso of the centralized planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "core/plan/lasso_score.hpp"
#include "core/plan/robot_lasso.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/lasso_checker.hpp"

namespace lockstep::core {
namespace {

// Grids: cells are named p1, p2, ... row by row.
Problem load(const std::string& text) {
  return maps::loadScenarioFromString(text, "lasso-team.yaml", ".", {.fullLtl = true});
}

PlanResult decentralized(const Problem& p) {
  PlanResult r = coord::planDecentralized(p);
  EXPECT_TRUE(r.lasso);
  EXPECT_EQ(r.planner, "decentralized");
  if (r.satisfied) {
    EXPECT_EQ(testing::checkLasso(p, r), "") << p.name;
  }
  return r;
}

PlanResult selfish(const Problem& p) {
  PlanResult r = baseline::planSelfish(p);
  EXPECT_TRUE(r.lasso);
  if (r.satisfied) {
    EXPECT_EQ(testing::checkLasso(p, r), "") << p.name;
  }
  return r;
}

TEST(LassoTeam, PatrolStartsItsCycleWhereTheRobotStands) {
  // p1 .. p5 in a row, r1 in p3 patrols p1 and p5: the least lap is p3 -> p1 -> p5 -> p3
  // (2 + 4 + 2 = 8, as p1 -> p5 -> p1), and r1 stands on it: no prefix. Both planners plan it
  // alone, like the exact one.
  const Problem p = load(
      "map: {grid: '.....'}\n"
      "robots: [{name: r1, start: p3, spec: 'G F at(p1) & G F at(p5)'}]\n");
  for (const PlanResult& r : {decentralized(p), selfish(p)}) {
    ASSERT_TRUE(r.satisfied) << r.reason;
    EXPECT_EQ(r.cycleCost, 8.0);
    EXPECT_EQ(r.cost, 0.0);
    EXPECT_EQ(r.cycle.size(), 8u);
  }
}

TEST(LassoTeam, KeepOutHoldsInPrefixAndCycle) {
  // p1 p2 p3 / p4 p5 p6: patrol p1 and p3 without entering p2, so only by the bottom row:
  // 4 moves each way, cycle 8, starting in p1.
  const Problem p = load(
      "map: {grid: \"...\\n...\"}\n"
      "robots: [{name: r1, start: p1, spec: 'G F at(p1) & G F at(p3) & G !at(p2)'}]\n");
  const PlanResult r = decentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cycleCost, 8.0);
  EXPECT_EQ(r.cost, 0.0);
  for (const Event& e : r.cycle) EXPECT_NE(p.workspace.regionName(e.to), "p2");
}

TEST(LassoTeam, AnotherRobotsKeepOutOfAnObjectRedirectsTheDelivery) {
  // p1 p2 p3 / p4 p5 p6. r2 (co-safe) may put o1 in p2 or p3: p2 is cheaper (pick, one move,
  // drop = 3), but r1's spec keeps o1 out of p2 forever, so r2 must take it to p3 (4). r1
  // patrols p4 and p6 (cycle 4, from p4). Decentralized: r2 plans with r1's invariant (the
  // constraint r1's spec puts on anyone who moves o1): prefix 4, cycle 4, the exact optimum.
  // Selfish: r2 ignores it, drops o1 in p2 and breaks r1's spec.
  const Problem p = load(
      "map: {grid: \"...\\n...\"}\n"
      "objects: [{name: o1, start: p1}]\n"
      "robots:\n"
      "  - {name: r1, start: p4, spec: 'G !in(o1, p2) & G F at(p4) & G F at(p6)'}\n"
      "  - {name: r2, start: p1, spec: 'F (in(o1, p2) | in(o1, p3))'}\n");
  const PlanResult d = decentralized(p);
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.cost, 4.0);
  EXPECT_EQ(d.cycleCost, 4.0);
  const PlanResult exact = baseline::planCentralized(p);
  ASSERT_TRUE(exact.satisfied);
  EXPECT_EQ(std::make_pair(d.cycleCost, d.cost), std::make_pair(exact.cycleCost, exact.cost));
  const PlanResult s = selfish(p);
  EXPECT_FALSE(s.satisfied);
  EXPECT_EQ(s.robotSatisfied, (std::vector<bool>{false, true}));
  EXPECT_NE(s.reason.find("the lasso does not satisfy the specs of r1"), std::string::npos)
      << s.reason;
}

TEST(LassoTeam, KeepOutOfAnObjectAndADeliveryThereAreJointlyUnsatisfiable) {
  // r2 must put o1 in p2; r1 keeps o1 out of p2 forever: each alone is satisfiable, together
  // not. The reason names r2 and the invariant it would have to keep.
  const Problem p = load(
      "map: {grid: '...'}\n"
      "objects: [{name: o1, start: p1}]\n"
      "robots:\n"
      "  - {name: r1, start: p3, spec: 'G !in(o1, p2) & G F at(p3)'}\n"
      "  - {name: r2, start: p1, spec: 'F in(o1, p2)'}\n");
  const PlanResult r = decentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("the spec of r2 cannot hold together with what other specs keep "
                          "(r1's G !in(o1, p2))"),
            std::string::npos)
      << r.reason;
}

TEST(LassoTeam, UnsatisfiableSpecNamesTheRobot) {
  const Problem p = load(
      "map: {grid: '...'}\n"
      "robots:\n"
      "  - {name: r1, start: p1, spec: 'G F at(p2) & G !at(p2)'}\n"
      "  - {name: r2, start: p3, spec: 'G F at(p2)'}\n");
  const PlanResult r = decentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.robotSatisfied, (std::vector<bool>{false, true}));
  EXPECT_EQ(r.reason.rfind("the spec of r1 (\"G F at(p2) & G !at(p2)\") cannot be satisfied by "
                           "any lasso of the robot",
                           0),
            0u)
      << r.reason;
}

TEST(LassoTeam, TwoShuttlesOfOneObjectArePlannedTogetherAndHandItOver) {
  // p1 p2 p3, o1 in p1: r1 wants it in p1 and r2 in p3, each infinitely often. Neither can
  // plan its laps alone (the other moves o1 too): the two form one group whose lasso is the
  // exact one of the pair, o1 going p1 -> p3 -> p1 once per lap.
  const Problem p = load(
      "map: {grid: '...'}\n"
      "objects: [{name: o1, start: p1}]\n"
      "robots:\n"
      "  - {name: r1, start: p1, spec: 'G F in(o1, p1)'}\n"
      "  - {name: r2, start: p3, spec: 'G F in(o1, p3)'}\n");
  const PlanResult d = decentralized(p);
  ASSERT_TRUE(d.satisfied) << d.reason;
  const PlanResult exact = baseline::planCentralized(p);
  ASSERT_TRUE(exact.satisfied);
  EXPECT_EQ(std::make_pair(d.cycleCost, d.cost), std::make_pair(exact.cycleCost, exact.cost));
  EXPECT_GT(d.cycleCost, 0.0);
}

TEST(LassoTeam, CarryKeepOutMakesTheShuttleGoAround) {
  // p1 p2 p3 / p4 p5 p6, o1 in p1: shuttle o1 between p1 and p3, never carrying it through
  // p2: carried, it goes by the bottom row (4 moves each way); empty-handed the robot may cut
  // through p2. A lap: pick, 4 moves, drop, pick, 4 moves, drop = 12, from the start.
  const Problem p = load(
      "map: {grid: \"...\\n...\"}\n"
      "objects: [{name: o1, start: p1}]\n"
      "robots: [{name: r1, start: p1, spec: 'G F in(o1, p1) & G F in(o1, p3) & "
      "G (carry(o1) -> !at(p2))'}]\n");
  const PlanResult d = decentralized(p);
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.cycleCost, 12.0);
  EXPECT_EQ(d.cost, 0.0);
  const PlanResult exact = baseline::planCentralized(p);
  EXPECT_EQ(std::make_pair(d.cycleCost, d.cost), std::make_pair(exact.cycleCost, exact.cost));
}

TEST(LassoTeam, MixedTeamKeepsTheCoSafeRobotsPlanAsToday) {
  // r1 and r2 deliver their own objects (co-safe, no other spec names them): the thesis
  // executor plans them, and their events are the same as for the co-safe team alone. r3
  // patrols.
  const std::string coSafe =
      "map: {grid: \"....\\n....\\n....\"}\n"
      "objects: [{name: o1, start: p1}, {name: o2, start: p4}]\n"
      "robots:\n"
      "  - {name: r1, start: p2, spec: 'F in(o1, p9)'}\n"
      "  - {name: r2, start: p3, spec: 'F (in(o2, p12) & F at(p1))'}\n";
  const Problem alone = load(coSafe);
  const Problem mixed =
      load(coSafe + "  - {name: r3, start: p5, spec: 'G F at(p5) & G F at(p8)'}\n");
  const PlanResult today = coord::planDecentralized(alone);
  ASSERT_TRUE(today.satisfied);
  const PlanResult r = decentralized(mixed);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.events, today.events);
  EXPECT_EQ(r.cost, today.cost);
  EXPECT_EQ(r.cycleCost, 6.0);
  EXPECT_EQ(r.robotCycleCost, (std::vector<double>{0.0, 0.0, 6.0}));
}

TEST(LassoTeam, StrictThesisRefusesSpecsThatAreNotCoSafe) {
  const Problem p = load(
      "map: {grid: '...'}\n"
      "robots: [{name: r1, start: p1, spec: 'G F at(p3)'}]\n");
  coord::DecentralizedOptions o;
  o.strictThesis = true;
  const PlanResult r = coord::planDecentralized(p, o);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.reason, "the thesis plans co-safe specs only (--strict-thesis)");
}

TEST(LassoTeam, RobotLassoNeedsOneLapForRecurrencesInAnyOrder) {
  // The 2x2 ring p1 p2 / p3 p4: visiting all four cells infinitely often costs one lap of the
  // ring, 4, in whatever order the spec lists them: the robot's lap search collects the
  // acceptance sets over one lap (no counter in spec order, which would need 8 or 12).
  std::array<int, 4> order{1, 2, 3, 4};
  int orders = 0;
  do {
    std::string spec;
    for (int c : order)
      spec += (spec.empty() ? "" : " & ") + std::string("G F at(p") + std::to_string(c) + ")";
    const Problem p =
        load("map: {grid: \"..\\n..\"}\nrobots: [{name: r1, start: p1, spec: '" + spec + "'}]\n");
    const plan::RobotLasso l = plan::planRobotLasso(p);
    ASSERT_EQ(l.status, search::SearchStatus::Found) << spec;
    EXPECT_EQ(l.cycleCost, 4.0) << spec;
    EXPECT_EQ(l.prefixCost, 0.0) << spec;
    decentralized(p);  // and the team's lasso replays
    ++orders;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 24);
}

TEST(LassoTeam, ARobotThatMayNotCarryItsObjectGetsHelp) {
  // 3x3 grid. r2 wants o2 (in p6) in p8 infinitely often but may never carry it in p6, which
  // is where it would pick it up: alone it has no lasso. r1 patrols p2 and may carry o2:
  // decentralized plans the two together (help), and r1 brings o2 to p8 in the prefix
  // (p9 -> p6, pick, p6 -> p5 -> p8, drop, then to p2: 7), as the exact planner does.
  const Problem p = load(
      "map: {grid: \"...\\n...\\n...\"}\n"
      "objects: [{name: o1, start: p2}, {name: o2, start: p6}]\n"
      "robots:\n"
      "  - {name: r1, start: p9, spec: 'G (at(p7) -> F at(p5)) & G F at(p2)'}\n"
      "  - {name: r2, start: p5, spec: 'G F in(o2, p8) & G (carry(o2) -> !at(p6))'}\n");
  const PlanResult d = decentralized(p);
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.robotCost, (std::vector<double>{7.0, 0.0}));
  const PlanResult exact = baseline::planCentralized(p);
  EXPECT_EQ(std::make_pair(d.cycleCost, d.cost), std::make_pair(exact.cycleCost, exact.cost));
  EXPECT_FALSE(selfish(p).satisfied);  // r2 alone has no lasso
}

TEST(LassoTeam, ScoreLassoRejectsACycleThatDoesNotCloseAndABrokenSpec) {
  // The score the planners rely on must be able to fail, on the same cases as the checker.
  const Problem p = load(
      "map: {grid: '.....'}\n"
      "robots: [{name: r1, start: p3, spec: 'G F at(p1) & G F at(p5)'}]\n");
  const PlanResult r = decentralized(p);
  ASSERT_TRUE(r.satisfied);
  PlanResult cut = r;
  cut.cycle.pop_back();
  plan::scoreLasso(p, cut);
  EXPECT_FALSE(cut.satisfied);
  EXPECT_EQ(cut.reason, "the cycle does not bring the team back to the state the prefix ends in");
  PlanResult stay = r;
  stay.cycle.clear();
  plan::scoreLasso(p, stay);
  EXPECT_FALSE(stay.satisfied);
  EXPECT_EQ(stay.reason, "the lasso does not satisfy the specs of r1");
  PlanResult again = r;
  again.reason.clear();
  plan::scoreLasso(p, again);
  EXPECT_TRUE(again.satisfied);
  EXPECT_EQ(again.cycleCost, 8.0);
}

}  // namespace
}  // namespace lockstep::core
