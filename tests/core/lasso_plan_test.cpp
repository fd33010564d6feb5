#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/lasso_checker.hpp"
#include "tests/support/lasso_eval.hpp"

namespace lockstep::core {
namespace {

// Grids: cells are named p1, p2, ... row by row.
Problem load(const std::string& text) {
  return maps::loadScenarioFromString(text, "lasso.yaml", ".", {.fullLtl = true});
}

PlanResult planChecked(const Problem& p) {
  PlanResult r = baseline::planCentralized(p);
  EXPECT_TRUE(r.lasso);
  if (r.satisfied) {
    EXPECT_EQ(testing::checkLasso(p, r), "");
  }
  return r;
}

TEST(LassoPlan, PatrolCyclesTwiceTheDistanceWithAnEmptyPrefix) {
  // p1 .. p5 in a row. Every lap must visit p1 and p5, 4 moves apart: a closed walk through both
  // costs at least 2 x 4 = 8, and p1 -> p5 -> p1 costs 8. Starting in p3, which lies on that
  // walk, the cycle can start right there: prefix cost 0.
  const Problem p = load(
      "map: {grid: '.....'}\n"
      "robots: [{name: r1, start: p3, spec: 'G F at(p1) & G F at(p5)'}]\n");
  const PlanResult r = planChecked(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cycleCost, 8.0);
  EXPECT_EQ(r.cycle.size(), 8u);
  EXPECT_EQ(r.cost, 0.0);
  EXPECT_TRUE(r.events.empty());
  ASSERT_EQ(r.robotCycleCost.size(), 1u);
  EXPECT_EQ(r.robotCycleCost[0], 8.0);
}

TEST(LassoPlan, KeepOutMakesTheDeliveryDetourAndThenStays) {
  // p1 p2 p3 / p4 p5 p6. The direct way p1 -> p2 -> p3 (2 moves) enters the keep-out p2; the
  // way around the bottom row p1 -> p4 -> p5 -> p6 -> p3 costs 4. Once in p3 the robot stays:
  // empty cycle, cycle cost 0 (staying away from p2 forever costs nothing).
  const Problem p = load(
      "map: {grid: \"...\\n...\"}\n"
      "robots: [{name: r1, start: p1, spec: 'F at(p3) & G !at(p2)'}]\n");
  ASSERT_EQ(p.workspace.regionName(RegionId(4)), "p5");
  const PlanResult r = planChecked(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cycleCost, 0.0);
  EXPECT_TRUE(r.cycle.empty());
  EXPECT_EQ(r.cost, 4.0);
  for (const Event& e : r.events) EXPECT_NE(p.workspace.regionName(e.to), "p2");
}

TEST(LassoPlan, KeepOutHoldsInTheCycleToo) {
  // Same grid, patrol p1 and p3 without entering p2: the only way between them is the bottom
  // row, 4 moves each way, so the cycle costs 8; r1 starts in p1 on it: prefix 0.
  const Problem p = load(
      "map: {grid: \"...\\n...\"}\n"
      "robots: [{name: r1, start: p1, spec: 'G F at(p1) & G F at(p3) & [] !at(p2)'}]\n");
  const PlanResult r = planChecked(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cycleCost, 8.0);
  EXPECT_EQ(r.cost, 0.0);
  for (const Event& e : r.cycle) EXPECT_NE(p.workspace.regionName(e.to), "p2");
}

TEST(LassoPlan, MixedTeamPairsAPrefixDeliveryWithARecurringPatrol) {
  // r1 (co-safe) walks p1 -> p2 -> p3: 2, its cheapest, and stays. r2 patrols p4 and p6 on the
  // bottom row: 2 moves apart, cycle 4, starting on it in p4. The two do not interact, so the
  // team optimum is cycle 4 (all r2's), prefix 2 (all r1's).
  const Problem p = load(
      "map: {grid: \"...\\n...\"}\n"
      "robots:\n"
      "  - {name: r1, start: p1, spec: 'F at(p3)'}\n"
      "  - {name: r2, start: p4, spec: 'G F at(p4) & G F at(p6)'}\n");
  const PlanResult r = planChecked(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cycleCost, 4.0);
  EXPECT_EQ(r.cost, 2.0);
  EXPECT_EQ(r.robotCycleCost, (std::vector<double>{0.0, 4.0}));
  EXPECT_EQ(r.robotCost, (std::vector<double>{2.0, 0.0}));
}

TEST(LassoPlan, RecurrencesInAnyOrderNeedOneLapNotSeveral) {
  // The 2x2 ring p1 p2 / p3 p4: p1-p2-p4-p3-p1. Visiting all four cells infinitely often costs
  // one lap of the ring, 4, whatever order the spec lists them in. A product with a
  // degeneralized automaton (a counter that waits for the acceptance sets in spec order) needs
  // several laps when the order is not the ring's (e.g. p1, p4, p2, p3 in either direction)
  // and would report 8 or 12: the lap relation must give 4 for all 24 orders.
  std::array<int, 4> order{1, 2, 3, 4};
  int orders = 0, maxCounterLaps = 0;
  do {
    std::string spec;
    for (int c : order)
      spec += (spec.empty() ? "" : " & ") + std::string("G F at(p") + std::to_string(c) + ")";
    const Problem p =
        load("map: {grid: \"..\\n..\"}\nrobots: [{name: r1, start: p1, spec: '" + spec + "'}]\n");
    const PlanResult r = planChecked(p);
    ASSERT_TRUE(r.satisfied) << spec << ": " << r.reason;
    EXPECT_EQ(r.cycleCost, 4.0) << spec;
    EXPECT_EQ(r.cost, 0.0) << spec;
    // How many laps of this cycle a counter in spec order needs to see all four (from p1).
    std::vector<std::string> lap{"p1"};
    for (const Event& e : r.cycle) lap.push_back(p.workspace.regionName(e.to));
    lap.pop_back();  // back in p1: the next lap's first letter
    std::size_t seen = 0;
    int laps = 0;
    while (seen < order.size() && laps < 10) {
      ++laps;
      for (const std::string& region : lap)
        if (seen < order.size() && region == "p" + std::to_string(order[seen])) ++seen;
    }
    maxCounterLaps = std::max(maxCounterLaps, laps);
    ++orders;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(orders, 24);
  // The case the test is about: for some orders a counter would have needed more than one lap
  // of the very cycle planned (so a counter-based product would have reported 8 or 12).
  EXPECT_GT(maxCounterLaps, 1);
}

TEST(LassoPlan, ObjectShuttleCarriesBackAndForth) {
  // p1 p2 p3, o1 in p1, r1 in p1: o1 must be in p1 and in p3 infinitely often. A lap: pick,
  // move, move, drop, pick, move, move, drop = 8; nothing cheaper moves o1 both ways. The cycle
  // can start in the initial state: prefix 0.
  const Problem p = load(
      "map: {grid: '...'}\n"
      "objects: [{name: o1, start: p1}]\n"
      "robots: [{name: r1, start: p1, spec: 'G F in(o1, p1) & G F in(o1, p3)'}]\n");
  const PlanResult r = planChecked(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cycleCost, 8.0);
  EXPECT_EQ(r.cost, 0.0);
}

TEST(LassoPlan, CheckerRejectsLassosThatDoNotCloseOrBreakASpec) {
  // The checker must be able to fail: a cycle cut short does not return to s_k, and the
  // patrol's plan for a robot that must also stay out of p5 breaks that spec.
  const Problem p = load(
      "map: {grid: '.....'}\n"
      "robots: [{name: r1, start: p3, spec: 'G F at(p1) & G F at(p5)'}]\n");
  PlanResult r = planChecked(p);
  ASSERT_TRUE(r.satisfied);
  PlanResult cut = r;
  cut.cycle.pop_back();
  EXPECT_EQ(testing::checkLasso(p, cut), "the cycle does not bring the team back to s_k");
  Problem strict = load(
      "map: {grid: '.....'}\n"
      "robots: [{name: r1, start: p3, spec: 'G F at(p1) & G !at(p5)'}]\n");
  EXPECT_EQ(testing::checkLasso(strict, r), "the spec of r1 does not hold on the lasso");
  PlanResult stay = r;
  stay.cycle.clear();
  stay.cycleCost = 0.0;
  EXPECT_EQ(testing::checkLasso(p, stay), "the spec of r1 does not hold on the lasso");
}

TEST(LassoPlan, UnsatisfiableSpecNamesTheRobot) {
  // r1 must stay in p1 forever and reach p2: no lasso.
  const Problem p = load(
      "map: {grid: '...'}\n"
      "robots:\n"
      "  - {name: r1, start: p1, spec: 'G at(p1) & F at(p2)'}\n"
      "  - {name: r2, start: p3, spec: 'G F at(p2)'}\n");
  const PlanResult r = baseline::planCentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(
      r.reason,
      "the spec of r1 cannot be satisfied by any lasso of the team (\"G at(p1) & F at(p2)\")");
}

TEST(LassoPlan, JointlyUnsatisfiableSpecsSayTheyCannotAllHold) {
  // Each alone is fine, but r1 needs o1 in p1 forever and r2 needs it in p3 infinitely often.
  const Problem p = load(
      "map: {grid: '...'}\n"
      "objects: [{name: o1, start: p1}]\n"
      "robots:\n"
      "  - {name: r1, start: p1, spec: 'G in(o1, p1)'}\n"
      "  - {name: r2, start: p3, spec: 'G F in(o1, p3)'}\n");
  const PlanResult r = baseline::planCentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.reason.rfind("the specs of r1, r2 cannot all hold on one lasso", 0), 0u) << r.reason;
}

std::string randomSpec(std::mt19937& rng, int depth) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  if (depth == 0 || pick(4) == 0) return "at(p" + std::to_string(1 + pick(4)) + ")";
  static const char* unary[] = {"!", "F ", "G "};
  static const char* binary[] = {" & ", " | ", " U ", " W ", " R "};
  if (pick(2) == 0) return std::string(unary[pick(3)]) + "(" + randomSpec(rng, depth - 1) + ")";
  return "(" + randomSpec(rng, depth - 1) + ")" + binary[pick(5)] + "(" +
         randomSpec(rng, depth - 1) + ")";
}

TEST(LassoPlan, LeastLassoMatchesBruteForceOverAllShortLassosOnRandomSpecs) {
  // One robot on the line p1 - p2 - p3 - p4 from p2, moves cost 1. Brute force: every walk of at
  // most 5 moves as the prefix, then every closed walk of at most 4 moves back to where it ends
  // as the cycle, each lasso judged by the lasso evaluator; the least (cycle, prefix) found
  // must be the planner's (whose plan the checker accepts) whenever the planner's lies within
  // those bounds, and the planner's may never be worse than it.
  std::mt19937 rng(7151);
  int compared = 0, found = 0;
  for (int round = 0; round < 200; ++round) {
    const std::string spec = randomSpec(rng, 3);
    const Problem p =
        load("map: {grid: '....'}\nrobots: [{name: r1, start: p2, spec: '" + spec + "'}]\n");
    if (p.formulas.coSafe(p.robots[0].spec)) continue;  // the lasso planner's case only
    const ltl::SyntaxTree tree = ltl::parseLtl(spec);
    std::pair<int, int> brute{99, 99};
    std::vector<int> walk{1};  // region indices; p2 is 1
    std::function<void(std::size_t, int)> cycles;
    std::function<void(int)> prefixes = [&](int depth) {
      const std::size_t k = walk.size() - 1;
      cycles(k, 0);
      if (depth == 5) return;
      for (int d : {-1, 1}) {
        const int n = walk.back() + d;
        if (n < 0 || n > 3) continue;
        walk.push_back(n);
        prefixes(depth + 1);
        walk.pop_back();
      }
    };
    cycles = [&](std::size_t k, int len) {
      if (walk.back() == walk[k]) {  // len 0: the empty cycle, s_k forever
        const std::size_t cycle = len == 0 ? 1 : static_cast<std::size_t>(len);
        const bool ok =
            testing::holdsOnLasso(tree, k, cycle, [&](const ltl::SyntaxNode& a, std::size_t i) {
              return a.name1 == "p" + std::to_string(walk[i] + 1);
            });
        if (ok) brute = std::min(brute, std::make_pair(len, static_cast<int>(k)));
      }
      if (len == 4) return;
      for (int d : {-1, 1}) {
        const int n = walk.back() + d;
        if (n < 0 || n > 3) continue;
        walk.push_back(n);
        cycles(k, len + 1);
        walk.pop_back();
      }
    };
    prefixes(0);
    const PlanResult r = planChecked(p);
    ++compared;
    if (!r.satisfied) {
      EXPECT_EQ(brute.first, 99) << spec << ": brute force found a lasso";
      continue;
    }
    ++found;
    const std::pair<int, int> planned{static_cast<int>(r.cycleCost), static_cast<int>(r.cost)};
    EXPECT_LE(planned, brute) << spec;
    if (planned.first <= 4 && planned.second <= 5) {
      EXPECT_EQ(planned, brute) << spec;
    }
  }
  EXPECT_GE(compared, 60);
  EXPECT_GE(found, 25);
  std::printf("%d random full-LTL specs compared with brute force, %d with a lasso\n", compared,
              found);
}

}  // namespace
}  // namespace lockstep::core
