#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/coord/bus.hpp"
#include "core/coord/messages.hpp"
#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/plan/robot_plan.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::coord {

/// How agents behave (the agent part of DecentralizedOptions).
struct AgentConfig {
  /// Reproduce the thesis: a robot whose spec holds shuts down and stops helping, initial
  /// states are not locked, a helper stops trying hand-over regions as soon as the team cost
  /// rises, and none of the cooperation beyond the thesis (exchanges, help after the own
  /// action, hand-overs by idle holders) happens. Off by default.
  bool strictThesis = false;
  bool helping = true;              ///< cooperation (Alg. 5)
  std::size_t horizon = 4;          ///< Alg. 2 horizon (requests ordered at a time)
  std::uint64_t seed = 1;           ///< Alg. 1's choice of the object to lock
  std::size_t helpCandidates = 32;  ///< hand-over regions a helper tries (Alg. 5 iteration limit)
  /// Bounds of each model-checking search of an agent.
  search::SearchOptions search = [] {
    search::SearchOptions o;
    o.maxStates = 2'000'000;
    return o;
  }();
  /// Bound of the search that also completes the own spec; beyond it the robot searches for
  /// its current goals alone (and keeps its spec by the automaton's dead states).
  std::size_t specSearchStates = 200'000;
  /// Distance tables of the map shared by the team's agents (must outlive them); each agent
  /// keeps its own when null. The map is the same for every robot, and so are its distances:
  /// sharing them changes no plan, only how often the same breadth-first search runs.
  DistanceCache* distances = nullptr;
};

/// What became of an event an agent handed to the world.
struct ActResult {
  enum class Kind : std::uint8_t {
    Done,     ///< it took effect at once
    Started,  ///< it is under way; the agent hears of it by completed() or aborted()
    Refused,  ///< it cannot happen now (`why` says why)
  };
  Kind kind = Kind::Done;
  std::string why;
};

/// Carries out an event in the world, at once or by starting it.
using ActFn = std::function<ActResult(const Event&)>;

/// One robot of the team (thesis Sections 4-5): it plans alone, takes part in ordering, and
/// executes its actions (Alg. 4) while helping and being helped (Alg. 5). It knows the problem
/// description (map, robots' names and weights, specs it hears of) and what it hears on the
/// bus; it shares no state with other agents.
class RobotAgent final : public Endpoint {
 public:
  enum class Status : std::uint8_t { Active, Idle, ShutDown, Failed, Gone };

  RobotAgent(const Problem& problem, RobotId robot, const AgentConfig& config, MessageBus& bus,
             const TeamState& world);

  /// Plans (Def. 12, Prop. 3) and locks (Alg. 1) from the current view.
  void plan();
  /// Ordering round `epoch` among `members`, phase 1: announce the remaining actions.
  void announce(std::uint32_t epoch, const std::vector<RobotId>& members);
  /// Phase 2: send the cost of each own request after every other request to the leaders.
  void sendPairCosts();
  /// Phase 3: as leader of objects, order their requests (Alg. 2).
  void lead();
  /// Phase 4: as coordinator, remove deadlocks (Alg. 3) and publish the final order.
  void coordinate();

  /// Alg. 5, requester side: when the next action on an object may start, ask the team for
  /// help once and accept the best offer. Called for every robot at the start of a round.
  void solicit();
  /// One turn of execution (Alg. 4): does at most one event. True when it acted.
  bool step(const ActFn& act);
  /// The robot leaves the team (it has already dropped what it carried).
  void leave();

  /// An event of this robot took effect in the world: the action it started, or a move it
  /// made only to get out of someone's way. The agent updates its view and automaton, tells
  /// the team (a synchronized transition) and goes on from there.
  void completed(const Event& e);
  /// The action it started was given up (e.g. to resolve a standoff); it did not take effect.
  /// When `avoid` is valid, the robot's next run keeps out of that region if it can (a way
  /// around the robot it gave way to).
  void aborted(const std::string& why, RegionId avoid = RegionId());
  /// Gives up every help arrangement (help promised to others, help awaited from others),
  /// tells the robots concerned, and puts down what it carries at its next turn; used to break
  /// a standstill of the whole team.
  void dropCooperation();
  /// The event under way, if any.
  [[nodiscard]] const std::optional<Event>& inFlight() const { return inFlight_; }
  /// Whether a move to neighbouring region `to`, made only to get out of the way, keeps the
  /// robot's spec satisfiable.
  [[nodiscard]] bool acceptsDetour(RegionId to);

  void onMessage(const Message& m) override;

