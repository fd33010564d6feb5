#include "core/coord/lasso_team.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <string>
#include <vector>

#include "core/plan/lasso_score.hpp"
#include "core/plan/lassos_in_turn.hpp"
#include "core/plan/robot_lasso.hpp"
#include "core/plan/sub_problem.hpp"
#include "core/search/lasso_search.hpp"

namespace lockstep::core::coord {
namespace {

using ltl::FormulaId;

// An invariant of `owner` that a part must keep.
struct Import {
  FormulaId invariant;
  RobotId owner;
};

// Who plans with whom: co-safe robots left to the executor, and the lasso parts (one robot or
// a group that moves the same objects) with the invariants of others they must keep.
struct Layout {
  std::vector<RobotId> executed;
  std::vector<std::vector<RobotId>> parts;
  std::vector<std::vector<Import>> imports;  // per part
  std::vector<bool> lassoObject;             // per object: named by a lasso part's spec
};

struct UnionFind {
  std::vector<std::size_t> up;
  explicit UnionFind(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), 0); }
  std::size_t find(std::size_t i) { return up[i] == i ? i : up[i] = find(up[i]); }
  void join(std::size_t a, std::size_t b) {
    up[std::max(find(a), find(b))] = std::min(find(a), find(b));
  }
};

Layout layout(const Problem& p, const std::vector<plan::SpecParts>& parts) {
  const std::size_t n = p.robots.size();
  Layout l;
  l.lassoObject.assign(p.objects.size(), false);
  std::vector<bool> lasso(n);
  for (std::size_t r = 0; r < n; ++r) lasso[r] = !p.formulas.coSafe(p.robots[r].spec);
  // A co-safe robot that handles an object a lasso part's spec names joins the lasso parts.
  for (bool grown = true; grown;) {
    grown = false;
    for (std::size_t r = 0; r < n; ++r)
      if (lasso[r])
        for (ObjectId o : plan::objectsOf(p.formulas, p.robots[r].spec))
          l.lassoObject[o.index()] = true;
    for (std::size_t r = 0; r < n; ++r) {
      if (lasso[r]) continue;
      for (ObjectId o : plan::objectsOf(p.formulas, p.robots[r].spec))
        if (l.lassoObject[o.index()]) lasso[r] = grown = true;
    }
  }
  UnionFind uf(n);
  std::vector<std::vector<std::size_t>> movers(p.objects.size());
  for (std::size_t r = 0; r < n; ++r)
    if (lasso[r])
      for (ObjectId o : parts[r].moved) movers[o.index()].push_back(r);
  for (const auto& m : movers)
    for (std::size_t i = 1; i < m.size(); ++i) uf.join(m[0], m[i]);
  // An invariant over objects that several parts move couples them.
  std::vector<std::pair<Import, std::size_t>> pending;  // with a robot of the part to keep it
  for (std::size_t j = 0; j < n; ++j) {
    if (!lasso[j]) continue;
    for (FormulaId inv : parts[j].invariants) {
      std::vector<std::size_t> keepers;
      for (ObjectId o : plan::objectsOf(p.formulas, inv))
        for (std::size_t r : movers[o.index()]) keepers.push_back(r);
      for (std::size_t i = 1; i < keepers.size(); ++i) uf.join(keepers[0], keepers[i]);
      if (!keepers.empty()) pending.push_back({{inv, RobotId::fromIndex(j)}, keepers[0]});
    }
  }
  std::vector<std::size_t> partOf(n, SIZE_MAX);
  for (std::size_t r = 0; r < n; ++r) {
    if (!lasso[r]) {
      l.executed.push_back(RobotId::fromIndex(r));
      continue;
    }
    const std::size_t root = uf.find(r);
    if (partOf[root] == SIZE_MAX) {
      partOf[root] = l.parts.size();
      l.parts.emplace_back();
      l.imports.emplace_back();
    }
    l.parts[partOf[root]].push_back(RobotId::fromIndex(r));
  }
  for (const auto& [imp, keeper] : pending) {
    const std::size_t part = partOf[uf.find(keeper)];
    const auto& members = l.parts[part];
    if (std::find(members.begin(), members.end(), imp.owner) == members.end())
      l.imports[part].push_back(imp);
  }
  return l;
}

// The plan of one lasso part.
struct PartPlan {
  bool found = false;
  bool exhausted = false;  // no lasso exists (else a bound stopped the search)
  std::vector<Event> prefix, cycle;
  std::size_t expanded = 0, stored = 0;
  std::string reason;
};

struct Planning {
  const Problem& p;
  const DecentralizedOptions& opt;
  const std::vector<plan::SpecParts>& parts;
  ltl::FormulaStore& store;  // a copy of p.formulas that imports extend
  DistanceCache& dist;
};

