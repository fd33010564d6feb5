#include "core/baseline/centralized.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>

#include "core/baseline/selfish_lasso.hpp"
#include "core/model/run_replay.hpp"
#include "core/search/lasso_search.hpp"
#include "core/search/lower_bound.hpp"

namespace lockstep::core::baseline {
namespace {

using ltl::Dfa;

std::vector<RobotId> allRobots(const Problem& p) {
  std::vector<RobotId> v;
  for (std::size_t i = 0; i < p.robots.size(); ++i) v.push_back(RobotId::fromIndex(i));
  return v;
}

// Why a robot's spec cannot be met from `s` with `active` robots acting, if a cheap check can
// tell: a contradictory spec, or a region or object nobody can reach.
std::string quickInfeasibility(const Problem& p, const RunReplay& a, RobotId r,
                               const std::vector<RobotId>& active, DistanceCache& dist) {
  const TeamState& s = a.state();
  const Dfa& d = a.dfa(r);
  const Dfa::State q = a.automaton(r);
  const std::string& name = p.robot(r).name;
  const std::string quoted = "\"" + p.robot(r).specText + "\"";
  if (d.dead(Dfa::kInitial))
    return "the spec of " + name + " can never be satisfied (" + quoted + " is contradictory)";
  if (d.dead(q)) {
    if (s == TeamState::initial(p))
      return "the spec of " + name + " is already violated in the initial state (" + quoted + ")";
    return "the spec of " + name + " can no longer be satisfied (" + quoted + " was violated)";
  }
  std::string why;
  const search::Bound b = search::lowerBound(p, a.store(), d.formula(q), r, s, active, dist, &why);
  if (std::isinf(b.team) || std::isinf(b.own))
    return "the spec of " + name +
           " cannot be satisfied: " + (why.empty() ? "a target is unreachable" : why);
  return {};
}

// A search from the replay's state; `dist` is shared by the searches of one plan.
search::SearchTask task(const RunReplay& a, std::vector<RobotId> active,
                        std::vector<RobotId> tracked, DistanceCache& dist) {
  search::SearchTask t;
  t.start = a.state();
  t.distances = &dist;
  t.active = std::move(active);
  t.tracked = std::move(tracked);
  for (RobotId r : t.tracked) t.dfaStart.push_back(a.automaton(r));
  return t;
}

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Ends a plan that did not satisfy every spec: scores what was done and says why.
PlanResult failed(const Problem& p, PlanResult res, std::string reason,
                  std::chrono::steady_clock::time_point t0) {
  scoreRun(p, res);
  res.satisfied = false;
  res.reason = std::move(reason);
  res.seconds = since(t0);
  return res;
}

// Whether robot r, acting alone on the objects of `t`, could satisfy its spec from the
// scenario's initial state (used to tell a spec the earlier robots' runs broke from one that
// never held alone).
bool couldAloneFromTheStart(const Problem& p, RobotId r, search::SearchTask t,
                            const search::SearchOptions& options) {
  RunReplay a(p);
  a.settle();
  t.start = a.state();
  t.dfaStart = {a.automaton(r)};
  return search::searchJoint(p, a.store(), a.dfas(), t, options).status ==
         search::SearchStatus::Found;
}

std::string namesBefore(const Problem& p, std::size_t i) {
  std::string names;
  for (std::size_t k = 0; k < i; ++k) names += (k ? ", " : "") + p.robots[k].name;
  return names;
}

bool allCoSafe(const Problem& p) {
  return std::all_of(p.robots.begin(), p.robots.end(),
                     [&](const RobotDef& r) { return p.formulas.coSafe(r.spec); });
}

// The least lasso (search::searchLasso) when some spec is not co-safe.
PlanResult planLasso(const Problem& p, const search::SearchOptions& options,
                     std::chrono::steady_clock::time_point t0) {
  PlanResult res;
  res.planner = "centralized";
  res.lasso = true;
  const auto everyone = allRobots(p);
  search::LassoResult lr = search::searchLasso(p, everyone, options);
  res.statesExpanded = lr.stats.expanded;
  res.statesStored = lr.stats.stored;
  auto fail = [&](std::string reason) { return failed(p, std::move(res), std::move(reason), t0); };
  if (lr.status == search::SearchStatus::Exhausted) {
    for (RobotId r : everyone) {
      search::SearchOptions small = options;
      small.maxStates = std::min<std::size_t>(options.maxStates, 2'000'000);
      if (search::searchLasso(p, {r}, small).status == search::SearchStatus::Exhausted)
        return fail("the spec of " + p.robot(r).name +
                    " cannot be satisfied by any lasso of the team (\"" + p.robot(r).specText +
                    "\")");
    }
    return fail("the specs of " + namesBefore(p, p.robots.size()) +
                " cannot all hold on one lasso (" + lr.reason + ")");
  }
  if (lr.status != search::SearchStatus::Found) return fail(lr.reason);
  res.events = std::move(lr.prefix);
  scoreRun(p, res);  // the prefix's costs; satisfaction is the lasso's, below
  res.cycle = std::move(lr.cycle);
  res.robotCycleCost.assign(p.robots.size(), 0.0);
  for (const Event& e : res.cycle)
    res.robotCycleCost[e.robot.index()] += actionCost(p.robot(e.robot).costs, e.kind);
  res.cycleCost = lr.cycleCost;
  res.satisfied = true;
  res.robotSatisfied.assign(p.robots.size(), true);
  res.reason.clear();
  res.seconds = since(t0);
  return res;
}

}  // namespace

PlanResult planCentralized(const Problem& p, const search::SearchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!allCoSafe(p)) return planLasso(p, options, t0);
  PlanResult res;
  res.planner = "centralized";
  RunReplay a(p);
  a.settle();
  DistanceCache dist(p.workspace);
  const auto everyone = allRobots(p);

