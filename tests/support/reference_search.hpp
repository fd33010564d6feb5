#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::testing {

/// Outcome of the reference search.
enum class ReferenceStatus {
  Optimal,       ///< `cost` is the optimal team cost, `events` a run that reaches it
  Infeasible,    ///< every reachable team state was explored: no run satisfies every spec
  TooLarge,      ///< stopped at ReferenceOptions::maxStates or its deadline
  Unsupported,   ///< disturbances or robots that join later (the reference plans none of them)
  Inconsistent,  ///< the witness failed the independent replay (a bug of the reference itself)
};

/// Bounds of the reference search.
struct ReferenceOptions {
  std::size_t maxStates = 200'000;  ///< distinct team states stored before giving up
  /// Gives up (TooLarge) at this time: the oracle of a time-boxed campaign must leave the
  /// planners their share of the budget.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Result of referenceOptimum.
struct ReferenceResult {
  ReferenceStatus status = ReferenceStatus::Infeasible;
  double cost = 0.0;               ///< team cost (when Optimal)
  std::vector<NamedEvent> events;  ///< an optimal run, by name (when Optimal)
  std::size_t states = 0;          ///< distinct team states stored
  std::string detail;              ///< why, when Inconsistent
};

/// The optimum of Problem 1 by plain Dijkstra over team states: every robot's region and load,
/// every object's place, and per robot the progression of its spec (as written, parsed by the
/// LTL parser) over the letters seen so far, one event per step, no pruning and no heuristic.
/// A spec holds at a state when its progressed formula holds on the state's letter repeated
/// forever (the contract's good-prefix semantics). Shares nothing with the planners beyond the
/// problem's names, costs and the parser; the witness it returns is checked with checkReplay.
ReferenceResult referenceOptimum(const core::Problem& problem,
                                 const ReferenceOptions& options = {});

/// Printable name of a status, e.g. "optimal".
const char* statusName(ReferenceStatus s);

}  // namespace lockstep::testing
