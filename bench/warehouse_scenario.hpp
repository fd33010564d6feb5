#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "core/model/problem.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::bench {

/// A generated team with mixed specs (`lockstep generate --mix`) on the MovingAI map `mapFile`
/// of data/movingai, e.g. "warehouse-10-20-10-2-1.map".
inline core::Problem warehouseScenario(const std::string& mapFile, std::size_t robots,
                                       std::size_t objects, std::uint64_t seed) {
  const std::filesystem::path map = std::filesystem::path(LOCKSTEP_DATA_DIR) / "movingai" / mapFile;
  const core::Workspace ws = maps::loadMap(map);
  maps::GenerateOptions g;
  g.robots = robots;
  g.objects = objects;
  g.mix = true;
  g.seed = seed;
  const std::string text = maps::generateScenario(ws, map.string(), g);
  return maps::loadScenarioFromString(text, "warehouse-bench.yaml", map.parent_path());
}

}  // namespace lockstep::bench
