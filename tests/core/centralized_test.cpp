#include <gtest/gtest.h>

#include <filesystem>

#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::baseline::planCentralized;

using testing::scenarioFromText;

TEST(Centralized, ThesisExample1CostsSix) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  const auto r = planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 6.0);
  EXPECT_EQ(r.robotCost[0], 6.0) << "r1 brings the vacuum cleaner on its way";
  testing::expectValidRun(p, r);
}

TEST(Centralized, ThesisExample2CostsEight) {
  const auto p = maps::loadScenario(testing::libraryFile("example-2.yaml"));
  const auto r = planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 8.0);
  testing::expectValidRun(p, r);
}

TEST(Centralized, HeuristicAndDijkstraAgreeAndTheHeuristicExpandsLess) {
  const auto p = maps::loadScenario(testing::libraryFile("example-3.yaml"));
  core::search::SearchOptions dijkstra;
  dijkstra.useHeuristic = false;
  const auto a = planCentralized(p);
  const auto d = planCentralized(p, dijkstra);
  ASSERT_TRUE(a.satisfied && d.satisfied);
  EXPECT_EQ(a.cost, d.cost);
  EXPECT_LT(a.statesExpanded, d.statesExpanded);
  testing::expectValidRun(p, a);
  testing::expectValidRun(p, d);
}

TEST(Centralized, SameInputGivesTheSameRun) {
  const auto p = maps::loadScenario(testing::libraryFile("warehouse-small.yaml"));
  const auto a = planCentralized(p);
  const auto b = planCentralized(p);
  ASSERT_TRUE(a.satisfied) << a.reason;
  EXPECT_EQ(a.events, b.events);
  testing::expectValidRun(p, a);
}

TEST(Centralized, HonoursCostWeights) {
  // r2 is expensive to move, so r1 fetches the object although r2 is closer.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "......."}
robots:
  - {name: r1, start: p1, spec: "true"}
  - {name: r2, start: p6, spec: "F in(o1, p7)", costs: {move: 10}}
objects:
  - {name: o1, start: p4}
)yaml");
  const auto r = planCentralized(p);
  ASSERT_TRUE(r.satisfied);
  EXPECT_EQ(r.cost, 3.0 + 1 + 3 + 1);
  EXPECT_EQ(r.robotCost[1], 0.0);
  testing::expectValidRun(p, r);
}

TEST(Centralized, FractionalWeightsUseTheExactHeap) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F at(p5)", costs: {move: 0.5}}
)yaml");
  const auto r = planCentralized(p);
  ASSERT_TRUE(r.satisfied);
  EXPECT_DOUBLE_EQ(r.cost, 2.0);
}

TEST(Centralized, UnreachableRegionIsInfeasibleWithAReasonNamingTheRobot) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..#.."}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
)yaml");
  const auto r = planCentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("r1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("p5"), std::string::npos) << r.reason;
}

TEST(Centralized, ContradictorySpecIsInfeasibleWithoutSearching) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "(at(p1) U at(p3)) & (at(p2) U at(p3)) & !at(p3)"}
)yaml");
  const auto r = planCentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("r1"), std::string::npos);
  EXPECT_NE(r.reason.find("contradictory"), std::string::npos) << r.reason;
  EXPECT_EQ(r.statesStored, 0u);
}

TEST(Centralized, SpecViolatedByTheInitialStateIsInfeasible) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "at(p2) U at(p3)"}
)yaml");
  const auto r = planCentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("the spec of r1 is already violated in the initial state"),
            std::string::npos)
      << r.reason;
}

TEST(Centralized, SpecsThatCannotHoldTogetherNameTheRobots) {
  // Each spec can be met by the team; together o1 would have to lie in p3 before p2 and in p2
  // before p3.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..."}
robots:
  - {name: r1, start: p1, spec: "!in(o1, p2) U in(o1, p3)"}
  - {name: r2, start: p3, spec: "!in(o1, p3) U in(o1, p2)"}
objects:
  - {name: o1, start: p1}
)yaml");
  const auto r = planCentralized(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("r1, r2"), std::string::npos) << r.reason;
}

