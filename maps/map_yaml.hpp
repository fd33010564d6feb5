#pragma once

#include <string>

#include "core/model/workspace.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps::detail {

/// Builds a workspace from a map mapping (`name`, `cell_size`, `grid`, `names`) of `src`.
core::Workspace workspaceFromYaml(const YamlSource& src, const YAML::Node& map,
                                  const std::string& defaultName);

}  // namespace lockstep::maps::detail
