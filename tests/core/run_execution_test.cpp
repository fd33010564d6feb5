#include <gtest/gtest.h>

#include <vector>

#include "core/coord/run_execution.hpp"
#include "tests/support/paths.hpp"

namespace lockstep {
namespace {

using core::ActionKind;
using core::Event;
using core::ObjectId;
using core::RegionId;
using core::RobotId;
using core::coord::ActResult;
using core::coord::GoalRun;
using core::coord::RunExecution;
using Kind = RunExecution::Step::Kind;

const RobotId kR1 = RobotId::fromIndex(0), kR2 = RobotId::fromIndex(1);
const ObjectId kO1 = ObjectId::fromIndex(0), kO2 = ObjectId::fromIndex(1);

Event move(int from, int to) {
  return {kR1, ActionKind::Move, RegionId::fromIndex(from), RegionId::fromIndex(to), ObjectId()};
}

// A search that always finds `events` (touching o1) and counts its calls and regions avoided.
struct FakeSearch {
  explicit FakeSearch(std::vector<Event> found) : events(std::move(found)) {}
  std::vector<Event> events;
  std::vector<RegionId> asked;  // `avoid` of every call
  bool findWhenAvoiding = true;
  RunExecution::SearchFn fn() {
    return [this](RegionId avoid) {
      asked.push_back(avoid);
      GoalRun r;
      r.found = findWhenAvoiding || !avoid.valid();
      if (r.found) {
        r.events = events;
        r.objects = {kO1};
      }
      return r;
    };
  }
};

ActResult done(const Event&) {
  return {};
}
ActResult started(const Event&) {
  return {ActResult::Kind::Started, {}};
}

TEST(RunExecution, FollowsOneSearchedRunEventByEvent) {
  RunExecution run;
  FakeSearch s{{move(0, 1), move(1, 2)}};
  const auto a = run.step(s.fn(), done);
  EXPECT_EQ(a.kind, Kind::Done);
  EXPECT_EQ(a.event, move(0, 1));
  EXPECT_TRUE(run.following());
  const auto b = run.step(s.fn(), done);
  EXPECT_EQ(b.event, move(1, 2));
  EXPECT_EQ(s.asked.size(), 1u) << "one search for the whole run";
  EXPECT_FALSE(run.following()) << "the run is used up";
  s.events.clear();
  EXPECT_EQ(run.step(s.fn(), done).kind, Kind::Empty) << "the goals hold: nothing to do";
  EXPECT_EQ(s.asked.size(), 2u);
}

TEST(RunExecution, NoRunIsReportedWhenTheSearchFindsNone) {
  RunExecution run;
  const auto r = run.step([](RegionId) { return GoalRun{}; }, done);
  EXPECT_EQ(r.kind, Kind::NoRun);
  EXPECT_FALSE(run.following());
}

TEST(RunExecution, ARefusedEventMakesTheNextStepSearchAgain) {
  RunExecution run;
  FakeSearch s{{move(0, 1), move(1, 2)}};
  const auto r = run.step(s.fn(), [](const Event&) {
    return ActResult{ActResult::Kind::Refused, "the way is blocked"};
  });
  EXPECT_EQ(r.kind, Kind::Refused);
  EXPECT_EQ(r.event, move(0, 1));
  EXPECT_EQ(r.why, "the way is blocked");
  EXPECT_FALSE(run.following());
  EXPECT_EQ(run.step(s.fn(), done).event, move(0, 1));
  EXPECT_EQ(s.asked.size(), 2u);
}

TEST(RunExecution, AStartedEventIsInFlightUntilItCompletes) {
  RunExecution run;
  FakeSearch s{{move(0, 1), move(1, 2)}};
  EXPECT_EQ(run.step(s.fn(), started).kind, Kind::Started);
  ASSERT_TRUE(run.inFlight().has_value());
  EXPECT_EQ(*run.inFlight(), move(0, 1));
  run.completed(move(0, 1));
  EXPECT_FALSE(run.inFlight().has_value());
  EXPECT_TRUE(run.following());
  EXPECT_EQ(run.remaining(), (std::vector<Event>{move(1, 2)}));
}

TEST(RunExecution, ADetourOrAChangedRunLeavesTheRun) {
  RunExecution run;
  FakeSearch s{{move(0, 1), move(1, 2)}};
  run.step(s.fn(), started);
  run.completed(move(0, 3));  // the world moved the robot out of someone's way
  EXPECT_FALSE(run.following());
  EXPECT_TRUE(run.inFlight().has_value()) << "the started event is still under way";

  RunExecution other;
  other.step(s.fn(), started);
  other.follow({move(0, 1), move(1, 0)}, {});  // a new run while the event is under way
  other.completed(move(0, 1));
  EXPECT_FALSE(other.inFlight().has_value());
  EXPECT_FALSE(other.following()) << "the event belonged to the old run";
}

TEST(RunExecution, AfterGivingWayTheNextSearchTriesToKeepOutOfTheRegionOnce) {
  RunExecution run;
  FakeSearch s{{move(0, 1)}};
  s.findWhenAvoiding = false;
  run.step(s.fn(), started);
  run.aborted(RegionId::fromIndex(1));
  EXPECT_FALSE(run.inFlight().has_value());
  run.step(s.fn(), done);
  ASSERT_EQ(s.asked.size(), 3u);
  EXPECT_EQ(s.asked[1], RegionId::fromIndex(1));
  EXPECT_FALSE(s.asked[2].valid()) << "no way around it: the usual run";
  run.invalidate();
  run.step(s.fn(), done);
  ASSERT_EQ(s.asked.size(), 4u);
  EXPECT_FALSE(s.asked[3].valid()) << "only the next search avoids it";
}

TEST(RunExecution, OnlyAnotherRobotsPickOrDropOfARunObjectInvalidatesIt) {
  RunExecution run;
  run.follow({move(0, 1)}, {kO1});
  const RegionId p = RegionId::fromIndex(2);
  run.othersEvent({kR2, ActionKind::Move, p, RegionId::fromIndex(3), ObjectId()});
  run.othersEvent({kR2, ActionKind::Pick, p, p, kO2});
  EXPECT_TRUE(run.following());
  run.othersEvent({kR2, ActionKind::Pick, p, p, kO1});
  EXPECT_FALSE(run.following());
}

TEST(RunExecution, APutDownIsDueOnce) {
  RunExecution run;
  EXPECT_FALSE(run.takePutDown());
  run.putDownFirst(true);
  EXPECT_TRUE(run.takePutDown());
  EXPECT_FALSE(run.takePutDown());
}

constexpr const char* kLine = R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F at(p1) & (!in(o2, p2) U in(o1, p5))"}
  - {name: r2, start: p5, spec: "F in(o1, p4)"}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p5}
)yaml";

