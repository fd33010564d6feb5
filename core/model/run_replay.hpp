#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core {

/// The one replay of a run: the team state, every robot's automaton, the specs' verdicts and
/// the costs, step by step. Whatever follows a run goes through this class (replay and scoreRun,
/// which score every planner's run; the centralized and selfish baselines; the render's Timeline
/// and SampledMotion), so they all agree on what a run satisfies and when.
///
/// The semantics: the automata first read the state after the disturbances due before any
/// event (`settle()` at the start), then one letter after each event (`apply`), then, when
/// disturbances become due after that event, one more letter after all of them (`settle()`).
/// Only robots that are part of the team read letters; a robot's spec is evaluated from the
/// moment it joins.
///
/// Owns a working copy of the problem's formulas (progression interns new formulas); the
/// problem must outlive the replay. Neither copyable nor movable (the automata point into the
/// copy).
class RunReplay {
 public:
  /// Before anything: the problem's initial state; no automaton has read a letter yet.
  explicit RunReplay(const Problem& p);
  RunReplay(const RunReplay&) = delete;
  RunReplay& operator=(const RunReplay&) = delete;

  /// Applies the disturbances due after the events so far (all of them, as one step) and
  /// lets every present robot's automaton read the new state. The first call reads the initial
  /// letter even when nothing is due; later calls without a due disturbance do nothing.
  /// Returns whether the automata read a letter.
  bool settle();
  /// Applies `e` and lets every present robot's automaton read the new state; `settle()` must
  /// have been called before the first event. When `e` is illegal, changes nothing, marks
  /// the replay illegal and says why.
  std::optional<std::string> apply(const Event& e);
  /// apply(e), then settle() when it was legal.
  std::optional<std::string> step(const Event& e);

  /// The disturbances the last settle() applied (empty when it applied none).
  [[nodiscard]] std::span<const Disturbance> settled() const { return settled_; }
  /// Events applied so far.
  [[nodiscard]] std::size_t eventsDone() const { return eventsDone_; }
  [[nodiscard]] const TeamState& state() const { return state_; }

  /// Robot `r`'s automaton state after the letters it has read.
  [[nodiscard]] ltl::Dfa::State automaton(RobotId r) const { return q_[r.index()]; }
  /// Robot `r`'s automaton (over store()).
  [[nodiscard]] ltl::Dfa& dfa(RobotId r) { return dfas_[r.index()]; }
  [[nodiscard]] const ltl::Dfa& dfa(RobotId r) const { return dfas_[r.index()]; }
  /// Every robot's automaton, per robot (planners search over them; they grow lazily).
  [[nodiscard]] std::vector<ltl::Dfa>& dfas() { return dfas_; }
  /// The working formula store of the automata.
  [[nodiscard]] ltl::FormulaStore& store() { return store_; }
  [[nodiscard]] const ltl::FormulaStore& store() const { return store_; }

  /// Robot `r` has read a letter and its spec holds (it stays satisfied from then on).
  [[nodiscard]] bool satisfied(RobotId r) const;
  /// Cost of robot `r`'s events so far.
  [[nodiscard]] double robotCost(RobotId r) const { return robotCost_[r.index()]; }
  /// Team cost of the events so far, added up in event order.
  [[nodiscard]] double cost() const { return cost_; }

  /// Legality, per-robot verdicts, presence and costs of what was replayed so far (its team
  /// cost adds up the robots' costs).
  [[nodiscard]] RunReport report() const;

 private:
  // Every present robot's automaton reads the state; `e`: the event that led to it, or null
  // when anything may have changed (the start, disturbances).
  void readLetter(const Event* e);
  // Robot i reads the state (its letter again unless `same`) and steps; whether the step left
  // its automaton state (it must step again on the next event even with the same letter).
  bool stepRobot(std::size_t i, bool same);

  const Problem* p_;
  ltl::FormulaStore store_;
  std::vector<ltl::Dfa> dfas_;
  TeamState state_;
  std::vector<ltl::Dfa::State> q_;     // per robot
  std::vector<std::uint8_t> started_;  // per robot: its automaton has read a letter
  std::vector<double> robotCost_;      // per robot
  // readLetter(): per robot its last letter (while letterKnown_), the last step taken with it
  // and whether the current event may change it; per object the robots whose specs mention it.
  std::vector<std::uint64_t> letter_;
  std::vector<std::uint8_t> letterKnown_, dirty_;
  std::vector<ltl::Dfa::State> stepFrom_, stepTo_;
  std::vector<std::vector<RobotId>> mentionedBy_;
  // The robots whose automata may still move with the letter they read (their last step left
  // its state), in index order, and per robot whether it is listed: the others are at a loop
  // of their letter, and only an event that can change their letter moves them.
  std::vector<std::size_t> moving_;
  std::vector<std::uint8_t> listed_;
  double cost_ = 0.0;
  std::size_t eventsDone_ = 0;
  std::size_t nextDisturbance_ = 0;
  std::span<const Disturbance> settled_;
  bool initialRead_ = false;
  bool legal_ = true;
  std::string error_;
  std::size_t errorIndex_ = 0;
};

}  // namespace lockstep::core
