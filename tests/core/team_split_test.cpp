// Robots whose specs cannot hold whatever the team does are found by a sound check of their
// automata, named with a reason, and left out; the rest of the team is planned.
#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "core/model/team_split.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::core {
namespace {

using testing::scenarioFromText;

// Example 2's corridor with r1's trivial spec and one spec for r2.
Problem withSpecOfR2(const std::string& spec) {
  return scenarioFromText(
      "map: {grid: '.....'}\n"
      "robots:\n"
      "  - {name: r1, start: p5, spec: 'F at(p3)'}\n"
      "  - {name: r2, start: p1, spec: '" +
      spec +
      "'}\n"
      "objects: [{name: o1, start: p3}, {name: o2, start: p4}]\n");
}

std::string reasonFor(const std::string& spec) {
  const Problem p = withSpecOfR2(spec);
  ltl::FormulaStore store = p.formulas;
  return impossibleSpecReason(p, store, RobotId::fromIndex(1));
}

TEST(TeamSplit, AnObjectCannotBeInTwoRegionsAtOnce) {
  EXPECT_EQ(reasonFor("F (in(o1, p1) & in(o1, p5))"), "o1 cannot be in p1 and p5 at once");
}

TEST(TeamSplit, ARobotCannotBeInTwoRegionsOrCarryTwoObjectsAtOnce) {
  EXPECT_EQ(reasonFor("F at(p2) & F (at(p1) & at(p4))"), "r2 cannot be at p1 and p4 at once");
  EXPECT_EQ(reasonFor("F (carry(o1) & carry(o2))"), "r2 cannot carry o1 and o2 at once");
  EXPECT_EQ(reasonFor("F !(carry(o1) -> !in(o1, p2))"), "o1 cannot lie in p2 while r2 carries it");
}

TEST(TeamSplit, AnInitiallyViolatedSpecIsNamed) {
  EXPECT_EQ(reasonFor("!at(p1) U at(p3)"),
            "the initial state already violates it (r2 starts in p1)");
}

TEST(TeamSplit, SpecsThatCanHoldAreKept) {
  for (const char* spec : {"F in(o1, p1) & F in(o1, p5)", "F (in(o1, p1) | in(o1, p5))",
                           "F carry(o1) & F carry(o2)", "!in(o2, p1) U in(o1, p2)", "true"})
    EXPECT_EQ(reasonFor(spec), "") << spec;
}

TEST(TeamSplit, TheRestOfTheTeamIsPlannedAndTheResultCoversEveryRobot) {
  const Problem p = withSpecOfR2("F (in(o1, p1) & in(o1, p5))");
  const TeamSplit split = splitTeam(p);
  ASSERT_TRUE(split.any());
  ASSERT_EQ(split.planned(p).robots.size(), 1u);
  EXPECT_EQ(split.planned(p).robots[0].name, "r1");
  for (const PlanResult& planned :
       {baseline::planCentralized(split.planned(p)), baseline::planSelfish(split.planned(p)),
        coord::planDecentralized(split.planned(p))}) {
    ASSERT_TRUE(planned.satisfied) << planned.planner << ": " << planned.reason;
    const PlanResult r = widenResult(p, split, planned);
    EXPECT_FALSE(r.satisfied) << r.planner;
    EXPECT_EQ(r.cost, 2.0) << r.planner;
    EXPECT_EQ(r.reason, "r2 left out: its spec cannot hold (o1 cannot be in p1 and p5 at once)");
    ASSERT_EQ(r.robotSatisfied.size(), 2u);
    EXPECT_TRUE(r.robotSatisfied[0]);
    EXPECT_FALSE(r.robotSatisfied[1]);
    EXPECT_EQ(r.robotReason[1], "o1 cannot be in p1 and p5 at once");
    for (const Event& e : r.events) EXPECT_EQ(e.robot, RobotId::fromIndex(0)) << r.planner;
  }
}

// Without the split (a planner called on the whole team), the reason does not call a spec that
// can never become true "violated".
TEST(TeamSplit, APlannerOnTheWholeTeamCallsTheSpecContradictoryNotViolated) {
  const Problem p = withSpecOfR2("F (in(o1, p1) & in(o1, p5))");
  for (const PlanResult& r : {coord::planDecentralized(p), baseline::planCentralized(p)}) {
    EXPECT_FALSE(r.satisfied);
    EXPECT_EQ(r.reason.find("violated"), std::string::npos) << r.planner << ": " << r.reason;
    EXPECT_NE(r.reason.find("the spec of r2 can never be satisfied"), std::string::npos)
        << r.planner << ": " << r.reason;
  }
}

TEST(TeamSplit, IdsOfDisturbancesFollowTheRobotsKept) {
  const Problem p = scenarioFromText(
      "map: {grid: '.....'}\n"
      "robots:\n"
      "  - {name: r1, start: p1, spec: 'F (at(p2) & at(p3))'}\n"
      "  - {name: r2, start: p5, spec: 'F at(p4)'}\n"
      "  - {name: r3, start: p3, spec: 'F at(p1)'}\n"
      "disturbances: [{after: 1, leave: r3}]\n");
  const TeamSplit split = splitTeam(p);
  ASSERT_EQ(split.keptIds.size(), 2u);
  EXPECT_EQ(split.keptIds[1], RobotId::fromIndex(2));
  ASSERT_EQ(split.planned(p).disturbances.size(), 1u);
  EXPECT_EQ(split.planned(p).disturbances[0].robot, RobotId::fromIndex(1));
}

TEST(TeamSplit, NobodyLeftOutPlansTheProblemItself) {
  const Problem p = withSpecOfR2("F in(o1, p1)");
  const TeamSplit split = splitTeam(p);
  EXPECT_FALSE(split.any());
  EXPECT_EQ(&split.planned(p), &p);
  const PlanResult r = baseline::planCentralized(p);
  const PlanResult same = widenResult(p, split, r);
  EXPECT_EQ(same.events, r.events);
  EXPECT_EQ(same.satisfied, r.satisfied);
  EXPECT_EQ(same.reason, r.reason);
}

}  // namespace
}  // namespace lockstep::core