TEST(RunExecution, OnlyUntilsAndNegationsCanBeViolated) {
  const auto p = testing::scenarioFromText(kLine);
  EXPECT_TRUE(core::coord::canBeViolated(p.formulas, p.robots[0].spec));
  EXPECT_FALSE(core::coord::canBeViolated(p.formulas, p.robots[1].spec));
}

TEST(RunExecution, TheSearchedRunMakesTheGoalTrueAndKeepsOutOfTheAvoidedRegion) {
  const auto p = testing::scenarioFromText(kLine);
  core::ltl::FormulaStore store = p.formulas;
  core::DistanceCache dist(p.workspace);
  const core::TeamState s = core::TeamState::initial(p);
  const RegionId p3 = *p.workspace.findRegion("p3"), p4 = *p.workspace.findRegion("p4");
  const core::ltl::Atom goal{core::ltl::AtomKind::In, kO1, p4};
  std::size_t expanded = 0;
  core::search::SearchOptions opt;
  const GoalRun r = core::coord::searchRun(p, store, kR1, s, dist,
                                           {{goal}, store.trueF(), RegionId()}, opt, expanded);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.cost, 5.0) << "a move to o1, pick, two moves, drop";
  EXPECT_EQ(r.objects, (std::vector<ObjectId>{kO1}));
  EXPECT_GT(expanded, 0u);
  core::TeamState end = s;
  for (const Event& e : r.events) ASSERT_FALSE(core::applyEvent(p, end, e).has_value());
  EXPECT_TRUE(core::holds(goal, kR1, end));
  const GoalRun around =
      core::coord::searchRun(p, store, kR1, s, dist, {{goal}, store.trueF(), p3}, opt, expanded);
  EXPECT_FALSE(around.found) << "on a line there is no way around p3";
}

// Two deliveries on a line, given dearer first: o1 (at p2, for p8) then o2 (at p7, for p3)
// costs 12 moves, the other order 17; putting o1 down on the way helps nothing here.
constexpr const char* kTwoDeliveries = R"yaml(
map: {grid: "........"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p8) & F in(o2, p3)"}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p7}
)yaml";

