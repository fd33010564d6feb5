#include "core/search/lasso_search.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <unordered_map>

#include "core/ltl/buchi.hpp"
#include "core/search/team_graph.hpp"

namespace lockstep::core::search {
namespace {

using ltl::Buchi;
using Key = std::vector<std::uint64_t>;
using Index = TeamGraph::Index;

struct KeyHash {
  std::size_t operator()(const Key& k) const noexcept {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (std::uint64_t v : k) h = (h ^ v) * 0x100000001b3ull + (h >> 27);
    return static_cast<std::size_t>(h);
  }
};

// A step of the product: a team step, or the stutter (nobody acts, cost 0).
struct Move {
  bool stutter = true;
  Event event;
  double cost = 0.0;
  Index to = 0;
};

constexpr std::int64_t kNone = -1;

// Phase 1: a product state (team state, one automaton state per tracked robot, before reading
// the team state's letter).
struct PrefixNode {
  Index team = 0;
  std::vector<Buchi::State> q;
  double cost = 0.0;
  std::int64_t parent = kNone;
  Move via;
  bool settled = false;
};

// Phase 2: a lap from `origin` so far, now at `at`; per robot, its lap relation as sorted
// triples (start state << 48 | current state << 32 | acceptance sets seen).
struct LapNode {
  Index origin = 0, at = 0;
  std::vector<Key> rel;
  double cost = 0.0;
  std::int64_t parent = kNone;
  Move via;
  bool settled = false;
};

std::uint64_t triple(std::uint64_t qs, std::uint64_t qc, std::uint64_t marks) {
  return qs << 48 | qc << 32 | marks;
}

// Drops a triple when another with the same start and current states saw a superset of its
// acceptance sets: it cannot accept more.
void normalize(Key& rel) {
  std::sort(rel.begin(), rel.end());
  rel.erase(std::unique(rel.begin(), rel.end()), rel.end());
  Key keep;
  for (std::size_t i = 0; i < rel.size();) {
    std::size_t j = i;
    while (j < rel.size() && rel[j] >> 32 == rel[i] >> 32) ++j;
    for (std::size_t a = i; a < j; ++a) {
      const std::uint64_t ma = rel[a] & 0xffffffffu;
      bool dominated = false;
      for (std::size_t b = i; b < j && !dominated; ++b)
        dominated = b != a && ((rel[b] & 0xffffffffu) & ma) == ma;
      if (!dominated) keep.push_back(rel[a]);
    }
    i = j;
  }
  rel.swap(keep);
}

class LassoSearch {
 public:
  LassoSearch(const Problem& p, const std::vector<RobotId>& tracked, const SearchOptions& o)
      : p_(p), tracked_(tracked), options_(o), store_(p.formulas), graph_(p), dist_(p.workspace) {
    for (RobotId r : tracked) automata_.emplace_back(store_, p.robot(r).spec);
  }

  LassoResult run() {
    LassoResult res;
    if (!prefixPhase(res) || !closeAutomata(res) || !lapPhase(res)) return res;
    res.stats.stored = prefix_.size() + laps_.size();
    if (!best_.found) {
      res.status = SearchStatus::Exhausted;
      res.reason = "no lasso of the team satisfies every spec (" +
                   std::to_string(res.stats.stored) + " product states)";
      return res;
    }
    res.status = SearchStatus::Found;
    res.cycleCost = best_.cycle;
    res.prefixCost = best_.prefix;
    for (std::int64_t n = best_.entry; n != kNone; n = prefix_[n].parent)
      if (prefix_[n].parent != kNone && !prefix_[n].via.stutter)
        res.prefix.push_back(prefix_[n].via.event);
    std::reverse(res.prefix.begin(), res.prefix.end());
    if (!best_.last.stutter) res.cycle.push_back(best_.last.event);
    for (std::int64_t n = best_.lap; n != kNone; n = laps_[n].parent)
      if (laps_[n].parent != kNone && !laps_[n].via.stutter)
        res.cycle.push_back(laps_[n].via.event);
    std::reverse(res.cycle.begin(), res.cycle.end());
    return res;
  }

 private:
  LassoResult unsupported(std::string why) {
    LassoResult r;
    r.status = SearchStatus::Unsupported;
    r.reason = std::move(why);
    return r;
  }

