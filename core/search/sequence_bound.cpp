#include "core/search/sequence_bound.hpp"

#include <algorithm>
#include <limits>

// Why the bound is admissible. Let robot R be the only robot that acts, and take any run from
// state s that satisfies the formula f. Every other robot stays where it is and keeps what it
// carries, so every object changes place only by R's picks and drops, and R carries at most
// one object at a time.
//
// Goals. Reading f top-down, a disjunction needs one of its kids, a conjunction all of them,
// and `F g` or `h U g` needs g at some moment t from now on (the left side of Until is
// dropped: that only asks less). So the run satisfies every goal of at least one alternative
// (a set of goals, below) of f; dropping goals, or replacing a disjunction of too many
// alternatives by "nothing", only asks less again. Within `F g`, the atoms of g hold at g's
// moment t, and the goals of g's own `F`s at moments >= t; so an `at` goal nested in such an
// `F` comes no earlier than the moments of the atoms beside that `F` (its `after` bits, which
// chains such as `F (in(o, a) & F at(b))` give). Other goals get no order from the formula: an
// object may lie in place long before a later `in` is asked for.
//
// Moments. For each goal not already met in s, pick one event of the run: for at(b), the moment
// R stands in b (after its `after` goals' events, taken as the earliest such visit); for
// in(o, a), the first drop of o in a (o is not in a now, and only R moves it); for carry(o),
// the first pick of o. The first pick of an object o that R does not carry now happens where o
// lies now, and it comes before every drop of o. Goals with the same atom and no order share
// their event; at goals with an order are kept apart (they may be different visits), which is
// still sound since several stops may be the same moment. Ordered that way, each event's
// predecessor events (`after`) are no later, by induction over the nesting.
//
// Cost. Listing the stops (regions of those events) in the order the run reaches them gives a
// sequence that starts where R stands now and respects every `after`; R's moves cover at least
// the shortest-path distance between consecutive stops (the triangle inequality), so their
// cost is at least `move` times the shortest such tour, found by a DP over subsets of stops.
// Picks and drops are disjoint from the moves and from each other: an object o that must
// reach k distinct regions is dropped at least k times and, when R does not carry it now,
// picked at least k times (each drop follows a pick since the previous one); carry(o) needs
// one pick; and if R carries an object with no `in` goal while another must be picked, R drops
// it first. An atom already true in s is taken as met (its moment may be now); an `at` goal is
// met when R stands there and its `after` goals are met. Objects carried by an idle robot can
// never be moved, so their goals are dropped (the formula cannot then be satisfied at all).
//
// Orders of first picks. A conjunct `h U g` of f at the top level (under conjunctions and
// disjunctions only, so evaluated from the run's first state on), with `!carry(o)` a conjunct of
// h, and R not carrying o now: g holds at some moment t with carry(o) false at every moment
// before t. R's first pick of o makes carry(o) true, so it leads to a moment >= t, while each
// event of a goal of g that holds at t (a `now` goal of g not met in s) leads to a moment <= t.
// For a goal about another object or an `at` goal, one action is not both (a pick moves nothing
// else and does not move R), so the pick stop of o (if o must be picked at all) comes after
// that goal's stop. Goals of g about o itself are left out of the order (o's first pick is the
// event of carry(o), and an in(o, a) not met needs a pick first). Such an order is not a goal
// (`pickOrder`): it asks nothing when o need not be picked.

