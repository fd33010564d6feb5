#include <gtest/gtest.h>

#include "core/coord/decentralized.hpp"
#include "core/coord/help_protocol.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/core/coord_parts_support.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::ObjectId;
using core::RobotId;
using core::coord::DecentralizedOptions;
using core::coord::HelpProtocol;
using core::coord::Message;
using core::coord::OwnActions;
using core::coord::planDecentralized;
using core::plan::StepKind;
using testing::PartFixture;
using testing::scenarioFromText;

// The agents' protocol on its own: these tests are about cooperation, so the improvement pass
// after the plan (which reaches some of these optima by itself) is off.
DecentralizedOptions agentsOnly() {
  DecentralizedOptions o;
  o.improve.enabled = false;
  return o;
}

DecentralizedOptions strict() {
  DecentralizedOptions o;
  o.strictThesis = true;
  return o;
}

TEST(Decentralized, ThesisExample1CostsSixBothWays) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  for (const auto& opt : {agentsOnly(), strict()}) {
    const auto r = planDecentralized(p, opt);
    ASSERT_TRUE(r.satisfied) << r.reason;
    EXPECT_EQ(r.cost, 6.0) << "r1 brings the vacuum cleaner on its way (Section 6)";
    testing::expectValidRun(p, r);
  }
}

TEST(Decentralized, ThesisExample2StrictGivesNineDefaultReachesEight) {
  const auto p = maps::loadScenario(testing::libraryFile("example-2.yaml"));
  const auto s = planDecentralized(p, strict());
  ASSERT_TRUE(s.satisfied) << s.reason;
  EXPECT_EQ(s.cost, 9.0) << "the thesis' robot 2 stops helping once its spec holds";
  testing::expectValidRun(p, s);
  const auto d = planDecentralized(p, agentsOnly());
  ASSERT_TRUE(d.satisfied) << d.reason;
  EXPECT_EQ(d.cost, 8.0) << "a satisfied robot that keeps helping reaches the optimum";
  testing::expectValidRun(p, d);
}

TEST(Decentralized, HelpOfferLowersTheCost) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  DecentralizedOptions alone = agentsOnly();
  alone.helping = false;
  const auto a = planDecentralized(p, alone);
  const auto h = planDecentralized(p, agentsOnly());
  ASSERT_TRUE(a.satisfied && h.satisfied);
  EXPECT_EQ(a.cost, 11.0) << "r2 fetches the object itself";
  EXPECT_LT(h.cost, a.cost);
}

// Each robot's object lies next to the other robot.
constexpr const char* kCrossed = R"yaml(
map: {grid: "......."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5)"}
  - {name: r2, start: p7, spec: "F in(o2, p3)"}
objects:
  - {name: o1, start: p6}
  - {name: o2, start: p2}
)yaml";

TEST(Decentralized, RobotsExchangeDeliveriesWhenThatIsCheaper) {
  const auto p = scenarioFromText(kCrossed);
  DecentralizedOptions alone = agentsOnly();
  alone.helping = false;
  EXPECT_EQ(planDecentralized(p, alone).cost, 16.0);
  const auto r = planDecentralized(p, agentsOnly());
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 8.0) << "r1 takes o2 and r2 takes o1";
  testing::expectValidRun(p, r);
}

TEST(Decentralized, ABusyRobotTakesOnAnotherDeliveryAfterItsOwn) {
  // In the small warehouse r1 can fetch tote_2 after its own delivery; r2 need not leave its
  // dock, where its spec wants it in the end.
  const auto p = maps::loadScenario(testing::libraryFile("warehouse-small.yaml"));
  const auto r = planDecentralized(p, agentsOnly());
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 29.0) << "the optimum";
  EXPECT_EQ(r.robotCost[1], 0.0);
  testing::expectValidRun(p, r);
  EXPECT_EQ(planDecentralized(p, strict()).cost, 43.0) << "thesis helpers only help when free";
}

// r1 (the helper) at p3 is free; r2 at p7 must bring o1 (at p4) to p1.
constexpr const char* kFreeHelper = R"yaml(
map: {grid: "......."}
robots:
  - {name: r1, start: p3, spec: "F at(p3)"}
  - {name: r2, start: p7, spec: "F in(o1, p1)"}
objects:
  - {name: o1, start: p4}
)yaml";

const ObjectId kO1 = ObjectId::fromIndex(0), kO2 = ObjectId::fromIndex(1);
const RobotId kR1 = RobotId::fromIndex(0), kR2 = RobotId::fromIndex(1), kR3 = RobotId::fromIndex(2);

