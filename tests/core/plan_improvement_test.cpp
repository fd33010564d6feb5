#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "core/coord/plan_improvement.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::coord::DecentralizedOptions;
using core::coord::planDecentralized;

DecentralizedOptions withoutImprovement() {
  DecentralizedOptions o;
  o.improve.enabled = false;
  return o;
}

// Three robots on a free 5 x 4 grid (p1..p5 the first row). The agents let r3, which has to
// pass by o1 anyway, fetch o1 for r1 and walk back and forth for its own visit of p11; the
// optimum (16) sends r3 to p11 on its way and lets r1 carry o1.
constexpr const char* kDetourScenario = R"yaml(
map: {grid: ".....\n.....\n.....\n....."}
robots:
  - {name: r1, start: p6, spec: "F in(o1, p9)"}
  - {name: r2, start: p9, spec: "F in(o2, p1)"}
  - {name: r3, start: p13, spec: "F at(p11)"}
objects:
  - {name: o1, start: p18}
  - {name: o2, start: p10}
)yaml";

TEST(PlanImprovement, FindsAStrictlyCheaperPlanOnAHandWrittenScenario) {
  const auto p = testing::scenarioFromText(kDetourScenario);
  const auto before = planDecentralized(p, withoutImprovement());
  ASSERT_TRUE(before.satisfied) << before.reason;
  const auto after = planDecentralized(p);
  ASSERT_TRUE(after.satisfied) << after.reason;
  testing::expectValidRun(p, after);
  EXPECT_LT(after.cost, before.cost - 0.5);
  const auto optimum = core::baseline::planCentralized(p);
  ASSERT_TRUE(optimum.satisfied);
  EXPECT_DOUBLE_EQ(after.cost, optimum.cost);
}

TEST(PlanImprovement, ImprovedPlansAreNeverWorseAndAlwaysReplayOnAGeneratedBatch) {
  int cheaper = 0;
  int planned = 0;
  const char* grids[] = {".....\n.....\n.....\n.....", ".....\n.#.#.\n.....\n.#...\n.....",
                         "......\n......\n.##.#.\n......\n......"};
  for (std::uint64_t seed = 1; seed <= 18; ++seed) {
    const std::size_t robots = 2 + seed % 3;  // 2 to 4: the whole team, pairs and triples
    const auto p =
        testing::generatedScenario(grids[seed % 3], robots, 1 + (seed + robots) % 3, seed);
    const auto before = planDecentralized(p, withoutImprovement());
    if (!before.satisfied) continue;
    ++planned;
    const auto after = planDecentralized(p);
    ASSERT_TRUE(after.satisfied) << "seed " << seed << ": " << after.reason;
    testing::expectValidRun(p, after);
    EXPECT_LE(after.cost, before.cost + 1e-9) << "seed " << seed;
    if (after.cost < before.cost - 1e-9) ++cheaper;
  }
  EXPECT_GE(planned, 15);
  EXPECT_GE(cheaper, 1) << "the pass improved no plan of the batch";
}

TEST(PlanImprovement, KeepsThePlanWhenEveryReSolveIsOutOfBounds) {
  const auto p = testing::scenarioFromText(kDetourScenario);
  const auto before = planDecentralized(p, withoutImprovement());
  DecentralizedOptions tiny;
  tiny.improve.statesPerSearch = 5;
  const auto after = planDecentralized(p, tiny);
  EXPECT_EQ(after.events, before.events);
  DecentralizedOptions shortParts;
  shortParts.improve.maxPartActions = 2;
  EXPECT_EQ(planDecentralized(p, shortParts).events, before.events);
}

TEST(PlanImprovement, IsDeterministic) {
  const auto p = testing::generatedScenario(".....\n.#.#.\n.....\n.#...\n.....", 4, 3, 2);
  const auto a = planDecentralized(p);
  const auto b = planDecentralized(p);
  EXPECT_EQ(a.events, b.events);
  EXPECT_EQ(a.cost, b.cost);
}

TEST(PlanImprovement, StrictThesisRunsWithoutThePass) {
  const auto p = testing::scenarioFromText(kDetourScenario);
  DecentralizedOptions thesis;
  thesis.strictThesis = true;
  DecentralizedOptions thesisOff = thesis;
  thesisOff.improve.enabled = false;
  EXPECT_EQ(planDecentralized(p, thesis).events, planDecentralized(p, thesisOff).events);
}

}  // namespace
}  // namespace lockstep
