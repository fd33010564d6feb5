#pragma once

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"

namespace lockstep::core::plan {

/// Scores a lasso plan (`result.events` the prefix, `result.cycle` repeated forever after it)
/// of a problem without disturbances: sets `lasso`, the prefix's cost and robotCost, the
/// cycle's cycleCost and robotCycleCost, robotPresent, and robotSatisfied/satisfied from the
/// generalized Büchi automaton of each robot's spec run on its infinite word (its letters in
/// every team state of the lasso). Events that do not replay, or a cycle that does not bring
/// the team back exactly to the state the prefix ends in, leave every robot unsatisfied; the
/// reason says so, or names the robots whose specs fail. A reason already set is kept in front.
void scoreLasso(const Problem& p, PlanResult& result);

}  // namespace lockstep::core::plan