// A group too large for its joint search, planned robot by robot: each plans its own lasso
// over the objects its spec names from where the earlier ones' prefixes left the group, and
// the group's cycle is their cycles in turn. Found only when that lasso of the group replays,
// closes and satisfies every spec of `group` (plan::scoreLasso).
PartPlan oneAfterAnother(const Planning& c, const Problem& group) {
  plan::RobotLassoOptions o;
  o.maxStates = c.opt.search.maxStates;
  o.deadline = c.opt.search.deadline;
  o.distances = &c.dist;
  const plan::LassosInTurn turns = plan::lassosInTurn(group, o);
  PartPlan out;
  out.expanded = turns.expanded;
  out.stored = turns.stored;
  out.reason = turns.reason;
  if (!turns.found) return out;
  PlanResult lasso;
  lasso.events = turns.prefix;
  lasso.cycle = turns.cycle;
  plan::scoreLasso(group, lasso);
  out.found = lasso.satisfied;
  out.reason = lasso.reason;
  out.prefix = std::move(lasso.events);
  out.cycle = std::move(lasso.cycle);
  return out;
}

// The lasso of one part with `imports` kept (the first robot's spec carries them).
PartPlan planPart(const Planning& c, const std::vector<RobotId>& robots,
                  const std::vector<Import>& imports, std::size_t maxStates) {
  std::vector<FormulaId> specs;
  std::vector<ObjectId> objects;
  std::vector<bool> moves(c.p.objects.size(), false);
  for (RobotId r : robots) {
    specs.push_back(c.p.robot(r).spec);
    for (ObjectId o : c.parts[r.index()].moved) moves[o.index()] = true;
  }
  for (const Import& i : imports) specs.front() = c.store.andOf(specs.front(), i.invariant);
  for (FormulaId f : specs)
    for (ObjectId o : plan::objectsOf(c.store, f)) objects.push_back(o);
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  const plan::SubProblem sub =
      plan::subProblem(c.p, c.store, robots, specs, objects, TeamState::initial(c.p));
  PartPlan out;
  search::SearchStatus status;
  std::vector<Event> prefix, cycle;
  if (robots.size() == 1) {
    plan::RobotLassoOptions o;
    o.maxStates = maxStates;
    o.deadline = c.opt.search.deadline;
    o.distances = &c.dist;
    for (ObjectId obj : objects) o.movable.push_back(moves[obj.index()]);
    plan::RobotLasso l = plan::planRobotLasso(sub.problem, o);
    status = l.status;
    prefix = std::move(l.prefix);
    cycle = std::move(l.cycle);
    out.expanded = l.expanded;
    out.stored = l.stored;
    out.reason = std::move(l.reason);
  } else {
    std::vector<RobotId> all;
    for (std::size_t i = 0; i < robots.size(); ++i) all.push_back(RobotId::fromIndex(i));
    search::SearchOptions o = c.opt.search;
    o.maxStates = maxStates;
    search::LassoResult l = search::searchLasso(sub.problem, all, o);
    status = l.status;
    prefix = std::move(l.prefix);
    cycle = std::move(l.cycle);
    out.expanded = l.stats.expanded;
    out.stored = l.stats.stored;
    out.reason = std::move(l.reason);
    if (status == search::SearchStatus::LimitReached) {
      PartPlan one = oneAfterAnother(c, sub.problem);
      out.expanded += one.expanded;
      out.stored += one.stored;
      if (one.found) {
        status = search::SearchStatus::Found;
        prefix = std::move(one.prefix);
        cycle = std::move(one.cycle);
      } else {
        out.reason += "; planned one after the other: " + one.reason;
      }
    }
  }
  out.found = status == search::SearchStatus::Found;
  for (const Event& e : prefix) out.prefix.push_back(sub.widen(e));
  for (const Event& e : cycle) out.cycle.push_back(sub.widen(e));
  out.exhausted = status == search::SearchStatus::Exhausted;
  if (!out.exhausted) return out;
  std::string names;
  for (RobotId r : robots) names += (names.empty() ? "" : ", ") + c.p.robot(r).name;
  if (imports.empty() || !planPart(c, robots, {}, maxStates).found) {
    out.reason = (robots.size() == 1
                      ? "the spec of " + names + " (\"" + c.p.robot(robots.front()).specText + "\")"
                      : "the specs of " + names) +
                 " cannot be satisfied by any lasso" +
                 (robots.size() == 1 ? " of the robot" : " of these robots together");
    return out;
  }
  std::string kept;
  for (const Import& i : imports)
    kept += (kept.empty() ? "" : ", ") + c.p.robot(i.owner).name + "'s " +
            c.p.formulaText(c.store, i.invariant);
  out.reason = (robots.size() == 1 ? "the spec of " : "the specs of ") + names +
               " cannot hold together with what other specs keep (" + kept + ")";
  return out;
}

