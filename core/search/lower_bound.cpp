#include "core/search/lower_bound.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace lockstep::core::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The one pass over a formula that every bound below makes: `v` gives the value of True,
// False and each atom (positive or negated), folds the kids' values of And (starting from
// True's value) and Or (from False's), and turns the value of what `F g` and `h U g` must
// reach, g, into theirs (the left side of Until costs nothing: it may hold already).
template <class V>
typename V::Value fold(const ltl::FormulaStore& store, ltl::FormulaId f, V& v) {
  using ltl::Op;
  switch (store.op(f)) {
    case Op::True:
      return v.truth();
    case Op::False:
      return v.falsity();
    case Op::Atom:
      return v.atom(store.atomInfo(store.atomOf(f)), true);
    case Op::NotAtom:
      return v.atom(store.atomInfo(store.atomOf(f)), false);
    case Op::And: {
      typename V::Value b = v.truth();
      for (ltl::FormulaId k : store.kids(f)) v.both(b, fold(store, k, v));
      return b;
    }
    case Op::Or: {
      typename V::Value b = v.falsity();
      for (ltl::FormulaId k : store.kids(f)) v.either(b, fold(store, k, v));
      return b;
    }
    case Op::Finally: {
      const ltl::FormulaId g = store.kids(f)[0];
      return v.eventually(g, fold(store, g, v));
    }
    case Op::Until: {
      const ltl::FormulaId g = store.kids(f)[1];
      return v.eventually(g, fold(store, g, v));
    }
    case Op::Release:  // not co-safe: these bounds are for co-safe specs; nothing is required
      return v.truth();
  }
  return v.truth();
}

// Folds of a single cost: conjunctions need their dearest kid, disjunctions their cheapest.
struct CostFold {
  using Value = double;
  static double truth() { return 0.0; }
  static double falsity() { return kInf; }
  static void both(double& acc, double kid) { acc = std::max(acc, kid); }
  static void either(double& acc, double kid) { acc = std::min(acc, kid); }
  static double eventually(ltl::FormulaId, double reach) { return reach; }
};

// What the bounds of one robot's formula in one team state read; also the fold of
// lowerBound (a Bound per subformula).
struct BoundContext {
  using Value = Bound;

  const Problem& p;
  const ltl::FormulaStore& store;
  RobotId robot;
  const TeamState& s;
  const std::vector<RobotId>& active;
  DistanceCache& dist;
  std::string* why;
  bool robotActive = false;

  double d(RegionId a, RegionId b) {
    if (a == b) return 0.0;  // without asking the cache, which would make a table for it
    const std::uint32_t v = dist.distance(a, b);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  }
  void explain(const std::string& text) {
    if (why && why->empty()) *why = text;
  }
  const std::string& rname(RobotId r) const { return p.robot(r).name; }
  std::string region(RegionId r) const { return p.workspace.regionName(r); }

  // The bounds of atom `a` (or of its negation).
  Bound atom(const ltl::Atom& a, bool positive) {
    switch (a.kind) {
      case ltl::AtomKind::At:
        return atAtom(a, positive);
      case ltl::AtomKind::Carry:
        return carryAtom(a, positive);
      case ltl::AtomKind::In:
        return inAtom(a, positive);
    }
    return {0, 0};
  }

  // at(r): the robot walks there; !at(r): it steps away.
  Bound atAtom(const ltl::Atom& a, bool positive) {
    const Costs& w = p.robot(robot).costs;
    const RegionId here = s.robotAt[robot.index()];
    if (positive) {
      if (here == a.region) return {0, 0};
      const double c = robotActive ? d(here, a.region) * w.move : kInf;
      if (std::isinf(c))
        explain(rname(robot) + " cannot reach region " + region(a.region) + " from " +
                region(here));
      return {c, c};
    }
    if (here != a.region) return {0, 0};
    const double c = robotActive && !p.workspace.neighbours(here).empty() ? w.move : kInf;
    if (std::isinf(c)) explain(rname(robot) + " cannot leave region " + region(here));
    return {c, c};
  }

