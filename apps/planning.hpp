#pragma once

#include <span>
#include <string>
#include <string_view>

#include "apps/options.hpp"
#include "core/coord/decentralized.hpp"
#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/model/team_split.hpp"
#include "core/search/joint_search.hpp"
#include "physics/closed_loop.hpp"
#include "physics/follower.hpp"

namespace lockstep::apps {

/// What a planner is run with; each planner reads the part that concerns it.
struct PlannerOptions {
  core::search::SearchOptions search = core::search::defaultSearchOptions();  ///< exact searches
  core::coord::DecentralizedOptions decentralized = core::coord::defaultDecentralizedOptions();
};

/// One planner of `--planner NAME`.
struct Planner {
  std::string_view name;
  std::string_view description;  ///< one line, for help texts
  bool handlesDisturbances;      ///< takes scenarios with `disturbances`
  /// Its agents can run in closed loop with the Box2D world (`simulate`, `render`); the other
  /// planners' plans are carried out by dependencies.
  bool closedLoop;
  core::PlanResult (*run)(const core::Problem& problem, const PlannerOptions& options);
};

/// Every planner, the default (decentralized) first. Static lifetime.
std::span<const Planner> planners();
/// The planner used without `--planner`.
const Planner& defaultPlanner();
/// The planner called `name`, or nullptr.
const Planner* findPlanner(std::string_view name);
/// The names of every planner for messages: "decentralized, centralized or selfish".
std::string plannerNames();

/// The `--planner NAME` option: sets `target` (which must outlive the parse) or fails with
/// "unknown planner 'NAME' (expected ...)" listing every planner.
Option plannerOption(const Planner*& target);

/// Why `planner` cannot take `problem` (disturbances need a planner that handles them), or an
/// empty string.
std::string plannerRefusal(const core::Problem& problem, const Planner& planner);

/// Plans the team of `split.planned(problem)` (the robots whose specs can hold, see
/// core::splitTeam) with `planner`; the result is for the whole `problem` (core::widenResult).
/// With nobody left to plan, the result has no events.
core::PlanResult planTeam(const core::Problem& problem, const core::TeamSplit& split,
                          const Planner& planner, const PlannerOptions& options);

/// A run on the Box2D world: a closed-loop planner's agents in closed loop with it (unless
/// `openLoop`), other planners' plans carried out by dependencies. A closed loop that ends
/// blocked or deadlocked is followed by the open-loop run of the discrete plan; the result is
/// that one when it finishes (see fallbackFrom).
struct PhysicalRun {
  core::PlanResult plan;  ///< closed loop: the run as it happened; else the discrete plan
  physics::SimulationResult simulation;
  bool closedLoop = false;
  /// When the closed loop did not finish and the planned run carried out by dependencies did:
  /// why the closed loop stopped (the run is then the open-loop one).
  std::string fallbackFrom;
};
PhysicalRun runPhysical(const core::Problem& problem, const Planner& planner,
                        const core::coord::DecentralizedOptions& decentralized,
                        const physics::SimulationDef& def, bool openLoop,
                        const physics::TrafficDef& traffic = physics::defaultTrafficDef());

/// The physical run scored as a plan: its events in effect order and their cost, satisfied
/// only when the run ended with every spec held (closed loop) or carried out a satisfying plan
/// to the end; `reason` says why not.
core::PlanResult scorePhysical(const core::Problem& problem, const PhysicalRun& run);

}  // namespace lockstep::apps
