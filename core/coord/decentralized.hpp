#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "core/coord/action_world.hpp"
#include "core/coord/agent.hpp"
#include "core/coord/plan_improvement.hpp"
#include "core/coord/team.hpp"
#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"

namespace lockstep::core::coord {

/// Configuration of the decentralized planner (thesis Sections 4-5): how the agents behave
/// (AgentConfig) and how the run is bounded and traced.
struct DecentralizedOptions : AgentConfig {
  /// Stop after this many rounds (every robot has one turn per round); 0: from the map size.
  std::size_t maxRounds = 0;
  /// Receives every message on the bus as one JSON object per line (see docs), when set.
  std::function<void(const std::string&)> trace;
  /// Where the agents run: in this process on the in-process bus when empty (deterministic),
  /// else the team this makes (e.g. agents in other processes behind a message broker, see
  /// net/). Either way the executor here is the one authority that commits events.
  TeamFactory team;
  /// The improvement pass after the plan is complete (planDecentralized only; see improvePlan).
  ImproveOptions improve;
};

/// Defaults: the improved pipeline, horizon 4, seed 1, no trace, the improvement pass on.
inline DecentralizedOptions defaultDecentralizedOptions() {
  return {};
}

/// The thesis pipeline: robot plans on T', locks, per-object ordering, deadlock removal, then
/// execution by agents that talk only through a deterministic in-process message bus, with
/// cooperation. Handles the problem's disturbances (robots leaving and joining, displaced
/// objects). Deterministic: the same problem and options give the same run. A team with specs
/// that are not all co-safe gets a lasso plan (planLassoTeam). A finished co-safe plan then
/// goes through the improvement pass (improvePlan) unless `options.improve.enabled` is false
/// or `options.strictThesis` is set (the pass is beyond the thesis).
PlanResult planDecentralized(const Problem& problem,
                             const DecentralizedOptions& options = defaultDecentralizedOptions());

/// The same executor in closed loop with a world where actions take time (a physics
/// simulation): each agent starts its next event when it may, and the team hears of it when
/// the world reports it done; events are taken into the discrete state one at a time, in the
/// order they happen, so the result is a legal run. Moves the world makes a robot do to get
/// out of the way are events of the run (and count in its cost).
PlanResult runDecentralized(const Problem& problem, ActionWorld& world,
                            const DecentralizedOptions& options = defaultDecentralizedOptions());

}  // namespace lockstep::core::coord
