// Regression tests for what the planner campaigns found (tests/core/planner_fuzz_test.cpp,
// fuzz/planner_campaign.cpp), each shrunk to a minimal scenario. The expected costs are the
// optimum of the reference search (tests/support/reference_search.hpp), checked by hand where
// the comment gives the run, never a planner's output.
#include <gtest/gtest.h>

#include <cstdlib>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/reference_search.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using testing::scenarioFromText;

// The exact planner (A* and Dijkstra), and the reference search, must all find `optimum`.
void expectOptimum(const std::string& yaml, double optimum) {
  const auto p = scenarioFromText(yaml);
  const auto ref = testing::referenceOptimum(p, {2'000'000});
  ASSERT_EQ(ref.status, testing::ReferenceStatus::Optimal) << testing::statusName(ref.status);
  EXPECT_EQ(ref.cost, optimum) << "the reference search";
  core::search::SearchOptions dijkstra;
  dijkstra.useHeuristic = false;
  for (const auto& options : {core::search::defaultSearchOptions(), dijkstra}) {
    const auto r = core::baseline::planCentralized(p, options);
    ASSERT_TRUE(r.satisfied) << r.reason;
    testing::expectValidRun(p, r);
    EXPECT_EQ(r.cost, optimum) << (options.useHeuristic ? "A*" : "Dijkstra");
  }
}

// r2 must have o1 lie in p5 before it ever stands in p25, and the cheapest run lets that hold
// for a moment only: r2 goes p4 -> p5 -> p10, picks o1, goes back to p5, drops it (its spec now
// holds), picks it again and carries it along p10, p15, p20, p19 to p18, where r1 stands; r1
// picks it (1) and moves to p17 (2): 15. A* once returned 16 (Dijkstra found 15).
constexpr const char* kExactMiss = R"yaml(
name: exact-miss
map: {grid: ".....\n.....\n.....\n.....\n.....\n"}
robots:
  - {name: r1, start: p18, spec: "F carry(o1) & F at(p17)", costs: {move: 2}}
  - {name: r2, start: p4, spec: "!at(p25) U in(o1, p5)"}
objects:
  - {name: o1, start: p10}
)yaml";

TEST(ReferenceSearch, FindsFifteenWhereADropSatisfiesASpecAndTheObjectIsPickedAgain) {
  const auto p = scenarioFromText(kExactMiss);
  const auto ref = testing::referenceOptimum(p, {2'000'000});
  ASSERT_EQ(ref.status, testing::ReferenceStatus::Optimal) << testing::statusName(ref.status);
  EXPECT_EQ(ref.cost, 15.0);
  const auto v = testing::checkReplay(p, ref.events);
  EXPECT_TRUE(v.allSatisfied());
  EXPECT_EQ(v.cost, 15.0);
}

TEST(ExactPlanner, FindsTheOptimumWhenADropSatisfiesASpecAndTheObjectIsPickedAgain) {
  expectOptimum(kExactMiss, 15.0);
}

// r1 picks o1 (1), takes it to p3 (1) and drops it (1): its spec holds. It picks o1 again (1),
// carries it to p1 (2) and drops it (1) for r2, whose F at(p1) held from the start; r2 picks it
// (3): 10. A* returned 10.5 (r2 walks to p2 and back instead).
TEST(ExactPlanner, FindsTheOptimumWhenAnObjectIsFetchedBackAfterADropSatisfiedASpec) {
  expectOptimum(R"yaml(
map: {grid: "...\n"}
robots:
  - {name: r1, start: p2, spec: "F (!(in(o1,p3) -> at(p2)))"}
  - {name: r2, start: p1, spec: "F carry(o1) & F at(p1)", costs: {move: 3, pick: 3, drop: 1.5}}
objects:
  - {name: o1, start: p2}
)yaml",
                10.0);
}