// The most states a search for help may store: help is tried for small parts of a map.
constexpr std::size_t kHelpStates = 200'000;

// Help: a part with no lasso of its own is planned together with another part (one robot may
// carry what the other may not carry, or fetch what it cannot reach), the first one in team
// order whose joint lasso is found; the pair's plan replaces both.
void askForHelp(const Planning& c, Layout& l, std::vector<PartPlan>& plans) {
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (plans[i].found || !plans[i].exhausted) continue;
    for (std::size_t j = 0; j < plans.size(); ++j) {
      if (j == i || !plans[j].found) continue;
      std::vector<RobotId> robots = l.parts[i];
      robots.insert(robots.end(), l.parts[j].begin(), l.parts[j].end());
      std::sort(robots.begin(), robots.end());
      std::vector<Import> imports;
      for (std::size_t k : {i, j})
        for (const Import& imp : l.imports[k])
          if (std::find(robots.begin(), robots.end(), imp.owner) == robots.end())
            imports.push_back(imp);
      PartPlan joint = planPart(c, robots, imports, std::min(kHelpStates, c.opt.search.maxStates));
      if (!joint.found) continue;
      const std::size_t first = std::min(i, j), second = std::max(i, j);
      plans[first] = std::move(joint);
      plans[second] = PartPlan{};
      plans[second].found = true;  // planned with the first
      l.parts[first] = robots;
      l.parts[second].clear();
      l.imports[first] = imports;
      l.imports[second].clear();
      break;
    }
  }
}

PlanResult unsatisfied(const Problem& p, std::string reason) {
  PlanResult res;
  res.planner = "decentralized";
  plan::scoreLasso(p, res);
  res.reason = std::move(reason);
  res.satisfied = false;
  res.robotSatisfied.assign(p.robots.size(), false);
  return res;
}

}  // namespace

PlanResult planLassoTeam(const Problem& p, const DecentralizedOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.strictThesis)
    return unsatisfied(p, "the thesis plans co-safe specs only (--strict-thesis)");
  if (!p.disturbances.empty())
    return unsatisfied(p, "specs that are not co-safe are planned for runs without disturbances");
  std::vector<plan::SpecParts> parts;
  for (const RobotDef& r : p.robots) parts.push_back(plan::specParts(p.formulas, r.spec));
  Layout l = layout(p, parts);
  DistanceCache own(p.workspace);
  ltl::FormulaStore store = p.formulas;
  const Planning c{p, opt, parts, store, opt.distances ? *opt.distances : own};

  PlanResult res;
  res.planner = "decentralized";
  std::string reasons;
  auto note = [&](const std::string& why) { reasons += (reasons.empty() ? "" : "; ") + why; };
  if (!l.executed.empty()) {
    std::vector<FormulaId> specs;
    std::vector<ObjectId> objects;
    for (RobotId r : l.executed) specs.push_back(p.robot(r).spec);
    for (std::size_t o = 0; o < p.objects.size(); ++o)
      if (!l.lassoObject[o]) objects.push_back(ObjectId::fromIndex(o));
    const plan::SubProblem sub =
        plan::subProblem(p, p.formulas, l.executed, specs, objects, TeamState::initial(p));
    DecentralizedOptions o = opt;
    o.distances = &c.dist;
    const PlanResult run = planDecentralized(sub.problem, o);
    for (const Event& e : run.events) res.events.push_back(sub.widen(e));
    res.statesExpanded += run.statesExpanded;
    res.statesStored += run.statesStored;
    if (!run.satisfied) note(run.reason);
  }
  std::vector<PartPlan> plans;
  for (std::size_t i = 0; i < l.parts.size(); ++i)
    plans.push_back(planPart(c, l.parts[i], l.imports[i], opt.search.maxStates));
  if (opt.helping) askForHelp(c, l, plans);  // --no-help: no cooperation
  for (const PartPlan& part : plans) {
    res.statesExpanded += part.expanded;
    res.statesStored += part.stored;
    if (!part.found) {
      note(part.reason);
      continue;
    }
    res.events.insert(res.events.end(), part.prefix.begin(), part.prefix.end());
    res.cycle.insert(res.cycle.end(), part.cycle.begin(), part.cycle.end());
  }
  plan::scoreLasso(p, res);
  if (!reasons.empty()) {
    res.satisfied = false;
    res.reason = reasons;  // what the parts said; the score's reason only repeats it
  }
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace lockstep::core::coord
