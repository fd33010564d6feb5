#include "core/plan/robot_lasso.hpp"

#include <algorithm>
#include <cassert>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <unordered_map>

#include "core/ltl/buchi.hpp"
#include "core/search/team_graph.hpp"

namespace lockstep::core::plan {
namespace {

using ltl::Buchi;
using search::SearchStatus;
using search::TeamGraph;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// A product state: team state (one robot and its objects) and automaton state before reading
// the team state's letter.
struct Node {
  TeamGraph::Index team = 0;
  Buchi::State q = 0;
  double dist = std::numeric_limits<double>::infinity();  // least prefix cost
  std::uint32_t parent = kNone;
  Event via;
  bool acted = false;  // `via` is an event (else the robot stayed)
  bool settled = false;
};

// A step of the product from a node: the event (if the robot acts), its cost, the node it
// leads to and the acceptance sets of the automaton's edge.
struct Succ {
  std::uint32_t to = 0;
  double cost = 0.0;
  std::uint64_t marks = 0;
  bool acted = false;
  Event event;
};

// A lap state: the candidate it started from, the node it is at, the acceptance sets seen.
struct Lap {
  std::uint32_t cand = 0, node = 0;
  std::uint64_t marks = 0;
  double g = std::numeric_limits<double>::infinity();
  std::uint32_t parent = kNone;
  Event via;
  bool acted = false;
  bool settled = false;
};

struct LapKey {
  std::uint32_t cand, node;
  std::uint64_t marks;
  bool operator==(const LapKey&) const = default;
};
struct LapKeyHash {
  std::size_t operator()(const LapKey& k) const noexcept {
    std::uint64_t h = (std::uint64_t{k.cand} << 32 | k.node) * 0x9e3779b97f4a7c15ull;
    return static_cast<std::size_t>(h ^ (k.marks * 0xff51afd7ed558ccdull) ^ (h >> 29));
  }
};

// Open-list entry: f, then insertion order (deterministic ties).
struct Open {
  double f;
  std::uint64_t seq;
  std::uint32_t index;
  bool goal;  // a lap that closes (index: the goal's entry)
  bool operator>(const Open& o) const { return f != o.f ? f > o.f : seq > o.seq; }
};
using OpenList = std::priority_queue<Open, std::vector<Open>, std::greater<>>;

class RobotLassoSearch {
 public:
  RobotLassoSearch(const Problem& p, const RobotLassoOptions& o)
      : p_(p),
        o_(o),
        store_(p.formulas),
        buchi_(store_, p.robots.front().spec),
        graph_(p),
        own_(o.distances ? std::nullopt : std::optional<DistanceCache>(p.workspace)),
        dist_(o.distances ? *o.distances : *own_) {
    // Drops where the spec names an object's place and where the robot and its objects
    // start; laps start where the letter can change: there and where the spec names a region.
    std::vector<bool> drops(p.workspace.regionCount(), false);
    drops[p.robots.front().start.index()] = true;
    for (std::size_t i = 0; i < p.objects.size(); ++i)
      if (o.movable.empty() || o.movable[i]) drops[p.objects[i].start.index()] = true;
    key_ = drops;
    for (ltl::AtomId a : buchi_.atoms()) {
      const ltl::Atom& atom = store_.atomInfo(a);
      if (!atom.region.valid()) continue;
      key_[atom.region.index()] = true;
      if (atom.kind == ltl::AtomKind::In) drops[atom.region.index()] = true;
    }
    graph_.restrictDrops(std::move(drops));
    graph_.restrictPicks(o.movable);
  }

  RobotLasso run() {
    RobotLasso res;
    const std::optional<std::uint32_t> stay = prefixes();
    res.expanded = expanded_;
    if (stay) {
      res.status = SearchStatus::Found;
      res.prefix = pathTo(*stay);
      res.prefixCost = nodes_[*stay].dist;
      res.stored = nodes_.size();
      return res;
    }
    if (stopped_) return stop(res);
    laps(res);
    res.expanded = expanded_;
    res.stored = nodes_.size() + laps_.size();
    return res;
  }

