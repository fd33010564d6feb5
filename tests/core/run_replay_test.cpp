#include <gtest/gtest.h>

#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/model/run_replay.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::core {
namespace {

// r1 takes o1 from p2 to p3 (four events); right after the drop o1 is moved to p5, then p4.
constexpr const char* kDeliveredThenDisplaced = R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "%s"}
objects:
  - {name: o1, start: p2}
disturbances:
  - {after: 4, displace: {object: o1, to: p5}}
  - {after: 4, displace: {object: o1, to: p4}}
)yaml";

Problem deliveredThenDisplaced(const std::string& spec) {
  std::string yaml = kDeliveredThenDisplaced;
  yaml.replace(yaml.find("%s"), 2, spec);
  return testing::scenarioFromText(yaml);
}

// r1's optimal run for "F in(o1, p3)": move to p2, pick, move to p3, drop.
std::vector<Event> delivery(const Problem& p) {
  std::vector<Event> events = baseline::planCentralized(p).events;
  EXPECT_EQ(events.size(), 4u);
  EXPECT_TRUE(!events.empty() && events.back().kind == ActionKind::Drop);
  return events;
}

TEST(RunReplay, ASpecMetByAnEventStaysMetWhenADisturbanceRightAfterUndoesIt) {
  const Problem p = deliveredThenDisplaced("F in(o1, p3)");
  RunReplay run(p);
  EXPECT_TRUE(run.settle()) << "the first settle reads the initial letter";
  for (const Event& e : delivery(p)) EXPECT_FALSE(run.step(e));
  EXPECT_EQ(run.settled().size(), 2u) << "both displacements due after four events, as one step";
  EXPECT_EQ(run.state().objectAt[0], *p.workspace.findRegion("p4"));
  EXPECT_TRUE(run.satisfied(RobotId::fromIndex(0)));
  EXPECT_TRUE(replay(p, delivery(p)).robotSatisfied[0]);
}

TEST(RunReplay, TheStateBetweenAnEventAndTheDisturbancesAfterItIsReadByTheSpecs) {
  // o1 lies in p3 only between the drop and the displacements; that alone violates the spec.
  const Problem p = deliveredThenDisplaced("!in(o1, p3) U in(o1, p4)");
  RunReplay run(p);
  run.settle();
  for (const Event& e : delivery(deliveredThenDisplaced("F in(o1, p3)"))) EXPECT_FALSE(run.step(e));
  EXPECT_FALSE(run.satisfied(RobotId::fromIndex(0)));
  EXPECT_TRUE(run.dfa(RobotId::fromIndex(0)).dead(run.automaton(RobotId::fromIndex(0))));
}

TEST(RunReplay, SettleReadsALetterOnlyAtTheStartAndWhenDisturbancesAreDue) {
  const Problem p = deliveredThenDisplaced("F in(o1, p3)");
  RunReplay run(p);
  EXPECT_TRUE(run.settle());
  EXPECT_FALSE(run.settle()) << "nothing is due before the first event";
  const auto events = delivery(p);
  ASSERT_EQ(events.size(), 4u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_FALSE(run.apply(events[k]));
    EXPECT_FALSE(run.settle()) << "nothing is due after " << k + 1 << " events";
  }
  EXPECT_FALSE(run.apply(events[3]));
  EXPECT_TRUE(run.settle());
  EXPECT_EQ(run.eventsDone(), 4u);
  EXPECT_EQ(run.cost(), 4.0);
  EXPECT_EQ(run.robotCost(RobotId::fromIndex(0)), 4.0);
}

TEST(RunReplay, AnIllegalEventChangesNothingAndIsReported) {
  const Problem p = deliveredThenDisplaced("F in(o1, p3)");
  auto events = delivery(p);
  ASSERT_EQ(events.size(), 4u);
  std::swap(events[0], events[1]);  // pick before reaching p2
  RunReplay run(p);
  run.settle();
  const TeamState before = run.state();
  EXPECT_TRUE(run.step(events[0]));
  EXPECT_EQ(run.state(), before);
  EXPECT_EQ(run.eventsDone(), 0u);
  EXPECT_EQ(run.cost(), 0.0);
  const RunReport rep = run.report();
  EXPECT_FALSE(rep.legal);
  EXPECT_EQ(rep.errorIndex, 0u);
  EXPECT_FALSE(rep.error.empty());
}

TEST(RunReplay, ARobotThatLeavesAndJoinsAgainHasItsSpecEvaluatedFromItsJoin) {
  // "!at(p1) U at(p3)" fails at once from p1; seen from p2, where r1 joins again (its agent
  // came back, see Team::returning), it holds once r1 reaches p3.
  const Problem p = testing::scenarioFromText(R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "!at(p1) U at(p3)"}
)yaml");
  const RegionId p1 = *p.workspace.findRegion("p1"), p2 = *p.workspace.findRegion("p2"),
                 p3 = *p.workspace.findRegion("p3");
  const RobotId r1 = RobotId::fromIndex(0);
  const std::vector<Event> events{{r1, ActionKind::Move, p1, p2, ObjectId()},
                                  {r1, ActionKind::Move, p2, p3, ObjectId()}};
  EXPECT_FALSE(replay(p, events).robotSatisfied[0]);
  Disturbance left, joined;
  left.kind = Disturbance::Kind::Leave;
  joined.kind = Disturbance::Kind::Join;
  left.robot = joined.robot = r1;
  left.to = joined.to = p2;
  left.after = joined.after = 1;
  const RunReport rep = replay(withNoticed(p, {left, joined}), events);
  EXPECT_TRUE(rep.legal) << rep.error;
  EXPECT_TRUE(rep.robotSatisfied[0]);
  EXPECT_TRUE(rep.allSatisfied());
}

}  // namespace
}  // namespace lockstep::core
