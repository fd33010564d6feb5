#pragma once

#include <yaml-cpp/yaml.h>

#include "core/model/problem.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps::detail {

/// Reads the scenario's optional `physics:` mapping of `root` over the defaults of
/// core::PhysicsParams and checks every value, given or default, against the rules of the
/// `physics:` block (docs/scenario-format.md): each one a finite number within its range, and
/// both radii fitting a cell of `cellSizeM` metres with the lane margin
/// (core::kCellMarginFraction). Throws LoadError at the offending value, or at `mapNode` when
/// a default radius does not fit the map's cells.
core::PhysicsParams readPhysics(const YamlSource& src, const YAML::Node& root,
                                const YAML::Node& mapNode, double cellSizeM);

}  // namespace lockstep::maps::detail
