#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::search {

/// The team's discrete state graph, interned on the fly: every legal event of every present
/// robot (move to an adjacent region, pick an object lying in its region, drop what it
/// carries), one robot per step. States are numbered in discovery order. Plain and explicit:
/// meant for the lasso search on small problems, not for the packed A* of searchJoint.
/// `problem` must outlive the graph.
class TeamGraph {
 public:
  using Index = std::uint32_t;
  /// One step: the event, its cost under the robot's weights, and the state it leads to.
  struct Step {
    Event event;
    double cost = 0.0;
    Index to = 0;
  };

  explicit TeamGraph(const Problem& problem) : p_(&problem) {}

  /// The index of `s`, adding it when new.
  Index intern(const TeamState& s);
  [[nodiscard]] const TeamState& state(Index i) const { return states_[i]; }
  [[nodiscard]] std::size_t size() const { return states_.size(); }
  /// The steps out of state i, in robot order, then move/pick/drop, then region/object order.
  const std::vector<Step>& steps(Index i);
  /// Drops only in the regions r with allowed[r.index()] (empty, the default: anywhere).
  /// Set before the first call to steps().
  void restrictDrops(std::vector<bool> allowed) { dropAllowed_ = std::move(allowed); }
  /// Picks only of the objects o with movable[o.index()] (empty, the default: any object).
  /// Set before the first call to steps().
  void restrictPicks(std::vector<bool> movable) { movable_ = std::move(movable); }

 private:
  struct KeyHash {
    std::size_t operator()(const std::vector<std::uint32_t>& k) const noexcept;
  };

  const Problem* p_;
  std::vector<TeamState> states_;
  std::unordered_map<std::vector<std::uint32_t>, Index, KeyHash> index_;
  std::vector<std::vector<Step>> steps_;
  std::vector<bool> expanded_;
  std::vector<bool> dropAllowed_;
  std::vector<bool> movable_;
};

}  // namespace lockstep::core::search
