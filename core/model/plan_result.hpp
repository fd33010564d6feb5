#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/run.hpp"

namespace lockstep::core {

/// What every planner returns: the run, its cost per robot, and why it failed if it did.
struct PlanResult {
  std::string planner;               ///< "centralized", "selfish", ...
  bool satisfied = false;            ///< every spec holds at the end of `events`
  std::vector<Event> events;         ///< in effect order; replays legally from the start state
  double cost = 0.0;                 ///< team cost of `events`
  std::vector<double> robotCost;     ///< per robot
  std::vector<bool> robotSatisfied;  ///< per robot
  std::vector<bool> robotPresent;    ///< per robot: still in the team at the end
  std::string reason;                ///< when !satisfied: names robots/objects and why
  /// Changes during the run that the scenario did not list, each with the event count it took
  /// effect at: what the executor noticed in a physical world (a stalled robot, a load that
  /// slipped off) and robots that left because their specs could no longer hold (Leave). A
  /// replay of `events` needs them: see withNoticed().
  std::vector<Disturbance> noticed;
  std::vector<RegionId> blocked;  ///< regions closed by stalled robots, in the order closed
  /// Per robot (may be empty): why its spec cannot hold, for a robot left out of the team.
  std::vector<std::string> robotReason;
  /// Per robot (decentralized only; may be empty): how its plans were made when not all by
  /// the exact search of its transition system: "subsets" (a batch of deliveries ordered by
  /// dynamic programming, as cheap as the search) or "heuristic" (ordered by a heuristic,
  /// not proven cheapest); empty when every plan was searched.
  std::vector<std::string> robotPlanOrder;
  /// True for a lasso plan (some spec is not co-safe): `events` is the prefix, `cycle` is
  /// repeated forever after it and brings the team back exactly to the state the prefix ends
  /// in (empty: the team stays there), and `satisfied` means every spec holds on the infinite
  /// run. `cost`/`robotCost` are the prefix's.
  bool lasso = false;
  std::vector<Event> cycle;
  double cycleCost = 0.0;              ///< team cost of one lap of `cycle`
  std::vector<double> robotCycleCost;  ///< per robot, one lap
  std::size_t statesExpanded = 0;      ///< search effort, summed over all searches
  std::size_t statesStored = 0;
  double seconds = 0.0;  ///< planning wall time
  /// A certified lower bound on the team optimum (search::teamLowerBound), when one was
  /// computed; infinite when no run can satisfy every spec.
  std::optional<double> lowerBound;
};

/// Fills cost, robotCost, robotSatisfied and satisfied from a replay of `result.events`.
void scoreRun(const Problem& p, PlanResult& result);

}  // namespace lockstep::core
