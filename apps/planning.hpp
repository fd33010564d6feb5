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
#include "physics/lasso_run.hpp"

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

/// The scenario `file` loaded for `planner` (plan_command.cpp): specs in full LTL (every
/// planner plans lasso plans) unless `strict` (--strict-thesis) is given, which keeps the
/// thesis' co-safety error. Throws maps::LoadError.
core::Problem loadForPlanner(const std::string& file, const Planner& planner, bool strict);

/// Whether every robot's spec is co-safe (the plan is a finite run, not a lasso).
bool allCoSafe(const core::Problem& problem);

/// core::splitTeam for a co-safe team; a team with a spec that is not co-safe is planned
/// whole (the split's checks are co-safe ones; a lasso plan takes the whole team).
core::TeamSplit splitForPlanning(const core::Problem& problem);

/// Plans the team of `split.planned(problem)` (the robots whose specs can hold, see
/// core::splitTeam) with `planner`; the result is for the whole `problem` (core::widenResult).
/// With nobody left to plan, the result has no events.
core::PlanResult planTeam(const core::Problem& problem, const core::TeamSplit& split,
                          const Planner& planner, const PlannerOptions& options);

/// A run on the Box2D world: a closed-loop planner's agents in closed loop with it (unless
/// `openLoop`), other planners' plans carried out by dependencies. A closed loop that ends
/// blocked or deadlocked is followed by the open-loop run of the discrete plan; the result is
/// that one when it finishes (see fallbackFrom).
///
/// A team with a spec that is not co-safe is planned first (a lasso plan, any planner), and
/// its prefix and `cycles` laps of its cycle (physics::unrollLasso) are carried out in closed
/// loop (physics::runLassoClosedLoop: standoffs resolved, the specs' safety parts kept), or by
/// dependencies with `openLoop`; a closed loop that does not finish falls back as above.
struct PhysicalRun {
  core::PlanResult plan;  ///< closed loop: the run as it happened; else the discrete plan
  physics::SimulationResult simulation;
  bool closedLoop = false;
  /// When the closed loop did not finish and the planned run carried out by dependencies did:
  /// why the closed loop stopped (the run is then the open-loop one).
  std::string fallbackFrom;
  /// A lasso plan's: what was carried out (plan.events and the laps of plan.cycle).
  physics::LassoSchedule schedule;
  /// A lasso plan's: per event of simulation.events, its lap (0 in the prefix, see lapsOf).
  std::vector<std::uint32_t> laps;
};
PhysicalRun runPhysical(const core::Problem& problem, const Planner& planner,
                        const core::coord::DecentralizedOptions& decentralized,
                        const physics::SimulationDef& def, bool openLoop,
                        const physics::TrafficDef& traffic = physics::defaultTrafficDef(),
                        std::size_t cycles = physics::kDefaultCycles);

/// The physical run scored as a plan: its events in effect order and their cost, satisfied
/// only when the run ended with every spec held (closed loop) or carried out a satisfying plan
/// to the end; `reason` says why not. For a lasso plan: `events` are the prefix and the laps
/// as carried out (`cost` theirs), `cycle`/`cycleCost` the plan's cycle (one lap), satisfied
/// when the plan is and every scheduled event took effect.
core::PlanResult scorePhysical(const core::Problem& problem, const PhysicalRun& run);

}  // namespace lockstep::apps
