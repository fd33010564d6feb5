#pragma once

#include <filesystem>
#include <string>

#include "core/model/problem.hpp"
#include "maps/diagnostic.hpp"

namespace lockstep::maps {

/// What the loader accepts beyond the contract.
struct LoadOptions {
  /// Specs in full LTL without next (G, R, W, ...), planned as lassos: see
  /// docs/scenario-format.md. False: only co-safe specs, as the contract says.
  bool fullLtl = false;
};

/// Loads a scenario file of the contract format (`name`, `map`, `robots`, `objects`,
/// `physics`). `map:` is an inline map mapping or a path relative to the scenario file (a
/// lockstep grid YAML or a MovingAI map). Specs are compiled to normal-form formulas.
/// Throws LoadError with `FILE:LINE:COLUMN` of the first problem found (for a spec, the column
/// of the offending token inside the spec string).
core::Problem loadScenario(const std::filesystem::path& file, LoadOptions options = {});

/// The same from text in memory. `displayName` appears in errors; relative map paths are
/// resolved against `baseDir`.
core::Problem loadScenarioFromString(const std::string& text, const std::string& displayName,
                                     const std::filesystem::path& baseDir,
                                     LoadOptions options = {});

}  // namespace lockstep::maps
