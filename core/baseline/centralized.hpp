#pragma once

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::baseline {

/// The exact optimum of Problem 1: A* over the joint state of the whole team
/// (see search::searchJoint); when some spec is not co-safe, the least lasso
/// (search::searchLasso). Infeasible problems end with a reason naming the robots.
PlanResult planCentralized(const Problem& problem,
                           const search::SearchOptions& options = search::defaultSearchOptions());

/// The thesis' selfish run: robots in file order, each plans its own optimal run from the
/// current state while the others idle, and carries it out before the next one starts. When
/// some spec is not co-safe: planSelfishLasso (selfish_lasso.hpp).
PlanResult planSelfish(const Problem& problem,
                       const search::SearchOptions& options = search::defaultSearchOptions());

}  // namespace lockstep::core::baseline
