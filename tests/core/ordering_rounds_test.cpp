#include <gtest/gtest.h>

#include <vector>

#include "core/coord/ordering.hpp"
#include "core/coord/ordering_rounds.hpp"
#include "tests/core/coord_parts_support.hpp"

namespace lockstep {
namespace {

using core::ObjectId;
using core::RobotId;
using core::coord::Message;
using core::coord::OrderingRounds;
using core::coord::RequestInfo;
using testing::PartFixture;

TEST(Ordering, BranchAndBoundFindsTheCheaperOrder) {
  // Example 2 in numbers: act1 = 6 then act2 = 7, or act2 = 5 then act1 = 4.
  core::coord::ObjectRequests req;
  req.who = {{core::RobotId::fromIndex(0), 1}, {core::RobotId::fromIndex(1), 1}};
  req.cost0 = {6, 5};
  req.after = {{0, 7}, {4, 0}};
  double cost = 0;
  const auto order = core::coord::orderRequests(req, 4, &cost);
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(cost, 9.0);
}

TEST(Ordering, AShortHorizonCommitsGreedilyWindowByWindow) {
  core::coord::ObjectRequests req;
  req.who = {{core::RobotId::fromIndex(0), 1},
             {core::RobotId::fromIndex(1), 1},
             {core::RobotId::fromIndex(2), 1}};
  req.cost0 = {2, 1, 9};
  req.after = {{0, 1, 1}, {5, 0, 5}, {9, 1, 0}};
  double cost = 0;
  EXPECT_EQ(core::coord::orderRequests(req, 3, &cost), (std::vector<std::size_t>{0, 2, 1}));
  EXPECT_EQ(cost, 4.0);
  EXPECT_EQ(core::coord::orderRequests(req, 1, &cost), (std::vector<std::size_t>{1, 0, 2}));
  EXPECT_EQ(cost, 7.0) << "each window continues from the request committed before it";
}

TEST(Ordering, KeepsEachRobotsOwnOrder) {
  core::coord::ObjectRequests req;
  const auto r0 = core::RobotId::fromIndex(0);
  req.who = {{r0, 1}, {r0, 2}};
  req.cost0 = {5, 1};
  req.after = {{0, 1}, {1, 0}};
  EXPECT_EQ(core::coord::orderRequests(req, 4), (std::vector<std::size_t>{0, 1}));
}

TEST(Deadlocks, ASequenceThatWouldDeadlockIsPermuted) {
  // r0: one action on o1, locking o2 until it is done. r1: an action on o2, then one on o1.
  // Alg. 2 put r1 first on o1, which waits for r1's o2 action, which waits for r0's lock.
  const core::ObjectId o1 = core::ObjectId::fromIndex(0), o2 = core::ObjectId::fromIndex(1);
  const auto r0 = core::RobotId::fromIndex(0), r1 = core::RobotId::fromIndex(1);
  std::vector<core::coord::RobotSchedule> robots(2);
  robots[0].object = {o1};
  robots[0].locks = {{o2}, {}};
  robots[1].object = {o2, o1};
  robots[1].locks = {{}, {}, {}};
  const std::vector<std::vector<std::pair<core::RobotId, std::size_t>>> seqs = {{{r1, 1}, {r0, 0}},
                                                                                {{r1, 0}}};
  const auto res = core::coord::removeDeadlocks(robots, seqs);
  ASSERT_TRUE(res.ok) << res.reason;
  EXPECT_EQ(res.sequences[0],
            (std::vector<std::pair<core::RobotId, std::size_t>>{{r0, 0}, {r1, 1}}));
  EXPECT_EQ(res.sequences[1], (std::vector<std::pair<core::RobotId, std::size_t>>{{r1, 0}}));
}

TEST(Deadlocks, LocksThatBlockEachOtherAreReported) {
  const core::ObjectId o1 = core::ObjectId::fromIndex(0), o2 = core::ObjectId::fromIndex(1);
  const auto r0 = core::RobotId::fromIndex(0), r1 = core::RobotId::fromIndex(1);
  std::vector<core::coord::RobotSchedule> robots(2);
  robots[0].object = {o1};
  robots[0].locks = {{o2}, {}};
  robots[1].object = {o2};
  robots[1].locks = {{o1}, {}};
  const auto res = core::coord::removeDeadlocks(robots, {{{r0, 0}}, {{r1, 0}}});
  EXPECT_FALSE(res.ok);
  EXPECT_FALSE(res.reason.empty());
}

// r1 at p1 and r2 at p6 both want o1 (at p3): r1 in p5, r2 in p4.
constexpr const char* kTwoDeliveries = R"yaml(
map: {grid: "......"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p5)"}
  - {name: r2, start: p6, spec: "F in(o1, p4)"}
objects:
  - {name: o1, start: p3}
)yaml";

const ObjectId kO1 = ObjectId::fromIndex(0);
const RobotId kR1 = RobotId::fromIndex(0), kR2 = RobotId::fromIndex(1);

// The Requests message of fixture `f`'s robot: one delivery of o1 to `to`, its first action.
Message deliveryRequest(const PartFixture& f, const std::string& to) {
  Message m = f.ctx.message(Message::Kind::Requests);
  RequestInfo r;
  r.action = {f.ctx.self, core::plan::StepKind::Deliver, kO1, f.region(to), 1};
  r.robotAt = f.view.robotAt[f.ctx.self.index()];
  r.objectAfter = f.region(to);
  r.cost0 = f.ctx.actionCost(r.action);
  m.requests.push_back(r);
  return m;
}

TEST(OrderingRounds, ARoundBetweenTwoRobotsOrdersTheCheaperWayRound) {
  PartFixture f1(kTwoDeliveries, 0), f2(kTwoDeliveries, 1);
  OrderingRounds a(f1.ctx), b(f2.ctx);
  const std::vector<RobotId> members{kR1, kR2};
  const Message req1 = deliveryRequest(f1, "p5"), req2 = deliveryRequest(f2, "p4");
  EXPECT_EQ(req1.requests[0].cost0, 6.0);
  EXPECT_EQ(req2.requests[0].cost0, 6.0);
  a.begin(members, req1);
  b.begin(members, req2);
  a.hear(req2);
  b.hear(req1);

  // r1, the lowest robot with a request on o1, leads it: r2 sends it its pair costs.
  a.sendPairCosts();
  b.sendPairCosts();
  EXPECT_TRUE(f1.bus.of(Message::Kind::PairCosts).empty()) << "the leader keeps its own";
  const auto costs = f2.bus.of(Message::Kind::PairCosts);
  ASSERT_EQ(costs.size(), 1u);
  EXPECT_EQ(costs[0].to, kR1);
  ASSERT_EQ(costs[0].costs.size(), 1u);
  EXPECT_EQ(costs[0].costs[0].before, kR1);
  EXPECT_EQ(costs[0].costs[0].cost, 4.0) << "from p6, o1 then lies in p5";
  a.hear(costs[0]);

  a.lead();
  b.lead();
  EXPECT_TRUE(f2.bus.of(Message::Kind::Sequence).empty());
  const auto seq = f1.bus.of(Message::Kind::Sequence);
  ASSERT_EQ(seq.size(), 1u);
  EXPECT_EQ(seq[0].cost, 10.0) << "r1 first: 6 + 4; r2 first: 6 + 6";
  const std::vector<std::pair<RobotId, std::uint32_t>> expected{{kR1, 1}, {kR2, 1}};
  EXPECT_EQ(seq[0].order, expected);
  b.hear(seq[0]);

  EXPECT_FALSE(b.coordinate().has_value()) << "only the first member coordinates";
  const auto order = a.coordinate();
  ASSERT_TRUE(order.has_value());
  ASSERT_EQ(order->kind, Message::Kind::Order);
  ASSERT_EQ(order->orders.size(), 1u);
  EXPECT_EQ(order->orders[0].first, kO1);
  EXPECT_EQ(order->orders[0].second, expected);

  b.hear(*order);
  EXPECT_TRUE(b.ordered());
  EXPECT_EQ(b.orderOf(kO1), expected);
  const auto waits = b.waitsFor(req2.requests[0].action);
  ASSERT_TRUE(waits.has_value());
  EXPECT_EQ(*waits, "waits for r1 to finish its action on o1");
  Message done = f1.ctx.message(Message::Kind::ActionDone);
  done.object = kO1;
  done.index = 1;
  b.hear(done);
  EXPECT_FALSE(b.waitsFor(req2.requests[0].action).has_value());
}

TEST(OrderingRounds, AnActionWaitsForTheOrderAndForOtherRobotsLocks) {
  PartFixture f(kTwoDeliveries, 1);
  OrderingRounds rounds(f.ctx);
  const core::plan::Action mine{kR2, core::plan::StepKind::Deliver, kO1, f.region("p4"), 1};
  EXPECT_EQ(rounds.waitsFor(mine), "waits for the ordering of its actions");
  Message order = f.ctx.message(Message::Kind::Order);
  rounds.hear(order);
  EXPECT_EQ(rounds.waitsFor(mine), "waits for an order on o1");
  order.orders = {{kO1, {{kR2, 1}}}};
  rounds.hear(order);
  EXPECT_FALSE(rounds.waitsFor(mine).has_value());

  Message locks;
  locks.kind = Message::Kind::Locks;
  locks.from = kR1;
  locks.objects = {kO1};
  rounds.hear(locks);
  EXPECT_EQ(rounds.waitsFor(mine), "waits for r1 to unlock o1");
  Message left;
  left.kind = Message::Kind::Left;
  left.from = kR1;
  rounds.hear(left);
  EXPECT_FALSE(rounds.waitsFor(mine).has_value()) << "a robot's locks leave with it";
}

TEST(OrderingRounds, MessagesOfAnotherRoundAreIgnored) {
  PartFixture f(kTwoDeliveries, 0);
  f.ctx.epoch = 2;
  OrderingRounds rounds(f.ctx);
  Message order;
  order.kind = Message::Kind::Order;
  order.from = kR1;
  order.epoch = 1;
  order.orders = {{kO1, {{kR1, 1}}}};
  rounds.hear(order);
  EXPECT_FALSE(rounds.ordered());
  order.epoch = 2;
  rounds.hear(order);
  EXPECT_TRUE(rounds.ordered());
  // A new round forgets the last one's order, and what was done in it.
  rounds.begin({kR1, kR2}, f.ctx.message(Message::Kind::Requests));
  EXPECT_FALSE(rounds.ordered());
  EXPECT_TRUE(rounds.orderOf(kO1).empty());
}

TEST(OrderingRounds, AnOrderNoActionCanFollowIsReportedAsADeadlock) {
  // r2 keeps o1 locked after its only action, so r1's action on o1 can never start.
  PartFixture f(kTwoDeliveries, 0);
  OrderingRounds rounds(f.ctx);
  Message mine = deliveryRequest(f, "p5");
  mine.objects = {};
  Message theirs;
  theirs.kind = Message::Kind::Requests;
  theirs.from = kR2;
  theirs.objects = {kO1};  // r2 holds a lock on o1 ...
  RequestInfo r;
  r.action = {kR2, core::plan::StepKind::Go, ObjectId(), f.region("p6"), 1};
  r.locksAfter = {kO1};  // ... and keeps it after its only action
  theirs.requests.push_back(r);
  rounds.begin({kR1, kR2}, mine);
  rounds.hear(theirs);
  rounds.lead();
  const auto out = rounds.coordinate();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->kind, Message::Kind::Deadlock);
  EXPECT_FALSE(out->text.empty());
}

}  // namespace
}  // namespace lockstep
