#include "core/search/team_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/model/run_replay.hpp"
#include "core/search/lower_bound.hpp"

namespace lockstep::core::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool integral(double w) {
  return w == std::floor(w);
}

// The cheapest walk to the first pick of a run, or 0 when a run may need none.
//
// Proof that it adds to the object-attributable bound. When no robot carries anything at the
// start, the first pick of any run takes an object from the region where it started (nothing
// has moved an object before it), and the robot that makes it walks there from its own start
// carrying nothing: at least w_move(R) * d(start(R), start(o)) for some robot R and object o.
// Those moves carry no object, so no object's attributable cost (its picks, its drops and the
// moves of whoever carries it) includes them. The object-attributable bound is positive only
// when some object must be picked (an `in`, `carry` or negated `in` atom that does not hold,
// with every object on the floor), so the walk is then part of every satisfying run.
double firstWalk(const Problem& p, const TeamState& s, DistanceCache& dist) {
  for (ObjectId held : s.carrying)
    if (held.valid()) return 0.0;
  double best = kInf;
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const double move = p.robots[r].costs.move;
    for (RegionId at : s.objectAt) {
      if (!at.valid()) continue;
      const std::uint32_t d = dist.distance(s.robotAt[r], at);
      if (d != Workspace::kUnreachable) best = std::min(best, move * d);
    }
  }
  return std::isinf(best) ? 0.0 : best;
}

// Whether every run that satisfies `f` makes atom `a` true at some point (a sufficient,
// syntactic test on the negation normal form): `a` itself, a conjunction with such a kid, a
// disjunction of such kids, `F g` and `h U g` with such a g.
bool demands(const ltl::FormulaStore& store, ltl::FormulaId f, ltl::AtomId a) {
  switch (store.op(f)) {
    case ltl::Op::Atom:
      return store.atomOf(f) == a;
    case ltl::Op::And:
      for (ltl::FormulaId k : store.kids(f))
        if (demands(store, k, a)) return true;
      return false;
    case ltl::Op::Or:
      for (ltl::FormulaId k : store.kids(f))
        if (!demands(store, k, a)) return false;
      return !store.kids(f).empty();
    case ltl::Op::Finally:
      return demands(store, store.kids(f)[0], a);
    case ltl::Op::Until:
      return demands(store, store.kids(f)[1], a);
    default:
      return false;
  }
}

