#pragma once

#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/base/ids.hpp"
#include "core/coord/agent_config.hpp"
#include "core/coord/agent_context.hpp"
#include "core/coord/bus.hpp"
#include "core/coord/help_protocol.hpp"
#include "core/coord/messages.hpp"
#include "core/coord/ordering_rounds.hpp"
#include "core/coord/run_execution.hpp"
#include "core/coord/team.hpp"
#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::coord {

/// One robot of the team (thesis Sections 4-5): it plans alone, takes part in ordering, and
/// executes its actions (Alg. 4) while helping and being helped (Alg. 5). It knows the problem
/// description (map, robots' names and weights, specs it hears of) and what it hears on the
/// bus; it shares no state with other agents. The agent keeps the robot's plan, locks and
/// automaton, and routes what it hears to its parts: the ordering rounds (OrderingRounds), the
/// help protocol (HelpProtocol) and the execution of its run (RunExecution).
class RobotAgent final : public Endpoint, public AgentLink {
 public:
  using Status = AgentStatus;

  /// `problem`, `bus` and (if set) config.distances must outlive the agent; `world` is copied.
  RobotAgent(const Problem& problem, RobotId robot, const AgentConfig& config, MessageBus& bus,
             const TeamState& world);
  RobotAgent(const RobotAgent&) = delete;  // its parts refer to its members
  RobotAgent& operator=(const RobotAgent&) = delete;

  /// Plans (Def. 12, Prop. 3) and locks (Alg. 1) from the current view.
  void plan() override;
  /// The search of the next plan() from the current view, with `distances` (any cache of the
  /// same map: distances are exact, so the plan is the same): it touches nothing outside this
  /// agent, so agents may prepare their plans on several threads at once. The next plan()
  /// takes the result instead of searching, when called before the view changes.
  void preparePlan(DistanceCache& distances);
  /// Ordering round `epoch` among `members`, phase 1: announce the remaining actions.
  void announce(std::uint32_t epoch, const std::vector<RobotId>& members) override;
  /// Phase 2: send the cost of each own request after every other request to the leaders.
  void sendPairCosts() override { ordering_.sendPairCosts(); }
  /// Phase 3: as leader of objects, order their requests (Alg. 2).
  void lead() override { ordering_.lead(); }
  /// Phase 4: as coordinator, remove deadlocks (Alg. 3) and publish the final order.
  void coordinate() override;

  /// Alg. 5, requester side: when the next action on an object may start, ask the team for
  /// help once and accept the best offer. Called for every robot at the start of a round.
  void solicit() override;
  /// One turn of execution (Alg. 4): does at most one event. True when it acted.
  bool step(const ActFn& act) override;
  /// The robot leaves the team (it has already dropped what it carried).
  void leave() override;

  /// An event of this robot took effect in the world: the action it started, or a move it
  /// made only to get out of someone's way. The agent updates its view and automaton, tells
  /// the team (a synchronized transition) and goes on from there.
  void completed(const Event& e) override;
  /// The action it started was given up (e.g. to resolve a standoff); it did not take effect.
  /// When `avoid` is valid, the robot's next run keeps out of that region if it can (a way
  /// around the robot it gave way to).
  void aborted(const std::string& why, RegionId avoid = RegionId()) override;
  /// Gives up every help arrangement (help promised to others, help awaited from others),
  /// tells the robots concerned, and puts down what it carries at its next turn; used to break
  /// a standstill of the whole team.
  void dropCooperation() override;
  /// The event under way, if any.
  [[nodiscard]] const std::optional<Event>& inFlight() const override { return run_.inFlight(); }
  /// Whether a move to neighbouring region `to`, made only to get out of the way, keeps the
  /// robot's spec satisfiable.
  [[nodiscard]] bool acceptsDetour(RegionId to) override;

  void onMessage(const Message& m) override;

  /// When solicit() and then step() would say nothing, call no ActFn and change nothing but
  /// waiting(): what waiting() would be after them; else nothing. A team whose agent is
  /// in another process skips those calls then (the same run, fewer round trips).
  [[nodiscard]] std::optional<std::string> settled() const;
  /// What solicit() and step() do in a settled() state, given `waiting`, what settled() said
  /// in it (not computed again): sets waiting() to it (their only effect).
  void settle(std::string waiting);
  /// Whether hearing a Transition would say nothing and change nothing the executor sees (the
  /// agent only updates its view): it has left, or its spec holds for good and it neither
  /// helps nor acts. A team whose agent is in another process holds transitions back then.
  [[nodiscard]] bool hearsTransitionsQuietly() const;

