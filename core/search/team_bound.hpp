#pragma once

#include <optional>

#include "core/model/problem.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core::search {

/// A certified lower bound on the team optimum of Problem 1 (the cost of the cheapest run in
/// which every spec holds), computed from the initial state in microseconds to milliseconds:
/// no run of any planner costs less. Infinite when a cheap check proves that no run
/// satisfies every spec. Always an integer: rounded up when every action weight is an integer
/// (the optimum then is one too), otherwise rounded down.
/// Nothing (std::nullopt) for scenarios with disturbances: objects moved or robots joining
/// from outside the team change what the team has to do, so no bound is claimed.
std::optional<double> teamLowerBound(const Problem& problem, DistanceCache& distances);

}  // namespace lockstep::core::search