TEST(Centralized, StopsAtTheStateLimit) {
  const auto p = maps::loadScenario(testing::libraryFile("example-3.yaml"));
  core::search::SearchOptions tiny;
  tiny.maxStates = 10;
  const auto r = planCentralized(p, tiny);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("max-states"), std::string::npos) << r.reason;
}

TEST(Centralized, HelpIsNeededWhenAnObjectMustBeHandedOver) {
  // r1 may never enter p3, r2 may never enter p1: o1 must change hands in p2.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..."}
robots:
  - {name: r1, start: p1, spec: "!at(p3) U in(o1, p3)"}
  - {name: r2, start: p3, spec: "!at(p1) U in(o1, p3)"}
objects:
  - {name: o1, start: p1}
)yaml");
  const auto r = planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 1 + 1 + 1 + 1 + 1 + 1 + 1);  // r1: pick, move, drop; r2: move, pick, move, drop
  testing::expectValidRun(p, r);
}

// The shared test vectors: scenarios with exact optima computed independently.
TEST(Centralized, ReachesEveryTestVectorOptimum) {
  const auto dir = testing::dataDir() / "testvectors";
  ASSERT_TRUE(std::filesystem::exists(dir / "optimal.json"))
      << "missing " << dir << " (data/ of the repository)";
  int count = 0;
  for (const auto& [file, optimum] : testing::testVectorOptima()) {
    SCOPED_TRACE(file);
    const auto p = maps::loadScenario(dir / file);
    const auto r = planCentralized(p);
    ASSERT_TRUE(r.satisfied) << r.reason;
    EXPECT_DOUBLE_EQ(r.cost, optimum);
    testing::expectValidRun(p, r);
    ++count;
  }
  EXPECT_EQ(count, 14);
}

// The index bits follow --max-states, so the same scenario is stored with inline slots (key,
// index and cost bound in one slot) under one limit and with tag slots under another.
TEST(Centralized, SlotLayoutDoesNotChangeTheRun) {
  const auto dir = testing::dataDir() / "testvectors";
  ASSERT_TRUE(std::filesystem::exists(dir / "vector-00.yaml")) << "missing " << dir;
  for (int i = 0; i < 14; ++i) {
    const std::string file =
        "vector-" + std::string(i < 10 ? "0" : "") + std::to_string(i) + ".yaml";
    SCOPED_TRACE(file);
    const auto p = maps::loadScenario(dir / file);
    core::search::SearchOptions few, many;
    few.maxStates = 1'000'000;              // 20 index bits
    many.maxStates = std::size_t{1} << 40;  // clamped: 32 index bits
    for (bool heuristic : {true, false}) {
      few.useHeuristic = many.useHeuristic = heuristic;
      const auto a = planCentralized(p, few);
      const auto b = planCentralized(p, many);
      ASSERT_TRUE(a.satisfied && b.satisfied);
      EXPECT_EQ(a.cost, b.cost);
      EXPECT_EQ(a.statesStored, b.statesStored);
      EXPECT_EQ(a.events, b.events);
    }
  }
}

// Twelve robots on 16 regions need more than one 64-bit word per joint state.
TEST(Centralized, KeysOfSeveralWordsFindTheOptimum) {
  std::string yaml = "name: wide\nmap: {grid: \"....\\n....\\n....\\n....\"}\nrobots:\n";
  yaml += "  - {name: r1, start: p1, spec: \"F at(p16)\"}\n";
  for (int r = 2; r <= 12; ++r)
    yaml += "  - {name: r" + std::to_string(r) + ", start: p" + std::to_string(r) +
            ", spec: \"true\"}\n";
  yaml += "objects:\n  - {name: o1, start: p16}\n";
  const auto p = scenarioFromText(yaml);
  const auto r = planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 6);
  testing::expectValidRun(p, r);
}

}  // namespace
}  // namespace lockstep