 private:
  // Phase 1: Dijkstra from the start; the first settled node where staying forever is
  // accepted, if any (else every reachable node is settled).
  std::optional<std::uint32_t> prefixes() {
    OpenList open;
    const std::uint32_t start = node(graph_.intern(TeamState::initial(p_)), Buchi::kInitial);
    nodes_[start].dist = 0.0;
    open.push({0.0, seq_++, start, false});
    while (!open.empty()) {
      const Open top = open.top();
      open.pop();
      if (nodes_[top.index].settled || top.f > nodes_[top.index].dist) continue;
      nodes_[top.index].settled = true;
      ++expanded_;
      if (staysAccepted(top.index)) return top.index;
      if (overBudget()) return std::nullopt;
      for (const Succ& s : successors(top.index)) {
        Node& n = nodes_[s.to];
        const double d = nodes_[top.index].dist + s.cost;
        if (n.settled || d >= n.dist) continue;
        n.dist = d;
        n.parent = top.index;
        n.via = s.event;
        n.acted = s.acted;
        open.push({d, seq_++, s.to, false});
      }
    }
    return std::nullopt;
  }

  // Phase 2: the least lap through a candidate, started at its node of least prefix cost.
  void laps(RobotLasso& res) {
    OpenList open;
    std::vector<std::uint32_t>& cands = cands_;
    for (std::uint32_t n = 0; n < nodes_.size(); ++n)
      if (nodes_[n].settled && key_[regionOf(n).index()]) cands.push_back(n);
    for (std::uint32_t c = 0; c < cands.size(); ++c) {
      const std::uint32_t l = lap({c, cands[c], 0});
      laps_[l].g = 0.0;
      open.push({0.0, seq_++, l, false});
    }
    struct Goal {
      std::uint32_t from;
      Succ step;
    };
    std::vector<Goal> goals;
    std::optional<double> best;
    std::optional<std::uint32_t> chosen;  // goal with the least prefix among the least laps
    while (!open.empty()) {
      const Open top = open.top();
      open.pop();
      if (best && top.f > *best) break;
      if (top.goal) {
        const Goal& g = goals[top.index];
        if (!best) best = top.f;
        const double pre = nodes_[cands[laps_[g.from].cand]].dist;
        if (!chosen || pre < nodes_[cands[laps_[goals[*chosen].from].cand]].dist)
          chosen = top.index;
        continue;
      }
      Lap cur = laps_[top.index];
      if (cur.settled || top.f > cur.g + heuristic(cur)) continue;
      laps_[top.index].settled = true;
      ++expanded_;
      if (overBudget()) return void(stop(res));
      const std::uint32_t target = cands[cur.cand];
      for (const Succ& s : successors(cur.node)) {
        const double g = cur.g + s.cost;
        const std::uint64_t marks = cur.marks | s.marks;
        if (s.to == target && marks == buchi_.allMarks()) {
          goals.push_back({top.index, s});
          open.push({g, seq_++, static_cast<std::uint32_t>(goals.size() - 1), true});
          continue;
        }
        Lap probe;
        probe.cand = cur.cand;
        probe.node = s.to;
        const double h = heuristic(probe);
        if (h == kInfinity) continue;
        const std::uint32_t l = lap({cur.cand, s.to, marks});
        Lap& next = laps_[l];
        if (next.settled || g >= next.g) continue;
        next.g = g;
        next.parent = top.index;
        next.via = s.event;
        next.acted = s.acted;
        open.push({g + h, seq_++, l, false});
      }
    }
    if (!chosen) {
      res.status = SearchStatus::Exhausted;
      res.reason = "no cycle satisfies the spec of " + p_.robots.front().name;
      return;
    }
    // The lap as (node, step into it) from the candidate back to it.
    const Goal& g = goals[*chosen];
    std::vector<std::pair<std::uint32_t, std::optional<Event>>> walk;  // node after each step
    walk.push_back({g.step.to, g.step.acted ? std::optional<Event>(g.step.event) : std::nullopt});
    for (std::uint32_t l = g.from; laps_[l].parent != kNone; l = laps_[l].parent)
      walk.push_back(
          {laps_[l].node, laps_[l].acted ? std::optional<Event>(laps_[l].via) : std::nullopt});
    std::reverse(walk.begin(), walk.end());
    // Start the cycle at the lap's node of least prefix cost (the last one is the candidate).
    std::size_t j = walk.size() - 1;
    for (std::size_t i = 0; i < walk.size(); ++i)
      if (nodes_[walk[i].first].dist < nodes_[walk[j].first].dist) j = i;
    res.status = SearchStatus::Found;
    res.prefix = pathTo(walk[j].first);
    res.prefixCost = nodes_[walk[j].first].dist;
    for (std::size_t k = 1; k <= walk.size(); ++k) {
      const auto& step = walk[(j + k) % walk.size()].second;
      if (step) res.cycle.push_back(*step);
    }
    res.cycleCost = *best;
  }