  bool limit(LassoResult& res, std::size_t expanded) {
    const std::size_t cap = std::min(options_.maxStates, kMaxLassoStates);
    const bool states = prefix_.size() + laps_.size() > cap;
    const bool late =
        (expanded & 1023u) == 0 && std::chrono::steady_clock::now() > options_.deadline;
    if (!states && !late) return false;
    res.status = SearchStatus::LimitReached;
    res.stats.expanded += expanded;
    res.stats.stored = prefix_.size() + laps_.size();
    res.reason = states ? "the lasso search stopped at " + std::to_string(cap) + " product states"
                        : "the lasso search ran out of time";
    return true;
  }

  std::uint64_t letter(std::size_t k, Index t) {
    const std::size_t n = tracked_.size();
    if (letters_.size() < (static_cast<std::size_t>(t) + 1) * n)
      letters_.resize((static_cast<std::size_t>(t) + 1) * n, kNoLetter);
    std::uint64_t& l = letters_[static_cast<std::size_t>(t) * n + k];
    if (l != kNoLetter) return l;
    l = 0;
    const auto atoms = automata_[k].atoms();
    for (std::size_t i = 0; i < atoms.size(); ++i)
      if (holds(store_.atomInfo(atoms[i]), tracked_[k], graph_.state(t))) l |= 1ull << i;
    return l;
  }

  std::vector<Move> moves(Index t) {
    std::vector<Move> out{Move{true, {}, 0.0, t}};
    for (const TeamGraph::Step& s : graph_.steps(t)) out.push_back({false, s.event, s.cost, s.to});
    return out;
  }

  // A lower bound on the cost of getting from team state `at` back to `origin`: every robot
  // must walk back to its region there (consistent: a move changes it by at most its cost).
  double homeBound(Index at, Index origin) {
    const TeamState& a = graph_.state(at);
    const TeamState& o = graph_.state(origin);
    double h = 0.0;
    for (std::size_t r = 0; r < a.robotAt.size(); ++r) {
      if (a.robotAt[r] == o.robotAt[r]) continue;
      const std::uint32_t d = dist_.distance(a.robotAt[r], o.robotAt[r]);
      if (d == Workspace::kUnreachable) return std::numeric_limits<double>::infinity();
      h += d * p_.robots[r].costs.move;
    }
    return h;
  }

  bool prefixPhase(LassoResult& res);
  bool closeAutomata(LassoResult& res);
  bool lapPhase(LassoResult& res);
  bool accepts(std::size_t k, const Key& rel, Buchi::State q);
  void closeLap(std::int64_t lap, const Move& m, const std::vector<Key>& rel, double cost);

  static constexpr std::uint64_t kNoLetter = std::numeric_limits<std::uint64_t>::max();

