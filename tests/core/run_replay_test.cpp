#include <gtest/gtest.h>

#include <vector>

#include "core/model/run_replay.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::core {
namespace {

// r1 takes o1 from p2 to p3 (four events); someone moves o1 to p5 right after the drop.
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

std::vector<Event> delivery(const Problem& p) {
  auto R = [&](const char* n) { return *p.workspace.findRegion(n); };
  const RobotId r1 = RobotId::fromIndex(0);
  const ObjectId o1 = ObjectId::fromIndex(0);
  return {{r1, ActionKind::Move, R("p1"), R("p2"), {}},
          {r1, ActionKind::Pick, R("p2"), R("p2"), o1},
          {r1, ActionKind::Move, R("p2"), R("p3"), {}},
          {r1, ActionKind::Drop, R("p3"), R("p3"), o1}};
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
  for (const Event& e : delivery(p)) run.step(e);
  EXPECT_FALSE(run.satisfied(RobotId::fromIndex(0)));
  EXPECT_TRUE(run.dfa(RobotId::fromIndex(0)).dead(run.automaton(RobotId::fromIndex(0))));
}

TEST(RunReplay, SettleReadsALetterOnlyAtTheStartAndWhenDisturbancesAreDue) {
  const Problem p = deliveredThenDisplaced("F in(o1, p3)");
  RunReplay run(p);
  EXPECT_TRUE(run.settle());
  EXPECT_FALSE(run.settle()) << "nothing is due before the first event";
  const auto events = delivery(p);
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

}  // namespace
}  // namespace lockstep::core
