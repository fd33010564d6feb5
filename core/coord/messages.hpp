#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::coord {

/// An action a robot still has to do, as it announces it for ordering (Alg. 2) and deadlock
/// removal (Alg. 3): what its cost depends on, and the locks the robot holds after it.
struct RequestInfo {
  plan::Action action;
  RegionId robotAt;      ///< the robot's region before the action (from its plan)
  ObjectId carrying;     ///< what it carries before the action
  RegionId objectAfter;  ///< where the object is once the action is done (the robot's region)
  double cost0 = 0.0;    ///< Def. 17 cost from the current state
  std::vector<ObjectId> locksAfter;  ///< the robot's locks once the action is done
};

/// Everything agents say to each other. Agents share nothing else.
struct Message {
  enum class Kind : std::uint8_t {
    Transition,   ///< `event` took effect (a synchronized transition for everyone else)
    Requests,     ///< `requests`: the sender's remaining actions (starts an ordering round)
    PairCosts,    ///< `costs`: the sender's cost of each of its requests after each other one
    Sequence,     ///< the leader of `object` orders its requests: `order` (Alg. 2)
    Order,        ///< the coordinator's final sequences for every object (Alg. 3): `orders`
    Deadlock,     ///< the coordinator found no order; `text` says why
    Locks,        ///< the sender now locks exactly `objects`
    ActionDone,   ///< the sender's action `index` on `object` is done and the object unlocked
    HelpRequest,  ///< the sender starts moving `object` to `region` (invalid: to pick it) at
                  ///< `cost`; `extra`: what it saves afterwards if someone does all of it
    HelpOffer,    ///< the sender can bring `object` to `region`; team cost `cost` (extra `extra`)
    HelpAccept,   ///< the receiver should bring `object` to `region`
    HelpDone,     ///< the sender put `object` in `region` for the receiver
    Joined,       ///< the sender joined the team in `region`
    Left,         ///< the sender left the team
    Displaced,    ///< someone outside the team put `object` into `region`
  };
  Kind kind = Kind::Transition;
  RobotId from;             ///< invalid for the environment (Displaced)
  RobotId to;               ///< invalid: broadcast
  std::uint32_t epoch = 0;  ///< ordering round the message belongs to
  Event event;
  ObjectId object;
  RegionId region;
  std::uint32_t index = 0;
  double cost = 0.0;
  double extra = 0.0;
  /// HelpOffer / HelpAccept of an exchange: the helper does the requester's action and the
  /// requester does the helper's: bring `swapObject` to `swapRegion`.
  ObjectId swapObject;
  RegionId swapRegion;
  /// HelpOffer / HelpAccept: the helper does it after its own current action.
  bool afterOwn = false;
  std::vector<ObjectId> objects;
  std::vector<RequestInfo> requests;
  /// PairCosts: the cost of `robot`'s action `index` right after `before`'s `beforeIndex`.
  struct PairCost {
    RobotId before;
    std::uint32_t beforeIndex = 0;
    RobotId robot;  ///< the robot of the later request (the sender)
    std::uint32_t index = 0;
    double cost = 0.0;
  };
  std::vector<PairCost> costs;
  /// Sequence / Order: (robot, action index) per object, in execution order.
  std::vector<std::pair<RobotId, std::uint32_t>> order;
  std::vector<std::pair<ObjectId, std::vector<std::pair<RobotId, std::uint32_t>>>> orders;
  std::string text;
};

/// The message's type as written in traces, e.g. "help_request".
const char* kindName(Message::Kind k);

/// One JSON object (no newline) describing the message, for `--trace`.
std::string toJson(const Problem& problem, const Message& m, std::size_t seq, std::size_t step);
/// The message as a networked bus carries it (docs/bus.md): the `--trace` object without seq
/// and step, plus what the trace leaves out and receivers need; numbers read back as the same
/// double (infinities as 1e999).
std::string toWireJson(const Problem& problem, const Message& m);
/// An event as one JSON object: {"robot":..,"action":..,"from":..,"to":..,"object":..}.
std::string eventJson(const Problem& problem, const Event& e);

}  // namespace lockstep::core::coord