  const Problem& p_;
  std::vector<RobotId> tracked_;
  SearchOptions options_;
  ltl::FormulaStore store_;
  TeamGraph graph_;
  DistanceCache dist_;
  std::vector<Buchi> automata_;
  std::vector<std::uint64_t> letters_;  // per (team state, robot)
  std::vector<PrefixNode> prefix_;
  std::vector<std::vector<std::uint32_t>> entries_;  // per team state: prefix nodes, cheapest first
  std::vector<LapNode> laps_;
  std::vector<std::unordered_map<Key, bool, KeyHash>> acceptMemo_;
  struct Best {
    bool found = false;
    double cycle = 0.0, prefix = 0.0;
    std::int64_t entry = kNone, lap = kNone;
    Move last;
  } best_;
};

using Queue = std::priority_queue<std::pair<double, std::uint32_t>,
                                  std::vector<std::pair<double, std::uint32_t>>, std::greater<>>;
using NodeIndex = std::unordered_map<Key, std::uint32_t, KeyHash>;

// Dijkstra's relaxation, shared by both phases: adds the node of `key` (made by `make`) or
// lowers its cost, and queues it.
template <class Node, class Make>
void relax(std::vector<Node>& nodes, NodeIndex& index, Queue& open, Key key, double cost,
           std::int64_t parent, const Move& via, Make make, double bound = 0.0) {
  auto [it, fresh] = index.emplace(std::move(key), static_cast<std::uint32_t>(nodes.size()));
  if (fresh) {
    nodes.push_back(make());
  } else if (nodes[it->second].settled || nodes[it->second].cost <= cost) {
    return;
  }
  Node& n = nodes[it->second];
  n.cost = cost;
  n.parent = parent;
  n.via = via;
  open.emplace(cost + bound, it->second);
}

bool LassoSearch::prefixPhase(LassoResult& res) {
  NodeIndex index;
  Queue open;
  auto reach = [&](Index team, std::vector<Buchi::State> q, double cost, std::int64_t parent,
                   const Move& via) {
    Key key{team};
    key.insert(key.end(), q.begin(), q.end());
    relax(prefix_, index, open, std::move(key), cost, parent, via, [&] {
      PrefixNode n;
      n.team = team;
      n.q = std::move(q);
      return n;
    });
  };
  reach(graph_.intern(TeamState::initial(p_)), std::vector<Buchi::State>(tracked_.size(), 0), 0.0,
        kNone, Move{});
  std::size_t expanded = 0;
  while (!open.empty()) {
    const auto [cost, id] = open.top();
    open.pop();
    if (prefix_[id].settled || cost > prefix_[id].cost) continue;
    prefix_[id].settled = true;
    if (limit(res, ++expanded)) return false;
    const Index team = prefix_[id].team;
    const std::vector<Buchi::State> q = prefix_[id].q;
    // Per robot: the automaton states it may be in after reading this state's letter.
    std::vector<std::vector<Buchi::State>> next(tracked_.size());
    bool alive = true;
    for (std::size_t k = 0; k < tracked_.size() && alive; ++k) {
      for (const Buchi::Edge& e : automata_[k].step(q[k], letter(k, team))) next[k].push_back(e.to);
      next[k].erase(std::unique(next[k].begin(), next[k].end()), next[k].end());
      alive = !next[k].empty();
    }
    if (!alive) continue;
    for (const Move& m : moves(team)) {
      std::vector<std::size_t> digit(tracked_.size(), 0);
      for (bool more = true; more;) {
        std::vector<Buchi::State> to(tracked_.size());
        for (std::size_t k = 0; k < tracked_.size(); ++k) to[k] = next[k][digit[k]];
        reach(m.to, std::move(to), cost + m.cost, id, m);
        more = false;
        for (std::size_t k = 0; k < digit.size() && !more; ++k) {
          if (++digit[k] < next[k].size())
            more = true;
          else
            digit[k] = 0;
        }
      }
    }
  }
  res.stats.expanded += expanded;
  entries_.assign(graph_.size(), {});
  for (std::uint32_t i = 0; i < prefix_.size(); ++i) entries_[prefix_[i].team].push_back(i);
  for (auto& e : entries_)
    std::stable_sort(e.begin(), e.end(), [&](std::uint32_t a, std::uint32_t b) {
      return prefix_[a].cost < prefix_[b].cost;
    });
  return true;
}

// Builds every automaton state reachable on the letters of the reachable team states, so
// that a lap relation can start from each of them.
bool LassoSearch::closeAutomata(LassoResult& res) {
  for (Index t = 0; t < graph_.size(); ++t) graph_.steps(t);  // grows the graph to closure
  for (std::size_t k = 0; k < tracked_.size(); ++k) {
    std::vector<std::uint64_t> ls;
    for (Index t = 0; t < graph_.size(); ++t) ls.push_back(letter(k, t));
    std::sort(ls.begin(), ls.end());
    ls.erase(std::unique(ls.begin(), ls.end()), ls.end());
    for (Buchi::State s = 0; s < automata_[k].size(); ++s)
      for (std::uint64_t l : ls) automata_[k].step(s, l);
    if (automata_[k].size() >= (1u << 16)) {
      res = unsupported("an automaton has more than 65535 states");
      return false;
    }
  }
  acceptMemo_.assign(tracked_.size(), {});
  return true;
}

// Whether robot k, entering the cycle in state q, accepts the lasso whose laps the relation
// describes: a strongly connected part of the lap graph reachable from q whose internal laps
// see every acceptance set.
bool LassoSearch::accepts(std::size_t k, const Key& rel, Buchi::State q) {
  Key memo = rel;
  memo.push_back(q);
  if (auto it = acceptMemo_[k].find(memo); it != acceptMemo_[k].end()) return it->second;
  const std::size_t n = automata_[k].size();
  std::vector<std::vector<std::size_t>> out(n);
  for (std::uint64_t t : rel) out[t >> 48].push_back((t >> 32) & 0xffffu);
  auto reachFrom = [&](std::size_t s) {
    std::vector<bool> seen(n, false);
    std::vector<std::size_t> stack{s};
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (std::size_t w : out[v])
        if (!seen[w]) {
          seen[w] = true;
          stack.push_back(w);
        }
    }
    return seen;  // nodes reachable in at least one lap
  };
  std::vector<std::vector<bool>> reach(n);
  for (std::size_t v = 0; v < n; ++v) reach[v] = reachFrom(v);
  const std::uint64_t all = automata_[k].allMarks();
  bool ok = false;
  for (std::size_t v = 0; v < n && !ok; ++v) {
    if (!(v == q || reach[q][v]) || !reach[v][v]) continue;  // v must lie on a cycle
    std::uint64_t seen = 0;
    for (std::uint64_t t : rel) {
      const std::size_t a = t >> 48, b = (t >> 32) & 0xffffu;
      const bool inA = a == v || (reach[v][a] && reach[a][v]);
      const bool inB = b == v || (reach[v][b] && reach[b][v]);
      if (inA && inB) seen |= t & 0xffffffffu;
    }
    ok = (seen & all) == all;
  }
  acceptMemo_[k].emplace(std::move(memo), ok);
  return ok;
}

void LassoSearch::closeLap(std::int64_t lap, const Move& m, const std::vector<Key>& rel,
                           double cost) {
  const Index origin = laps_[lap].origin;
  for (std::uint32_t e : entries_[origin]) {
    const PrefixNode& entry = prefix_[e];
    if (best_.found && (cost > best_.cycle || (cost == best_.cycle && entry.cost >= best_.prefix)))
      return;  // entries are cheapest first: no later one can win
    bool all = true;
    for (std::size_t k = 0; k < tracked_.size() && all; ++k) all = accepts(k, rel[k], entry.q[k]);
    if (!all) continue;
    best_ = {true, cost, entry.cost, e, lap, m};
    return;
  }
}

bool LassoSearch::lapPhase(LassoResult& res) {
  NodeIndex index;
  Queue open;
  auto reach = [&](Index origin, Index at, std::vector<Key> rel, double cost, std::int64_t parent,
                   const Move& via) {
    Key key{static_cast<std::uint64_t>(origin) << 32 | at};
    for (const Key& r : rel) {
      key.push_back(r.size());
      key.insert(key.end(), r.begin(), r.end());
    }
    const double h = homeBound(at, origin);
    if (h == std::numeric_limits<double>::infinity()) return;
    relax(
        laps_, index, open, std::move(key), cost, parent, via,
        [&] {
          LapNode n;
          n.origin = origin;
          n.at = at;
          n.rel = std::move(rel);
          return n;
        },
        h);
  };
  for (Index t = 0; t < graph_.size(); ++t) {
    if (t >= entries_.size() || entries_[t].empty()) continue;
    std::vector<Key> identity(tracked_.size());
    for (std::size_t k = 0; k < tracked_.size(); ++k)
      for (std::uint64_t s = 0; s < automata_[k].size(); ++s)
        identity[k].push_back(triple(s, s, 0));
    reach(t, t, std::move(identity), 0.0, kNone, Move{});
  }
  std::size_t expanded = 0;
  while (!open.empty()) {
    const auto [f, id] = open.top();  // A*: cost so far + homeBound
    open.pop();
    const double cost = laps_[id].cost;
    if (laps_[id].settled || f > cost + homeBound(laps_[id].at, laps_[id].origin)) continue;
    if (best_.found && f > best_.cycle) break;
    laps_[id].settled = true;
    if (limit(res, ++expanded)) return false;
    const Index at = laps_[id].at, origin = laps_[id].origin;
    // Every relation reads this state's letter, whichever step follows.
    std::vector<Key> rel(tracked_.size());
    bool alive = true;
    for (std::size_t k = 0; k < tracked_.size() && alive; ++k) {
      const std::uint64_t l = letter(k, at);
      for (std::uint64_t t : laps_[id].rel[k])
        for (const Buchi::Edge& e : automata_[k].step((t >> 32) & 0xffffu, l))
          rel[k].push_back(triple(t >> 48, e.to, (t | e.marks) & 0xffffffffu));
      normalize(rel[k]);
      alive = !rel[k].empty();
    }
    if (!alive) continue;
    for (const Move& m : moves(at)) {
      if (m.to == origin) closeLap(id, m, rel, cost + m.cost);
      reach(origin, m.to, rel, cost + m.cost, id, m);
    }
  }
  res.stats.expanded += expanded;
  return true;
}

}  // namespace

LassoResult searchLasso(const Problem& problem, const std::vector<RobotId>& tracked,
                        const SearchOptions& options) {
  if (!problem.disturbances.empty()) {
    LassoResult r;
    r.status = SearchStatus::Unsupported;
    r.reason = "lasso plans do not support disturbances yet";
    return r;
  }
  for (RobotId r : tracked) {
    if (ltl::Buchi::markCountOf(problem.formulas, problem.robot(r).spec) > 32) {
      LassoResult res;
      res.status = SearchStatus::Unsupported;
      res.reason = "the spec of " + problem.robot(r).name +
                   " has more than 32 distinct 'U' and 'F' parts (lasso plans support 32)";
      return res;
    }
  }
  return LassoSearch(problem, tracked, options).run();
}

}  // namespace lockstep::core::search