namespace lockstep::core::search {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Caps that keep the bound cheap; past them goals are dropped, which keeps it admissible.
constexpr std::size_t kMaxGoals = 16;         // per alternative, as read off the formula
constexpr std::size_t kMaxAlternatives = 16;  // per formula
constexpr std::size_t kMaxStops = 9;          // regions of one tour (the DP is 2^n n^2)
constexpr std::size_t kMaxTours = 1u << 14;   // stops keys remembered (see tours_)

using Goal = SequenceBound::Goal;
using Goals = SequenceBound::Goals;

// x & y: y's goals appended to x's; a goal without order that x already has is shared.
Goals conjoin(const Goals& x, const Goals& y) {
  if (x.size() + y.size() > kMaxGoals) return x.size() >= y.size() ? x : y;
  Goals out = x;
  std::vector<std::uint32_t> index(y.size());
  for (std::size_t j = 0; j < y.size(); ++j) {
    auto same = y[j].after == 0
                    ? std::find(out.begin(), out.begin() + static_cast<long>(x.size()), y[j])
                    : out.begin() + static_cast<long>(x.size());
    if (same != out.begin() + static_cast<long>(x.size())) {
      index[j] = static_cast<std::uint32_t>(same - out.begin());
    } else {
      index[j] = static_cast<std::uint32_t>(out.size());
      out.push_back(y[j]);
    }
  }
  for (std::size_t j = 0; j < y.size(); ++j) {
    if (y[j].after == 0) continue;
    std::uint32_t bits = 0;
    for (std::size_t k = 0; k < y.size(); ++k)
      if (y[j].after >> k & 1u) bits |= 1u << index[k];
    out[index[j]].after = bits;
  }
  return out;
}

// The objects whose carrying conjunct h forbids (`!carry(o)`, alone or in a conjunction).
std::vector<ObjectId> forbiddenCarries(const ltl::FormulaStore& store, ltl::FormulaId h) {
  std::vector<ObjectId> out;
  auto take = [&](ltl::FormulaId k) {
    if (store.op(k) != ltl::Op::NotAtom) return;
    const ltl::Atom& a = store.atomInfo(store.atomOf(k));
    if (a.kind == ltl::AtomKind::Carry) out.push_back(a.object);
  };
  if (store.op(h) == ltl::Op::And) {
    for (ltl::FormulaId k : store.kids(h)) take(k);
  } else {
    take(h);
  }
  return out;
}

// The alternatives of f (see the argument at the top). `fromNow`: f is evaluated from the
// run's first state on (f is the formula itself or under conjunctions and disjunctions of it).
std::vector<Goals> alternativesOf(const ltl::FormulaStore& store, ltl::FormulaId f,
                                  bool fromNow = true) {
  using ltl::Op;
  switch (store.op(f)) {
    case Op::False:
      return {};
    case Op::Atom:
      return {Goals{Goal{store.atomInfo(store.atomOf(f)), 0, true}}};
    case Op::And: {
      std::vector<Goals> acc{Goals{}};
      for (ltl::FormulaId k : store.kids(f)) {
        const std::vector<Goals> kid = alternativesOf(store, k, fromNow);
        if (kid.empty()) return {};
        if (acc.size() * kid.size() > kMaxAlternatives) continue;  // that conjunct is dropped
        std::vector<Goals> next;
        for (const Goals& x : acc)
          for (const Goals& y : kid) next.push_back(conjoin(x, y));
        acc = std::move(next);
      }
      return acc;
    }
    case Op::Or: {
      std::vector<Goals> acc;
      for (ltl::FormulaId k : store.kids(f)) {
        std::vector<Goals> kid = alternativesOf(store, k, fromNow);
        acc.insert(acc.end(), kid.begin(), kid.end());
        if (acc.size() > kMaxAlternatives) return {Goals{}};
      }
      return acc;
    }
    case Op::Finally:
    case Op::Until: {
      const auto kids = store.kids(f);
      std::vector<Goals> alts = alternativesOf(store, kids[kids.size() - 1], false);
      const std::vector<ObjectId> unpicked = fromNow && store.op(f) == Op::Until
                                                 ? forbiddenCarries(store, kids[0])
                                                 : std::vector<ObjectId>{};
      for (Goals& goals : alts) {
        std::uint32_t now = 0;
        for (std::size_t i = 0; i < goals.size(); ++i)
          if (goals[i].now) now |= 1u << i;
        for (Goal& g : goals) {
          if (!g.now && g.atom.kind == ltl::AtomKind::At) g.after |= now;
          g.now = false;
        }
        if (now == 0) continue;
        for (ObjectId o : unpicked) {
          std::uint32_t before = now;
          for (std::size_t i = 0; i < goals.size(); ++i)
            if (goals[i].atom.kind != ltl::AtomKind::At && goals[i].atom.object == o)
              before &= ~(1u << i);
          if (before != 0 && goals.size() < kMaxGoals)
            goals.push_back(Goal{{ltl::AtomKind::Carry, o, {}}, before, false, true});
        }
      }
      return alts;
    }
    case Op::True:
    case Op::NotAtom:
    case Op::Release:  // not co-safe; nothing is required of a finite run
      return {Goals{}};
  }
  return {Goals{}};
}

}  // namespace

SequenceBound::SequenceBound(const ltl::FormulaStore& store, ltl::FormulaId f)
    : alternatives_(alternativesOf(store, f)) {}

