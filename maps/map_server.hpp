#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/model/workspace.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps::detail {

/// Builds a workspace from a ROS map_server description (`image`, `resolution`, `origin`,
/// `negate`, `occupied_thresh`, `free_thresh`, `mode`) plus lockstep's `cell_size` and `name`.
/// The occupancy image (PGM or PNG, relative to `baseDir`) is cut into cells of `cell_size`
/// metres from its lower-left corner; a cell is free when every pixel in it is free. The
/// lower-left corner of the grid lies at `origin` in world coordinates. `cellSizeOverride`
/// (metres) replaces the file's `cell_size`. When no cell is free, the error names the largest
/// smaller cell size that has free cells.
core::Workspace workspaceFromMapServer(const YamlSource& src, const YAML::Node& map,
                                       const std::filesystem::path& baseDir,
                                       const std::string& defaultName,
                                       std::optional<double> cellSizeOverride = std::nullopt);

}  // namespace lockstep::maps::detail
