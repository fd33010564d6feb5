#pragma once

#include <filesystem>
#include <string>

#include "core/model/workspace.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps::detail {

/// Builds a workspace from a map mapping of `src`: a grid map (`name`, `cell_size`, `grid`,
/// `names`) or a ROS map_server map (`image`, ...; files relative to `baseDir`).
core::Workspace workspaceFromYaml(const YamlSource& src, const YAML::Node& map,
                                  const std::filesystem::path& baseDir,
                                  const std::string& defaultName);

}  // namespace lockstep::maps::detail