double SequenceBound::operator()(const Problem& p, RobotId robot, const TeamState& s,
                                 DistanceCache& dist) {
  double best = kInf;
  for (const Goals& goals : alternatives_) {
    best = std::min(best, price(goals, p, robot, s, dist));
    if (best == 0.0) break;
  }
  return best;
}

double SequenceBound::price(const Goals& goals, const Problem& p, RobotId robot, const TeamState& s,
                            DistanceCache& dist) {
  const RegionId here = s.robotAt[robot.index()];
  const ObjectId held = s.carrying[robot.index()];
  const std::size_t n = goals.size();
  // Which goals are met in s.
  met_.assign(n, 0);
  std::uint32_t metBits = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const ltl::Atom& a = goals[i].atom;
    if (goals[i].pickOrder) {
      met_[i] = 1;  // asks nothing itself (and no goal's `after` names it)
      continue;
    }
    if (a.kind == ltl::AtomKind::At) continue;
    const RegionId at = s.objectAt[a.object.index()];
    const bool idleHolder = !at.valid() && held != a.object;
    met_[i] = idleHolder || (a.kind == ltl::AtomKind::In ? at == a.region : held == a.object);
    if (met_[i]) metBits |= 1u << i;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (met_[i] || goals[i].atom.kind != ltl::AtomKind::At) continue;
      if (goals[i].atom.region == here && (goals[i].after & ~metBits) == 0) {
        met_[i] = 1;
        metBits |= 1u << i;
        changed = true;
      }
    }
  }
  // The stops: a pick stop per object to pick (where it lies now), a drop stop per `in` atom,
  // a visit per `at` goal (after the stops of its `after` goals). Slot 0 is "nothing", slot 1
  // the object R carries now (if any), then one per object to pick.
  stops_.clear();
  pickStops_.clear();
  stopOf_.assign(n, -1);
  hasDrop_.assign(1, 0);
  bool capped = false;
  auto addStop = [&](RegionId r, std::uint32_t after, std::uint8_t slot, bool pick) {
    if (stops_.size() >= kMaxStops) {
      capped = true;
      return -1;
    }
    stops_.push_back({r, after, slot, pick});
    return static_cast<int>(stops_.size()) - 1;
  };
  const Costs& w = p.robot(robot).costs;
  if (held.valid()) hasDrop_.push_back(0);
  double actions = 0.0;
  bool heldDelivered = false, picksOther = false;
  for (std::size_t i = 0; i < n; ++i) {
    const ltl::Atom& a = goals[i].atom;
    if (met_[i] || a.kind == ltl::AtomKind::At) continue;
    // The first unmet goal of its object prices the object's picks and drops.
    bool first = true;
    for (std::size_t j = 0; j < i && first; ++j)
      first =
          met_[j] || goals[j].atom.kind == ltl::AtomKind::At || goals[j].atom.object != a.object;
    if (!first) continue;
    std::size_t regions = 0;  // distinct regions o must reach
    bool carry = false;
    for (std::size_t j = i; j < n; ++j) {
      const ltl::Atom& b = goals[j].atom;
      if (met_[j] || b.kind == ltl::AtomKind::At || b.object != a.object) continue;
      carry = carry || b.kind == ltl::AtomKind::Carry;
      bool repeat = false;
      for (std::size_t k = i; k < j && !repeat; ++k) repeat = !met_[k] && goals[k].atom == b;
      if (b.kind == ltl::AtomKind::In && !repeat) ++regions;
    }
    const bool carried = a.object == held;
    const std::size_t picks =
        carried ? (regions > 0 ? regions - 1 : 0) : std::max<std::size_t>(regions, carry ? 1 : 0);
    actions += static_cast<double>(picks) * w.pick + static_cast<double>(regions) * w.drop;
    heldDelivered = heldDelivered || (carried && regions > 0);
    picksOther = picksOther || (!carried && picks > 0);
    std::uint8_t slot = 1;
    if (!carried) {
      slot = static_cast<std::uint8_t>(hasDrop_.size());
      hasDrop_.push_back(0);
    }
    hasDrop_[slot] = regions > 0;
    const int pick = carried ? -1 : addStop(s.objectAt[a.object.index()], 0, slot, true);
    if (pick >= 0) pickStops_.emplace_back(a.object, pick);
    const std::uint32_t afterPick = pick >= 0 ? 1u << pick : 0u;
    for (std::size_t j = i; j < n; ++j) {
      const ltl::Atom& b = goals[j].atom;
      if (met_[j] || b.kind == ltl::AtomKind::At || b.object != a.object) continue;
      if (b.kind == ltl::AtomKind::Carry) {
        stopOf_[j] = pick;
        continue;
      }
      for (std::size_t k = i; k < j && stopOf_[j] < 0; ++k)
        if (!met_[k] && goals[k].atom == b) stopOf_[j] = stopOf_[k];
      if (stopOf_[j] < 0) stopOf_[j] = addStop(b.region, afterPick, slot, false);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (met_[i] || goals[i].atom.kind != ltl::AtomKind::At) continue;
    stopOf_[i] = addStop(goals[i].atom.region, 0, 0, false);
  }
  // The `at` visits' order, through the stops of the goals they follow (met ones impose none).
  for (std::size_t i = 0; i < n; ++i) {
    if (met_[i] || goals[i].atom.kind != ltl::AtomKind::At || stopOf_[i] < 0) continue;
    std::uint32_t after = 0;
    for (std::size_t j = 0; j < n; ++j)
      if ((goals[i].after >> j & 1u) && !met_[j] && stopOf_[j] >= 0) after |= 1u << stopOf_[j];
    stops_[static_cast<std::size_t>(stopOf_[i])].after = after;
  }
  // First picks after the goals their `!carry(o) U g` names (R carries o now: no pick stop).
  for (const Goal& g : goals) {
    if (!g.pickOrder) continue;
    const auto pick = std::find_if(pickStops_.begin(), pickStops_.end(),
                                   [&](const auto& ps) { return ps.first == g.atom.object; });
    if (pick == pickStops_.end()) continue;
    std::uint32_t after = 0;
    for (std::size_t j = 0; j < n; ++j)
      if ((g.after >> j & 1u) && !met_[j] && stopOf_[j] >= 0) after |= 1u << stopOf_[j];
    stops_[static_cast<std::size_t>(pick->second)].after |= after;
  }
  // Without every stop the tour cannot tell what R holds; then only this is sure: carrying an
  // object that need not go anywhere, R drops it before it picks another.
  const bool hands = !capped;
  if (capped && held.valid() && !heldDelivered && picksOther) actions += w.drop;
  const std::uint8_t start = held.valid() && hands ? 1 : 0;
  double tour = shortestTour(robot, here, start, hands, w, dist);
  if (tour == kInf) {  // the orders are acyclic by construction; unreachable stops remain
    // (every order is a goal's stop before a later one: `at` visits after the goals of their
    // enclosing F, drops after their object's pick, picks after other objects' stops)
    for (Stop& stop : stops_) stop.after = 0;
    tour = shortestTour(robot, here, start, hands, w, dist);
  }
  return tour + actions;
}