// The cheapest assignment of rows to distinct columns (rows <= columns), by the Hungarian
// method with potentials: O(rows^2 columns).
double assignment(const std::vector<std::vector<double>>& cost) {
  const std::size_t n = cost.size();
  if (n == 0) return 0.0;
  const std::size_t m = cost[0].size();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<std::size_t> rowOf(m + 1, 0), way(m + 1, 0);  // 1-based rows; 0: none
  for (std::size_t i = 1; i <= n; ++i) {
    rowOf[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(m + 1, kInf);
    std::vector<std::uint8_t> used(m + 1, 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = rowOf[j0];
      double delta = kInf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double c = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (c < minv[j]) {
          minv[j] = c;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= m; ++j) {
        if (used[j]) {
          u[rowOf[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (rowOf[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      rowOf[j0] = rowOf[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  double total = 0.0;
  for (std::size_t j = 1; j <= m; ++j)
    if (rowOf[j] != 0) total += cost[rowOf[j] - 1][j - 1];
  return total;
}

// The walks to the objects' first picks, by assignment (the proof is at teamLowerBound).
// `formulas[r]`: robot r's formula, invalid when its spec holds.
double walksToFirstPicks(const Problem& p, const ltl::FormulaStore& store,
                         const std::vector<ltl::FormulaId>& formulas, const TeamState& s,
                         const std::vector<RobotId>& team, DistanceCache& dist) {
  for (ObjectId held : s.carrying)
    if (held.valid()) return 0.0;
  double move = kInf, pick = kInf, drop = kInf;
  for (const RobotDef& r : p.robots) {
    move = std::min(move, r.costs.move);
    pick = std::min(pick, r.costs.pick);
    drop = std::min(drop, r.costs.drop);
  }
  auto d = [&](RegionId a, RegionId b) {
    const std::uint32_t v = dist.distance(a, b);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };
  // need[o]: the object-attributable bound (as in the heuristic's object sum); target[o]: a
  // region o must visit in every satisfying run, when one is known.
  const std::size_t objects = p.objects.size();
  std::vector<double> need(objects, 0.0);
  std::vector<RegionId> target(objects);
  for (std::size_t r = 0; r < formulas.size(); ++r) {
    if (!formulas[r].valid()) continue;
    for (ltl::AtomId a : store.atomsOf(formulas[r])) {
      const ltl::Atom& atom = store.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At) continue;
      const std::size_t o = atom.object.index();
      need[o] = std::max(need[o], objectLowerBound(p, store, formulas[r], RobotId::fromIndex(r), s,
                                                   team, dist, atom.object));
      if (atom.kind == ltl::AtomKind::In && !target[o].valid() && demands(store, formulas[r], a))
        target[o] = atom.region;
    }
  }
  std::vector<std::size_t> picked;  // D: the objects every satisfying run picks
  for (std::size_t o = 0; o < objects; ++o)
    if (need[o] > 0.0 && s.objectAt[o].valid()) picked.push_back(o);
  // The assignment is cubic: 0.2 s for 500 objects; beyond this many, no walks are claimed.
  constexpr std::size_t kMaxAssigned = 1000;
  if (picked.empty() || picked.size() > kMaxAssigned) return 0.0;
  // Columns: robot starts, the last drops of the objects of D, and (at no cost) the last
  // drops of the other objects.
  const double big = 1e15;
  const std::size_t others = std::min(objects - picked.size(), picked.size());
  std::vector<std::vector<double>> cost(picked.size());
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const RegionId at = s.objectAt[picked[i]];
    std::vector<double>& row = cost[i];
    for (std::size_t r = 0; r < p.robots.size(); ++r)
      row.push_back(std::min(big, move * d(s.robotAt[r], at)));
    for (std::size_t k = 0; k < picked.size(); ++k) {
      const std::size_t o = picked[k];
      if (!target[o].valid()) {
        row.push_back(0.0);
      } else {
        const RegionId from = s.objectAt[o];
        const double claimed = std::max(0.0, need[o] - pick - drop - move * d(from, target[o]));
        row.push_back(std::min(big, std::max(0.0, move * d(target[o], at) - claimed)));
      }
    }
    row.resize(row.size() + others, 0.0);
  }
  const double total = assignment(cost);
  return total >= big ? 0.0 : total;
}

}  // namespace

// The bound is the largest of three, each a lower bound on the cost of every satisfying run:
//
// 1. The exact planner's heuristic in the initial state (JointHeuristic): robots' own costs
//    summed, one spec's team cost, or the object-attributable costs summed over objects (each
//    object's picks, drops and the moves of whoever carries it).
// 2. That object sum plus the walk to the first pick of the run (firstWalk).
// 3. That object sum plus the walks to the first pick of every object the run must pick
//    (walksToFirstPicks), when no robot carries anything at the start. Let D be the objects
//    whose attributable bound is positive: each is picked, the first time where it starts.
//    Every pick is preceded, for its robot, by its start or its last drop, and the empty
//    moves between are a walk from there; these walks carry nothing, so no object's
//    attributable cost contains them. Link each pick to its predecessor, and each drop after
//    which its object is picked again where it lies (an intermediate drop) to that re-pick.
//    Every event has at most one link out and one link in (a start or drop precedes at most
//    one pick; a pick re-picks after at most one drop), and a first pick has none in, so the
//    chain of links from the first pick of each object of D is a path, the paths of distinct
//    objects share no event, and each ends at a start or at some object's last drop. The
//    chain's walks add up, by the triangle inequality, to at least the distance from its end
//    to where o starts. When the end is the last drop, in x, of an object o' (o itself
//    included) that must visit a region t (`demands`), o' was carried at least
//    d(start(o'), t) + d(t, x); the bound of o' claims at most
//    `need(o') - pick - drop - d(start(o'), t)` of the second part, so the rest plus the
//    walks is at least d(t, start(o)) less that claim. Every walk and carry costs at least
//    the cheapest move. Hence the walks cost at least the cheapest assignment of the objects
//    of D to distinct ends: a robot's start (the distance), the last drop of an object of D
//    (d(t, start(o)) less the claim, or 0 when no region it must visit is known) or of an
//    object not in D (0); and they are disjoint from the attributable costs.
std::optional<double> teamLowerBound(const Problem& p, DistanceCache& distances) {
  if (!p.disturbances.empty()) return std::nullopt;
  RunReplay replay(p);
  replay.settle();
  std::vector<RobotId> team;
  std::vector<const ltl::Dfa*> dfas;
  std::vector<ltl::Dfa::State> q;
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const RobotId id = RobotId::fromIndex(r);
    team.push_back(id);
    dfas.push_back(&replay.dfa(id));
    q.push_back(replay.automaton(id));
    if (replay.dfa(id).dead(q.back())) return kInf;
  }
  // The A* heuristic of the exact planner is admissible in every state, the initial one too:
  // each of its three parts is a lower bound on the cost of every run that satisfies all
  // specs (see JointHeuristic), so its largest part is one on the optimum.
  JointHeuristic heuristic(p, replay.store(), team, distances, team, dfas);
  const JointHeuristic::Parts parts = heuristic.parts(replay.state(), q);
  double bound = parts.largest();
  if (std::isinf(bound)) return kInf;
  if (parts.objectSum > 0.0) {
    std::vector<ltl::FormulaId> formulas;
    for (std::size_t r = 0; r < p.robots.size(); ++r)
      formulas.push_back(dfas[r]->accepting(q[r]) ? ltl::FormulaId() : dfas[r]->formula(q[r]));
    const double walks =
        std::max(firstWalk(p, replay.state(), distances),
                 walksToFirstPicks(p, replay.store(), formulas, replay.state(), team, distances));
    bound = std::max(bound, parts.objectSum + walks);
  }
  bool integer = true;
  for (const RobotDef& r : p.robots)
    integer = integer && integral(r.costs.move) && integral(r.costs.pick) && integral(r.costs.drop);
  // The parts add up integers exactly when the weights are integers; the margin only guards
  // against rounding of fractional weights.
  return integer ? std::ceil(bound - 1e-9) : std::floor(bound + 1e-9);
}

}  // namespace lockstep::core::search