TEST(RunExecution, PastItsBoundTheSearchOfSeveralDeliveriesMakesThemInTheCheapestOrder) {
  const auto p = testing::scenarioFromText(kTwoDeliveries);
  core::ltl::FormulaStore store = p.formulas;
  core::DistanceCache dist(p.workspace);
  const core::TeamState s = core::TeamState::initial(p);
  const RegionId p3 = *p.workspace.findRegion("p3"), p8 = *p.workspace.findRegion("p8");
  const std::vector<core::ltl::Atom> goals{{core::ltl::AtomKind::In, kO2, p3},
                                           {core::ltl::AtomKind::In, kO1, p8}};
  core::search::SearchOptions opt;
  std::size_t expanded = 0;
  const GoalRun exact = core::coord::searchRun(p, store, kR1, s, dist,
                                               {goals, store.trueF(), RegionId()}, opt, expanded);
  ASSERT_TRUE(exact.found);
  EXPECT_FALSE(exact.sequenced);
  EXPECT_EQ(exact.cost, 16.0) << "12 moves, 2 picks, 2 drops";
  // The search of every run stops at once: the deliveries are made in turn, in both orders.
  const GoalRun inTurn = core::coord::searchRun(
      p, store, kR1, s, dist, {goals, store.trueF(), RegionId(), 1}, opt, expanded);
  ASSERT_TRUE(inTurn.found);
  EXPECT_TRUE(inTurn.sequenced);
  EXPECT_EQ(inTurn.cost, 16.0) << "the cheaper order, not the order of the goals";
  core::TeamState end = s;
  bool o1First = false;
  for (const Event& e : inTurn.events) {
    ASSERT_FALSE(core::applyEvent(p, end, e).has_value());
    if (e.kind == ActionKind::Drop && e.object == kO1) o1First = !core::holds(goals[0], kR1, end);
  }
  EXPECT_TRUE(o1First);
  for (const core::ltl::Atom& g : goals) EXPECT_TRUE(core::holds(g, kR1, end));
  // A run that cannot exist (p5 avoided on a line): once the first search has seen every
  // state, nothing is searched again in turn.
  const RegionId p5 = *p.workspace.findRegion("p5");
  std::size_t plain = 0, first = 0;
  EXPECT_FALSE(
      core::coord::searchRun(p, store, kR1, s, dist, {goals, store.trueF(), p5}, opt, plain).found);
  EXPECT_FALSE(
      core::coord::searchRun(p, store, kR1, s, dist, {goals, store.trueF(), p5, 10'000}, opt, first)
          .found);
  EXPECT_EQ(first, plain);
}

// With more than three deliveries only the order of the goals is tried; when it has no run
// (the robot holds the last one's object, so the first cannot come first), the search of
// every run is made again within the whole bound and finds what it finds without the first.
TEST(RunExecution, WhenNoOrderOfTheDeliveriesHasARunTheWholeSearchIsMadeAgain) {
  const auto p = testing::scenarioFromText(R"yaml(
map: {grid: "........"}
robots:
  - {name: r1, start: p1, spec: "F in(o4, p8)"}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p4}
  - {name: o3, start: p6}
  - {name: o4, start: p1}
)yaml");
  core::ltl::FormulaStore store = p.formulas;
  core::DistanceCache dist(p.workspace);
  core::TeamState s = core::TeamState::initial(p);
  const ObjectId o4 = ObjectId::fromIndex(3);
  s.carrying[kR1.index()] = o4;
  s.objectAt[o4.index()] = RegionId();
  auto at = [&](const char* name) { return *p.workspace.findRegion(name); };
  const std::vector<core::ltl::Atom> goals{
      {core::ltl::AtomKind::In, kO1, at("p3")},
      {core::ltl::AtomKind::In, kO2, at("p5")},
      {core::ltl::AtomKind::In, ObjectId::fromIndex(2), at("p7")},
      {core::ltl::AtomKind::In, o4, at("p8")}};
  core::search::SearchOptions opt;
  std::size_t expanded = 0;
  const GoalRun exact = core::coord::searchRun(p, store, kR1, s, dist,
                                               {goals, store.trueF(), RegionId()}, opt, expanded);
  ASSERT_TRUE(exact.found);
  const GoalRun again = core::coord::searchRun(
      p, store, kR1, s, dist, {goals, store.trueF(), RegionId(), 1}, opt, expanded);
  ASSERT_TRUE(again.found);
  EXPECT_FALSE(again.sequenced);
  EXPECT_EQ(again.cost, exact.cost);
  EXPECT_EQ(again.events, exact.events);
}

}  // namespace
}  // namespace lockstep
