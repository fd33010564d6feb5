#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::baseline::planSelfish;

using testing::scenarioFromText;

TEST(Selfish, Example1CostsElevenBecauseR2FetchesTheObjectItself) {
  // The thesis' walkthrough: r1 goes to p3 (2); r2 goes to p5, takes o1, carries it to p1 and
  // drops it (3 + 1 + 4 + 1 = 9). The thesis text says 12; NOTES.md corrects it to 11.
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  const auto r = planSelfish(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 11.0);
  EXPECT_EQ(r.robotCost[0], 2.0);
  EXPECT_EQ(r.robotCost[1], 9.0);
  const auto v = testing::checkReplay(p, testing::toNamed(p, r.events));
  EXPECT_TRUE(v.allSatisfied()) << v.error;
}

TEST(Selfish, RobotsActOneAfterTheOtherInFileOrder) {
  const auto p = maps::loadScenario(testing::libraryFile("example-2.yaml"));
  const auto r = planSelfish(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  // r1 first: 2 + 1 + 2 + 1; then r2 moves o1 from p5 to p4: 4 + 1 + 1 + 1 (the thesis' 13).
  EXPECT_EQ(r.cost, 13.0);
  std::size_t firstR2 = r.events.size();
  for (std::size_t i = 0; i < r.events.size(); ++i)
    if (r.events[i].robot.value == 1 && firstR2 == r.events.size()) firstR2 = i;
  for (std::size_t i = firstR2; i < r.events.size(); ++i) EXPECT_EQ(r.events[i].robot.value, 1u);
}

TEST(Selfish, FailsWhenARobotCannotDoItAlone) {
  // Only a hand-over satisfies both; alone, r1 may not enter p3.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..."}
robots:
  - {name: r1, start: p1, spec: "!at(p3) U in(o1, p3)"}
  - {name: r2, start: p3, spec: "true"}
objects:
  - {name: o1, start: p1}
)yaml");
  const auto r = planSelfish(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("r1 cannot satisfy its spec alone"), std::string::npos) << r.reason;
  EXPECT_TRUE(core::baseline::planCentralized(p).satisfied);
}

TEST(Selfish, FailsWhenAnEarlierRobotViolatedALaterSpec) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "..."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p2)"}
  - {name: r2, start: p3, spec: "!in(o1, p2) U at(p1)"}
objects:
  - {name: o1, start: p1}
)yaml");
  const auto r = planSelfish(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_NE(r.reason.find("r2"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("no longer"), std::string::npos) << r.reason;
}

TEST(Selfish, SaysWhenTheEarlierRobotsRunsLeftALaterSpecNoRunAlone) {
  // r2 could pick o1 in p5 at once; r1 takes it to p1 first. r2's automaton is not dead (o1
  // could come back), but alone it cannot leave p5 without entering p4: the reason names the
  // earlier runs instead of a bare count of explored states.
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p4, spec: "F in(o1, p1)"}
  - {name: r2, start: p5, spec: "!at(p4) U carry(o1)"}
objects:
  - {name: o1, start: p5}
)yaml");
  const auto r = planSelfish(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.reason.rfind("selfish run: the earlier robots' runs (r1) left r2 no run that "
                           "satisfies its spec alone, although it had one in the initial state",
                           0),
            0u)
      << r.reason;
}

TEST(Selfish, ASpecThatNeverHeldAloneIsStillReportedAsSuch) {
  const auto p = scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p2, spec: "F in(o1, p1)"}
  - {name: r2, start: p5, spec: "!carry(o1) U in(o1, p4)"}
objects:
  - {name: o1, start: p2}
)yaml");
  const auto r = planSelfish(p);
  EXPECT_FALSE(r.satisfied);
  EXPECT_EQ(r.reason.rfind("selfish run: r2 cannot satisfy its spec alone (all ", 0), 0u)
      << r.reason;
}

}  // namespace
}  // namespace lockstep