  // A lower bound on the rest of a lap: the robot walks back to the lap's start, and first
  // brings every object that is not where the start has it there (the largest such errand).
  // Consistent: one step changes no term by more than its cost.
  double heuristic(const Lap& l) {
    const TeamState& now = graph_.state(nodes_[l.node].team);
    const TeamState& goal = graph_.state(nodes_[cands_[l.cand]].team);
    const Costs& w = p_.robots.front().costs;
    const RegionId at = now.robotAt.front(), back = goal.robotAt.front();
    double h = moves(at, back);
    for (std::size_t o = 0; o < now.objectAt.size() && h != kInfinity; ++o) {
      const ObjectId obj = ObjectId::fromIndex(o);
      const bool carried = now.carrying.front() == obj, kept = goal.carrying.front() == obj;
      if (carried == kept && now.objectAt[o] == goal.objectAt[o]) continue;
      // To the object (unless carried), then to its place at the start (unless kept), then back.
      double errand = 0.0;
      RegionId from = at;
      if (!carried) {
        errand += moves(from, now.objectAt[o]) + w.pick;
        from = now.objectAt[o];
      }
      if (!kept) {
        errand += moves(from, goal.objectAt[o]) + w.drop;
        from = goal.objectAt[o];
      }
      h = std::max(h, errand + moves(from, back));
    }
    return h;
  }

  double moves(RegionId from, RegionId to) {
    const std::uint32_t d = dist_.distance(from, to);
    return d == Workspace::kUnreachable ? kInfinity : d * p_.robots.front().costs.move;
  }

  RegionId regionOf(std::uint32_t n) { return graph_.state(nodes_[n].team).robotAt.front(); }

  std::uint32_t node(TeamGraph::Index t, Buchi::State q) {
    const std::uint64_t k = std::uint64_t{t} << 32 | q;
    auto [it, fresh] = index_.emplace(k, static_cast<std::uint32_t>(nodes_.size()));
    if (fresh) {
      Node n;
      n.team = t;
      n.q = q;
      nodes_.push_back(n);
    }
    return it->second;
  }

  std::uint32_t lap(const LapKey& k) {
    auto [it, fresh] = lapIndex_.emplace(k, static_cast<std::uint32_t>(laps_.size()));
    if (fresh) {
      Lap l;
      l.cand = k.cand;
      l.node = k.node;
      l.marks = k.marks;
      laps_.push_back(l);
    }
    return it->second;
  }

  std::uint64_t letter(TeamGraph::Index t) {
    if (letters_.size() <= t) letters_.resize(t + 1, kUnknown);
    if (letters_[t] != kUnknown) return letters_[t];
    std::uint64_t l = 0;
    const auto atoms = buchi_.atoms();
    for (std::size_t i = 0; i < atoms.size(); ++i)
      if (holds(store_.atomInfo(atoms[i]), RobotId(0), graph_.state(t))) l |= 1ull << i;
    return letters_[t] = l;
  }

  std::vector<Succ> successors(std::uint32_t n) {
    const TeamGraph::Index t = nodes_[n].team;
    const std::vector<Buchi::Edge> edges = buchi_.step(nodes_[n].q, letter(t));
    const std::vector<TeamGraph::Step> steps = graph_.steps(t);
    std::vector<Succ> out;
    for (const Buchi::Edge& e : edges) {
      out.push_back({node(t, e.to), 0.0, e.marks, false, {}});
      for (const TeamGraph::Step& s : steps)
        out.push_back({node(s.to, e.to), s.cost, e.marks, true, s.event});
    }
    return out;
  }

