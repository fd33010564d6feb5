#include "core/coord/delivery_exchange.hpp"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <numeric>
#include <optional>
#include <vector>

#include "core/search/pick_walks.hpp"

namespace lockstep::core::coord {
namespace {

constexpr double kEps = 1e-9;
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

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
  RegionId start, end;   // where it starts, where its plan ends
  bool keepEnd = false;  // its spec mentions `at`: it still ends where its plan ended
  std::size_t delivery = kNone;
  double cost = 0.0;  // of its events in the plan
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
void findSimple(const Problem& p, const std::vector<Event>& events, std::vector<Simple>& simple,
                std::vector<Delivery>& deliveries) {
  const TeamState s0 = TeamState::initial(p);
  const std::size_t nr = p.robots.size();
  std::vector<std::size_t> handled(p.objects.size(), 0);  // picks and drops per object
  for (const Event& e : events)
    if (e.kind != ActionKind::Move) ++handled[e.object.index()];
  // Per robot: 0 walking empty-handed, 1 carrying, 2 walking after its drop, 3 not simple.
  std::vector<std::uint8_t> phase(nr, 0);
  std::vector<RegionId> end(s0.robotAt);
  std::vector<double> cost(nr, 0.0);
  std::vector<Delivery> of(nr);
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
    switch (e.kind) {
      case ActionKind::Move:
        end[r] = e.to;
        if (ph == 1) {
          of[r].carrying.push_back(e);
          ++of[r].moves;
        }
        break;
      case ActionKind::Pick:
        if (ph != 0 || handled[e.object.index()] != 2 || !s0.objectAt[e.object.index()].valid()) {
          ph = 3;
          break;
        }
        ph = 1;
        of[r].pickAt = i;
        of[r].from = s0.objectAt[e.object.index()];
        of[r].carrying.push_back(e);
        break;
      case ActionKind::Drop:
        if (ph != 1) {
          ph = 3;
          break;
        }
        ph = 2;
        of[r].to = end[r];
        of[r].carrying.push_back(e);
        break;
    }
  }
  for (std::size_t r = 0; r < nr; ++r) {
    if (phase[r] == 3 || phase[r] == 1) continue;
    Simple sr;
    sr.robot = RobotId::fromIndex(r);
    sr.start = s0.robotAt[r];
    sr.end = end[r];
    sr.keepEnd = demandsAt(p, p.robots[r].spec);
    sr.cost = cost[r];
    if (phase[r] == 2) {
      sr.delivery = deliveries.size();
      of[r].owner = simple.size();
      deliveries.push_back(std::move(of[r]));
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

class Exchange {
 public:
  Exchange(const Problem& p, DistanceCache& dist, std::vector<Simple> simple,
           std::vector<Delivery> deliveries)
      : p_(p), dist_(dist), simple_(std::move(simple)), deliveries_(std::move(deliveries)) {}

  // The cheapest assignment of the deliveries to the simple robots: per simple robot, its
  // delivery (kNone for none). Empty when no assignment is cheaper than the plan's.
  std::vector<std::size_t> assign() {
    const std::size_t n = simple_.size();
    const std::size_t m = deliveries_.size();
    // Rows: deliveries; columns: robots; entry: what the robot's events cost with that
    // delivery, less what they cost with none (shifted to be non-negative).
    std::vector<double> idle(n), cost(m * n);
    for (std::size_t r = 0; r < n; ++r) idle[r] = idleCost(r);
    double lowest = 0.0;
    for (std::size_t k = 0; k < m; ++k)
      for (std::size_t r = 0; r < n; ++r) {
        cost[k * n + r] = deliveryCost(r, k) - idle[r];
        lowest = std::min(lowest, cost[k * n + r]);
      }
    for (double& c : cost) c -= lowest;
    search::AssignmentScratch scratch;
    const std::vector<std::size_t> column = search::cheapestColumns(cost, m, n, scratch);
    std::vector<std::size_t> to(n, kNone);
    for (std::size_t k = 0; k < m; ++k) to[column[k]] = k;
    double total = 0.0, before = 0.0;
    for (std::size_t r = 0; r < n; ++r) {
      total += newCost(r, to[r]);
      before += simple_[r].cost;
    }
    if (!(total < before - kEps)) return {};
    return to;
  }

  // The groups of robots the assignment `to` changes, largest saving first: robots joined
  // with the robot whose plan made the delivery they are given.
  std::vector<std::vector<std::size_t>> groupsOf(const std::vector<std::size_t>& to) {
    const std::size_t n = simple_.size();
    Groups g(n);
    for (std::size_t r = 0; r < n; ++r)
      if (to[r] != kNone) g.join(r, deliveries_[to[r]].owner);
    std::vector<std::vector<std::size_t>> members(n);
    for (std::size_t r = 0; r < n; ++r) members[g.find(r)].push_back(r);
    std::vector<std::pair<double, std::size_t>> saving;
    for (std::size_t root = 0; root < n; ++root) {
      if (members[root].size() < 2) continue;
      double s = 0.0;
      for (std::size_t r : members[root]) s += simple_[r].cost - newCost(r, to[r]);
      if (s > kEps) saving.emplace_back(-s, root);
    }
    std::sort(saving.begin(), saving.end());
    std::vector<std::vector<std::size_t>> out;
    for (const auto& [s, root] : saving) out.push_back(std::move(members[root]));
    return out;
  }

  // `events` with the robots of `groups` given the deliveries of `to`.
  std::vector<Event> rebuild(const std::vector<Event>& events,
                             const std::vector<std::vector<std::size_t>>& groups,
                             const std::vector<std::size_t>& to) {
    // Per robot of the problem: its group's index + 1, 0 when untouched.
    std::vector<std::size_t> groupOf(p_.robots.size(), 0);
    for (std::size_t g = 0; g < groups.size(); ++g)
      for (std::size_t r : groups[g]) groupOf[simple_[r].robot.index()] = g + 1;
    std::vector<std::uint8_t> placed(groups.size(), 0);
    std::vector<Event> out;
    out.reserve(events.size());
    std::vector<std::size_t> order;
    auto place = [&](std::size_t g) {
      placed[g] = 1;
      // The deliveries in the order the plan made them, each robot's walk to its end after.
      order.clear();
      for (std::size_t r : groups[g])
        if (to[r] != kNone) order.push_back(r);
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return deliveries_[to[a]].pickAt < deliveries_[to[b]].pickAt;
      });
      for (std::size_t r : order) {
        const Delivery& d = deliveries_[to[r]];
        const RobotId id = simple_[r].robot;
        appendWalk(p_.workspace, dist_, id, simple_[r].start, d.from, out);
        for (Event e : d.carrying) {
          e.robot = id;
          out.push_back(e);
        }
      }
      for (std::size_t r : groups[g])
        if (simple_[r].keepEnd)
          appendWalk(p_.workspace, dist_, simple_[r].robot,
                     to[r] == kNone ? simple_[r].start : deliveries_[to[r]].to, simple_[r].end,
                     out);
    };
    for (const Event& e : events) {
      const std::size_t g = groupOf[e.robot.index()];
      if (g == 0) {
        out.push_back(e);
        continue;
      }
      if (!placed[g - 1]) place(g - 1);
    }
    // Groups of robots that had no event (idle robots given a delivery by an idle owner do
    // not exist: every delivery comes from some event) go where the run ends.
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (!placed[g]) place(g);
    return out;
  }

  [[nodiscard]] std::size_t robots() const { return simple_.size(); }
  [[nodiscard]] std::size_t deliveries() const { return deliveries_.size(); }

 private:
  const Problem& p_;
  DistanceCache& dist_;
  std::vector<Simple> simple_;
  std::vector<Delivery> deliveries_;

  double moves(RegionId a, RegionId b) {
    if (a == b) return 0.0;
    const std::uint32_t d = dist_.distance(a, b);
    return d == Workspace::kUnreachable ? 1e12 : double(d);
  }
  // What simple robot r's events cost with no delivery.
  double idleCost(std::size_t r) {
    const Simple& s = simple_[r];
    if (s.delivery == kNone) return s.cost;
    return s.keepEnd ? p_.robot(s.robot).costs.move * moves(s.start, s.end) : 0.0;
  }
  // What simple robot r's events cost with delivery k.
  double deliveryCost(std::size_t r, std::size_t k) {
    const Simple& s = simple_[r];
    if (s.delivery == k) return s.cost;
    const Delivery& d = deliveries_[k];
    const Costs& c = p_.robot(s.robot).costs;
    const double walks = moves(s.start, d.from) + (s.keepEnd ? moves(d.to, s.end) : 0.0);
    return c.move * (walks + double(d.moves)) + c.pick + c.drop;
  }
  double newCost(std::size_t r, std::size_t k) {
    return k == kNone ? idleCost(r) : deliveryCost(r, k);
  }
};

bool cheaperRun(const Problem& p, const std::vector<Event>& events, double cost) {
  const RunReport rep = replay(p, events);
  return rep.legal && rep.allSatisfied() && rep.cost < cost - kEps;
}

}  // namespace

ExchangeStats exchangeDeliveries(const Problem& p, PlanResult& plan, DistanceCache& dist,
                                 const ExchangeOptions& opt) {
  ExchangeStats stats;
  if (!opt.enabled || !plan.satisfied || plan.lasso || !p.disturbances.empty() ||
      !plan.noticed.empty())
    return stats;
  std::vector<Simple> simple;
  std::vector<Delivery> deliveries;
  findSimple(p, plan.events, simple, deliveries);
  stats.robots = simple.size();
  stats.deliveries = deliveries.size();
  if (deliveries.empty() || deliveries.size() > opt.maxDeliveries || simple.size() < 2)
    return stats;
  Exchange x(p, dist, std::move(simple), std::move(deliveries));
  const std::vector<std::size_t> to = x.assign();
  if (to.empty()) return stats;
  const auto groups = x.groupsOf(to);
  stats.groups = groups.size();
  if (groups.empty()) return stats;
  std::size_t budget = opt.replayedEvents;
  auto tryRun = [&](std::vector<Event> events, std::size_t accepted) {
    if (budget < events.size()) return false;
    budget -= events.size();
    ++stats.replays;
    if (!cheaperRun(p, events, plan.cost)) return false;
    const double before = plan.cost;
    plan.events = std::move(events);
    scoreRun(p, plan);
    stats.saved += before - plan.cost;
    stats.accepted += accepted;
    return true;
  };
  if (tryRun(x.rebuild(plan.events, groups, to), groups.size())) return stats;
  if (groups.size() == 1) return stats;
  // One group at a time, on top of those kept. The events of a robot not yet exchanged are
  // still those findSimple read, so the groups' deliveries are still theirs to give.
  for (const auto& g : groups) tryRun(x.rebuild(plan.events, {g}, to), 1);
  return stats;
}

}  // namespace lockstep::core::coord
