#include "core/coord/delivery_exchange.hpp"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

#include "core/search/pick_walks.hpp"

namespace lockstep::core::coord {
namespace {

constexpr double kEps = 1e-9;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);
constexpr double kFar = 1e15;  // moves to an unreachable region
constexpr double kBig = 1e18;  // the assignments' price of what cannot be
constexpr double kInf = std::numeric_limits<double>::infinity();

// An entry of an assignment's matrix: finite, so that the method's sums stay numbers.
double entry(double c) {
  return c < kBig ? c : kBig;  // NaN too
}

// One delivery of a simple robot's plan: its pick, carrying moves and drop.
struct Delivery {
  std::size_t owner = kNone;    // the robot whose plan made it
  std::size_t pickAt = 0;       // index of the pick in the plan's events
  std::vector<Event> carrying;  // pick, the moves while carrying, drop
  RegionId from, to;            // where the object lay, where it was dropped
  std::size_t moves = 0;        // moves while carrying
};

// A robot whose plan has the simple shape.
struct Simple {
  RobotId robot;
  RegionId start;
  // The last region of its spec's `at` atoms its plan visits (its start when none), where it
  // still walks after an exchange when keepEnd (its spec demands a visit of a region).
  RegionId end;
  bool keepEnd = false;
  std::vector<std::size_t> own;  // the deliveries its plan made, in order
  double cost = 0.0;             // of its events in the plan
  std::size_t actions = 0;       // its events in the plan
  std::size_t firstEvent = 0;    // the index of its first event in the plan (their count if none)
};

bool mentions(const Problem& p, ltl::FormulaId f, ltl::AtomKind kind) {
  for (ltl::AtomId a : p.formulas.atomsOf(f))
    if (p.formulas.atomInfo(a).kind == kind) return true;
  return false;
}

// Whether every run that satisfies `f` visits some region (an `at` atom `demands` holds of).
bool demandsAt(const Problem& p, ltl::FormulaId f) {
  for (ltl::AtomId a : p.formulas.atomsOf(f))
    if (p.formulas.atomInfo(a).kind == ltl::AtomKind::At && search::demands(p.formulas, f, a))
      return true;
  return false;
}

// The robots of simple shape and their deliveries.
void findSimple(const Problem& p, const std::vector<Event>& events, std::size_t maxOwn,
                std::vector<Simple>& simple, std::vector<Delivery>& deliveries) {
  const TeamState s0 = TeamState::initial(p);
  const std::size_t nr = p.robots.size();
  std::vector<std::size_t> handled(p.objects.size(), 0);  // picks and drops per object
  for (const Event& e : events)
    if (e.kind != ActionKind::Move) ++handled[e.object.index()];
  // Per robot: 0 walking empty-handed, 1 carrying, 2 walking after its drop, 3 not simple.
  std::vector<std::uint8_t> phase(nr, 0);
  std::vector<RegionId> end(s0.robotAt);
  // Per robot: the regions of its spec's `at` atoms, and the last of them its plan visits
  // (where it still goes after an exchange; its start when it visits none).
  std::vector<std::vector<RegionId>> atRegions(nr);
  std::vector<RegionId> lastVisit(s0.robotAt);
  for (std::size_t r = 0; r < nr; ++r)
    for (ltl::AtomId a : p.formulas.atomsOf(p.robots[r].spec))
      if (p.formulas.atomInfo(a).kind == ltl::AtomKind::At)
        atRegions[r].push_back(p.formulas.atomInfo(a).region);
  std::vector<double> cost(nr, 0.0);
  std::vector<std::size_t> count(nr, 0);
  std::vector<std::size_t> firstOf(nr, events.size());
  std::vector<std::vector<Delivery>> of(nr);
  for (std::size_t r = 0; r < nr; ++r) {
    const RobotDef& def = p.robots[r];
    if (!def.initiallyPresent || s0.carrying[r].valid() ||
        mentions(p, def.spec, ltl::AtomKind::Carry))
      phase[r] = 3;
  }
  for (std::size_t i = 0; i < events.size(); ++i) {
    const Event& e = events[i];
    const std::size_t r = e.robot.index();
    std::uint8_t& ph = phase[r];
    if (ph == 3) continue;
    cost[r] += actionCost(p.robots[r].costs, e.kind);
    if (count[r]++ == 0) firstOf[r] = i;
    switch (e.kind) {
      case ActionKind::Move:
        end[r] = e.to;
        if (std::find(atRegions[r].begin(), atRegions[r].end(), e.to) != atRegions[r].end())
          lastVisit[r] = e.to;
        if (ph == 1) {
          of[r].back().carrying.push_back(e);
          ++of[r].back().moves;
        }
        break;
      case ActionKind::Pick:
        if (ph == 1 || of[r].size() == maxOwn || handled[e.object.index()] != 2 ||
            !s0.objectAt[e.object.index()].valid()) {
          ph = 3;
          break;
        }
        ph = 1;
        of[r].emplace_back();
        of[r].back().pickAt = i;
        of[r].back().from = s0.objectAt[e.object.index()];
        of[r].back().carrying.push_back(e);
        break;
      case ActionKind::Drop:
        if (ph != 1) {
          ph = 3;
          break;
        }
        ph = 2;
        of[r].back().to = end[r];
        of[r].back().carrying.push_back(e);
        break;
    }
  }
  for (std::size_t r = 0; r < nr; ++r) {
    if (phase[r] == 3 || phase[r] == 1) continue;
    Simple sr;
    sr.robot = RobotId::fromIndex(r);
    sr.start = s0.robotAt[r];
    sr.end = lastVisit[r];
    sr.keepEnd = demandsAt(p, p.robots[r].spec);
    sr.cost = cost[r];
    sr.actions = count[r];
    sr.firstEvent = firstOf[r];
    for (Delivery& d : of[r]) {
      sr.own.push_back(deliveries.size());
      d.owner = simple.size();
      deliveries.push_back(std::move(d));
    }
    simple.push_back(sr);
  }
}

// Appends the moves of `robot` along a shortest path from `from` to `to` (the first
// neighbour, in the workspace's fixed order, that is one move closer).
void appendWalk(const Workspace& ws, DistanceCache& dist, RobotId robot, RegionId from, RegionId to,
                std::vector<Event>& out) {
  std::uint32_t left = dist.distance(from, to);
  assert(left != Workspace::kUnreachable);
  RegionId at = from;
  while (left > 0) {
    bool stepped = false;
    for (RegionId n : ws.neighbours(at)) {
      if (dist.distance(n, to) != left - 1) continue;
      out.push_back(Event{robot, ActionKind::Move, at, n, ObjectId()});
      at = n;
      --left;
      stepped = true;
      break;
    }
    assert(stepped && "a region one move closer must exist");
    if (!stepped) return;
  }
}

// The rounds of a run: a round ends where a robot that already acted in it acts again (the
// executor's turns, in which each robot acts once at most).
struct Rounds {
  std::vector<std::size_t> of;     // per event: its round
  std::vector<std::size_t> start;  // per round: the index of its first event; then the count
};

Rounds roundsOf(const std::vector<Event>& events, std::size_t robots) {
  Rounds r;
  r.of.reserve(events.size());
  std::vector<std::size_t> actedIn(robots, kNone);
  for (std::size_t i = 0; i < events.size(); ++i) {
    std::size_t& a = actedIn[events[i].robot.index()];
    if (r.start.empty() || a == r.start.size() - 1) r.start.push_back(i);
    a = r.start.size() - 1;
    r.of.push_back(r.start.size() - 1);
  }
  r.start.push_back(events.size());
  return r;
}

// Disjoint sets of the simple robots.
struct Groups {
  std::vector<std::size_t> parent;
  explicit Groups(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// Per simple robot, the deliveries it makes, in order.
using Chains = std::vector<std::vector<std::size_t>>;

class Exchange {
 public:
  /// `rounds`: the rounds of the plan's events (roundsOf).
  Exchange(const Problem& p, DistanceCache& dist, std::vector<Simple> simple,
           std::vector<Delivery> deliveries, Rounds rounds)
      : p_(p),
        dist_(dist),
        simple_(std::move(simple)),
        deliveries_(std::move(deliveries)),
        rounds_(std::move(rounds)) {}

  // New distributions of the deliveries that cost less than the plan, cheapest first: one
  // delivery per robot at most (the cheapest assignment), and chains of deliveries (the
  // cheapest path cover, repaired).
  std::vector<Chains> candidates() {
    double before = 0.0;
    for (const Simple& s : simple_) before += s.cost;
    std::vector<std::pair<double, Chains>> found;
    for (Chains c : {oneEach(), chained()}) {
      if (c.empty()) continue;
      const double t = total(c);
      if (t < before - kEps) found.emplace_back(t, std::move(c));
    }
    std::stable_sort(found.begin(), found.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<Chains> out;
    for (auto& f : found) out.push_back(std::move(f.second));
    return out;
  }

  // The groups of robots the distribution `chains` changes, largest saving first: robots
  // joined with the robots whose plans made the deliveries they are given.
  std::vector<std::vector<std::size_t>> groupsOf(const Chains& chains) {
    const std::size_t n = simple_.size();
    Groups g(n);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t k : chains[r]) g.join(r, deliveries_[k].owner);
    std::vector<std::vector<std::size_t>> members(n);
    for (std::size_t r = 0; r < n; ++r) members[g.find(r)].push_back(r);
    std::vector<std::pair<double, std::size_t>> saving;
    for (std::size_t root = 0; root < n; ++root) {
      // A robot alone in its group changes only when it makes its own deliveries in
      // another order.
      if (members[root].empty() || (members[root].size() == 1 && chains[root] == simple_[root].own))
        continue;
      double sv = 0.0;
      for (std::size_t r : members[root]) sv += simple_[r].cost - chainCost(r, chains[r]);
      if (sv > kEps) saving.emplace_back(-sv, root);
    }
    std::sort(saving.begin(), saving.end());
    std::vector<std::vector<std::size_t>> out;
    for (const auto& [sv, root] : saving) out.push_back(std::move(members[root]));
    return out;
  }

  // `events` with the robots of `groups` given the deliveries of `chains`. The others'
  // events keep their order; each robot of a group does its deliveries in turn from the
  // round where its group first acted, one event per round of the run (roundsOf), and its
  // walk to its end (keepEnd) from the round after its plan ended or its deliveries end,
  // whichever is later: every event that came before its end still does
  // (a delivery its spec waits for, made by a robot left as it was). Robots acting at the
  // same point go in the order the plan made their first deliveries.
  std::vector<Event> rebuild(const std::vector<Event>& events,
                             const std::vector<std::vector<std::size_t>>& groups,
                             const Chains& chains) {
    const std::size_t nr = p_.robots.size();
    std::vector<std::size_t> groupOf(nr, 0);  // per robot: its group's index + 1, or 0
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t r : groups[g]) groupOf[simple_[r].robot.index()] = g + 1;
    std::vector<std::size_t> first(groups.size(), events.size());  // a group's first event
    std::vector<std::size_t> last(nr, kNone);  // per robot: its last event in `events`
    for (std::size_t i = 0; i < events.size(); ++i) {
      const std::size_t r = events[i].robot.index();
      last[r] = i;
      if (groupOf[r] != 0) first[groupOf[r] - 1] = std::min(first[groupOf[r] - 1], i);
    }
    const Rounds rounds = roundsOf(events, nr);
    const std::size_t count = rounds.start.size() - 1;
    // Just before the end of round k (events after the run's end go one per place).
    auto endOf = [&](std::size_t k) {
      return k < count ? double(rounds.start[k + 1]) - 0.5 : double(events.size() + k - count);
    };
    struct Timed {
      double time;
      std::size_t rank;  // among events at the same time
      Event event;
    };
    std::vector<Timed> timed;
    timed.reserve(events.size() + events.size() / 4);
    for (std::size_t i = 0; i < events.size(); ++i)
      if (groupOf[events[i].robot.index()] == 0) timed.push_back({double(i), 0, events[i]});
    std::vector<Event> own;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      std::vector<std::size_t> order(groups[g]);
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const std::size_t pa = chains[a].empty() ? kNone : deliveries_[chains[a].front()].pickAt;
        const std::size_t pb = chains[b].empty() ? kNone : deliveries_[chains[b].front()].pickAt;
        return pa < pb;
      });
      for (std::size_t rank = 0; rank < order.size(); ++rank) {
        const std::size_t r = order[rank];
        const RobotId id = simple_[r].robot;
        own.clear();
        RegionId at = simple_[r].start;
        for (std::size_t k : chains[r]) {
          const Delivery& d = deliveries_[k];
          appendWalk(p_.workspace, dist_, id, at, d.from, own);
          for (Event e : d.carrying) {
            e.robot = id;
            own.push_back(e);
          }
          at = d.to;
        }
        std::size_t k = first[g] < events.size() ? rounds.of[first[g]] : count;
        for (const Event& e : own) timed.push_back({endOf(k++), rank + 1, e});
        if (!simple_[r].keepEnd) continue;
        own.clear();
        appendWalk(p_.workspace, dist_, id, at, simple_[r].end, own);
        const std::size_t end = last[id.index()];
        if (end != kNone) k = std::max(k, rounds.of[end] + 1);
        for (const Event& e : own) timed.push_back({endOf(k++), rank + 1, e});
      }
    }
    std::stable_sort(timed.begin(), timed.end(), [](const Timed& a, const Timed& b) {
      return a.time < b.time || (a.time == b.time && a.rank < b.rank);
    });
    std::vector<Event> out;
    out.reserve(timed.size());
    for (const Timed& x : timed) out.push_back(x.event);
    return out;
  }

 private:
  const Problem& p_;
  DistanceCache& dist_;
  std::vector<Simple> simple_;
  std::vector<Delivery> deliveries_;
  Rounds rounds_;  // of the plan

  double moves(RegionId a, RegionId b) {
    if (a == b) return 0.0;
    const std::uint32_t d = dist_.distance(a, b);
    return d == Workspace::kUnreachable ? kFar : double(d);
  }
  // What simple robot r's events cost when it makes the deliveries of `chain` in turn (its
  // plan's events when that is what it did).
  double chainCost(std::size_t r, const std::vector<std::size_t>& chain) {
    const Simple& s = simple_[r];
    if (chain == s.own) return s.cost;
    const double walked = movesOf(r, chain);
    if (walked >= kFar) return kInf;  // some walk has no way
    const Costs& c = p_.robot(s.robot).costs;
    return c.move * walked + double(chain.size()) * (c.pick + c.drop);
  }
  // How many actions simple robot r takes when it makes the deliveries of `chain` in turn.
  std::size_t chainActions(std::size_t r, const std::vector<std::size_t>& chain) {
    if (chain == simple_[r].own) return simple_[r].actions;
    return static_cast<std::size_t>(movesOf(r, chain)) + 2 * chain.size();
  }
  // The moves of simple robot r making the deliveries of `chain` in turn from its start, its
  // walk to its end included (kFar or more when some walk has no way).
  double movesOf(std::size_t r, const std::vector<std::size_t>& chain) {
    const Simple& s = simple_[r];
    double walked = 0.0;
    RegionId at = s.start;
    for (std::size_t k : chain) {
      walked += moves(at, deliveries_[k].from) + double(deliveries_[k].moves);
      at = deliveries_[k].to;
    }
    if (s.keepEnd) walked += moves(at, s.end);
    return walked;
  }
  // Fills the first robots' columns of an assignment's matrix (`columns` wide, a row per
  // delivery): what robot r's events cost with delivery k alone, less what they cost with
  // none (a shift common to the rows changes no assignment).
  void startColumns(std::vector<double>& cost, std::size_t columns) {
    for (std::size_t r = 0; r < simple_.size(); ++r) {
      const double idle = chainCost(r, {});
      for (std::size_t k = 0; k < deliveries_.size(); ++k)
        cost[k * columns + r] = entry(chainCost(r, {k}) - idle);
    }
  }
  // Whether robot r making the deliveries of `chain` would still act after the plan's last
  // round: it starts in the round where the first of its group acted, at the latest where
  // the first of it and the robots whose deliveries it takes did, and acts once per round.
  bool tooLong(std::size_t r, const std::vector<std::size_t>& chain) {
    if (chain.empty() || chain == simple_[r].own) return false;
    std::size_t start = simple_[r].firstEvent;
    for (std::size_t k : chain) start = std::min(start, simple_[deliveries_[k].owner].firstEvent);
    const std::size_t count = rounds_.start.size() - 1;
    const std::size_t from = start < rounds_.of.size() ? rounds_.of[start] : count;
    return from + chainActions(r, chain) > count;
  }
  double total(const Chains& chains) {
    double t = 0.0;
    for (std::size_t r = 0; r < simple_.size(); ++r) t += chainCost(r, chains[r]);
    return t;
  }

  // The cheapest assignment of the deliveries to distinct robots, one each at most; none
  // when there are more deliveries than robots.
  Chains oneEach() {
    const std::size_t n = simple_.size();
    const std::size_t m = deliveries_.size();
    if (m > n) return {};
    // Rows: deliveries; columns: robots.
    std::vector<double> cost(m * n);
    startColumns(cost, n);
    search::AssignmentScratch scratch;
    const std::vector<std::size_t> column = search::cheapestColumns(cost, m, n, scratch);
    Chains chains(n);
    for (std::size_t k = 0; k < m; ++k) chains[column[k]].push_back(k);
    return chains;
  }

  // Chains of deliveries: the cheapest assignment of each delivery to a predecessor, a
  // robot's start or another delivery's drop (a path cover, priced with the cheapest weights
  // where the robot is not known), then repaired: cycles are cut where their link is
  // dearest, a robot that must end somewhere keeps only the first delivery of its chain and
  // one that would act for more rounds than the plan has only what fits, and what was cut
  // off goes delivery by delivery to the end of the chain of the robot it makes dearer by
  // the least (within the rounds when some robot has room). Empty when every robot must end
  // somewhere.
  Chains chained() {
    const std::size_t n = simple_.size();
    const std::size_t m = deliveries_.size();
    if (std::all_of(simple_.begin(), simple_.end(), [](const Simple& s) { return s.keepEnd; }))
      return {};
    std::vector<RobotId> team;
    for (const Simple& s : simple_) team.push_back(s.robot);
    const Costs cheap = p_.cheapestCosts(team);
    // Rows: deliveries; columns: robots, then the deliveries' drops.
    const std::size_t columns = n + m;
    std::vector<double> cost(m * columns);
    startColumns(cost, columns);
    for (std::size_t k = 0; k < m; ++k) {
      const Delivery& d = deliveries_[k];
      const double carry = cheap.move * double(d.moves) + cheap.pick + cheap.drop;
      for (std::size_t j = 0; j < m; ++j)
        cost[k * columns + n + j] =
            j == k ? kBig : entry(cheap.move * moves(deliveries_[j].to, d.from) + carry);
    }
    search::AssignmentScratch scratch;
    const std::vector<std::size_t> pred = search::cheapestColumns(cost, m, columns, scratch);
    std::vector<std::size_t> next(m, kNone);
    Chains chains(n);
    std::vector<std::uint8_t> reached(m, 0);
    for (std::size_t k = 0; k < m; ++k)
      if (pred[k] >= n) next[pred[k] - n] = k;
    std::vector<std::vector<std::size_t>> cut;  // chains cut off, to give to robots
    auto follow = [&](std::size_t k, std::vector<std::size_t>& into) {
      for (; k != kNone && !reached[k]; k = next[k]) {
        reached[k] = 1;
        into.push_back(k);
      }
    };
    for (std::size_t k = 0; k < m; ++k) {
      if (pred[k] >= n) continue;
      const std::size_t r = pred[k];
      std::vector<std::size_t> chain;
      follow(k, chain);
      if (simple_[r].keepEnd && chain.size() > 1) {
        std::vector<std::size_t> rest(chain.size() - 1);
        std::copy(chain.begin() + 1, chain.end(), rest.begin());
        cut.push_back(std::move(rest));
        chain.resize(1);
      }
      chains[r] = std::move(chain);
    }
    for (std::size_t k = 0; k < m; ++k) {
      if (reached[k]) continue;
      // A cycle: cut it before its dearest link.
      std::size_t head = k;
      double dearest = -1.0;
      for (std::size_t j = next[k];; j = next[j]) {
        const double c = cost[j * columns + pred[j]];
        if (c > dearest) {
          dearest = c;
          head = j;
        }
        if (j == k) break;
      }
      std::vector<std::size_t> chain;
      follow(head, chain);
      cut.push_back(std::move(chain));
    }
    // What was cut off, and the ends of chains longer than the horizon, go delivery by
    // delivery to the robot whose events they make dearer by the least within the horizon
    // (beyond it only when no robot has room).
    std::vector<std::size_t> loose;
    for (const auto& chain : cut) loose.insert(loose.end(), chain.begin(), chain.end());
    for (std::size_t r = 0; r < n; ++r)
      while (chains[r].size() > 1 && tooLong(r, chains[r])) {
        loose.push_back(chains[r].back());
        chains[r].pop_back();
      }
    for (std::size_t k : loose) {
      std::size_t best = kNone;
      double bestKey = 0.0;
      for (std::size_t r = 0; r < n; ++r) {
        const double was = chainCost(r, chains[r]);
        chains[r].push_back(k);
        const double key = chainCost(r, chains[r]) - was + (tooLong(r, chains[r]) ? kBig : 0.0);
        chains[r].pop_back();
        if (best == kNone || key < bestKey) {
          best = r;
          bestKey = key;
        }
      }
      chains[best].push_back(k);
    }
    return chains;
  }
};