  // carry(o): the robot picks o up; !carry(o): it puts o down.
  Bound carryAtom(const ltl::Atom& a, bool positive) {
    const Costs& w = p.robot(robot).costs;
    const RegionId here = s.robotAt[robot.index()];
    const ObjectId held = s.carrying[robot.index()];
    const std::string& on = p.object(a.object).name;
    if (positive) {
      if (held == a.object) return {0, 0};
      if (!robotActive) {
        explain(rname(robot) + " must carry " + on + " but may not act");
        return {kInf, kInf};
      }
      // The robot picks the object itself (after putting down what it holds). On the
      // floor, the object and the robot must also meet: the robot walks to it, or other
      // robots bring it part of the way (a first one walks to it, picks and drops it, and
      // the distance left is covered at no less than the cheapest move of anyone). Only
      // the pick and the drop are the robot's own for certain while others could help.
      const RegionId at = s.objectAt[a.object.index()];
      const double fixed = w.pick + (held.valid() ? w.drop : 0.0);
      double own = fixed, team = fixed;
      if (at.valid()) {
        const double walk = d(here, at) * w.move;
        double firstCarrier = kInf, cheapestMove = w.move;
        for (RobotId j : active) {
          if (j == robot) continue;
          const Costs& wj = p.robot(j).costs;
          firstCarrier =
              std::min(firstCarrier, d(s.robotAt[j.index()], at) * wj.move + wj.pick + wj.drop);
          cheapestMove = std::min(cheapestMove, wj.move);
        }
        const double helped = firstCarrier + d(here, at) * cheapestMove;
        team += std::min(walk, helped);
        if (std::isinf(helped)) own += walk;
      }
      if (std::isinf(team))
        explain(rname(robot) + " cannot reach object " + on + " from " + region(here));
      return {team, own};
    }
    if (held != a.object) return {0, 0};
    const double c = robotActive ? w.drop : kInf;
    return {c, c};
  }

  // in(o, r): someone brings o to r; !in(o, r): someone takes it away. None of it is the
  // robot's own for certain.
  Bound inAtom(const ltl::Atom& a, bool positive) {
    const RegionId at = s.objectAt[a.object.index()];
    const std::string& on = p.object(a.object).name;
    double best = kInf;
    if (positive) {
      if (at == a.region) return {0, 0};
      // On the floor: a first robot walks to the object and picks it; the object then
      // travels to the region, perhaps handed from robot to robot, so its moves cost at
      // least the cheapest move each, and a last robot drops it.
      double firstPick = kInf, cheapestMove = kInf, cheapestDrop = kInf;
      for (RobotId j : active) {
        const Costs& wj = p.robot(j).costs;
        const RegionId rj = s.robotAt[j.index()];
        double c;
        if (at.valid()) {
          firstPick = std::min(firstPick, d(rj, at) * wj.move + wj.pick);
          cheapestMove = std::min(cheapestMove, wj.move);
          cheapestDrop = std::min(cheapestDrop, wj.drop);
          continue;
        }
        if (s.carrying[j.index()] == a.object) {
          c = d(rj, a.region) * wj.move + wj.drop;
        } else {
          // Carried by someone else: that robot drops it first, then someone brings it.
          c = wj.pick + wj.drop;
        }
        best = std::min(best, c);
      }
      if (at.valid()) best = firstPick + d(at, a.region) * cheapestMove + cheapestDrop;
      if (std::isinf(best)) explain("no robot can bring " + on + " to region " + region(a.region));
      return {best, 0};
    }
    if (at != a.region) return {0, 0};
    for (RobotId j : active) {
      const Costs& wj = p.robot(j).costs;
      best = std::min(best, d(s.robotAt[j.index()], at) * wj.move + wj.pick);
    }
    if (std::isinf(best)) explain("no robot can take " + on + " out of region " + region(a.region));
    return {best, 0};
  }

  // Cost attributable to object `o` that making atom `a` (or its negation) true requires.
  double objectAtom(const ltl::Atom& a, bool positive, ObjectId o) {
    if (a.kind == ltl::AtomKind::At || a.object != o) return 0.0;
    const RegionId at = s.objectAt[o.index()];
    const ObjectId held = s.carrying[robot.index()];
    const auto [move, pick, drop] = p.cheapestCosts(active);
    if (a.kind == ltl::AtomKind::Carry) {
      if (positive) return held == o ? 0.0 : (robotActive ? p.robot(robot).costs.pick : kInf);
      return held == o ? p.robot(robot).costs.drop : 0.0;
    }
    if (!positive) return at == a.region ? pick : 0.0;
    if (at == a.region) return 0.0;
    if (at.valid()) return pick + drop + d(at, a.region) * move;
    const RobotId h = s.holder(o);
    if (std::find(active.begin(), active.end(), h) == active.end()) return kInf;
    // The holder carries it all the way, or hands it on (a pick and a drop more) to robots
    // that move it no cheaper than the cheapest move.
    const Costs& wh = p.robot(h).costs;
    const double far = d(s.robotAt[h.index()], a.region);
    return wh.drop + std::min(far * wh.move, pick + drop + far * move);
  }

