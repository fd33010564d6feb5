// Random scenarios against the planners: the exact planner against an independent reference
// search, and every planner's run against an independent replay. Fixed seeds; a failure prints
// the scenario (shrunk) and its seed. The long campaign is fuzz/planner_campaign.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>

#include "core/baseline/centralized.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"
#include "tests/support/reference_search.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using testing::scenarioFromText;

// The exact planner once returned 16 here: r2 must have o1 lie in p5 before it ever stands in
// p25, and the cheapest run lets that hold for a moment only. r2 goes p4 -> p5 -> p10, picks o1,
// goes back to p5, drops it (its spec now holds), picks it again and carries it along
// p10, p15, p20, p19 to p18, where r1 stands; r1 picks it (1) and moves to p17 (2): 15.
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

TEST(ReferenceSearch, ReportsInfeasibleWhenAWallCutsTheTargetOff) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..#.."}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
)yaml");
  EXPECT_EQ(testing::referenceOptimum(p).status, testing::ReferenceStatus::Infeasible);
}

TEST(ReferenceSearch, HonoursAnUntilThatForbidsTheDirectPath) {
  // r1 may not pass p2 before o1 lies in p3: it fetches o1 from p1 first (pick, 2 moves, drop),
  // then goes on to p5 (2 moves): 6.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "(!at(p4) U in(o1, p3)) & F at(p5)"}
objects:
  - {name: o1, start: p1}
)yaml");
  const auto ref = testing::referenceOptimum(p);
  ASSERT_EQ(ref.status, testing::ReferenceStatus::Optimal);
  EXPECT_EQ(ref.cost, 6.0);
}

TEST(ReferenceSearch, GivesUpAtItsStateLimit) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "......\n......\n......"}
robots:
  - {name: r1, start: p1, spec: "F at(p18)"}
  - {name: r2, start: p18, spec: "F at(p1)"}
)yaml");
  EXPECT_EQ(testing::referenceOptimum(p, {50}).status, testing::ReferenceStatus::TooLarge);
  const auto full = testing::referenceOptimum(p);
  ASSERT_EQ(full.status, testing::ReferenceStatus::Optimal);
  EXPECT_EQ(full.cost, 14.0);
}

TEST(RandomScenario, TheSameSeedGivesTheSameScenarioAndItLoads) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    testing::SeededChoices a(seed), b(seed);
    const auto dir = testing::campaignLibraryDir();
    const std::string x = testing::randomScenario(a, testing::wideShape(), dir).yaml();
    EXPECT_EQ(x, testing::randomScenario(b, testing::wideShape(), dir).yaml());
    EXPECT_NO_THROW((void)testing::loadRandomScenario(x, dir)) << x;
  }
}

// Runs `count` scenarios of `shape` from `seed`; every finding fails the test with its YAML.
testing::CampaignStats campaign(std::uint64_t seed, std::size_t count,
                                const testing::ScenarioShape& shape,
                                const testing::CheckOptions& options) {
  testing::CampaignStats stats;
  const auto dir = testing::campaignLibraryDir();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t s = testing::scenarioSeed(seed, i);
    testing::SeededChoices c(s);
    testing::checkGenerated(testing::randomScenario(c, shape, dir), options, dir, s, stats,
                            [](const testing::Finding& f) { ADD_FAILURE() << describe(f); });
  }
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu scenarios in %.1f s: reference decided %zu, exact decided %zu, findings %zu\n",
              stats.scenarios, secs, stats.referenceDecided, stats.exactDecided, stats.findings);
  return stats;
}

TEST(PlannerFuzz, ExactPlannerMatchesTheReferenceOnTwoThousandTinyScenarios) {
  testing::CheckOptions o;
  const auto stats = campaign(20261215, 2000, testing::tinyShape(), o);
  EXPECT_GE(stats.referenceDecided, 1800u) << "most tiny scenarios must be decided";
}

TEST(PlannerFuzz, EveryPlannerGivesAValidRunOnSmallScenarios) {
  testing::CheckOptions o;
  o.everyPlanner = true;
  o.referenceStates = 50'000;
  const auto stats = campaign(7, 300, testing::smallShape(), o);
  EXPECT_GE(stats.exactDecided, 250u);
}

TEST(PlannerFuzz, TheDecentralizedPlannerHandlesRandomDisturbances) {
  testing::CheckOptions o;
  o.everyPlanner = true;
  o.referenceStates = 50'000;
  testing::ScenarioShape shape = testing::smallShape();
  shape.disturbances = true;
  (void)campaign(11, 150, shape, o);
}

}  // namespace
}  // namespace lockstep