  // Whether the automaton, in the node's state, accepts the node's letter forever: a strongly
  // connected part of its edges on that letter, reachable from the state, sees every set.
  bool staysAccepted(std::uint32_t n) {
    const std::uint64_t l = letter(nodes_[n].team);
    const auto memo = stays_.find({nodes_[n].q, l});
    if (memo != stays_.end()) return memo->second;
    std::vector<Buchi::State> reach{nodes_[n].q};
    std::map<Buchi::State, std::vector<Buchi::Edge>> out;
    for (std::size_t i = 0; i < reach.size(); ++i) {
      out[reach[i]] = buchi_.step(reach[i], l);
      for (const Buchi::Edge& e : out[reach[i]])
        if (std::find(reach.begin(), reach.end(), e.to) == reach.end()) reach.push_back(e.to);
    }
    auto reaches = [&](Buchi::State a, Buchi::State b) {
      std::vector<Buchi::State> seen{a};
      for (std::size_t i = 0; i < seen.size(); ++i) {
        if (seen[i] == b) return true;
        for (const Buchi::Edge& e : out[seen[i]])
          if (std::find(seen.begin(), seen.end(), e.to) == seen.end()) seen.push_back(e.to);
      }
      return false;
    };
    bool accepted = false;
    for (Buchi::State s : reach) {
      std::uint64_t seen = 0;
      bool cycle = false;
      for (Buchi::State a : reach)
        if (reaches(s, a) && reaches(a, s))
          for (const Buchi::Edge& e : out[a])
            if (reaches(e.to, s) && reaches(s, e.to)) {
              seen |= e.marks;
              cycle = true;
            }
      if (cycle && seen == buchi_.allMarks()) accepted = true;
    }
    return stays_[{nodes_[n].q, l}] = accepted;
  }

  std::vector<Event> pathTo(std::uint32_t n) const {
    std::vector<Event> path;
    for (; nodes_[n].parent != kNone; n = nodes_[n].parent)
      if (nodes_[n].acted) path.push_back(nodes_[n].via);
    std::reverse(path.begin(), path.end());
    return path;
  }

  bool overBudget() {
    if (nodes_.size() + laps_.size() >= o_.maxStates) {
      stopped_ = "the lasso search of " + p_.robots.front().name + " stored " +
                 std::to_string(o_.maxStates) + " states (--max-states)";
    } else if ((expanded_ & 1023) == 0 && std::chrono::steady_clock::now() >= o_.deadline) {
      stopped_ = "the time limit was reached in the lasso search of " + p_.robots.front().name +
                 " (--time-limit)";
    }
    return stopped_.has_value();
  }

  RobotLasso& stop(RobotLasso& res) {
    res.status = SearchStatus::LimitReached;
    res.reason = *stopped_;
    res.stored = nodes_.size() + laps_.size();
    return res;
  }

  static constexpr std::uint64_t kUnknown = ~0ull;
  const Problem& p_;
  RobotLassoOptions o_;
  ltl::FormulaStore store_;
  Buchi buchi_;
  TeamGraph graph_;
  std::optional<DistanceCache> own_;
  DistanceCache& dist_;
  std::vector<bool> key_;
  std::vector<Node> nodes_;
  std::unordered_map<std::uint64_t, std::uint32_t> index_;
  std::vector<Lap> laps_;
  std::unordered_map<LapKey, std::uint32_t, LapKeyHash> lapIndex_;
  std::vector<std::uint32_t> cands_;  // phase 2: the nodes laps start from
  std::vector<std::uint64_t> letters_;
  std::map<std::pair<Buchi::State, std::uint64_t>, bool> stays_;
  std::uint64_t seq_ = 0;
  std::size_t expanded_ = 0;
  std::optional<std::string> stopped_;
};

}  // namespace

RobotLasso planRobotLasso(const Problem& problem, const RobotLassoOptions& options) {
  assert(problem.robots.size() == 1 && "a lasso of one robot");
  return RobotLassoSearch(problem, options).run();
}

}  // namespace lockstep::core::plan
