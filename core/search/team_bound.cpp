#include "core/search/team_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/model/run_replay.hpp"
#include "core/search/lower_bound.hpp"
#include "core/search/pick_walks.hpp"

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

// The walks to the first picks of the objects every run must pick (pick_walks.hpp, where the
// proof is). `formulas[r]`: robot r's formula, invalid when its spec holds.
double walksToFirstPicks(const Problem& p, const ltl::FormulaStore& store,
                         const std::vector<ltl::FormulaId>& formulas, const TeamState& s,
                         const std::vector<RobotId>& team, DistanceCache& dist) {
  // Per object: the object-attributable bound (as in the heuristic's object sum) and a
  // region it must visit in every satisfying run, when one is known.
  std::vector<ObjectNeed> needs(p.objects.size());
  for (std::size_t o = 0; o < needs.size(); ++o) needs[o].object = ObjectId::fromIndex(o);
  for (std::size_t r = 0; r < formulas.size(); ++r) {
    if (!formulas[r].valid()) continue;
    for (ltl::AtomId a : store.atomsOf(formulas[r])) {
      const ltl::Atom& atom = store.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At) continue;
      ObjectNeed& n = needs[atom.object.index()];
      n.need = std::max(n.need, objectLowerBound(p, store, formulas[r], RobotId::fromIndex(r), s,
                                                 team, dist, atom.object));
      if (atom.kind == ltl::AtomKind::In && !n.target.valid() && demands(store, formulas[r], a))
        n.target = atom.region;
    }
  }
  AssignmentScratch scratch;
  return search::walksToFirstPicks(p, s, team, needs, dist, scratch);
}

}  // namespace

// The bound is the largest of three, each a lower bound on the cost of every satisfying run:
//
// 1. The exact planner's heuristic in the initial state (JointHeuristic): robots' own costs
//    summed, one spec's team cost, or the object-attributable costs summed over objects (each
//    object's picks, drops and the moves of whoever carries it), in a team of several robots
//    with the walks of 3 added (the heuristic computes them the same way).
// 2. That object sum plus the walk to the first pick of the run (firstWalk).
// 3. That object sum plus the walks to the first pick of every object the run must pick
//    (walksToFirstPicks: an assignment of those objects to robots' starts and objects' last
//    drops; the proof is in pick_walks.cpp). Those walks carry nothing, so no object's
//    attributable cost contains them.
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
  // each of its parts (ownSum, teamMax, objectSum + walks) is a lower bound on the cost of
  // every run that satisfies all specs (see JointHeuristic), so the largest is one on the
  // optimum.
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
