#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::plan {

/// Bounds of one robot's lasso search (planRobotLasso).
struct RobotLassoOptions {
  std::size_t maxStates = 4'000'000;  ///< product and lap states stored, together
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// Distances over a workspace equal to the problem's (shared by several searches); null: the
  /// search keeps its own.
  DistanceCache* distances = nullptr;
  /// Per object of the problem: whether the robot may pick it (empty: every object).
  std::vector<bool> movable;
};

/// One robot's lasso: `prefix` from its start, then `cycle` repeated forever (empty: it stays).
struct RobotLasso {
  search::SearchStatus status = search::SearchStatus::Exhausted;
  std::vector<Event> prefix;
  std::vector<Event> cycle;
  double prefixCost = 0.0;   ///< cost of `prefix`
  double cycleCost = 0.0;    ///< cost of one lap of `cycle`
  std::size_t expanded = 0;  ///< product and lap states expanded
  std::size_t stored = 0;    ///< product and lap states stored
  std::string reason;        ///< when not Found
};

/// A lasso of robot 0 of `problem`, a part with one robot and the objects it handles
/// (SubProblem), over its own product: its region graph x the places of its objects x the
/// generalized Büchi automaton of its spec, with a zero-cost step where it does not act.
///
/// The robot drops objects only in the regions its spec names in in(o, R) atoms and where it
/// and its objects start: the product stays (regions x a few places per object), whatever the
/// map's size.
/// First the least prefix to a state where staying forever satisfies the spec (cycle cost 0:
/// optimal), found by Dijkstra. Otherwise an A* over laps (per lap: where it started, the
/// product state now, the acceptance sets seen) from every product state in which the robot
/// stands in a region its spec names or an object may lie (every lap that changes the robot's
/// letter passes one), the bound being the walk back to the lap's start after the largest
/// errand that brings an object back to its place there: the least lap through
/// such a state, which is then started at its state of least prefix cost. Exact for the cycle
/// cost up to the drop restriction; the prefix is the least one to the lap found.
RobotLasso planRobotLasso(const Problem& problem, const RobotLassoOptions& options = {});

}  // namespace lockstep::core::plan
