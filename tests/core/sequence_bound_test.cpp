// The sequence bound (goals of a robot acting alone, in their cheapest order) must never exceed
// the cost still needed: checked in every state of Dijkstra's optimal runs from generated
// starts (carried objects and objects already in place included), for robots alone and for
// teams; and it must make two- and three-object searches on the 22,599-region warehouse small.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/search/joint_search.hpp"
#include "core/search/lower_bound.hpp"
#include "core/search/sequence_bound.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"

namespace lockstep {
namespace {

using core::ObjectId;
using core::RegionId;
using core::RobotId;

struct Checked {
  std::size_t runs = 0, states = 0, tight = 0;  // runs found, states checked, h == cost left
};

// Searches `task` with Dijkstra and with A*; along Dijkstra's optimal run, the heuristic (and,
// for a robot alone, the sequence bound itself) is at most the cost left.
void checkAlongOptimalRun(core::Problem p, const core::search::SearchTask& task, Checked& out) {
  std::vector<core::ltl::Dfa> dfas;
  for (const core::RobotDef& r : p.robots) dfas.emplace_back(p.formulas, r.spec);
  core::search::SearchTask t = task;
  t.dfaStart.clear();
  for (RobotId r : t.tracked) {
    core::ltl::Dfa& d = dfas[r.index()];
    t.dfaStart.push_back(d.step(core::ltl::Dfa::kInitial, letterOf(p.formulas, d, r, t.start)));
    if (d.dead(t.dfaStart.back())) return;
  }
  core::search::SearchOptions dijkstra;
  dijkstra.useHeuristic = false;
  dijkstra.maxStates = 300'000;
  const auto exact = core::search::searchJoint(p, p.formulas, dfas, t, dijkstra);
  core::search::SearchOptions astar;
  astar.maxStates = 300'000;
  const auto fast = core::search::searchJoint(p, p.formulas, dfas, t, astar);
  if (exact.status == core::search::SearchStatus::LimitReached) return;
  ASSERT_EQ(exact.status, fast.status);
  if (exact.status != core::search::SearchStatus::Found) return;
  EXPECT_NEAR(fast.cost, exact.cost, 1e-9);
  ++out.runs;
  core::DistanceCache dist(p.workspace);
  std::vector<const core::ltl::Dfa*> tracked;
  for (RobotId r : t.tracked) tracked.push_back(&dfas[r.index()]);
  core::search::JointHeuristic h(p, p.formulas, t.active, dist, t.tracked, tracked);
  core::TeamState s = t.start;
  std::vector<core::ltl::Dfa::State> q = t.dfaStart;
  double g = 0.0;
  for (std::size_t k = 0;; ++k) {
    const double left = exact.cost - g;
    const double bound = h(s, q);
    EXPECT_LE(bound, left + 1e-9) << "state " << k << " of the run";
    if (bound >= left - 1e-9) ++out.tight;
    if (t.active.size() == 1 && t.tracked.size() == 1 &&
        !dfas[t.tracked[0].index()].accepting(q[0])) {
      core::search::SequenceBound sequence(p.formulas, dfas[t.tracked[0].index()].formula(q[0]));
      EXPECT_LE(sequence(p, t.tracked[0], s, dist), left + 1e-9) << "state " << k;
    }
    ++out.states;
    if (k == exact.events.size()) break;
    const core::Event& e = exact.events[k];
    g += core::actionCost(p.robot(e.robot).costs, e.kind);
    ASSERT_FALSE(core::applyEvent(p, s, e).has_value());
    for (std::size_t i = 0; i < q.size(); ++i) {
      core::ltl::Dfa& d = dfas[t.tracked[i].index()];
      q[i] = d.step(q[i], letterOf(p.formulas, d, t.tracked[i], s));
    }
  }
  EXPECT_NEAR(g, exact.cost, 1e-9);
}

// A random legal prefix from the initial state: robots walk, pick and drop, so that the start
// of a search may have objects carried or already delivered.
core::TeamState randomStart(const core::Problem& p, testing::Choices& c, std::size_t steps) {
  core::TeamState s = core::TeamState::initial(p);
  for (std::size_t k = 0; k < steps; ++k) {
    const RobotId r = RobotId::fromIndex(c.below(p.robots.size()));
    const RegionId here = s.robotAt[r.index()];
    core::Event e{r, core::ActionKind::Move, here, here, ObjectId()};
    if (s.carrying[r.index()].valid() && c.chance(30)) {
      e.kind = core::ActionKind::Drop;
      e.object = s.carrying[r.index()];
    } else if (const auto nb = p.workspace.neighbours(here); !nb.empty() && c.chance(60)) {
      e.to = nb[c.below(nb.size())];
    } else {
      for (std::size_t o = 0; o < p.objects.size(); ++o)
        if (s.objectAt[o] == here)
          e = {r, core::ActionKind::Pick, here, here, ObjectId::fromIndex(o)};
      if (e.kind == core::ActionKind::Move) continue;
    }
    (void)core::applyEvent(p, s, e);
  }
  return s;
}

std::vector<RobotId> everyRobot(const core::Problem& p) {
  std::vector<RobotId> v;
  for (std::size_t i = 0; i < p.robots.size(); ++i) v.push_back(RobotId::fromIndex(i));
  return v;
}

TEST(SequenceBound, NeverExceedsTheCostLeftOnGeneratedScenarios) {
  const auto dir = testing::campaignLibraryDir();
  Checked alone, team;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    testing::SeededChoices c(seed);
    const testing::RandomScenario rs = testing::randomScenario(c, testing::tinyShape(), dir);
    const core::Problem p = testing::loadRandomScenario(rs.yaml(), dir);
    if (!p.disturbances.empty()) continue;
    SCOPED_TRACE(rs.yaml());
    for (std::size_t variant = 0; variant < 3; ++variant) {
      core::search::SearchTask t;
      t.start = randomStart(p, c, variant * 4);
      for (RobotId r : everyRobot(p)) {
        t.active = t.tracked = {r};
        checkAlongOptimalRun(p, t, alone);
      }
      if (p.robots.size() < 2) continue;
      t.active = t.tracked = everyRobot(p);
      checkAlongOptimalRun(p, t, team);
    }
  }
  EXPECT_GT(alone.runs, 200u);
  EXPECT_GT(team.runs, 60u);
  EXPECT_GT(alone.tight, alone.states / 3) << "the bound should often be the cost left";
}

// Specs that need several goals in turn, on a 3 x 4 grid with unit or mixed weights.
TEST(SequenceBound, NeverExceedsTheCostLeftOnSequencedDeliveries) {
  const char* specs[] = {
      "F in(o1, A) & F in(o2, B)",
      "F (in(o1, A) & F in(o2, B))",
      "F at(A) & F in(o1, B)",
      "F (in(o1, A) & F at(B))",
      "F (at(A) & F (in(o1, B) & F at(C)))",
      "!at(A) U in(o1, B)",
      "(!at(A) U in(o1, B)) & F in(o2, C)",
      "F carry(o1) & F in(o2, A)",
      "F in(o1, A) & F in(o1, B)",
      "F (in(o1, A) & in(o2, B))",
      "F in(o1, A) & F in(o2, B) & F in(o3, C)",
      "F (in(o1, A) | in(o2, B)) & F at(C)",
      // Orders of first picks from `!carry(o) U g` at the top level, and nested (no order).
      "(!carry(o2) U in(o1, A)) & F in(o2, B)",
      "(!in(o1, A) U in(o1, B)) & (!carry(o1) U in(o2, C))",
      "((!carry(o2) & !carry(o3)) U in(o1, A)) & F in(o2, B) & F in(o3, C)",
      "(!carry(o1) U (in(o2, A) & F at(B))) & F in(o1, C)",
      "F (at(A) & (!carry(o1) U in(o2, B))) & F in(o1, C)",
      "(!carry(o1) U in(o2, A)) | (!carry(o2) U in(o1, B))",
  };
  Checked alone, team;
  testing::SeededChoices c(20261215);
  auto cell = [&] { return "p" + std::to_string(1 + c.below(12)); };
  for (const char* spec : specs) {
    for (std::size_t k = 0; k < 12; ++k) {
      std::string text = spec;
      for (const char* name : {"A", "B", "C"})
        for (std::size_t at = text.find(std::string(name) + ")"); at != std::string::npos;
             at = text.find(std::string(name) + ")"))
          text.replace(at, 1, cell());
      std::string yaml = "map: {grid: \"....\\n....\\n....\"}\nrobots:\n";
      yaml += "  - {name: r1, start: " + cell() + ", spec: \"" + text + "\"" +
              (k % 3 == 1 ? ", costs: {move: 2, pick: 3, drop: 1}" : "") + "}\n";
      yaml += "  - {name: r2, start: " + cell() + ", spec: \"F at(" + cell() + ")\"}\n";
      yaml += "objects:\n";
      for (int o = 1; o <= 3; ++o)
        yaml += "  - {name: o" + std::to_string(o) + ", start: " + cell() + "}\n";
      const core::Problem p = testing::scenarioFromText(yaml);
      SCOPED_TRACE(yaml);
      core::search::SearchTask t;
      t.start = core::TeamState::initial(p);
      if (k % 4 == 2) {  // r1 starts with an object in hand
        const ObjectId o = ObjectId::fromIndex(c.below(3));
        t.start.carrying[0] = o;
        t.start.objectAt[o.index()] = RegionId();
      }
      const RobotId r1 = RobotId::fromIndex(0);
      t.active = t.tracked = {r1};
      checkAlongOptimalRun(p, t, alone);
      t.active = t.tracked = everyRobot(p);
      checkAlongOptimalRun(p, t, team);
    }
  }
  EXPECT_GT(alone.runs, 100u);
  EXPECT_GT(team.runs, 100u);
}

// The bound remembers the cost of each set of stops after the first leg: a bound used in many
// states (a robot walking, picking, dropping, objects in and out of place) must give exactly
// what a new bound gives in each of them.
TEST(SequenceBound, ReusedBoundEqualsANewOneInEveryState) {
  const char* specs[] = {
      "F in(o1, p3) & F in(o2, p12)",
      "F (in(o1, p5) & F at(p9))",
      "F (at(p2) & F (in(o1, p11) & F at(p4)))",
      "F carry(o3) & F in(o2, p1) & F in(o1, p7)",
      "F in(o1, p6) & F in(o1, p10)",
      "(!carry(o2) U in(o1, p3)) & F in(o2, p12)",
  };
  testing::SeededChoices c(20261221);
  std::size_t compared = 0, distinct = 0;
  for (const char* spec : specs) {
    std::string yaml = "map: {grid: \"....\\n....\\n....\"}\nrobots:\n";
    yaml += "  - {name: r1, start: p1, spec: \"" + std::string(spec) +
            "\", costs: {move: 2, pick: 3, drop: 1}}\n";
    yaml +=
        "objects:\n  - {name: o1, start: p4}\n  - {name: o2, start: p9}\n"
        "  - {name: o3, start: p12}\n";
    const core::Problem p = testing::scenarioFromText(yaml);
    SCOPED_TRACE(spec);
    core::DistanceCache dist(p.workspace);
    core::search::SequenceBound reused(p.formulas, p.robots[0].spec);
    std::vector<double> seen;
    for (std::size_t k = 0; k < 300; ++k) {
      const core::TeamState s = randomStart(p, c, k % 40);
      core::search::SequenceBound fresh(p.formulas, p.robots[0].spec);
      core::DistanceCache own(p.workspace);
      const double a = reused(p, RobotId::fromIndex(0), s, dist);
      EXPECT_EQ(a, fresh(p, RobotId::fromIndex(0), s, own)) << "state " << k;
      if (std::find(seen.begin(), seen.end(), a) == seen.end()) seen.push_back(a);
      ++compared;
    }
    distinct += seen.size();
  }
  EXPECT_EQ(compared, 1800u);
  EXPECT_GT(distinct, 25u) << "the states should give many different bounds";
}

// An order of o's first pick after goals about o itself would point at itself (o's first pick
// is carry(o)'s event) and make the tour impossible, which dropped every order of the tour:
// such goals are left out, and the bound is the one of the same spec without the Until.
TEST(SequenceBound, AnUntilAboutItsOwnObjectKeepsTheOtherOrders) {
  const std::string objects = "objects:\n  - {name: o1, start: p3}\n";
  auto bound = [&](const std::string& spec) {
    const core::Problem p = testing::scenarioFromText(
        "map: {grid: \"......\"}\nrobots:\n  - {name: r1, start: p1, spec: \"" + spec + "\"}\n" +
        objects);
    core::DistanceCache dist(p.workspace);
    core::search::SequenceBound b(p.formulas, p.robots[0].spec);
    return b(p, RobotId::fromIndex(0), core::TeamState::initial(p), dist);
  };
  const double plain = bound("F carry(o1) & F (at(p6) & F at(p1))");
  EXPECT_EQ(plain, 11.0) << "10 moves and a pick";
  EXPECT_EQ(bound("(!carry(o1) U carry(o1)) & F (at(p6) & F at(p1))"), plain);
  EXPECT_EQ(bound("(!carry(o1) U in(o1, p4)) & F (at(p6) & F at(p1))"),
            bound("F in(o1, p4) & F (at(p6) & F at(p1))"))
      << "no order of o1's pick after its own drop: the goals alone count";
}

// One robot on the 22,599-region map, where the generator puts the robot of a one-robot team
// of seed `seed`; its objects o1..o3 and targets T1..T3 are the places of that team's objects.
core::Problem onWarehouse(std::string spec, std::uint64_t seed) {
  const auto map = testing::dataDir() / "movingai" / "warehouse-20-40-10-2-1.map";
  const core::Workspace ws = maps::loadMap(map);
  maps::GenerateOptions g;
  g.robots = 1;
  g.objects = 6;
  g.seed = seed;
  const core::Problem team = maps::loadScenarioFromString(
      maps::generateScenario(ws, map.string(), g), "team.yaml", map.parent_path());
  auto place = [&](std::size_t o) { return ws.regionName(team.objects[o].start); };
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string key = "T" + std::to_string(k + 1);
    for (std::size_t at = spec.find(key); at != std::string::npos; at = spec.find(key))
      spec.replace(at, key.size(), place(3 + k));
  }
  std::string yaml = "map: " + map.string() +
                     "\nrobots:\n  - {name: r1, start: " + ws.regionName(team.robots[0].start) +
                     ", spec: \"" + spec + "\"}\nobjects:\n";
  for (std::size_t o = 0; o < 3; ++o)
    yaml += "  - {name: o" + std::to_string(o + 1) + ", start: " + place(o) + "}\n";
  return testing::scenarioFromText(yaml);
}