  static Bound truth() { return {0, 0}; }
  static Bound falsity() { return {kInf, kInf}; }
  static void both(Bound& acc, const Bound& kid) {
    acc.team = std::max(acc.team, kid.team);
    acc.own = std::max(acc.own, kid.own);
  }
  static void either(Bound& acc, const Bound& kid) {
    acc.team = std::min(acc.team, kid.team);
    acc.own = std::min(acc.own, kid.own);
  }
  Bound eventually(ltl::FormulaId g, Bound reach);
  bool onlyOwnAt(ltl::FormulaId f) const;
};

// The robot's own cost of an `at`-only formula if it stood in region `from`.
struct CostFromRegion : CostFold {
  BoundContext& c;
  RegionId from;
  double move;

  double atom(const ltl::Atom& a, bool positive) const {
    if (positive) return from == a.region ? 0.0 : c.d(from, a.region) * move;
    return from == a.region ? move : 0.0;
  }
};

// The cost attributable to one object (objectLowerBound).
struct ObjectCost : CostFold {
  BoundContext& c;
  ObjectId object;

  double atom(const ltl::Atom& a, bool positive) const { return c.objectAtom(a, positive, object); }
};

// The bound of `F f` or `h U f` given f's bound b: b, or more when f is a conjunction
// `a & F g & ...` with an atom a. Once a first becomes true the robot stands in a known region
// L, and g must hold from then on, so the costs before and after add up: bound(a) + bound(g
// from L). Used when g only mentions the robot's own `at` atoms and L is certain: `at(L)`, or
// `in(o, L)` / `carry(o)` when this robot is the only one acting (it must make the drop or the
// pick itself).
Bound BoundContext::eventually(ltl::FormulaId f, Bound b) {
  if (store.op(f) != ltl::Op::And || !robotActive) return b;
  const bool alone = active.size() == 1;
  const auto kids = store.kids(f);
  for (ltl::FormulaId a : kids) {
    if (store.op(a) != ltl::Op::Atom) continue;
    const ltl::Atom& anchor = store.atomInfo(store.atomOf(a));
    if (holds(anchor, robot, s)) continue;
    RegionId at;
    if (anchor.kind == ltl::AtomKind::At)
      at = anchor.region;
    else if (alone && anchor.kind == ltl::AtomKind::In)
      at = anchor.region;
    else if (alone && anchor.kind == ltl::AtomKind::Carry)
      at = s.objectAt[anchor.object.index()];
    if (!at.valid()) continue;
    CostFromRegion from{{}, *this, at, p.robot(robot).costs.move};
    double after = 0.0;
    for (ltl::FormulaId g : kids)
      if (g != a && store.op(g) == ltl::Op::Finally && onlyOwnAt(g))
        after = std::max(after, fold(store, g, from));
    if (after == 0.0) continue;
    const Bound first = fold(store, a, *this);
    b.team = std::max(b.team, first.team + after);
    b.own = std::max(b.own, first.own + after);
  }
  return b;
}

// Whether every atom of f (on both sides of an Until) is an `at` atom.
bool BoundContext::onlyOwnAt(ltl::FormulaId f) const {
  const ltl::Op op = store.op(f);
  if (op == ltl::Op::Atom || op == ltl::Op::NotAtom)
    return store.atomInfo(store.atomOf(f)).kind == ltl::AtomKind::At;
  for (ltl::FormulaId k : store.kids(f))
    if (!onlyOwnAt(k)) return false;
  return true;
}

}  // namespace

Bound lowerBound(const Problem& problem, const ltl::FormulaStore& store, ltl::FormulaId f,
                 RobotId robot, const TeamState& state, const std::vector<RobotId>& active,
                 DistanceCache& distances, std::string* why) {
  BoundContext ctx{problem, store, robot, state, active, distances, why};
  ctx.robotActive = std::find(active.begin(), active.end(), robot) != active.end();
  Bound b = fold(store, f, ctx);
  if (why && !std::isinf(b.team) && !std::isinf(b.own)) why->clear();
  return b;
}

double objectLowerBound(const Problem& problem, const ltl::FormulaStore& store, ltl::FormulaId f,
                        RobotId robot, const TeamState& state, const std::vector<RobotId>& active,
                        DistanceCache& distances, ObjectId object) {
  BoundContext ctx{problem, store, robot, state, active, distances, nullptr};
  ctx.robotActive = std::find(active.begin(), active.end(), robot) != active.end();
  ObjectCost cost{{}, ctx, object};
  return fold(store, f, cost);
}