  [[nodiscard]] Status status() const { return status_; }
  [[nodiscard]] bool satisfied() const { return dfa_.accepting(q_); }
  [[nodiscard]] bool wantsReorder() const { return wantsReorder_; }
  void clearReorder() { wantsReorder_ = false; }
  [[nodiscard]] const std::string& failure() const { return failure_; }
  /// What the robot waits for, when it did not act in its last turn.
  [[nodiscard]] const std::string& waiting() const { return waiting_; }
  [[nodiscard]] bool busy() const;
  [[nodiscard]] std::size_t statesExpanded() const { return expanded_; }
  [[nodiscard]] const plan::RobotPlan& currentPlan() const { return plan_; }

 private:
  struct Goal {
    ltl::Atom atom;
    RobotId requester;      ///< for help goals: who asked
    bool afterOwn = false;  ///< promised after the current own action
  };
  struct SearchOutcome {
    bool found = false;
    double cost = 0.0;
    std::vector<Event> events;
    std::vector<ObjectId> objects;  ///< the objects the run may touch (sorted)
  };

  void see(const Event& e);  // updates the view and the automaton
  void progress();           // finishes actions whose proposition holds
  void finishAll();          // own spec holds
  void announceDone();       // ActionDone for finished, unlocked object actions
  void publishLocks();
  bool mayStart(const plan::Action& a, bool ignoreHolder = false);
  ltl::Atom atomOf(const plan::Action& a) const;
  // `avoid`, when valid: a region the run keeps out of.
  SearchOutcome searchGoals(const std::vector<ltl::Atom>& goals, bool withSpec,
                            std::size_t maxStates = 0, RegionId avoid = RegionId());
  bool canBeViolated(ltl::FormulaId f) const;
  double requestCost(const plan::Action& a);
  void answerHelp(const Message& m);
  bool execute(const std::vector<ltl::Atom>& goals, const ActFn& act);
  void took(const Event& e);  // an own event took effect
  void abandonHelp();         // tells every requester its help is off, and drops it
  void fail(std::string why);
  [[nodiscard]] std::vector<ObjectId> currentLocks() const;

  const Problem& problem_;
  RobotId self_;
  AgentConfig config_;
  MessageBus& bus_;
  ltl::FormulaStore store_;
  ltl::Dfa dfa_;
  ltl::Dfa::State q_ = ltl::Dfa::kInitial, qBefore_ = ltl::Dfa::kInitial;
  TeamState view_;
  std::unique_ptr<DistanceCache> ownDist_;  // when config_.distances is null
  DistanceCache& dist_;
  Status status_ = Status::Active;
  std::string failure_, waiting_;
  bool wantsReorder_ = false;
  std::size_t expanded_ = 0;

  plan::RobotPlan plan_;
  std::size_t pos_ = 0;                // actions of plan_ done
  std::set<std::uint32_t> announced_;  // action indices reported done
  std::vector<ObjectId> lastLocks_;

  // ordering
  std::uint32_t epoch_ = 0;
  std::vector<RobotId> members_;
  std::map<std::uint32_t, Message> heard_;  // robot -> its Requests of this epoch
  std::map<std::uint32_t, std::vector<Message::PairCost>> pairCosts_;  // object -> costs
  std::map<std::uint32_t, Message> sequences_;                         // object -> Sequence
  std::map<std::uint32_t, std::vector<std::pair<RobotId, std::uint32_t>>> order_;
  bool ordered_ = false;
  std::set<std::pair<std::uint32_t, std::uint32_t>> done_;   // (robot, index) done
  std::map<std::uint32_t, std::vector<ObjectId>> lockedBy_;  // robot -> its locks

  // execution and cooperation
  std::vector<Event> run_;
  std::vector<ObjectId> runObjects_;
  std::size_t runPos_ = 0;
  bool runValid_ = false;
  std::uint64_t runId_ = 0;         // changes whenever run_ is searched again
  std::optional<Event> inFlight_;   // started, not yet taken effect
  std::uint64_t inFlightRun_ = 0;   // runId_ when it started
  RegionId avoidNext_;              // the next run keeps out of it if it can
  bool putDown_ = false;            // put down what it carries before anything else
  std::uint32_t requestedFor_ = 0;  // action index help was asked for (0: none)
  std::vector<Message> offers_;
  enum class Helped : std::uint8_t { No, Delegated, Partial } helped_ = Helped::No;
  RobotId helper_;
  std::vector<Goal> helpGoals_;
};

}  // namespace lockstep::core::coord
