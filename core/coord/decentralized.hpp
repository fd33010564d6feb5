#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::coord {

/// Configuration of the decentralized planner (thesis Sections 4-5).
struct DecentralizedOptions {
  /// Reproduce the thesis: a robot whose spec holds shuts down and stops helping, initial
  /// states are not locked, and a helper stops trying hand-over regions as soon as the team
  /// cost rises. Off by default: satisfied robots keep helping (Example 2 reaches 8, not 9).
  bool strictThesis = false;
  bool helping = true;              ///< cooperation (Alg. 5)
  std::size_t horizon = 4;          ///< Alg. 2 horizon (requests ordered at a time)
  std::uint64_t seed = 1;           ///< Alg. 1's choice of the object to lock
  std::size_t helpCandidates = 32;  ///< hand-over regions a helper tries (Alg. 5 iteration limit)
  /// Stop after this many rounds (every robot has one turn per round); 0: from the map size.
  std::size_t maxRounds = 0;
  /// Bounds of each agent's model-checking searches.
  search::SearchOptions search = [] {
    search::SearchOptions o;
    o.maxStates = 2'000'000;
    return o;
  }();
  /// Receives every message on the bus as one JSON object per line (see docs), when set.
  std::function<void(const std::string&)> trace;
};

/// Defaults: the improved pipeline, horizon 4, seed 1, no trace.
inline DecentralizedOptions defaultDecentralizedOptions() {
  return {};
}

/// The thesis pipeline: robot plans on T', locks, per-object ordering, deadlock removal, then
/// execution by agents that talk only through a deterministic in-process message bus, with
/// cooperation. Handles the problem's disturbances (robots leaving and joining, displaced
/// objects). Deterministic: the same problem and options give the same run.
PlanResult planDecentralized(const Problem& problem,
                             const DecentralizedOptions& options = defaultDecentralizedOptions());

}  // namespace lockstep::core::coord
