#include "core/coord/plan_improvement.hpp"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/model/run_replay.hpp"
#include "core/search/joint_search.hpp"
#include "core/search/lower_bound.hpp"

namespace lockstep::core::coord {
namespace {

constexpr double kEps = 1e-9;

using Group = std::vector<RobotId>;

template <class T>
void sortUnique(std::vector<T>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Per robot, sorted: the objects its spec mentions and the objects it picks or drops.
std::vector<std::vector<ObjectId>> objectsOfRobots(const Problem& p,
                                                   const std::vector<Event>& events) {
  std::vector<std::vector<ObjectId>> of(p.robots.size());
  for (std::size_t i = 0; i < p.robots.size(); ++i)
    for (ltl::AtomId a : p.formulas.atomsOf(p.robots[i].spec))
      if (ObjectId o = p.formulas.atomInfo(a).object; o.valid()) of[i].push_back(o);
  for (const Event& e : events)
    if (e.kind != ActionKind::Move) of[e.robot.index()].push_back(e.object);
  for (auto& v : of) sortUnique(v);
  return of;
}

template <class T>
bool share(const std::vector<T>& a, const std::vector<T>& b) {
  auto i = a.begin();
  auto j = b.begin();
  while (i != a.end() && j != b.end()) {
    if (*i == *j) return true;
    *i < *j ? ++i : ++j;
  }
  return false;
}

// Per robot, sorted: the regions it stands in during the plan.
std::vector<std::vector<RegionId>> regionsOfRobots(const Problem& p,
                                                   const std::vector<Event>& events) {
  std::vector<std::vector<RegionId>> of(p.robots.size());
  for (std::size_t i = 0; i < p.robots.size(); ++i) of[i].push_back(p.robots[i].start);
  for (const Event& e : events) of[e.robot.index()].push_back(e.to);
  for (auto& v : of) sortUnique(v);
  return of;
}

// The groups to re-solve, in the order tried: the whole team when it is small, then pairs of
// robots whose plans interact (they share an object, in their specs or in their events, or a
// region they stand in), then triples joined by two such pairs. Robots that do not act are
// candidates too: others may do their work.
std::vector<Group> candidateGroups(const Problem& p, const std::vector<Event>& events,
                                   const ImproveOptions& opt) {
  Group team;
  for (std::size_t i = 0; i < p.robots.size(); ++i)
    if (p.robots[i].initiallyPresent) team.push_back(RobotId::fromIndex(i));
  std::vector<Group> groups;
  if (team.size() <= opt.wholeTeamSize) groups.push_back(team);
  const auto objects = objectsOfRobots(p, events);
  const auto regions = regionsOfRobots(p, events);
  // Per pair of team robots (i < j, indices into team), computed on first use.
  std::vector<std::int8_t> links(team.size() * team.size(), -1);
  auto linked = [&](std::size_t i, std::size_t j) {
    std::int8_t& l = links[i * team.size() + j];
    if (l < 0) {
      const RobotId a = team[i], b = team[j];
      l = share(objects[a.index()], objects[b.index()]) ||
          share(regions[a.index()], regions[b.index()]);
    }
    return l == 1;
  };
  auto add = [&](Group g) {
    if (groups.size() < opt.maxGroups && std::find(groups.begin(), groups.end(), g) == groups.end())
      groups.push_back(std::move(g));
  };
  for (std::size_t i = 0; i < team.size() && groups.size() < opt.maxGroups; ++i)
    for (std::size_t j = i + 1; j < team.size(); ++j)
      if (linked(i, j)) add({team[i], team[j]});
  if (opt.groupSize < 3) return groups;
  for (std::size_t i = 0; i < team.size() && groups.size() < opt.maxGroups; ++i)
    for (std::size_t j = i + 1; j < team.size(); ++j)
      for (std::size_t k = j + 1; k < team.size(); ++k) {
        const int count = int(linked(i, j)) + int(linked(j, k)) + int(linked(i, k));
        if (count >= 2) add({team[i], team[j], team[k]});
      }
  return groups;
}

bool inGroup(const Group& g, RobotId r) {
  return std::find(g.begin(), g.end(), r) != g.end();
}

// The objects a group's search may move: those its robots' specs mention or they handle.
std::vector<ObjectId> movableOf(const Group& g, const std::vector<std::vector<ObjectId>>& of) {
  std::vector<ObjectId> v;
  for (RobotId r : g) v.insert(v.end(), of[r.index()].begin(), of[r.index()].end());
  sortUnique(v);
  return v;
}

// One attempt: the group's part re-solved after the first `k` events of `others`.
class Attempt {
 public:
  Attempt(const Problem& p, const Group& g, DistanceCache& dist) : p_(p), g_(g), dist_(dist) {}

  /// The last solve() proved the cheapest part from its point (found it or bounded it).
  [[nodiscard]] bool settled() const { return settled_; }

  // The group's cheapest part from the state after others[0, k), when one costing less than
  // `budget` exists within the bounds; nothing otherwise.
  std::optional<std::vector<Event>> solve(const std::vector<Event>& others, std::size_t k,
                                          double budget, const std::vector<ObjectId>* movable,
                                          const search::SearchOptions& so, ImproveStats& stats) {
    RunReplay a(p_);
    a.settle();
    for (std::size_t i = 0; i < k; ++i)
      if (a.step(others[i])) return std::nullopt;  // the others cannot go first without it
    search::SearchTask t;
    t.start = a.state();
    t.active = g_;
    t.tracked = g_;
    t.distances = &dist_;
    for (RobotId r : g_) t.dfaStart.push_back(a.automaton(r));
    if (movable) {
      t.movable = *movable;
      t.restrictObjects = true;
    }
    std::vector<const ltl::Dfa*> dfas;
    for (RobotId r : g_) dfas.push_back(&a.dfa(r));
    search::JointHeuristic h(p_, a.store(), t.active, dist_, t.tracked, dfas);
    if (h(t.start, t.dfaStart) >= budget - kEps) {
      settled_ = true;  // cannot be cheaper
      return std::nullopt;
    }
    search::SearchResult r = search::searchJoint(p_, a.store(), a.dfas(), t, so);
    settled_ = r.status == search::SearchStatus::Found;
    ++stats.searches;
    stats.expanded += r.stats.expanded;
    stats.stored += r.stats.stored;
    if (r.status != search::SearchStatus::Found || r.cost >= budget - kEps) return std::nullopt;
    return std::move(r.events);
  }

 private:
  const Problem& p_;
  const Group& g_;
  DistanceCache& dist_;
  bool settled_ = false;
};

// Tries to make `plan` cheaper by re-solving group `g`. Returns true when the plan is known to
// be optimal afterwards: `g` is the whole team and its exact search settled the optimum.
bool improveGroup(const Problem& p, PlanResult& plan, const Group& g, bool wholeTeam,
                  const ImproveOptions& opt, DistanceCache& dist, ImproveStats& stats) {
  std::vector<Event> others;
  double groupCost = 0.0;
  std::size_t own = 0;
  std::size_t firstOwn = 0;  // others' events before the group's first event
  bool seenOwn = false;
  for (const Event& e : plan.events) {
    if (inGroup(g, e.robot)) {
      groupCost += actionCost(p.robot(e.robot).costs, e.kind);
      seenOwn = true;
      ++own;
    } else {
      others.push_back(e);
      if (!seenOwn) ++firstOwn;
    }
  }
  if (own > opt.maxPartActions) return false;
  std::vector<std::size_t> points{0, firstOwn, others.size()};
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const auto movable = movableOf(g, objectsOfRobots(p, plan.events));
  Attempt attempt(p, g, dist);
  for (std::size_t k : points) {
    if (stats.stored >= opt.totalStates || std::chrono::steady_clock::now() >= opt.deadline)
      return false;
    search::SearchOptions so;
    so.deadline = opt.deadline;
    so.maxStates = std::min(opt.statesPerSearch, opt.totalStates - stats.stored);
    so.maxBytes = opt.bytesPerSearch;
    auto part = attempt.solve(others, k, groupCost, wholeTeam ? nullptr : &movable, so, stats);
    if (!part) {
      if (wholeTeam && attempt.settled()) return true;
      continue;
    }
    std::vector<Event> events(others.begin(), others.begin() + std::ptrdiff_t(k));
    events.insert(events.end(), part->begin(), part->end());
    events.insert(events.end(), others.begin() + std::ptrdiff_t(k), others.end());
    if (!replaysCheaper(p, events, plan.cost)) continue;
    const double before = plan.cost;
    plan.events = std::move(events);
    scoreRun(p, plan);
    stats.saved += before - plan.cost;
    ++stats.accepted;
    return wholeTeam;
  }
  return false;
}

}  // namespace

ImproveStats improvePlan(const Problem& problem, PlanResult& plan, const ImproveOptions& options,
                         DistanceCache* distances) {
  ImproveStats stats;
  if (!options.enabled || !plan.satisfied || plan.lasso || !problem.disturbances.empty() ||
      !plan.noticed.empty())
    return stats;
  std::optional<DistanceCache> own;
  if (!distances) distances = &own.emplace(problem.workspace);
  const std::vector<Group> groups = candidateGroups(problem, plan.events, options);
  const auto team =
      std::size_t(std::count_if(problem.robots.begin(), problem.robots.end(),
                                [](const RobotDef& r) { return r.initiallyPresent; }));
  bool optimal = false;
  for (const Group& g : groups) {
    if (stats.stored >= options.totalStates) break;
    optimal = improveGroup(problem, plan, g, g.size() == team, options, *distances, stats);
    if (optimal) break;
  }
  // The exchange comes last: the exact re-solves of a small team start from the agents' plan
  // (from an exchanged one they settled one of the generated 4-robot teams at 27, not its
  // optimum 26), and the re-solves seldom apply to a large team, where the exchange gains.
  if (!optimal) {
    ExchangeOptions exchange = options.exchange;
    exchange.deadline = std::min(exchange.deadline, options.deadline);
    stats.exchange = exchangeDeliveries(problem, plan, *distances, exchange);
    stats.saved += stats.exchange.saved;
  }
  plan.statesExpanded += stats.expanded;
  plan.statesStored += stats.stored;
  return stats;
}

}  // namespace lockstep::core::coord