std::size_t SequenceBound::KeyHash::operator()(const std::vector<std::uint64_t>& key) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::uint64_t k : key) h ^= k + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return static_cast<std::size_t>(h);
}

// The cheapest sequence of stops from `from`, each after its `after` stops. Everything but the
// first leg is looked up by the stops (tourFromStops computes it on a miss).
double SequenceBound::shortestTour(RobotId robot, RegionId from, std::uint8_t holding, bool hands,
                                   const Costs& w, DistanceCache& dist) {
  const std::size_t n = stops_.size();
  if (n == 0) return 0.0;
  key_.clear();
  key_.push_back(std::uint64_t{robot.index()} | std::uint64_t{holding} << 32 |
                 std::uint64_t{hands} << 40 | std::uint64_t{hasDrop_.size()} << 48);
  std::uint64_t drops = 0;
  for (std::size_t h = 0; h < hasDrop_.size(); ++h) drops |= std::uint64_t{hasDrop_[h]} << h;
  key_.push_back(drops);
  for (const Stop& stop : stops_)
    key_.push_back(std::uint64_t{stop.region.index()} | std::uint64_t{stop.after} << 32 |
                   std::uint64_t{stop.slot} << 48 | std::uint64_t{stop.pick} << 56);
  auto it = tours_.find(key_);
  if (it == tours_.end()) {
    if (tours_.size() >= kMaxTours) tours_.clear();
    std::vector<double> first;
    tourFromStops(holding, hands, w, dist, first);
    it = tours_.emplace(key_, std::move(first)).first;
  }
  double best = kInf;
  for (std::size_t j = 0; j < n; ++j) {
    if (it->second[j] == kInf) continue;
    const RegionId to = stops_[j].region;
    if (from == to) {
      best = std::min(best, it->second[j]);
      continue;
    }
    const std::uint32_t v = dist.distance(from, to);
    if (v != Workspace::kUnreachable)
      best = std::min(best, static_cast<double>(v) * w.move + it->second[j]);
  }
  return best;
}

