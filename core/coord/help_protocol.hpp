#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/base/ids.hpp"
#include "core/coord/agent_context.hpp"
#include "core/coord/messages.hpp"
#include "core/ltl/formula.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::coord {

/// Help one robot promised to give: make `atom` true for `requester`.
struct HelpGoal {
  ltl::Atom atom;
  RobotId requester;      ///< who asked
  bool afterOwn = false;  ///< promised after the helper's current own action
};

/// What a robot is doing when it hears a request for help.
struct OwnActions {
  bool idle = false;                      ///< its spec holds: it only helps
  const plan::Action* current = nullptr;  ///< its current own action, if any
  const plan::Action* next = nullptr;     ///< the action after it, if any
  /// Whether an own action may start now (order, locks, holders); asked only when needed.
  std::function<bool(const plan::Action&)> mayStart;
};

/// One robot's side of cooperation (thesis Alg. 5): as requester it asks the team for help
/// with an action on an object and accepts the best offer; as helper it answers requests with
/// offers (hand-over part way, and beyond the thesis: exchanging actions, or helping after its
/// own action) and carries out the goals it was given.
class HelpProtocol {
 public:
  /// Whether, and how, someone else carries out the current own action.
  enum class Helped : std::uint8_t {
    No,
    Delegated,  ///< someone does all of it
    Partial,    ///< someone brings the object part of the way
  };

  /// `ctx` must outlive the protocol.
  explicit HelpProtocol(const AgentContext& ctx) : ctx_(ctx) {}

  /// Whether this robot may still ask for help with own action `a` (not asked yet, not helped).
  [[nodiscard]] bool mayAsk(const plan::Action& a) const {
    return requestedFor_ != a.index && helped_ == Helped::No;
  }
  /// Requester side: asks for help with own action `a` on an object (followed by `next`, when
  /// given), waits for the offers (a flush of the bus) and accepts the cheapest one that
  /// lowers the team cost, if any.
  void solicit(const plan::Action& a, const plan::Action* next);
  /// Helper side: answers HelpRequest `m` with an offer when helping is cheaper for the team.
  void answer(const Message& m, const OwnActions& own);
  /// Takes in HelpOffer, HelpAccept, HelpDone and Left messages. True when the robot's run
  /// must be searched again (its goals or its help changed).
  bool hear(const Message& m);

  /// Reports the help goals that now hold (HelpDone) and drops them; true when there were any.
  bool reportDone();
  /// Tells every requester its help is off, and drops it.
  void abandon();
  /// Gives up every arrangement: help promised (abandon()), help awaited, requests made.
  void dropAll();
  /// The current own action is done: help for it is over, help promised after it comes next.
  void ownActionDone();
  /// The robot planned again: it may ask again.
  void forgetRequest() { requestedFor_ = 0; }
  /// Help awaited for the own action is no longer needed (the robot's spec holds).
  void stopBeingHelped() { helped_ = Helped::No; }
  /// The robot left the team: its promises go with it.
  void leave() { goals_.clear(); }

  /// The goals of the help promised; `later`: also those promised after the own action.
  [[nodiscard]] std::vector<ltl::Atom> goalAtoms(bool later) const;
  [[nodiscard]] const std::vector<HelpGoal>& goals() const { return goals_; }
  [[nodiscard]] Helped helped() const { return helped_; }
  /// Who helps with the current own action (valid while helped() != No).
  [[nodiscard]] RobotId helper() const { return helper_; }
  /// Whether the robot promised help or waits for help.
  [[nodiscard]] bool busy() const { return !goals_.empty() || helped_ != Helped::No; }

 private:
  void offerBesidesOwn(const Message& m, const plan::Action& mine, const plan::Action* next,
                       const OwnActions& own, RegionId objAt);
  void offerHandOver(const Message& m, RegionId objAt, RegionId ownAt);
  void accept(const Message& offer, const plan::Action& a);

  const AgentContext& ctx_;
  std::uint32_t requestedFor_ = 0;  // own action index help was asked for (0: none)
  std::vector<Message> offers_;     // offers heard for the current request
  Helped helped_ = Helped::No;
  RobotId helper_;
  std::vector<HelpGoal> goals_;
};

}  // namespace lockstep::core::coord
