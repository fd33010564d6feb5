#include "core/plan/robot_plan.hpp"

#include "core/plan/delivery_order.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace lockstep::core::plan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// What the automaton's atoms ask of the robot: regions to be in, places for objects, objects
// to carry.
struct Targets {
  std::vector<RegionId> at;
  std::vector<ObjectId> objects;          // mentioned by any atom, sorted
  std::vector<std::vector<RegionId>> in;  // per entry of `objects`
  std::vector<std::uint8_t> carry;        // per entry of `objects`

  Targets(const ltl::FormulaStore& store, const ltl::Dfa& dfa) {
    for (ltl::AtomId a : dfa.atoms()) {
      const ltl::Atom& atom = store.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At) {
        at.push_back(atom.region);
      } else {
        objects.push_back(atom.object);
      }
    }
    std::sort(at.begin(), at.end());
    at.erase(std::unique(at.begin(), at.end()), at.end());
    std::sort(objects.begin(), objects.end());
    objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
    in.resize(objects.size());
    carry.assign(objects.size(), 0);
    for (ltl::AtomId a : dfa.atoms()) {
      const ltl::Atom& atom = store.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At) continue;
      const std::size_t k = slot(atom.object);
      if (atom.kind == ltl::AtomKind::In)
        in[k].push_back(atom.region);
      else
        carry[k] = 1;
    }
    for (auto& v : in) std::sort(v.begin(), v.end());
  }
  [[nodiscard]] std::size_t slot(ObjectId o) const {
    return static_cast<std::size_t>(std::lower_bound(objects.begin(), objects.end(), o) -
                                    objects.begin());
  }
  static bool contains(const std::vector<RegionId>& v, RegionId r) {
    return std::binary_search(v.begin(), v.end(), r);
  }
};

// The region nearest to `from` (by moves; `from` itself first) that is not in `avoid`.
RegionId nearestOutside(const Workspace& ws, RegionId from, const std::vector<RegionId>& avoid) {
  if (!Targets::contains(avoid, from)) return from;
  std::vector<RegionId> frontier{from}, seen{from};
  for (std::size_t depth = 0; depth < 64 && !frontier.empty(); ++depth) {
    std::vector<RegionId> next;
    for (RegionId r : frontier)
      for (RegionId nb : ws.neighbours(r)) {
        if (std::find(seen.begin(), seen.end(), nb) != seen.end()) continue;
        if (!Targets::contains(avoid, nb)) return nb;
        seen.push_back(nb);
        next.push_back(nb);
      }
    frontier = std::move(next);
  }
  return {};
}

struct Node {
  PlanState state;
  ltl::Dfa::State q;
  double g;
  std::int32_t parent;
  Action action;  // the transition from the parent
};

struct KeyHash {
  std::size_t operator()(const std::vector<std::uint32_t>& k) const noexcept {
    std::uint64_t h = k.size();
    for (std::uint32_t v : k) h = mix(h ^ v);
    return static_cast<std::size_t>(h);
  }
};

}  // namespace

PlanState planStateOf(const TeamState& s, RobotId r) {
  return {s.robotAt[r.index()], s.carrying[r.index()], s.objectAt};
}

std::uint64_t letterOf(const ltl::FormulaStore& store, const ltl::Dfa& dfa, const PlanState& q) {
  std::uint64_t letter = 0;
  const auto atoms = dfa.atoms();
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    const ltl::Atom& a = store.atomInfo(atoms[i]);
    bool v = false;
    switch (a.kind) {
      case ltl::AtomKind::At:
        v = q.robotAt == a.region;
        break;
      case ltl::AtomKind::In:
        v = q.objectAt[a.object.index()] == a.region;
        break;
      case ltl::AtomKind::Carry:
        v = q.carrying == a.object;
        break;
    }
    if (v) letter |= std::uint64_t{1} << i;
  }
  return letter;
}