  auto fail = [&](std::string reason) { return failed(p, std::move(res), std::move(reason), t0); };
  for (RobotId r : everyone) {
    if (std::string why = quickInfeasibility(p, a, r, everyone, dist); !why.empty())
      return fail(why);
  }

  search::SearchResult sr =
      search::searchJoint(p, a.store(), a.dfas(), task(a, everyone, everyone, dist), options);
  res.statesExpanded = sr.stats.expanded;
  res.statesStored = sr.stats.stored;
  if (sr.status == search::SearchStatus::Found) {
    res.events = std::move(sr.events);
    scoreRun(p, res);
    res.seconds = since(t0);
    return res;
  }
  if (sr.status != search::SearchStatus::Exhausted) return fail(sr.reason);

  // Exhausted: name the robots. A robot whose spec fails even alone is the culprit.
  std::string culprits;
  for (RobotId r : everyone) {
    search::SearchOptions small = options;
    small.maxStates = std::min<std::size_t>(options.maxStates, 2'000'000);
    search::SearchResult one =
        search::searchJoint(p, a.store(), a.dfas(), task(a, everyone, {r}, dist), small);
    if (one.status == search::SearchStatus::Exhausted) {
      return fail("the spec of " + p.robot(r).name +
                  " cannot be satisfied by any run of the team (" + one.reason + ")");
    }
    culprits += (culprits.empty() ? "" : ", ") + p.robot(r).name;
  }
  return fail("the specs of " + culprits + " cannot all hold in one run (" + sr.reason + ")");
}

PlanResult planSelfish(const Problem& p, const search::SearchOptions& options) {
  if (!allCoSafe(p)) return planSelfishLasso(p, options);
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult res;
  res.planner = "selfish";
  // Follows the run as it grows: each robot plans from where the earlier ones left the team.
  RunReplay a(p);
  a.settle();
  DistanceCache dist(p.workspace);

  auto fail = [&](std::string reason) { return failed(p, std::move(res), std::move(reason), t0); };

  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    const RobotId r = RobotId::fromIndex(i);
    if (a.satisfied(r)) continue;
    const std::vector<RobotId> alone{r};
    if (std::string why = quickInfeasibility(p, a, r, alone, dist); !why.empty())
      return fail("selfish run: " + why +
                  (i > 0 ? " (after the earlier robots' runs, acting alone)" : " (acting alone)"));
    // Alone, a robot has no reason to touch objects its spec does not mention: only those are
    // part of its search (exact for the robot's own optimum, and small on big maps).
    search::SearchTask t = task(a, alone, alone, dist);
    for (ltl::AtomId atom : a.dfa(r).atoms())
      if (a.store().atomInfo(atom).kind != ltl::AtomKind::At)
        t.movable.push_back(a.store().atomInfo(atom).object);
    std::sort(t.movable.begin(), t.movable.end());
    t.movable.erase(std::unique(t.movable.begin(), t.movable.end()), t.movable.end());
    t.restrictObjects = true;
    search::SearchResult sr = search::searchJoint(p, a.store(), a.dfas(), t, options);
    res.statesExpanded += sr.stats.expanded;
    res.statesStored += sr.stats.stored;
    if (sr.status == search::SearchStatus::Exhausted && i > 0 &&
        couldAloneFromTheStart(p, r, t, options))
      return fail("selfish run: the earlier robots' runs (" + namesBefore(p, i) + ") left " +
                  p.robot(r).name +
                  " no run that satisfies its spec alone, although it had one in the initial "
                  "state (" +
                  sr.reason + " after them)");
    if (sr.status != search::SearchStatus::Found)
      return fail("selfish run: " + p.robot(r).name + " cannot satisfy its spec alone" +
                  (sr.status == search::SearchStatus::Exhausted ? " (" + sr.reason + ")"
                                                                : ": " + sr.reason));
    for (const Event& e : sr.events) {
      // Only a disturbance (which this baseline does not plan for) can make an event illegal.
      if (auto err = a.step(e))
        return fail("selfish run: a disturbance cut the run of " + p.robot(r).name + " (" + *err +
                    ")");
      res.events.push_back(e);
    }
  }
  scoreRun(p, res);
  // Every robot ran until its spec held, and a spec that holds stays satisfied; only a
  // disturbance during a robot's run can leave its spec unmet.
  assert(res.satisfied || !p.disturbances.empty());
  if (!res.satisfied) res.reason = "selfish run: a disturbance during the runs left a spec unmet";
  res.seconds = since(t0);
  return res;
}

}  // namespace lockstep::core::baseline
