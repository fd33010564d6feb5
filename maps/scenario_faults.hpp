#pragma once

#include <yaml-cpp/yaml.h>

#include "core/model/problem.hpp"
#include "maps/yaml_source.hpp"

namespace lockstep::maps::detail {

/// Whether a `disturbances:` entry is a physical fault (it has a `time:` key rather than
/// `after:`).
bool isFault(const YAML::Node& entry);

/// Reads a physical fault of `disturbances:` (docs/scenario-format.md):
/// `{time: T, stall: ROBOT}`, `{time: T, slip: ROBOT}` or
/// `{time: T, push: ROBOT, impulse: [X, Y]}`; T in simulated seconds (finite, 0 or more),
/// the impulse in N s (finite, at most WorldDef's robot mass times 10 m/s). Robots are
/// looked up in `p`. Throws LoadError at the offending value.
core::Fault readFault(const YamlSource& src, const YAML::Node& entry, const core::Problem& p);

}  // namespace lockstep::maps::detail