double actionCost(const Costs& w, DistanceCache& distances, RegionId robotAt, ObjectId carrying,
                  RegionId objectAt, const Action& a) {
  auto d = [&](RegionId x, RegionId y) {
    const std::uint32_t v = distances.distance(x, y);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };
  const bool holds = carrying.valid() && carrying == a.object;
  // Something else in hand must be put down first (where the robot stands).
  const double free = carrying.valid() && !holds && a.kind != StepKind::Go ? w.drop : 0.0;
  switch (a.kind) {
    case StepKind::Go:
      return d(robotAt, a.region) * w.move;
    case StepKind::Pick:
      if (holds) return 0.0;
      if (!objectAt.valid()) return kInf;
      return free + d(robotAt, objectAt) * w.move + w.pick;
    case StepKind::Deliver:
      if (holds) return d(robotAt, a.region) * w.move + w.drop;
      if (!objectAt.valid()) return kInf;
      if (objectAt == a.region) return 0.0;
      return free + (d(robotAt, objectAt) + d(objectAt, a.region)) * w.move + w.pick + w.drop;
  }
  return kInf;
}

RobotPlan planRobot(const Problem& problem, const ltl::FormulaStore& store, ltl::Dfa& dfa,
                    RobotId robot, const TeamState& s, ltl::Dfa::State q0, DistanceCache& distances,
                    const PlanOptions& options) {
  // A batch of many deliveries: searching T' would explode, so the visits are ordered.
  const auto batch = batchVisits(store, dfa.formula(q0));
  if (batch && batch->size() > options.maxSearchedVisits) {
    RobotPlan ordered = planBatch(problem, store, dfa, robot, s, q0, distances);
    if (ordered.found) return ordered;
  }
  RobotPlan plan;
  plan.robot = robot;
  const Costs& w = problem.robot(robot).costs;
  const Workspace& ws = problem.workspace;
  const Targets t(store, dfa);
  std::vector<ObjectId> relevant = t.objects;
  const ObjectId held = s.carrying[robot.index()];
  if (held.valid() && !std::binary_search(relevant.begin(), relevant.end(), held)) {
    relevant.push_back(held);
    std::sort(relevant.begin(), relevant.end());
  }
  auto targetsIn = [&](ObjectId o) -> const std::vector<RegionId>& {
    static const std::vector<RegionId> none;
    const std::size_t k = t.slot(o);
    return k < t.objects.size() && t.objects[k] == o ? t.in[k] : none;
  };
  auto wantsCarry = [&](ObjectId o) {
    const std::size_t k = t.slot(o);
    return k < t.objects.size() && t.objects[k] == o && t.carry[k];
  };
  auto d = [&](RegionId x, RegionId y) {
    const std::uint32_t v = distances.distance(x, y);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };

  std::vector<Node> nodes;
  std::unordered_map<std::vector<std::uint32_t>, std::int32_t, KeyHash> index;
  auto keyOf = [&](const PlanState& st, ltl::Dfa::State q) {
    std::vector<std::uint32_t> k{st.robotAt.value, st.carrying.value, q};
    for (ObjectId o : relevant) k.push_back(st.objectAt[o.index()].value);
    return k;
  };
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  nodes.push_back({planStateOf(s, robot), q0, 0.0, -1, {}});
  index.emplace(keyOf(nodes[0].state, q0), 0);
  open.push({0.0, 0});
  std::int32_t goal = -1;
  std::vector<std::uint8_t> closed;
  while (!open.empty()) {
    // Plain copies, not structured bindings: lambdas below capture them (C++20 does not let
    // a lambda capture a structured binding, and clang rejects it).
    const double g = open.top().first;
    const std::int32_t ni = open.top().second;
    open.pop();
    const auto idx = static_cast<std::size_t>(ni);
    if (closed.size() <= idx) closed.resize(nodes.size(), 0);
    if (closed[idx] || g > nodes[idx].g) continue;
    closed[idx] = 1;
    if (dfa.accepting(nodes[idx].q)) {
      goal = ni;
      break;
    }
    if (nodes.size() > options.maxNodes) {
      plan.reason = "the plan search stopped after " + std::to_string(nodes.size()) + " states";
      break;
    }
    const PlanState cur = nodes[idx].state;
    const ltl::Dfa::State cq = nodes[idx].q;
    auto push = [&](PlanState next, double cost, const Action& a) {
      if (std::isinf(cost)) return;
      const ltl::Dfa::State nq = dfa.step(cq, letterOf(store, dfa, next));
      if (dfa.dead(nq)) return;
      auto key = keyOf(next, nq);
      const double ng = g + cost;
      auto it = index.find(key);
      if (it != index.end()) {
        Node& n = nodes[static_cast<std::size_t>(it->second)];
        if (ng >= n.g - 1e-12) return;
        n.g = ng;
        n.parent = ni;
        n.action = a;
        n.state = std::move(next);
        open.push({ng, it->second});
        return;
      }
      const auto id = static_cast<std::int32_t>(nodes.size());
      nodes.push_back({std::move(next), nq, ng, ni, a});
      index.emplace(std::move(key), id);
      open.push({ng, id});
    };
    // Go: to every `at` target, and out of the way when the robot stands on one.
    std::vector<RegionId> goTargets = t.at;
    if (Targets::contains(t.at, cur.robotAt)) {
      const RegionId away = nearestOutside(ws, cur.robotAt, t.at);
      if (away.valid()) goTargets.push_back(away);
    }
    for (RegionId r : goTargets) {
      if (r == cur.robotAt) continue;
      PlanState next = cur;
      next.robotAt = r;
      push(std::move(next), d(cur.robotAt, r) * w.move, {robot, StepKind::Go, {}, r, 0});
    }
    for (ObjectId o : relevant) {
      const RegionId at = cur.objectAt[o.index()];
      const bool holding = cur.carrying == o;
      if (!holding && (!at.valid() || cur.carrying.valid())) continue;
      const RegionId from = holding ? cur.robotAt : at;
      // Deliver: to every `in` target of o, or out of the way of the ones it is in.
      std::vector<RegionId> places = targetsIn(o);
      if (holding || Targets::contains(places, at)) {
        const RegionId away = nearestOutside(ws, from, places);
        if (away.valid()) places.push_back(away);
      }
      for (RegionId r : places) {
        if (!holding && r == at) continue;
        PlanState next = cur;
        next.robotAt = r;
        next.carrying = ObjectId();
        next.objectAt[o.index()] = r;
        const double c = holding ? d(from, r) * w.move + w.drop
                                 : (d(cur.robotAt, at) + d(at, r)) * w.move + w.pick + w.drop;
        push(std::move(next), c, {robot, StepKind::Deliver, o, r, 0});
      }
      if (!holding && wantsCarry(o)) {
        PlanState next = cur;
        next.robotAt = at;
        next.carrying = o;
        next.objectAt[o.index()] = RegionId();
        push(std::move(next), d(cur.robotAt, at) * w.move + w.pick,
             {robot, StepKind::Pick, o, {}, 0});
      }
    }
  }
  plan.nodes = nodes.size();
  if (goal < 0 && batch && nodes.size() > options.maxNodes) {
    RobotPlan ordered = planBatch(problem, store, dfa, robot, s, q0, distances);
    ordered.nodes = plan.nodes;
    if (ordered.found) return ordered;
  }
  if (goal < 0) {
    if (plan.reason.empty())
      plan.reason = "no run of its extended transition system satisfies the spec of " +
                    problem.robot(robot).name;
    return plan;
  }
  std::vector<std::int32_t> path;
  for (std::int32_t k = goal; k >= 0; k = nodes[static_cast<std::size_t>(k)].parent)
    path.push_back(k);
  std::reverse(path.begin(), path.end());
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Node& n = nodes[static_cast<std::size_t>(path[i])];
    plan.states.push_back(n.state);
    if (i > 0) {
      Action a = n.action;
      a.index = static_cast<std::uint32_t>(i);
      plan.actions.push_back(a);
    }
  }
  plan.cost = nodes[static_cast<std::size_t>(goal)].g;
  plan.locks.assign(plan.states.size(), {});
  plan.found = true;
  return plan;
}

