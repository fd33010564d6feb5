#pragma once

#include <cstdint>
#include <string>

#include "core/model/workspace.hpp"

namespace lockstep::maps {

/// What `generateScenario` makes.
struct GenerateOptions {
  std::size_t robots = 2;
  std::size_t objects = 2;
  bool mix = false;        ///< mix delivery, sequencing and until specs (else deliveries only)
  std::uint64_t seed = 0;  ///< same seed, same map, same options: same scenario
};

/// Default options: 2 robots, 2 objects, deliveries, seed 0.
inline GenerateOptions defaultGenerateOptions() {
  return {};
}

/// A random scenario in the contract format on `ws`, which the scenario refers to as `mapRef`.
/// Robots and objects start in the largest connected component (distinct cells while there are
/// enough); object j is the task of robot j mod robots; a robot without an object must visit a
/// region. With `mix`, tasks are `F in(o, R)`, `F (in(o, R) & F at(A))` or
/// `!in(o, A) U in(o, R)`. Deterministic for a given seed on every platform.
std::string generateScenario(const core::Workspace& ws, const std::string& mapRef,
                             const GenerateOptions& options = defaultGenerateOptions());

}  // namespace lockstep::maps
