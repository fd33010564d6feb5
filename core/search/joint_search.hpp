#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::search {

/// Tuning of the joint-state search.
struct SearchOptions {
  /// Stop (status LimitReached) once this many joint states are stored.
  std::size_t maxStates = 10'000'000;
  /// A* with the admissible heuristic (true) or plain Dijkstra (false); both are exact.
  bool useHeuristic = true;
  /// Explore one order of the robots' independent actions (a partial-order reduction, see
  /// core/search/action_order.hpp; exact too) instead of every interleaving.
  bool reduceOrders = true;
  /// Stop (status LimitReached) once the search holds more than this many bytes (state table,
  /// hash index and open list); 0: no bound.
  std::size_t maxBytes = 0;
  /// Stop (status LimitReached) at this time; the default never comes.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Default options: 10 million states, heuristic on.
inline SearchOptions defaultSearchOptions() {
  return {};
}

enum class SearchStatus {
  Found,         ///< an optimal run was found
  Exhausted,     ///< every reachable joint state was explored: no run exists
  LimitReached,  ///< stopped at SearchOptions::maxStates
  Unsupported,   ///< the joint state does not fit the packed representation
};

/// Counters of one search.
struct SearchStats {
  std::size_t expanded = 0;   ///< states taken off the open list and expanded
  std::size_t generated = 0;  ///< successors generated (including duplicates)
  std::size_t stored = 0;     ///< distinct joint states stored
  std::size_t bytes = 0;      ///< bytes held by the state table, hash index and open list
  std::size_t keyBits = 0;    ///< bits of one packed joint state
  double seconds = 0.0;       ///< wall time of the search
};

/// What to search: who may act, whose specs must hold, from where.
struct SearchTask {
  TeamState start;
  std::vector<RobotId> active;            ///< robots that may act; the others stay idle
  std::vector<RobotId> tracked;           ///< robots whose specs must all be accepted
  std::vector<ltl::Dfa::State> dfaStart;  ///< per tracked robot: its state after `start`'s letter
  /// When non-empty, only these objects (and any an active robot carries at the start) may be
  /// picked up; the others stay where they are and are not part of the packed state.
  std::vector<ObjectId> movable;
  /// Use `movable` even when it is empty (no object may be picked up).
  bool restrictObjects = false;
  /// Shared distance tables (must outlive the call); a private cache when null.
  DistanceCache* distances = nullptr;
  /// Regions a robot may not enter in this search (e.g. where another robot stands in its
  /// way); distances stay those of the whole map, so the heuristic stays admissible.
  std::vector<std::pair<RobotId, RegionId>> avoid;
};

struct SearchResult {
  SearchStatus status = SearchStatus::Exhausted;
  std::vector<Event> events;  ///< the optimal run, in effect order (when Found)
  double cost = 0.0;
  SearchStats stats;
  std::string reason;  ///< why no run was found (when not Found)
};

/// Exact minimum-cost run by A* over packed joint states (robot regions, carried objects,
/// object places, one automaton state per tracked robot), one robot acting per step. States are
/// generated on the fly; nothing is enumerated up front. `dfas[i]` is robot i's automaton over
/// `store`; both are extended lazily during the search.
SearchResult searchJoint(const Problem& problem, ltl::FormulaStore& store,
                         std::vector<ltl::Dfa>& dfas, const SearchTask& task,
                         const SearchOptions& options = defaultSearchOptions());

/// searchJoint for one tracked robot whose automaton is `dfa` (over `store`), which need not
/// be the automaton of its scenario spec: agents search for their current task this way.
SearchResult searchRobot(const Problem& problem, ltl::FormulaStore& store, ltl::Dfa& dfa,
                         const SearchTask& task,
                         const SearchOptions& options = defaultSearchOptions());

}  // namespace lockstep::core::search
