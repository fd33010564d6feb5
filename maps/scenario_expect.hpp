#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "maps/diagnostic.hpp"

namespace lockstep::maps {

/// `expect: physics:` of a scenario: the scenario run on Box2D in closed loop, and what that
/// run must do.
struct PhysicsExpect {
  std::optional<double> maxTimeSeconds;  ///< simulated seconds, at most
  std::optional<double> minSeparationM;  ///< metres between robot centres, at least
  /// The golden run (physics::recordRun text), resolved against the scenario's folder; empty
  /// when none is named.
  std::filesystem::path record;
  double toleranceM = 0.001;  ///< metres: how far poses may stray from the record
};

/// `expect: robots: NAME:` of a scenario: one robot's costs (as `cost:` and `cycle_cost:`).
struct RobotExpect {
  std::string robot;                              ///< its name, one of the scenario's robots
  std::optional<double> cost, costMax;            ///< its prefix cost, exactly / at most
  std::optional<double> cycleCost, cycleCostMax;  ///< one lap of the cycle, exactly / at most
};

/// The `expect:` block of a scenario (a compatible extension of the scenario format, see
/// docs/scenario-format.md): what `lockstep check` requires of the scenario's run. Every field
/// left out is not checked.
struct ScenarioExpect {
  std::optional<std::string> planner;  ///< the planner to run; nullopt: the default planner
  std::optional<bool> satisfied;       ///< every spec holds at the end of the run
  std::optional<double> cost;          ///< the team cost, exactly
  std::optional<double> costMax;       ///< the team cost, at most
  /// The team cost of one lap of a lasso plan's cycle (0 for a plan without one), exactly /
  /// at most.
  std::optional<double> cycleCost, cycleCostMax;
  std::vector<RobotExpect> robots;  ///< per robot named under `robots:`, in file order
  std::optional<PhysicsExpect> physics;
};

/// Reads the `expect:` block of the scenario file `file`; nothing when the file has no
/// top-level `expect:` key (a map file, a scenario without expectations). Only the block is
/// checked here (the scenario itself is loadScenario's). `planners` are the planner names
/// `planner:` may take. Throws LoadError at the offending value (FILE:LINE:COLUMN) for a bad
/// block, and for a file that cannot be read or is not a YAML mapping.
std::optional<ScenarioExpect> loadExpect(const std::filesystem::path& file,
                                         std::span<const std::string_view> planners);

/// The same from text in memory; `displayName` appears in errors, a relative `record` is
/// resolved against `baseDir`.
std::optional<ScenarioExpect> loadExpectFromString(const std::string& text,
                                                   const std::string& displayName,
                                                   const std::filesystem::path& baseDir,
                                                   std::span<const std::string_view> planners);

}  // namespace lockstep::maps
