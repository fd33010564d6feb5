#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/base/ids.hpp"
#include "core/coord/agent_context.hpp"
#include "core/coord/messages.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::coord {

/// One robot's share of the ordering rounds (thesis Alg. 2-3) and what it has heard of the
/// team's locks and finished actions, which decide when an action on an object may start.
/// A round runs in four phases, each a round of messages: begin() announces the remaining
/// actions, sendPairCosts() prices them after the others', lead() orders the requests on the
/// objects this robot leads, coordinate() removes deadlocks and publishes the final order.
class OrderingRounds {
 public:
  /// `ctx` must outlive the rounds; its epoch names the current round.
  explicit OrderingRounds(const AgentContext& ctx) : ctx_(ctx) {}

  /// Phase 1 of round ctx.epoch among `members`: forgets the last round and publishes `mine`,
  /// this robot's Requests message.
  void begin(const std::vector<RobotId>& members, Message mine);
  /// Phase 2: sends the cost of each own request right after every other request on the same
  /// object to that object's leader (the lowest robot with a request on it).
  void sendPairCosts();
  /// Phase 3: as leader of objects, orders their requests (Alg. 2) and publishes a Sequence
  /// per object.
  void lead();
  /// Phase 4: as coordinator (the first member), removes deadlocks (Alg. 3) and returns the
  /// Order (or Deadlock) message for the team; nothing for the other members. The caller
  /// hears it itself and publishes it.
  [[nodiscard]] std::optional<Message> coordinate() const;

  /// Takes in a message of the rounds (Requests, PairCosts, Sequence, Order, Locks,
  /// ActionDone, Left); ignores messages of another round where the round matters.
  void hear(const Message& m);
  /// This robot's own action `index` is done and its object unlocked.
  void ownActionDone(std::uint32_t index) { done_.insert({ctx_.self, index}); }

  /// Why this robot's action `a` on an object cannot start yet (the order, an earlier action
  /// of another robot, another robot's lock), or nothing when the order and locks allow it.
  [[nodiscard]] std::optional<std::string> waitsFor(const plan::Action& a) const;
  /// Whether the current round published its order.
  [[nodiscard]] bool ordered() const { return ordered_; }
  /// The order of the current round on object `o`: (robot, action index), first first; empty
  /// when there is none.
  [[nodiscard]] std::vector<std::pair<RobotId, std::uint32_t>> orderOf(ObjectId o) const;

 private:
  [[nodiscard]] RobotId leaderOf(ObjectId o) const;
  [[nodiscard]] double pairCost(const RequestInfo& j, RobotId before, const RequestInfo& i) const;

  const AgentContext& ctx_;
  std::vector<RobotId> members_;
  std::map<RobotId, Message> heard_;  // robot -> its Requests of this round
  std::map<ObjectId, std::vector<Message::PairCost>> pairCosts_;
  std::map<ObjectId, Message> sequences_;  // object -> its leader's Sequence
  std::map<ObjectId, std::vector<std::pair<RobotId, std::uint32_t>>> order_;
  bool ordered_ = false;
  std::set<std::pair<RobotId, std::uint32_t>> done_;   // (robot, action index) done
  std::map<RobotId, std::vector<ObjectId>> lockedBy_;  // robot -> its locks
};

}  // namespace lockstep::core::coord