// One pass of exchangeDeliveries over the robots whose plans make at most `maxOwn`
// deliveries; `budget`: events its replays may still step through.
void exchangeOnce(const Problem& p, PlanResult& plan, DistanceCache& dist,
                  const ExchangeOptions& opt, std::size_t maxOwn, std::size_t& budget,
                  ExchangeStats& stats) {
  std::vector<Simple> simple;
  std::vector<Delivery> deliveries;
  findSimple(p, plan.events, maxOwn, simple, deliveries);
  stats.robots = std::max(stats.robots, simple.size());
  stats.deliveries = std::max(stats.deliveries, deliveries.size());
  if (deliveries.empty() || deliveries.size() > opt.maxDeliveries || simple.size() < 2) return;
  // The team's run takes about as many rounds as the plan (each robot acting once per
  // round at most): no robot is given more to do than it can do in the plan's rounds.
  Exchange x(p, dist, std::move(simple), std::move(deliveries),
             roundsOf(plan.events, p.robots.size()));
  // Each distribution is carried out on a copy of the plan; the cheapest result is kept.
  std::optional<PlanResult> best;
  std::size_t bestGroups = 0, bestAccepted = 0;
  for (const Chains& to : x.candidates()) {
    const auto groups = x.groupsOf(to);
    if (groups.empty()) continue;
    PlanResult trial = plan;
    std::size_t accepted = 0;
    auto tryRun = [&](std::vector<Event> events, std::size_t count) {
      if (budget < events.size() || std::chrono::steady_clock::now() >= opt.deadline) return false;
      budget -= events.size();
      ++stats.replays;
      if (!replaysCheaper(p, events, trial.cost)) return false;
      trial.events = std::move(events);
      scoreRun(p, trial);
      accepted += count;
      return true;
    };
    if (!tryRun(x.rebuild(trial.events, groups, to), groups.size()) && groups.size() > 1) {
      // One group at a time, on top of those kept. The events of a robot not yet exchanged
      // are still those findSimple read, so the groups' deliveries are still theirs to give.
      for (const auto& g : groups) tryRun(x.rebuild(trial.events, {g}, to), 1);
    }
    if (accepted > 0 && (!best || trial.cost < best->cost - kEps)) {
      best = std::move(trial);
      bestGroups = groups.size();
      bestAccepted = accepted;
    }
  }
  if (!best) return;
  stats.groups += bestGroups;
  stats.accepted += bestAccepted;
  stats.saved += plan.cost - best->cost;
  plan = std::move(*best);
}

}  // namespace

ExchangeStats exchangeDeliveries(const Problem& p, PlanResult& plan, DistanceCache& dist,
                                 const ExchangeOptions& opt) {
  ExchangeStats stats;
  if (!opt.enabled || !plan.satisfied || plan.lasso || !p.disturbances.empty() ||
      !plan.noticed.empty())
    return stats;
  if (std::chrono::steady_clock::now() >= opt.deadline) return stats;
  std::size_t budget = opt.replayedEvents;
  // First the robots of one delivery (their exchanges seldom break a spec), then every robot
  // whose deliveries nobody else handles, on the result.
  exchangeOnce(p, plan, dist, opt, 1, budget, stats);
  if (std::chrono::steady_clock::now() < opt.deadline)
    exchangeOnce(p, plan, dist, opt, kNone, budget, stats);
  return stats;
}

}  // namespace lockstep::core::coord