// The free helper r3 takes o1 from p3 to p5 (pick, 2 moves, drop: 4), picks it again and brings
// it to p1 (pick, 4 moves, drop: 6), where the expensive r4 picks it (2): 12. A* returned 14.
TEST(ExactPlanner, FindsTheOptimumWhenAHelperDeliversAnObjectAndBringsItBack) {
  expectOptimum(R"yaml(
map: {grid: "....."}
robots:
  - {name: r3, start: p3, spec: "true"}
  - {name: r4, start: p1, spec: "F (in(o1, p5) & F carry(o1))", costs: {move: 3, pick: 2, drop: 3}}
objects:
  - {name: o1, start: p3}
)yaml",
                12.0);
}

// F (carry(o1) & F !carry(o1)): r3 only has to pick o1 and put it down; r1 brings it to r3
// (11 moves, pick, 7 moves, drop: 20) on its way to nothing, r2 walks to p1 (5), r3 picks and
// drops (2): 27. A* returned 31.
TEST(ExactPlanner, FindsTheOptimumWhenASpecAsksToCarryAnObjectAndPutItDown) {
  expectOptimum(R"yaml(
map: {grid: ".................."}
robots:
  - {name: r1, start: p6, spec: "!carry(o1) U at(p17)"}
  - {name: r2, start: p6, spec: "!carry(o1) U at(p1)"}
  - {name: r3, start: p10, spec: "F (!(carry(o1) -> !(F (!carry(o1)))))", costs: {move: 2}}
objects:
  - {name: o1, start: p17}
)yaml",
                27.0);
}

// r1 passes p4 with o1, drops it in p2 for r2's first wish, picks it again and brings it back
// to r2 in p12 (15). A* returned 16.
TEST(ExactPlanner, FindsTheOptimumWhenADropAndARepickHappenOnADetour) {
  expectOptimum(R"yaml(
map: {grid: "......\n###...\n"}
robots:
  - {name: r1, start: p12, spec: "F (at(p4))"}
  - {name: r2, start: p12, spec: "F (in(o1, p2) & F carry(o1))", costs: {move: 2}}
objects:
  - {name: o1, start: p5}
)yaml",
                15.0);
}

// r3 cannot reach p4 without passing p3 first, so its spec cannot hold; the decentralized
// planner crashed here instead of saying so (RobotAgent::onMessage, core/coord/agent.cpp:
// the message for a spec violated by a transition names the event's object, which a move
// does not have).
// Run in a child process so that a crash fails this test only.
TEST(Decentralized, SaysWhyWhenOneRobotsSpecCannotHoldInsteadOfCrashing) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r2, start: p2, spec: "F at(p5)"}
  - {name: r3, start: p2, spec: "F at(p4) & !at(p3) U at(p4)"}
)yaml");
  EXPECT_EXIT(
      {
        const auto r = core::coord::planDecentralized(p);
        const bool ok = testing::runProblems(p, r).empty() && !r.satisfied &&
                        r.reason.find("r3") != std::string::npos;
        std::exit(ok ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

// r2 picks o1 and is told to leave; before it drops o1, someone outside the team takes o1 out of
// its hands and puts it into p8. r2 then has nothing to drop and is gone: the decentralized
// planner still made r2 drop o1, an illegal event (o1 lies in p8 and r2 is no longer in the
// team).
TEST(Disturbances, ALeavingRobotWhoseObjectIsDisplacedDoesNotDropItAfterwards) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "...\n#..\n...\n"}
robots:
  - {name: r2, start: p8, spec: "F (in(o1, p2) & F carry(o1))"}
objects:
  - {name: o1, start: p8}
disturbances:
  - {after: 1, leave: r2}
  - {after: 1, displace: {object: o1, to: p8}}
)yaml");
  const auto r = core::coord::planDecentralized(p);
  const std::vector<std::string> problems = testing::runProblems(p, r);
  EXPECT_TRUE(problems.empty()) << problems.front();
}

}  // namespace
}  // namespace lockstep