// Per stop j, the cheapest tour of all stops that reaches j first, without the leg to j: a DP
// over (stops visited, last stop, slot of the object R holds), from the full set back, of the
// cost still to pay. Legs cost `move` per shortest-path step. With `hands`, reaching a pick
// stop, or another object's drop stop, while R holds an object that it picked at its pick stop
// (or held at the start) and has not dropped at any of its drop stops since, costs a drop of
// that object in between that none of its drop stops makes, and a pick again if it must still
// reach one of them: each object pays this at most once, since it is held in this sense only
// from its one pick stop (or the start) on.
void SequenceBound::tourFromStops(std::uint8_t holding, bool hands, const Costs& w,
                                  DistanceCache& dist, std::vector<double>& first) {
  const std::size_t n = stops_.size();
  // The cache prefers the table of the second region (and makes that one when neither has a
  // table and the questions have cost enough): the more lasting one (targets, then where
  // objects lie), not a place an object was just dropped on the way. Distances are symmetric.
  auto d = [&](RegionId a, RegionId b) {
    if (a == b) return 0.0;
    const std::uint32_t v = dist.distance(a, b);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v) * w.move;
  };
  legs_.resize(n * n);
  for (std::size_t j = 0; j < n; ++j) {
    legs_[j * n + j] = 0.0;
    for (std::size_t i = 0; i < j; ++i) {
      const bool iLasts = !stops_[i].pick && stops_[j].pick;
      legs_[i * n + j] = legs_[j * n + i] =
          iLasts ? d(stops_[j].region, stops_[i].region) : d(stops_[i].region, stops_[j].region);
    }
  }
  const std::size_t slots = hands ? hasDrop_.size() : 1;
  // Per slot: its pick stops. R can hold slot h after the stops of `mask` only if h is
  // nothing, what it held at the start, or one of them is h's pick stop.
  std::vector<std::uint32_t> pickStops(slots, 0);
  for (std::size_t j = 0; j < n; ++j)
    if (hands && stops_[j].pick) pickStops[stops_[j].slot] |= 1u << j;
  auto at = [&](std::size_t mask, std::size_t last, std::size_t slot) -> double& {
    return tour_[(mask * n + last) * slots + slot];
  };
  // The slot R holds after reaching stop j holding `h`, and what reaching it costs beyond the leg.
  auto reach = [&](std::size_t h, std::size_t j, double& extra) -> std::size_t {
    extra = 0.0;
    if (!hands) return 0;
    const Stop& stop = stops_[j];
    if (stop.slot == 0) return h;  // a visit
    if (h != 0 && h != stop.slot) extra = w.drop + (hasDrop_[h] ? w.pick : 0.0);
    return stop.pick ? stop.slot : 0;
  };
  const std::size_t full = (std::size_t{1} << n) - 1;
  tour_.assign((full + 1) * n * slots, kInf);
  for (std::size_t last = 0; last < n; ++last)
    for (std::size_t h = 0; h < slots; ++h) at(full, last, h) = 0.0;
  const std::size_t start = hands ? holding : 0;
  for (std::size_t mask = full - 1; mask >= 1; --mask) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!(mask >> i & 1u)) continue;
      for (std::size_t h = 0; h < slots; ++h) {
        if (h != 0 && h != start && (pickStops[h] & mask) == 0) continue;
        double best = kInf;
        for (std::size_t j = 0; j < n; ++j) {
          if ((mask >> j & 1u) || (stops_[j].after & ~mask) != 0) continue;
          double extra;
          const std::size_t next = reach(h, j, extra);
          const double rest = at(mask | std::size_t{1} << j, j, next);
          if (rest == kInf) continue;
          best = std::min(best, legs_[i * n + j] + extra + rest);
        }
        at(mask, i, h) = best;
      }
    }
  }
  first.assign(n, kInf);
  for (std::size_t j = 0; j < n; ++j) {
    if (stops_[j].after != 0) continue;
    double extra;
    const std::size_t h = reach(start, j, extra);
    const double rest = at(std::size_t{1} << j, j, h);
    if (rest != kInf) first[j] = extra + rest;
  }
}

}  // namespace lockstep::core::search
