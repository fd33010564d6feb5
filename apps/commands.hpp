#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/coord/decentralized.hpp"
#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/search/joint_search.hpp"
#include "physics/closed_loop.hpp"
#include "physics/follower.hpp"

namespace lockstep::apps {

/// Whether `name` is one of the planners: decentralized, centralized, selfish.
bool isPlanner(const std::string& name);
/// Why `planner` cannot take `problem` (only the decentralized planner handles disturbances),
/// or an empty string.
std::string plannerRefusal(const core::Problem& problem, const std::string& planner);
/// Runs the named planner (`search` bounds centralized and selfish).
core::PlanResult runPlanner(const core::Problem& problem, const std::string& planner,
                            const core::search::SearchOptions& search,
                            const core::coord::DecentralizedOptions& decentralized);

/// A run on the Box2D world: the decentralized planner in closed loop with it (unless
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
PhysicalRun runPhysical(const core::Problem& problem, const std::string& planner,
                        const core::coord::DecentralizedOptions& decentralized,
                        const physics::SimulationDef& def, bool openLoop,
                        const physics::TrafficDef& traffic = physics::defaultTrafficDef());

/// `lockstep map info FILE` and `lockstep map show FILE --out PNG`.
int runMap(const std::vector<std::string>& args);
/// `lockstep generate --map FILE --robots N --objects K [--mix] --seed S [--out FILE]`.
int runGenerate(const std::vector<std::string>& args);
/// `lockstep import-kiva MAP TASKS [--tasks K] [--out FILE]`.
int runImportKiva(const std::vector<std::string>& args);
/// `lockstep render SCENARIO --out DIR [--video FILE.mp4] [--figures] ...`.
int runRender(const std::vector<std::string>& args);
/// `lockstep simulate SCENARIO --out DIR [--planner ...]`.
int runSimulate(const std::vector<std::string>& args);

extern const char* const kMapHelp;
extern const char* const kGenerateHelp;
extern const char* const kImportKivaHelp;
extern const char* const kRenderHelp;
extern const char* const kSimulateHelp;

/// The whole of `s` as a decimal integer, or nullopt.
std::optional<long long> parseInt(std::string_view s);

/// Prints "lockstep: error: MSG" and the help text; returns exit status 2.
int usageError(const std::string& msg, const char* help);

}  // namespace lockstep::apps
