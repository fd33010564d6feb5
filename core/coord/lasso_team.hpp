#pragma once

#include "core/coord/decentralized.hpp"
#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"

namespace lockstep::core::coord {

/// The decentralized planner for a team whose specs are not all co-safe (planDecentralized
/// calls it): a lasso plan, the thesis' pipeline applied to the prefix and to the cycle.
///
/// Every robot plans its own lasso over its own product (its regions x the objects it handles
/// x the Büchi automaton of its spec, plan::planRobotLasso), so its safety parts constrain
/// every step of its prefix and of its cycle. A spec's invariants over object places
/// (conjuncts `G p` with p over in(o, R) atoms only, e.g. `G !in(o1, p7)`, `G in(o2, shelf)`)
/// are what another robot could break: every robot that moves one of those objects plans
/// with them as part of its own spec (the locks' idea for the whole infinite run). Robots whose
/// specs move the same object otherwise (two shuttles of one tote) cannot order their laps
/// alone: they form a group whose lasso is planned jointly (search::searchLasso), so one may
/// bring back what the other needs in the cycle. A robot (or group) with no lasso of its own
/// asks for help: it is planned jointly with another part, the first in team order for which
/// that joint lasso exists (e.g. another robot carries an object it may not carry through a
/// region); on large maps that joint search is bounded and may not find one. Not with
/// `helping` off (--no-help). Co-safe robots whose
/// objects no other spec names are planned and executed by the thesis executor (planDecentralized),
/// as today.
///
/// The team's prefix is the executor's run, then each robot's (or group's) prefix; the team's
/// cycle is each robot's (group's) cycle in turn. Regions hold any number of robots and the
/// parts move disjoint objects, so every lap replays in this order, closes (each part brings
/// its own robots and objects back) and cannot deadlock; plan::scoreLasso checks the result.
/// Not for problems with disturbances, nor with strictThesis (the thesis has no such specs):
/// those end unsatisfied with the reason.
PlanResult planLassoTeam(const Problem& problem, const DecentralizedOptions& options);

}  // namespace lockstep::core::coord
