#pragma once

#include <optional>
#include <string>

#include "core/model/problem.hpp"
#include "physics/follower.hpp"

namespace lockstep::physics {

/// A physical run as text, for regression tests of users' own: a header line, one line per
/// event (`event K T ROBOT ACTION ...`) and one per body and sample (`pose T KIND NAME X Y
/// HOLDER`, HOLDER `-` when none). Stable across runs of the same binary.
std::string recordRun(const core::Problem& problem, const SimulationResult& run);

/// The first difference between a recorded run and a new one: events must be equal (same
/// robots, actions, regions, objects, times within 1e-6 s) and poses within `toleranceMetres`.
/// Nothing when they match; a sentence naming the line otherwise.
std::optional<std::string> compareRuns(const std::string& recorded, const std::string& now,
                                       double toleranceMetres);

}  // namespace lockstep::physics
