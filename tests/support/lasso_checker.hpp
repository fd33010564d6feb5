#pragma once

#include <string>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"

namespace lockstep::testing {

/// Replays a lasso plan independently of the planners' automata: every event of the prefix and
/// of the cycle is legal (applyEvent), the cycle brings the team back exactly to the state the
/// prefix ends in (regions, carried objects, object places), the costs add up, and every
/// robot's spec, parsed again from its text, holds on its infinite word (lasso_eval.hpp) with
/// atoms read directly from the team states. Returns an empty string when all hold, else the
/// first failure.
std::string checkLasso(const core::Problem& p, const core::PlanResult& plan);

}  // namespace lockstep::testing