core::search::SearchResult searchAlone(core::Problem& p) {
  core::ltl::Dfa dfa(p.formulas, p.robots[0].spec);
  core::search::SearchTask t;
  t.start = core::TeamState::initial(p);
  t.active = t.tracked = {RobotId::fromIndex(0)};
  t.dfaStart = {dfa.step(core::ltl::Dfa::kInitial,
                         letterOf(p.formulas, dfa, RobotId::fromIndex(0), t.start))};
  core::search::SearchOptions o;
  o.maxStates = 300'000;
  return core::search::searchRobot(p, p.formulas, dfa, t, o);
}

// Placements where the cheapest order is also the cheapest run. Where putting an object down
// on the way and fetching it later looks cheaper to the bound (seeds 1 to 3 of the two
// deliveries, seeds 1, 2 and 4 of the three), the search still stores over 300,000 states:
// the bound prices the put-down but not the way back to it (docs/performance.md).
TEST(SequenceBound, TwoAndThreeObjectSpecsOnTheBigWarehouseExpandFewStates) {
  const std::pair<const char*, std::uint64_t> cases[] = {
      {"F at(T1) & F in(o1, T2)", 1},
      {"F at(T1) & F in(o1, T2)", 2},
      {"F at(T1) & F in(o1, T2)", 3},
      {"F at(T1) & F in(o1, T2)", 4},
      {"F in(o1, T1) & F in(o2, T2)", 4},
      {"F (in(o1, T1) & F in(o2, T2))", 4},
      {"F in(o1, T1) & F in(o2, T2) & F in(o3, T3)", 3},
      // With the order given (as an agent's run that must deliver one object before it
      // touches its own), every placement is fast: the two orders' gap no longer opens up.
      {"(!carry(o2) U in(o1, T1)) & F in(o2, T2)", 1},
      {"(!carry(o2) U in(o1, T1)) & F in(o2, T2)", 2},
      {"(!carry(o2) U in(o1, T1)) & F in(o2, T2)", 3},
      {"(!carry(o2) U in(o1, T1)) & F in(o2, T2)", 4},
      {"(!in(o2, T3) U in(o2, T2)) & (!carry(o2) U in(o1, T1))", 1},
  };
  for (const auto& [spec, seed] : cases) {
    core::Problem p = onWarehouse(spec, seed);
    ASSERT_EQ(p.workspace.regionCount(), 22'599u);
    const auto r = searchAlone(p);
    ASSERT_EQ(r.status, core::search::SearchStatus::Found) << spec << ": " << r.reason;
    EXPECT_LT(r.stats.expanded, 10'000u) << spec << ", seed " << seed << " (cost " << r.cost << ")";
  }
}

}  // namespace
}  // namespace lockstep
