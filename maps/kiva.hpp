#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/model/workspace.hpp"
#include "maps/diagnostic.hpp"

namespace lockstep::maps {

/// Parses a MAPD benchmark warehouse map: a line `rows cols`, the number of task endpoints, the
/// number of agents, a time limit, then the grid (`.` free, `@` shelf, `e` task endpoint, `r`
/// agent start). Endpoints are named `e0`, `e1`, ... and agent starts `park0`, `park1`, ... in
/// row-major order; the other free cells keep their default names.
core::Workspace loadKivaMap(const std::string& text, const std::string& displayName);

/// One task of a MAPD task file: carry something from one endpoint to another.
struct KivaTask {
  long long release = 0;  ///< release time step (not used by lockstep's planners)
  int pickup = 0;         ///< 0-based endpoint index
  int delivery = 0;       ///< 0-based endpoint index
};

/// Parses a MAPD task file: the task count, then lines `release pickup delivery 0 0`.
/// `endpoints` bounds the indices. Throws LoadError.
std::vector<KivaTask> loadKivaTasks(const std::filesystem::path& file, int endpoints);

/// A scenario (contract YAML) for the first `k` tasks of `tasksFile` on `mapFile`: one object
/// per task at its pickup endpoint, every agent at its parking cell, task i given to robot
/// i mod agents as a conjunct `F in(t_i, e_delivery)`. `mapRef` is how the scenario refers to
/// the map file (a path relative to where the scenario will be written).
std::string kivaScenario(const std::filesystem::path& mapFile,
                         const std::filesystem::path& tasksFile, std::size_t k,
                         const std::string& mapRef);

/// True when `text` starts like a MAPD map (`rows cols` on the first line).
bool looksLikeKiva(const std::string& text);

}  // namespace lockstep::maps
