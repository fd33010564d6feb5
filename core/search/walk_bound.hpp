#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/search/action_order.hpp"
#include "core/search/lower_bound.hpp"
#include "core/search/task_tables.hpp"

namespace lockstep::core::search {

/// A bound on the cost left in a state of the reduced search (ActionOrder) that a plain move of
/// an empty-handed robot reached. There only that robot acts until its next event, so whatever
/// the others do afterwards starts from one of the states its possible events lead to: the
/// cost left is at least the least, over those events, of the walk to where the event can
/// happen (its distance on the whole map, times the robot's move cost), the event's cost, and
/// the joint heuristic of the state after it. Admissible because the heuristic is and because
/// the state after the event is exactly that one (nobody else acts during the walk). Every
/// reference given to the constructor must outlive the object.
class WalkBound {
 public:
  /// For the search of `tables` with movable objects `movable` (problem indices), automata
  /// `dfas` (per tracked robot) whose states fit below `dfaLimit`.
  WalkBound(const Problem& problem, ltl::FormulaStore& store, const TaskTables& tables,
            const std::vector<std::size_t>& movable, std::vector<ltl::Dfa*> dfas,
            const std::vector<std::size_t>& dfaLimit, DistanceCache& distances,
            JointHeuristic& heuristic);

  /// The bound in team state `s` with automaton states `q`, where mover `a` walks and its walk
  /// must end in an event dependent on `need` (ActionOrder footprint, 0: none); 0 when `a`
  /// carries something (it may drop it anywhere). Infinite when no permitted event is left.
  double operator()(const TeamState& s, const std::vector<ltl::Dfa::State>& q, std::size_t a,
                    std::uint32_t need, const ActionOrder& order);

 private:
  // The heuristic after an event that leads to s_ with the automata of `stepped` advanced;
  // infinite when one dies.
  double after(const std::vector<std::size_t>& stepped);

  ltl::FormulaStore& store_;
  const TaskTables& tables_;
  const std::vector<std::size_t>& movable_;
  std::vector<ltl::Dfa*> dfas_;
  const std::vector<std::size_t>& dfaLimit_;
  DistanceCache& dist_;
  JointHeuristic& heuristic_;
  std::vector<std::vector<RegionId>> atRegions_;     // per mover: its spec's at regions
  std::vector<std::vector<std::size_t>> objectAut_;  // per object: automata that mention it
  TeamState s_;
  std::vector<ltl::Dfa::State> q_;
};

}  // namespace lockstep::core::search
