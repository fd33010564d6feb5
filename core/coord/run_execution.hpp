#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/base/ids.hpp"
#include "core/coord/agent_config.hpp"
#include "core/ltl/formula.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::coord {

/// A run of one robot that makes its current goals true (the thesis' T-hat run, Section 5).
struct GoalRun {
  bool found = false;
  double cost = 0.0;
  std::vector<Event> events;
  std::vector<ObjectId> objects;  ///< the objects the run may touch (sorted)
  std::string limit;              ///< when not found: the search's limit that stopped it, or ""
  /// Found as deliveries one after the other (see searchRun), not by the search of every run.
  bool sequenced = false;
};

/// What a robot's run must achieve.
struct RunGoals {
  std::vector<ltl::Atom> goals;  ///< every one true at some point, each before touching others
  /// What must hold as well: the robot's remaining spec, or true (the store's trueF()).
  ltl::FormulaId spec;
  RegionId avoid;  ///< when valid: a region the run keeps out of
  /// With several deliveries (`in` goals of distinct objects): the states the search of every
  /// run may store before the deliveries are made one after the other instead (see
  /// searchRun); 0: no such bound.
  std::size_t sequencedAfterStates = 0;
};

/// Searches robot `self`'s cheapest run from `view` for `want` (thesis Section 5: the other
/// objects are not carried until the goals hold), within `options`; adds the states it
/// expanded to `expanded`. `store` receives the formulas of the search. With several
/// deliveries and `want.sequencedAfterStates` reached, the run is the cheapest that makes the
/// deliveries one after the other (every order for up to three, else the order of the goals),
/// each such search within `options`; its `sequenced` says so. When no order has a run, the
/// search of every run is made again within `options`.
GoalRun searchRun(const Problem& problem, ltl::FormulaStore& store, RobotId self,
                  const TeamState& view, DistanceCache& dist, const RunGoals& want,
                  const search::SearchOptions& options, std::size_t& expanded);

/// Whether some run can make formula `f` false for good (it has a negated atom or an until);
/// a formula of eventualities alone is never broken by a run for other goals.
bool canBeViolated(const ltl::FormulaStore& store, ltl::FormulaId f);

/// One robot's execution (thesis Alg. 4): the run it follows towards its current goals, where
/// it is in it, and the event it started that has not taken effect yet. It searches a new run
/// when it has none or the old one no longer holds.
class RunExecution {
 public:
  /// Searches a run for the current goals, keeping out of `avoid` when it is valid.
  using SearchFn = std::function<GoalRun(RegionId avoid)>;

  /// What one step did.
  struct Step {
    enum class Kind : std::uint8_t {
      NoRun,    ///< no run reaches the goals
      Empty,    ///< the goals hold already: nothing to do
      Refused,  ///< the world refused `event` (`why`); the run will be searched again
      Started,  ///< `event` is under way (in flight)
      Done,     ///< `event` took effect
    };
    Kind kind = Kind::Empty;
    Event event;
    std::string why;
  };

  /// Hands the next event of the run to `act`, after searching a run by `search` when there
  /// is none (first keeping out of the region given to aborted(), if any).
  Step step(const SearchFn& search, const ActFn& act);
  /// Follows `events` (touching `objects`, sorted) from now on, instead of searching.
  void follow(std::vector<Event> events, std::vector<ObjectId> objects);
  /// The run no longer holds: the next step searches again.
  void invalidate() { valid_ = false; }
  /// Another robot's event took effect: a pick or drop of an object the run relies on
  /// invalidates it.
  void othersEvent(const Event& e);
  /// Own event `e` took effect: the event in flight, or a move the world made to get out of
  /// the way (which leaves the run).
  void completed(const Event& e);
  /// The event in flight was given up; when `avoid` is valid the next run keeps out of it if
  /// it can.
  void aborted(RegionId avoid);
  /// Puts down what the robot carries before anything else, at its next turn.
  void putDownFirst(bool on) { putDown_ = on; }
  /// Whether a put-down is due; clears it.
  bool takePutDown() { return std::exchange(putDown_, false); }
  /// Whether a put-down is due.
  [[nodiscard]] bool putDownDue() const { return putDown_; }

  /// The event under way, if any.
  [[nodiscard]] const std::optional<Event>& inFlight() const { return inFlight_; }
  /// Whether the current run still holds and has events left.
  [[nodiscard]] bool following() const { return valid_ && pos_ < run_.size(); }
  /// The events of the run still to do.
  [[nodiscard]] std::vector<Event> remaining() const;

 private:
  std::vector<Event> run_;
  std::vector<ObjectId> objects_;  // what run_ may touch (sorted)
  std::size_t pos_ = 0;            // events of run_ done
  bool valid_ = false;
  std::uint64_t id_ = 0;           // changes whenever run_ changes
  std::optional<Event> inFlight_;  // started, not yet taken effect
  std::uint64_t inFlightRun_ = 0;  // id_ when it started
  RegionId avoidNext_;             // the next run keeps out of it if it can
  bool putDown_ = false;
};

}  // namespace lockstep::core::coord
