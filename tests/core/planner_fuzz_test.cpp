// Random scenarios against the planners: the exact planner against an independent reference
// search, and every planner's run against an independent replay. Fixed seeds; a failure prints
// the scenario (shrunk) and its seed. The long campaign is fuzz/planner_campaign.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"
#include "tests/support/reference_search.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using testing::scenarioFromText;

TEST(PlannerChecks, NamesEachSearchBeforeItStarts) {
  // A campaign charges a scenario that runs out of time to the search then running; a slow
  // reference search (the oracle) is not held against the planners.
  const core::Problem p = testing::scenarioFromText(R"yaml(
map: {grid: "....\n"}
robots:
  - {name: r1, start: p1, spec: "F at(p4)"}
)yaml");
  testing::CheckOptions o;
  o.everyPlanner = true;
  std::vector<std::string> stages;
  o.onStage = [&](const std::string& s) { stages.push_back(s); };
  EXPECT_TRUE(testing::checkScenario(p, o).findings.empty());
  EXPECT_EQ(stages, (std::vector<std::string>{"the exact planner (A*)", "the reference search",
                                              "the exact planner (Dijkstra)", "the selfish planner",
                                              "the decentralized planner"}));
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

// The cheapest run of at most `depth` events that satisfies every spec, found by trying every
// sequence of events and deciding each with checkReplay (holdsOnWord): no states, no formulas.
std::optional<double> cheapestByEnumeration(const core::Problem& p, std::size_t depth) {
  std::vector<testing::NamedEvent> alphabet;
  for (const auto& r : p.robots)
    for (std::size_t a = 0; a < p.workspace.regionCount(); ++a) {
      const std::string here = p.workspace.regionName(core::RegionId::fromIndex(a));
      for (core::RegionId b : p.workspace.neighbours(core::RegionId::fromIndex(a)))
        alphabet.push_back({r.name, "move", here, p.workspace.regionName(b), "", ""});
      for (const auto& o : p.objects) {
        alphabet.push_back({r.name, "pick", "", "", o.name, here});
        alphabet.push_back({r.name, "drop", "", "", o.name, here});
      }
    }
  std::optional<double> best;
  std::vector<testing::NamedEvent> run;
  auto visit = [&](auto& self) -> void {
    const testing::ReplayVerdict v = testing::checkReplay(p, run);
    if (!v.legal || (best && v.cost >= *best)) return;
    if (v.allSatisfied()) {
      best = v.cost;
      return;
    }
    if (run.size() == depth) return;
    for (const auto& e : alphabet) {
      run.push_back(e);
      self(self);
      run.pop_back();
    }
  };
  visit(visit);
  return best;
}

TEST(ReferenceSearch, AgreesWithEveryRunEnumeratedOnTinyScenarios) {
  testing::ScenarioShape shape;
  shape.maxRobots = 2;
  shape.maxObjects = 1;
  shape.maxCells = 4;
  const auto dir = testing::campaignLibraryDir();
  constexpr std::size_t kDepth = 5;
  std::size_t withinDepth = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    testing::SeededChoices c(seed);
    testing::RandomScenario s = testing::randomScenario(c, shape, dir);
    for (auto& r : s.robots) r.costs.clear();  // unit costs: a run's cost is its length
    const auto p = testing::loadRandomScenario(s.yaml(), dir);
    const auto ref = testing::referenceOptimum(p);
    const auto brute = cheapestByEnumeration(p, kDepth);
    ASSERT_NE(ref.status, testing::ReferenceStatus::TooLarge) << s.yaml();
    if (ref.status == testing::ReferenceStatus::Optimal && ref.cost <= kDepth) {
      EXPECT_EQ(brute, std::optional<double>(ref.cost)) << s.yaml();
      ++withinDepth;
    } else {
      EXPECT_FALSE(brute.has_value()) << "enumeration finds " << *brute << ", the reference "
                                      << testing::statusName(ref.status) << "\n"
                                      << s.yaml();
    }
  }
  std::printf("%zu of 150 optima within %zu events\n", withinDepth, kDepth);
  EXPECT_GE(withinDepth, 60u) << "enough scenarios are compared run by run";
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

// Under the sanitizers (make test-asan, a Debug build) the campaigns run a fifth of their
// scenarios, so that they stay short there too; the seeds stay the same.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t kShare = 5;
#else
constexpr std::size_t kShare = 1;
#endif

// Runs `count` scenarios of `shape` from `seed`; every finding fails the test with its YAML.
testing::CampaignStats campaign(std::uint64_t seed, std::size_t count,
                                const testing::ScenarioShape& shape,
                                const testing::CheckOptions& options) {
  testing::CampaignStats stats;
  const auto dir = testing::campaignLibraryDir();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < count / kShare; ++i) {
    const std::uint64_t s = testing::scenarioSeed(seed, i);
    testing::SeededChoices c(s);
    testing::checkGenerated(testing::randomScenario(c, shape, dir), options, dir, s, stats,
                            [](const testing::Finding& f) { ADD_FAILURE() << describe(f); });
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%zu scenarios in %.1f s: reference decided %zu, exact decided %zu, findings %zu\n",
              stats.scenarios, secs, stats.referenceDecided, stats.exactDecided, stats.findings);
  return stats;
}

TEST(PlannerFuzz, ExactPlannerMatchesTheReferenceOnTwoThousandTinyScenarios) {
  testing::CheckOptions o;
  o.referenceStates = 30'000;
  const auto stats = campaign(20261215, 2000, testing::tinyShape(), o);
  EXPECT_GE(stats.referenceDecided, 1800u / kShare) << "most tiny scenarios must be decided";
}

TEST(PlannerFuzz, EveryPlannerGivesAValidRunOnTwoHundredSmallScenarios) {
  testing::CheckOptions o;
  o.everyPlanner = true;
  o.referenceStates = 50'000;
  const auto stats = campaign(7, 200, testing::smallShape(), o);
  EXPECT_GE(stats.exactDecided, 170u / kShare);
}

TEST(PlannerFuzz, TheDecentralizedPlannerHandlesRandomDisturbances) {
  testing::CheckOptions o;
  o.everyPlanner = true;
  o.referenceStates = 50'000;
  testing::ScenarioShape shape = testing::smallShape();
  shape.disturbances = true;
  (void)campaign(11, 100, shape, o);
}

}  // namespace
}  // namespace lockstep
