#pragma once

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::baseline {

/// The selfish baseline for a team whose specs are not all co-safe (planSelfish calls it): in
/// file order, each robot plans its own lasso alone (plan::planRobotLasso over the objects its
/// spec names) from where the earlier robots' prefixes left the team, ignoring what the others'
/// specs need, and carries out its prefix before the next one plans. The team's cycle is each
/// robot's cycle in turn. The result is scored as it is (plan::scoreLasso): a robot whose
/// objects a later prefix moved, or whose spec another's moves broke, makes it unsatisfied,
/// with the reason.
PlanResult planSelfishLasso(const Problem& problem, const search::SearchOptions& options);

}  // namespace lockstep::core::baseline
