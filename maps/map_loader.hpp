#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/model/workspace.hpp"
#include "maps/diagnostic.hpp"

namespace lockstep::maps {

/// Loads a map file, recognising the format by content: a lockstep grid YAML (`grid`, `names`,
/// `cell_size`), a ROS map_server YAML (`image`, `resolution`, ...), a MovingAI benchmark map
/// (`type octile` header) or a MAPD warehouse map (`rows cols` first line).
/// Throws LoadError with the file, line and column. `cellSize` (metres), when given, replaces
/// the `cell_size` of a ROS map_server map (the image is cut into cells of that size); other
/// formats fail with it (their cells are those of their grid).
core::Workspace loadMap(const std::filesystem::path& file,
                        std::optional<double> cellSize = std::nullopt);

/// Parses map text already in memory; `displayName` is used in errors and as default name.
core::Workspace loadMapFromString(const std::string& text, const std::string& displayName,
                                  std::optional<double> cellSize = std::nullopt);

/// Parses a MovingAI `.map` (`type octile`, `height H`, `width W`, `map`, then H rows of W
/// characters; `.` and `G` free, everything else blocked) with unit cells.
core::Workspace loadMovingAi(const std::string& text, const std::string& displayName);

}  // namespace lockstep::maps