// A message of kind `k` from `from` to `to` (invalid: broadcast) about `o` and region `at`.
Message said(Message::Kind k, RobotId from, RobotId to, ObjectId o = ObjectId(),
             core::RegionId at = core::RegionId(), double cost = 0.0) {
  Message m;
  m.kind = k;
  m.from = from;
  m.to = to;
  m.object = o;
  m.region = at;
  m.cost = cost;
  return m;
}

// `from` asks everyone to help bring o1 to `to` at `cost`.
Message helpRequest(RobotId from, core::RegionId to, double cost) {
  return said(Message::Kind::HelpRequest, from, RobotId(), kO1, to, cost);
}

OwnActions freeRobot() {
  return {false, nullptr, nullptr, [](const core::plan::Action&) { return true; }};
}

TEST(HelpProtocol, AFreeRobotOffersTheCheapestHandOverForTheTeam) {
  PartFixture f(kFreeHelper);
  HelpProtocol help(f.ctx);
  // r2 alone: 3 moves to o1, pick, 3 moves to p1, drop. r1 does it all for 6 (1 + 3 moves,
  // pick, drop); handing over on the way costs more (r2 still walks to the object).
  help.answer(helpRequest(kR2, f.region("p1"), 8.0), freeRobot());
  const auto offers = f.bus.of(Message::Kind::HelpOffer);
  ASSERT_EQ(offers.size(), 1u);
  EXPECT_EQ(offers[0].to, kR2);
  EXPECT_EQ(offers[0].region, f.region("p1"));
  EXPECT_EQ(offers[0].cost, 6.0);
  EXPECT_FALSE(offers[0].swapObject.valid());
}

TEST(HelpProtocol, NoOfferWhenHelpingCostsTheTeamMore) {
  PartFixture f(kFreeHelper);
  HelpProtocol help(f.ctx);
  help.answer(helpRequest(kR2, f.region("p1"), 5.0), freeRobot());
  EXPECT_TRUE(f.bus.sent.empty());
}

TEST(HelpProtocol, ABusyHelperOffersAnExchangeOrHelpAfterItsOwnAction) {
  PartFixture f(kCrossed);
  const core::plan::Action mine{kR1, StepKind::Deliver, kO1, f.region("p5"), 1};
  bool mayStart = true;
  const OwnActions own{false, &mine, nullptr, [&](const core::plan::Action&) { return mayStart; }};
  Message req = helpRequest(kR2, f.region("p3"), 8.0);
  req.object = kO2;
  {
    HelpProtocol help(f.ctx);
    help.answer(req, own);
    const auto offers = f.bus.of(Message::Kind::HelpOffer);
    ASSERT_EQ(offers.size(), 1u);
    // r1 brings o2 to p3 (4) and r2 o1 to p5 (4) instead of r1's own 8.
    EXPECT_EQ(offers[0].swapObject, kO1);
    EXPECT_EQ(offers[0].swapRegion, f.region("p5"));
    EXPECT_EQ(offers[0].cost, 0.0);
    EXPECT_FALSE(offers[0].afterOwn);
  }
  f.bus.sent.clear();
  mayStart = false;
  {
    HelpProtocol help(f.ctx);
    help.answer(req, own);
    const auto offers = f.bus.of(Message::Kind::HelpOffer);
    ASSERT_EQ(offers.size(), 1u);
    EXPECT_TRUE(offers[0].afterOwn) << "its own action cannot start: no exchange";
    EXPECT_EQ(offers[0].cost, 6.0) << "from p5: 3 moves to o2, pick, a move, drop";
  }
}

TEST(HelpProtocol, AThesisHelperBusyWithAnObjectOffersNothing) {
  core::coord::AgentConfig cfg;
  cfg.strictThesis = true;
  PartFixture f(kCrossed, 0, cfg);
  HelpProtocol help(f.ctx);
  const core::plan::Action mine{kR1, StepKind::Deliver, kO1, f.region("p5"), 1};
  Message req = helpRequest(kR2, f.region("p3"), 8.0);
  req.object = kO2;
  help.answer(req, {false, &mine, nullptr, [](const core::plan::Action&) { return true; }});
  EXPECT_TRUE(f.bus.sent.empty());
}

Message accept(RobotId from, RobotId to, ObjectId o, core::RegionId at) {
  return said(Message::Kind::HelpAccept, from, to, o, at);
}