  [[nodiscard]] Status status() const override { return status_; }
  [[nodiscard]] bool satisfied() const override { return dfa_.accepting(q_); }
  [[nodiscard]] bool wantsReorder() const override { return wantsReorder_; }
  void clearReorder() override { wantsReorder_ = false; }
  [[nodiscard]] const std::string& failure() const override { return failure_; }
  /// What the robot waits for, when it did not act in its last turn.
  [[nodiscard]] const std::string& waiting() const override { return waiting_; }
  [[nodiscard]] bool busy() const override { return help_.busy() || run_.inFlight().has_value(); }
  [[nodiscard]] std::size_t statesExpanded() const override { return expanded_; }
  /// The least exact way any of the robot's plans was made so far (see RobotPlan::order).
  [[nodiscard]] plan::RobotPlan::Order planOrder() const override { return planOrder_; }

 private:
  void see(const Event& e);  // updates the view and the automaton
  void heardTransition(const Message& m);
  void heardDisplaced(const Message& m);
  void progress();      // finishes actions whose proposition holds
  void finishAll();     // own spec holds
  void announceDone();  // ActionDone for finished, unlocked object actions
  void publishLocks();
  [[nodiscard]] std::vector<RequestInfo> remainingRequests();
  bool mayStart(const plan::Action& a, bool ignoreHolder = false);
  // Why action `a` may not start yet (mayStart() without its effect on waiting_).
  [[nodiscard]] std::optional<std::string> blockedBy(const plan::Action& a,
                                                     bool ignoreHolder) const;
  [[nodiscard]] std::string waitsForHelper(const plan::Action& a) const;
  [[nodiscard]] static ltl::Atom atomOf(const plan::Action& a);
  [[nodiscard]] const plan::Action* actionAt(std::size_t k) const {
    return k < plan_.actions.size() ? &plan_.actions[k] : nullptr;
  }
  bool execute(const std::vector<ltl::Atom>& goals, const ActFn& act);
  bool putDown(const ActFn& act);  // puts down what it carries, when its spec allows
  void took(const Event& e);       // an own event took effect
  // Whether carrying out `run` (own events) from the current view kills the automaton.
  bool breaksSpec(const std::vector<Event>& run);
  void abandonHelp();  // tells every requester its help is off, and drops it
  void fail(std::string why);
  [[nodiscard]] bool needsPlanSearch() const;
  [[nodiscard]] plan::PlanOptions planOptions() const;
  [[nodiscard]] plan::RobotPlan searchPlan(DistanceCache& distances);
  [[nodiscard]] const std::vector<ObjectId>& currentLocks() const;

  const Problem& problem_;
  RobotId self_;
  AgentConfig config_;
  ltl::FormulaStore store_;
  ltl::Dfa dfa_;
  bool breaksSpec_ = false;  // the last run for the goals alone was refused: it broke the spec
  std::string limit_;        // the limit that stopped the last search for the goals alone, or ""
  ltl::Dfa::State q_ = ltl::Dfa::kInitial, qBefore_ = ltl::Dfa::kInitial;
  TeamState view_;
  // see(): the letter of view_ (while letterKnown_), the last step taken with it, and per
  // object whether the spec mentions it (filled on first use, last entry marks that).
  bool letterKnown_ = false;
  std::uint64_t letter_ = 0;
  ltl::Dfa::State stepFrom_ = ltl::Dfa::kInitial, stepTo_ = ltl::Dfa::kInitial;
  std::vector<std::uint8_t> mentioned_;
  // Whether the spec has an atom about object `o` (an invalid or unknown one counts as yes).
  bool specMentions(ObjectId o);
  std::unique_ptr<DistanceCache> ownDist_;  // when config_.distances is null
  DistanceCache& dist_;
  AgentContext ctx_;  // what the parts share; ctx_.epoch is the current ordering round
  Status status_ = Status::Active;
  std::string failure_, waiting_;
  bool wantsReorder_ = false;
  std::size_t expanded_ = 0;

  plan::RobotPlan plan_;
  std::optional<plan::RobotPlan> prepared_;  // preparePlan()'s result, for the next plan()
  std::size_t pos_ = 0;                      // actions of plan_ done
  plan::RobotPlan::Order planOrder_ = plan::RobotPlan::Order::Searched;
  std::set<std::uint32_t> announced_;  // action indices reported done
  std::size_t announceFrom_ = 0;       // actions before it are announced or not on an object
  std::vector<ObjectId> lastLocks_;

  OrderingRounds ordering_;
  HelpProtocol help_;
  RunExecution run_;
};

}  // namespace lockstep::core::coord