void lockPlan(RobotPlan& plan, const Problem& problem, const ltl::FormulaStore& store,
              ltl::Dfa& dfa, ltl::Dfa::State qBefore, ltl::Dfa::State q,
              const PlanOptions& options) {
  plan.locks.assign(plan.states.size(), {});
  if (!plan.found || plan.states.size() < 2) return;
  const Targets t(store, dfa);
  const std::size_t a = plan.states.size() - 1;
  std::vector<std::uint64_t> letters;
  for (const PlanState& st : plan.states) letters.push_back(letterOf(store, dfa, st));

  // Does the plan's word, with state i replaced by `v` (inserted after q0 when i == 0), still
  // satisfy the spec?
  auto satisfiesWith = [&](std::size_t i, const PlanState& v) {
    ltl::Dfa::State s = i == 0 ? dfa.step(qBefore, letters[0]) : q;
    if (i == 0) s = dfa.step(s, letterOf(store, dfa, v));
    for (std::size_t k = 1; k <= a && !dfa.accepting(s); ++k) {
      s = dfa.step(s, k == i ? letterOf(store, dfa, v) : letters[k]);
      if (dfa.dead(s)) return false;
    }
    return dfa.accepting(s);
  };
  // The places another robot could leave object o in: its targets, out of the way, carried.
  auto alternatives = [&](ObjectId o, RegionId now) {
    std::vector<RegionId> out;
    const std::size_t k = t.slot(o);
    const std::vector<RegionId>& targets = t.in[k];
    for (RegionId r : targets)
      if (r != now) out.push_back(r);
    const RegionId from = now.valid() ? now : problem.robot(plan.robot).start;
    const RegionId away = nearestOutside(problem.workspace, from, targets);
    if (away.valid() && away != now && (now.valid() && Targets::contains(targets, now)))
      out.push_back(away);
    if (now.valid()) out.push_back(RegionId());  // carried by someone else
    return out;
  };

  const std::size_t first = options.lockInitialState ? 0 : 1;
  for (std::size_t i = first; i < a; ++i) {
    const PlanState& st = plan.states[i];
    std::vector<ObjectId> candidates;
    for (ObjectId o : t.objects) {
      if (st.carrying == o) continue;
      if (i > 0 && plan.actions[i - 1].object == o) continue;  // just moved by this robot
      if (plan.actions[i].object == o) continue;               // moved next (Def. 13.4)
      candidates.push_back(o);
    }
    std::vector<ObjectId>& locks = plan.locks[i];
    auto locked = [&](ObjectId o) {
      return std::find(locks.begin(), locks.end(), o) != locks.end();
    };
    for (ObjectId o : candidates) {
      for (RegionId r : alternatives(o, st.objectAt[o.index()])) {
        PlanState v = st;
        v.objectAt[o.index()] = r;
        if (!satisfiesWith(i, v)) {
          locks.push_back(o);
          break;
        }
      }
    }
    // Two objects moved together (bounded): lock one of them, chosen by the seeded generator.
    if (candidates.size() <= 6) {
      for (std::size_t x = 0; x < candidates.size(); ++x)
        for (std::size_t y = x + 1; y < candidates.size(); ++y) {
          const ObjectId ox = candidates[x], oy = candidates[y];
          if (locked(ox) || locked(oy)) continue;
          bool broken = false;
          for (RegionId rx : alternatives(ox, st.objectAt[ox.index()])) {
            for (RegionId ry : alternatives(oy, st.objectAt[oy.index()])) {
              PlanState v = st;
              v.objectAt[ox.index()] = rx;
              v.objectAt[oy.index()] = ry;
              if (!satisfiesWith(i, v)) {
                broken = true;
                break;
              }
            }
            if (broken) break;
          }
          if (broken) {
            const std::uint64_t r = mix(options.seed ^ mix(plan.robot.value * 1315423911ull + i));
            locks.push_back((r & 1) ? oy : ox);
          }
        }
    }
    std::sort(locks.begin(), locks.end());
  }
}

std::string describe(const Problem& problem, const Action& a) {
  const std::string& rn = problem.robot(a.robot).name;
  const std::string idx = " (#" + std::to_string(a.index) + ")";
  switch (a.kind) {
    case StepKind::Go:
      return rn + ": go to " + problem.workspace.regionName(a.region) + idx;
    case StepKind::Deliver:
      return rn + ": " + problem.object(a.object).name + " -> " +
             problem.workspace.regionName(a.region) + idx;
    case StepKind::Pick:
      return rn + ": take " + problem.object(a.object).name + idx;
  }
  return "?";
}

}  // namespace lockstep::core::plan
