#pragma once

#include <string>
#include <vector>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::testing {

/// An event as the contract prints it: names, not ids.
struct NamedEvent {
  std::string robot;
  std::string action;          ///< move, pick, drop
  std::string from, to;        ///< move
  std::string object, region;  ///< pick, drop
};

/// Result of an independent replay: legality and, per robot, whether its spec holds.
struct ReplayVerdict {
  bool legal = true;
  std::string error;
  std::vector<bool> satisfied;  ///< per robot (true for a robot that left the team)
  std::vector<bool> present;    ///< per robot: in the team at the end
  std::vector<double> robotCost;
  double cost = 0.0;
  [[nodiscard]] bool allSatisfied() const;
};

/// Replays `events` from the scenario's initial state with its own bookkeeping (by name) and
/// decides each robot's spec with holdsOnWord on the spec text as written. Shares nothing with
/// the planners beyond the scenario's names, costs and the LTL parser. Disturbances apply when
/// their event counts are reached; a joining robot's spec is decided from the moment it joins.
ReplayVerdict checkReplay(const core::Problem& problem, const std::vector<NamedEvent>& events);

/// GoogleTest expectations that a planner's run replays legally (checkReplay), satisfies every
/// spec that must hold, and costs what the planner says, in total and per robot.
void expectValidRun(const core::Problem& problem, const core::PlanResult& result);

/// The events of a plan, by name.
std::vector<NamedEvent> toNamed(const core::Problem& problem,
                                const std::vector<core::Event>& events);

}  // namespace lockstep::testing