JointHeuristic::JointHeuristic(const Problem& problem, ltl::FormulaStore& store,
                               const std::vector<RobotId>& active, DistanceCache& distances,
                               std::vector<RobotId> tracked, std::vector<const ltl::Dfa*> dfas)
    : p_(problem),
      store_(store),
      active_(active),
      dist_(distances),
      tracked_(std::move(tracked)),
      dfas_(std::move(dfas)),
      objectNeed_(problem.objects.size(), 0.0),
      objectTouched_(problem.objects.size(), 0),
      objectsOf_(tracked_.size()),
      objectTarget_(problem.objects.size()) {
  assert(dfas_.size() == tracked_.size() && "one automaton per tracked robot");
  if (active_.size() == 1) {
    const auto it = std::find(tracked_.begin(), tracked_.end(), active_[0]);
    if (it != tracked_.end()) alone_ = static_cast<std::size_t>(it - tracked_.begin());
  }
}

double JointHeuristic::Parts::largest() const {
  return std::max({ownSum, teamMax, objectSum + walks});
}

JointHeuristic::Parts JointHeuristic::parts(const TeamState& s,
                                            const std::vector<ltl::Dfa::State>& q) {
  double ownSum = 0.0, teamMax = 0.0;
  bool infinite = false;
  for (std::size_t t = 0; t < q.size() && !infinite; ++t) {
    const ltl::Dfa& d = *dfas_[t];
    if (d.accepting(q[t])) continue;
    const ltl::FormulaId f = d.formula(q[t]);
    Bound b = lowerBound(p_, store_, f, tracked_[t], s, active_, dist_);
    if (t == alone_) {
      if (sequenceOf_.size() <= q[t]) sequenceOf_.resize(q[t] + 1);
      auto& sequence = sequenceOf_[q[t]];
      if (!sequence) sequence.emplace(store_, f);
      const double alone = (*sequence)(p_, tracked_[t], s, dist_);
      b.own = std::max(b.own, alone);
      b.team = std::max(b.team, alone);
    }
    ownSum += b.own;
    teamMax = std::max(teamMax, b.team);
    if (std::isinf(teamMax) || std::isinf(ownSum)) {
      infinite = true;
      break;
    }
    const FormulaObjects& fo = formulaObjects(t, q[t]);
    for (std::size_t i = 0; i < fo.objects.size(); ++i) {
      const ObjectId o = fo.objects[i];
      const double need = objectLowerBound(p_, store_, f, tracked_[t], s, active_, dist_, o);
      if (!objectTouched_[o.index()]) {
        objectTouched_[o.index()] = 1;
        touched_.push_back(o.index());
      }
      objectNeed_[o.index()] = std::max(objectNeed_[o.index()], need);
      if (!objectTarget_[o.index()].valid()) objectTarget_[o.index()] = fo.targets[i];
    }
  }
  std::sort(touched_.begin(), touched_.end());
  double objectSum = 0.0;
  for (std::size_t o : touched_) objectSum += objectNeed_[o];
  double walks = 0.0;
  if (!infinite && active_.size() > 1 && objectSum > 0.0) {
    needs_.clear();
    for (std::size_t o : touched_)
      needs_.push_back({ObjectId::fromIndex(o), objectNeed_[o], objectTarget_[o]});
    walks = walksToFirstPicks(p_, s, active_, needs_, dist_, assignment_);
  }
  for (std::size_t o : touched_) {
    objectNeed_[o] = 0.0;
    objectTouched_[o] = 0;
    objectTarget_[o] = RegionId();
  }
  touched_.clear();
  if (infinite) return {kInf, kInf, kInf, 0.0};
  return {ownSum, objectSum, teamMax, walks};
}

const JointHeuristic::FormulaObjects& JointHeuristic::formulaObjects(std::size_t t,
                                                                     ltl::Dfa::State q) {
  auto& cache = objectsOf_[t];
  if (cache.size() <= q) cache.resize(q + 1);
  FormulaObjects& entry = cache[q];
  if (!entry.computed) {
    entry.computed = true;
    const ltl::FormulaId f = dfas_[t]->formula(q);
    for (ltl::AtomId a : store_.atomsOf(f)) {
      const ltl::Atom& atom = store_.atomInfo(a);
      if (atom.kind == ltl::AtomKind::At) continue;
      auto it = std::find(entry.objects.begin(), entry.objects.end(), atom.object);
      if (it == entry.objects.end()) {
        entry.objects.push_back(atom.object);
        entry.targets.emplace_back();
        it = entry.objects.end() - 1;
      }
      RegionId& target = entry.targets[static_cast<std::size_t>(it - entry.objects.begin())];
      if (atom.kind == ltl::AtomKind::In && !target.valid() && demands(store_, f, a))
        target = atom.region;
    }
  }
  return entry;
}

}  // namespace lockstep::core::search
