#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/search/joint_search.hpp"
#include "core/search/key_layout.hpp"

namespace lockstep::core::search {

/// The objects a search may move, in index order: SearchTask::movable and whatever an active
/// robot carries at the start, or every object when the task does not restrict them.
std::vector<std::size_t> movableObjects(const Problem& problem, const SearchTask& task);

/// What generating successors needs to know of a search task, gathered once per search. The
/// movers point into this object's own tables: it may be moved, not copied.
struct TaskTables {
  /// What one tracked robot's spec mentions.
  struct Tracked {
    RobotId robot;
    std::vector<std::uint8_t> atRegion;   ///< per region: the spec mentions at(region)
    std::vector<std::uint8_t> objectUse;  ///< per object: the spec mentions it
  };

  /// What expanding needs of one active robot.
  struct Mover {
    std::size_t robot = 0;  ///< index in the problem
    Field pos, carry;       ///< its region and carried-object fields
    int tracked = -1;       ///< its index in `tracked`, or -1
    /// Per region: its spec mentions at(region); null when it mentions no region.
    const std::uint8_t* atRegion = nullptr;
    const std::uint8_t* avoid = nullptr;        ///< per region: it may not enter; null: none
    double move = 0.0, pick = 0.0, drop = 0.0;  ///< its action costs
  };

  TaskTables() = default;
  /// The tables of `task` on `problem`, where `dfas[t]` is the automaton (over `store`) of
  /// tracked robot t and `layout` places the active robots' fields.
  TaskTables(const Problem& problem, const ltl::FormulaStore& store, const SearchTask& task,
             const std::vector<const ltl::Dfa*>& dfas, const KeyLayout& layout);
  TaskTables(TaskTables&&) = default;
  TaskTables& operator=(TaskTables&&) = default;
  TaskTables(const TaskTables&) = delete;
  TaskTables& operator=(const TaskTables&) = delete;

  std::vector<Tracked> tracked;             ///< per tracked robot
  std::vector<Mover> movers;                ///< per active robot
  std::vector<std::uint8_t> objectTracked;  ///< per object: some tracked spec mentions it
  /// Per active robot, per region: SearchTask::avoid forbids it (empty when it forbids none).
  std::vector<std::vector<std::uint8_t>> avoid;
};

}  // namespace lockstep::core::search
