#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/model/workspace.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps::detail {

/// The error of a cell size override on a map whose cells are its grid.
inline constexpr const char* kCellSizeOnlyForMapServer =
    "a cell size can only be chosen for ROS map_server maps; this map's cells are its grid";

/// Builds a workspace from a map mapping of `src`: a grid map (`name`, `cell_size`, `grid`,
/// `names`) or a ROS map_server map (`image`, ...; files relative to `baseDir`).
/// `cellSizeOverride` (metres) is for map_server maps only: a grid map fails with it.
core::Workspace workspaceFromYaml(const YamlSource& src, const YAML::Node& map,
                                  const std::filesystem::path& baseDir,
                                  const std::string& defaultName,
                                  std::optional<double> cellSizeOverride = std::nullopt);

}  // namespace lockstep::maps::detail