TEST(HelpProtocol, AcceptedHelpIsReportedDoneOnceItsGoalHolds) {
  PartFixture f(kFreeHelper);
  HelpProtocol help(f.ctx);
  EXPECT_TRUE(help.hear(accept(kR2, kR1, kO1, f.region("p1"))));
  ASSERT_EQ(help.goals().size(), 1u);
  EXPECT_TRUE(help.busy());
  help.answer(helpRequest(kR2, f.region("p1"), 8.0), freeRobot());
  EXPECT_TRUE(f.bus.sent.empty()) << "a robot that promised help offers no more";
  EXPECT_FALSE(help.reportDone()) << "o1 still lies in p4";
  f.view.objectAt[kO1.index()] = f.region("p1");
  EXPECT_TRUE(help.reportDone());
  const auto done = f.bus.of(Message::Kind::HelpDone);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].to, kR2);
  EXPECT_EQ(done[0].region, f.region("p1"));
  EXPECT_TRUE(help.goals().empty());
}

TEST(HelpProtocol, ARequesterLeavingTakesItsHelpGoalsAlong) {
  PartFixture f(kFreeHelper);
  HelpProtocol help(f.ctx);
  help.hear(accept(kR2, kR1, kO1, f.region("p1")));
  help.hear(accept(kR2, kR2, kO1, f.region("p2")));  // addressed to someone else
  ASSERT_EQ(help.goals().size(), 1u);
  help.hear(said(Message::Kind::Left, kR2, RobotId()));
  EXPECT_TRUE(help.goals().empty());
}

TEST(HelpProtocol, AnAcceptedExchangeDelegatesTheOwnAction) {
  PartFixture f(kCrossed);
  HelpProtocol help(f.ctx);
  Message m = accept(kR2, kR1, kO2, f.region("p3"));
  m.swapObject = kO1;
  m.swapRegion = f.region("p5");
  help.hear(m);
  EXPECT_EQ(help.helped(), HelpProtocol::Helped::Delegated);
  EXPECT_EQ(help.helper(), kR2);
  EXPECT_TRUE(help.hear(said(Message::Kind::HelpDone, kR2, kR1)));
  EXPECT_EQ(help.helped(), HelpProtocol::Helped::No);
}

// r1 at p1 must bring o1 (at p6) to p5; r2 and r3 may help.
constexpr const char* kThreeRobots = R"yaml(
map: {grid: "......."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5)"}
  - {name: r2, start: p7, spec: "F at(p7)"}
  - {name: r3, start: p4, spec: "F at(p4)"}
objects:
  - {name: o1, start: p6}
)yaml";

Message offer(RobotId from, RobotId to, core::RegionId at, double cost) {
  return said(Message::Kind::HelpOffer, from, to, kO1, at, cost);
}

TEST(HelpProtocol, TheRequesterAcceptsTheCheapestOfferThatLowersTheCost) {
  PartFixture f(kThreeRobots);
  HelpProtocol help(f.ctx);
  const core::plan::Action a{kR1, StepKind::Deliver, kO1, f.region("p5"), 1};
  f.bus.onFlush = [&] {
    help.hear(offer(kR2, kR1, f.region("p5"), 3.0));
    help.hear(offer(kR3, kR1, f.region("p4"), 2.0));
    help.hear(offer(kR3, kR2, f.region("p5"), 0.0));  // not for r1
    help.hear(offer(kR2, kR1, f.region("p5"), 9.0));
  };
  ASSERT_TRUE(help.mayAsk(a));
  help.solicit(a, nullptr);
  const auto req = f.bus.of(Message::Kind::HelpRequest);
  ASSERT_EQ(req.size(), 1u);
  EXPECT_EQ(req[0].cost, 8.0);
  EXPECT_EQ(req[0].region, f.region("p5"));
  const auto acc = f.bus.of(Message::Kind::HelpAccept);
  ASSERT_EQ(acc.size(), 1u);
  EXPECT_EQ(acc[0].to, kR3);
  EXPECT_EQ(acc[0].region, f.region("p4"));
  EXPECT_EQ(help.helped(), HelpProtocol::Helped::Partial) << "r3 brings o1 part of the way";
  EXPECT_EQ(help.helper(), kR3);
  EXPECT_FALSE(help.mayAsk(a));
}

TEST(HelpProtocol, ARobotAsksOnceUnlessAnotherRobotHoldsTheObject) {
  PartFixture f(kThreeRobots);
  HelpProtocol help(f.ctx);
  const core::plan::Action a{kR1, StepKind::Deliver, kO1, f.region("p5"), 1};
  help.solicit(a, nullptr);
  EXPECT_TRUE(f.bus.of(Message::Kind::HelpAccept).empty()) << "no offers";
  EXPECT_FALSE(help.mayAsk(a));
  help.forgetRequest();
  EXPECT_TRUE(help.mayAsk(a)) << "after planning again";
  f.view.carrying[kR2.index()] = kO1;
  f.view.objectAt[kO1.index()] = core::RegionId();
  help.solicit(a, nullptr);
  EXPECT_TRUE(help.mayAsk(a)) << "asked again each round while r2 holds o1";
}

}  // namespace
}  // namespace lockstep
