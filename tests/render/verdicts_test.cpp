#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "core/model/run_replay.hpp"
#include "render/sampled_motion.hpp"
#include "render/scene.hpp"
#include "render/timeline.hpp"
#include "tests/support/disturbance_scenarios.hpp"
#include "tests/support/paths.hpp"

// The render draws a robot as "done" exactly when the planners say its spec holds: after every
// prefix of a run (and the disturbances due then), the timeline's and the sampled motion's
// marks equal the RunReplay verdict, and at the end they equal PlanResult::robotSatisfied.

namespace lockstep::render {
namespace {

struct Case {
  const char* name;
  const char* yaml;
};

// The scenarios with disturbances of the planner and closed-loop tests, then disturbances that
// fall right after the event that meets a spec (where reading the state before the disturbance
// decides the verdict).
const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"leave while carrying", testing::kLeaveWhileCarrying},
      {"join", testing::kJoin},
      {"displace", testing::kDisplace},
      {"leave, join and displace", testing::kLeaveJoinDisplace},
      {"displace right after the delivery", R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p3)"}
objects:
  - {name: o1, start: p2}
disturbances:
  - {after: 4, displace: {object: o1, to: p5}}
)yaml"},
      {"leave right after reaching the goal", R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F at(p3)"}
  - {name: r2, start: p5, spec: "F at(p5)"}
disturbances:
  - {after: 2, leave: r1}
)yaml"},
      {"two disturbances at one count, one before any event", R"yaml(
map: {grid: "......"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p4)"}
  - {name: r2, start: p6, spec: "F carry(o2)"}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p6}
disturbances:
  - {after: 0, displace: {object: o2, to: p5}}
  - {after: 3, displace: {object: o1, to: p3}}
  - {after: 3, displace: {object: o2, to: p6}}
)yaml"},
  };
  return all;
}

// The RunReplay verdicts after each prefix of `events`: [k][robot].
std::vector<std::vector<bool>> verdictsPerPrefix(const core::Problem& p,
                                                 const std::vector<core::Event>& events) {
  core::RunReplay run(p);
  run.settle();
  std::vector<std::vector<bool>> out;
  auto record = [&] {
    std::vector<bool> v;
    for (std::size_t r = 0; r < p.robots.size(); ++r)
      v.push_back(run.satisfied(core::RobotId::fromIndex(r)));
    out.push_back(v);
  };
  record();
  for (const core::Event& e : events) {
    EXPECT_FALSE(run.step(e)) << "planners produce legal runs";
    record();
  }
  return out;
}

void expectRenderAgrees(const core::Problem& p, const core::PlanResult& plan) {
  const std::vector<std::vector<bool>> want = verdictsPerPrefix(p, plan.events);
  ASSERT_EQ(plan.robotSatisfied.size(), p.robots.size());
  for (std::size_t r = 0; r < p.robots.size(); ++r)
    EXPECT_EQ(plan.robotSatisfied[r], want.back()[r]) << "robot " << p.robots[r].name;

  const Timeline timeline(p, plan.events);
  std::vector<double> times;
  for (std::size_t k = 0; k < plan.events.size(); ++k) times.push_back(1.0 + k);
  const SampledMotion sampled(p, {Scene(p, 64, 48).initialState()}, plan.events, times);
  for (std::size_t k = 0; k <= plan.events.size(); ++k) {
    const SceneState t = timeline.afterEvents(k), s = sampled.afterEvents(k);
    ASSERT_EQ(t.robotSatisfied.size(), p.robots.size());
    ASSERT_EQ(s.robotSatisfied.size(), p.robots.size());
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      EXPECT_EQ(t.robotSatisfied[r] != 0, want[k][r])
          << "timeline, robot " << p.robots[r].name << " after " << k << " events";
      EXPECT_EQ(s.robotSatisfied[r] != 0, want[k][r])
          << "sampled motion, robot " << p.robots[r].name << " after " << k << " events";
    }
  }
  const SceneState end = timeline.at(timeline.duration());
  for (std::size_t r = 0; r < p.robots.size(); ++r)
    EXPECT_EQ(end.robotSatisfied[r] != 0, plan.robotSatisfied[r])
        << "timeline at its end, robot " << p.robots[r].name;
}

TEST(Verdicts, RenderMarksEqualTheDecentralizedPlannersVerdicts) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const core::Problem p = testing::scenarioFromText(c.yaml);
    const core::PlanResult plan = core::coord::planDecentralized(p);
    ASSERT_TRUE(plan.satisfied) << plan.reason;
    expectRenderAgrees(p, plan);
  }
}

TEST(Verdicts, RenderMarksEqualTheSelfishPlannersVerdicts) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    const core::Problem p = testing::scenarioFromText(c.yaml);
    // The selfish baseline does not plan for disturbances; a run they cut ends early, legally.
    const core::PlanResult plan = core::baseline::planSelfish(p);
    EXPECT_EQ(plan.satisfied, plan.reason.empty()) << plan.reason;
    expectRenderAgrees(p, plan);
  }
}

TEST(Verdicts, ASpecMetRightBeforeADisturbanceUndoesItStaysMet) {
  const core::Problem p = testing::scenarioFromText(cases()[4].yaml);
  const core::PlanResult plan = core::coord::planDecentralized(p);
  ASSERT_TRUE(plan.satisfied) << plan.reason;
  ASSERT_EQ(plan.events.size(), 4u) << "move, pick, move, drop";
  const Timeline timeline(p, plan.events);
  EXPECT_EQ(timeline.afterEvents(3).robotSatisfied[0], 0);
  EXPECT_EQ(timeline.afterEvents(4).robotSatisfied[0], 1)
      << "o1 lay in p3 after the drop, before someone moved it";
}

TEST(Verdicts, ARobotThatLeavesRightAfterMeetingItsSpecIsMarkedDone) {
  const core::Problem p = testing::scenarioFromText(cases()[5].yaml);
  const core::PlanResult plan = core::coord::planDecentralized(p);
  ASSERT_TRUE(plan.satisfied) << plan.reason;
  ASSERT_EQ(plan.events.size(), 2u);
  ASSERT_EQ(plan.robotSatisfied.size(), 2u);
  EXPECT_TRUE(plan.robotSatisfied[0]);
  EXPECT_FALSE(plan.robotPresent[0]);
  EXPECT_EQ(Timeline(p, plan.events).afterEvents(2).robotSatisfied[0], 1);
}

}  // namespace
}  // namespace lockstep::render
