#include "core/coord/help_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lockstep::core::coord {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

// The regions after `from` along a shortest path to `to` (the first neighbour in the
// workspace's order at each step); empty when `to` cannot be reached.
std::vector<RegionId> shortestPath(const Workspace& ws, DistanceCache& dist, RegionId from,
                                   RegionId to) {
  std::vector<RegionId> path;
  const DistanceCache::Row toTarget = dist.table(to);
  RegionId cur = from;
  while (cur != to && toTarget[cur.index()] != Workspace::kUnreachable) {
    RegionId next;
    for (RegionId nb : ws.neighbours(cur))
      if (toTarget[nb.index()] + 1 == toTarget[cur.index()]) {
        next = nb;
        break;
      }
    if (!next.valid()) break;
    path.push_back(next);
    cur = next;
  }
  return path;
}

// At most `limit` positions of a path of `n` regions, spread evenly, the last always in.
std::vector<std::size_t> spreadPositions(std::size_t n, std::size_t limit) {
  std::vector<std::size_t> k;
  limit = std::max<std::size_t>(limit, 1);
  if (n <= limit) {
    for (std::size_t i = 0; i < n; ++i) k.push_back(i);
    return k;
  }
  for (std::size_t i = 0; i < limit - 1; ++i) k.push_back(i * n / (limit - 1));
  k.push_back(n - 1);
  return k;
}

}  // namespace

void HelpProtocol::solicit(const plan::Action& a, const plan::Action* next) {
  const TeamState& view = ctx_.view;
  const RobotId holder = view.holder(a.object);
  // Ask again each round for an object another robot holds.
  if (!holder.valid() || holder == ctx_.self) requestedFor_ = a.index;
  if (view.carrying[ctx_.self.index()].valid()) return;
  const double cost = ctx_.actionCost(a);
  const double move = ctx_.problem.robot(ctx_.self).costs.move;
  offers_.clear();
  Message m = ctx_.message(Message::Kind::HelpRequest);
  m.object = a.object;
  m.region = a.kind == plan::StepKind::Deliver ? a.region : RegionId();
  m.cost = cost;
  const bool nextIsMove = next != nullptr && next->kind == plan::StepKind::Go;
  // What this robot gains if someone else does the whole delivery: its next move starts from
  // where it stands instead of from the target.
  if (!ctx_.config.strictThesis && a.kind == plan::StepKind::Deliver && nextIsMove) {
    const RegionId here = view.robotAt[ctx_.self.index()];
    m.extra = (static_cast<double>(ctx_.dist.distance(a.region, next->region)) -
               static_cast<double>(ctx_.dist.distance(here, next->region))) *
              move;
  }
  ctx_.bus.publish(std::move(m));
  ctx_.bus.flush();
  // An exchange leaves this robot in the other robot's target: its next move changes by that.
  auto effective = [&](const Message& o) {
    if (!o.swapObject.valid() || !nextIsMove) return o.cost;
    return o.cost + (static_cast<double>(ctx_.dist.distance(o.swapRegion, next->region)) -
                     static_cast<double>(ctx_.dist.distance(a.region, next->region))) *
                        move;
  };
  const Message* best = nullptr;
  double bestCost = cost - kEps;
  for (const Message& o : offers_)
    if (const double c = effective(o); c < bestCost - kEps) {
      best = &o;
      bestCost = c;
    }
  if (best) accept(*best, a);
  offers_.clear();
}

void HelpProtocol::accept(const Message& offer, const plan::Action& a) {
  Message acc = ctx_.message(Message::Kind::HelpAccept, offer.from);
  acc.object = offer.object;
  acc.region = offer.region;
  acc.swapObject = offer.swapObject;
  acc.swapRegion = offer.swapRegion;
  acc.afterOwn = offer.afterOwn;
  helper_ = offer.from;
  helped_ = (a.kind == plan::StepKind::Deliver && offer.region == a.region) ? Helped::Delegated
                                                                            : Helped::Partial;
  if (offer.swapObject.valid())
    goals_.push_back({{ltl::AtomKind::In, offer.swapObject, offer.swapRegion}, offer.from});
  ctx_.bus.publish(std::move(acc));
}

void HelpProtocol::answer(const Message& m, const OwnActions& own) {
  if (!ctx_.config.helping || m.from == ctx_.self) return;
  const TeamState& view = ctx_.view;
  const RegionId here = view.robotAt[ctx_.self.index()];
  const ObjectId o = m.object;
  const ObjectId held = view.carrying[ctx_.self.index()];
  if (busy() || (held.valid() && (held != o || !own.idle || ctx_.config.strictThesis))) return;
  // A robot done with its spec that holds the object brings it along (or puts it down).
  const RegionId objAt = held == o ? here : view.objectAt[o.index()];
  if (!objAt.valid()) return;
  if (own.current != nullptr && own.current->onObject()) {
    if (own.current->object == o) return;
    offerBesidesOwn(m, *own.current, own.next, own, objAt);
    return;
  }
  // Free, or only a region of its own to visit.
  offerHandOver(m, objAt, own.current != nullptr ? own.current->region : RegionId());
}

// Busy with an object of its own. Beyond the thesis, two offers: exchange the two actions, or
// do the requester's action after its own (the requester then stays where it is).
void HelpProtocol::offerBesidesOwn(const Message& m, const plan::Action& mine,
                                   const plan::Action* next, const OwnActions& own,
                                   RegionId objAt) {
  if (ctx_.config.strictThesis) return;  // a thesis helper only helps with moves of its own
  if (mine.kind != plan::StepKind::Deliver || !m.region.valid()) return;
  const TeamState& view = ctx_.view;
  const Costs& w = ctx_.problem.robot(ctx_.self).costs;
  const ObjectId o = m.object;
  const plan::Action theirs{m.from, plan::StepKind::Deliver, o, m.region, 0};
  Message offer = ctx_.message(Message::Kind::HelpOffer, m.from);
  offer.object = o;
  offer.region = m.region;
  offer.cost = m.cost - kEps;
  // How much more my next move costs when I end in `end` instead of my own target.
  auto nextMoveDelta = [&](RegionId end) {
    if (next == nullptr || next->kind != plan::StepKind::Go) return 0.0;
    return (static_cast<double>(ctx_.dist.distance(end, next->region)) -
            static_cast<double>(ctx_.dist.distance(mine.region, next->region))) *
           w.move;
  };
  if (own.mayStart(mine)) {
    const double myOwn = ctx_.actionCost(mine);
    const double iDoTheirs = ctx_.actionCost(theirs);
    const RegionId myObjAt = view.objectAt[mine.object.index()];
    const double theyDoMine =
        plan::actionCost(ctx_.problem.robot(m.from).costs, ctx_.dist, view.robotAt[m.from.index()],
                         view.carrying[m.from.index()], myObjAt, mine);
    // (The requester adds what ending in my target instead of its own costs it.)
    const double swapCost = iDoTheirs + theyDoMine - myOwn + nextMoveDelta(m.region);
    if (swapCost < offer.cost - kEps) {
      offer.cost = swapCost;
      offer.extra = iDoTheirs - myOwn;
      offer.swapObject = mine.object;
      offer.swapRegion = mine.region;
    }
  }
  // Afterwards: from where my delivery ends, fetch o and bring it to the target; my next
  // move then starts from there.
  const double after = plan::actionCost(w, ctx_.dist, mine.region, ObjectId(), objAt, theirs) +
                       nextMoveDelta(m.region);
  if (after - m.extra < offer.cost - kEps) {
    offer.cost = after - m.extra;
    offer.extra = after;
    offer.swapObject = ObjectId();
    offer.swapRegion = RegionId();
    offer.afterOwn = true;
  }
  // The requester judges an exchange with its own next move counted in: offer it when it
  // might pay off.
  const double slack = offer.swapObject.valid() ? std::max(0.0, m.extra) : 0.0;
  if (offer.cost - slack < m.cost - kEps) ctx_.bus.publish(std::move(offer));
}

// Alg. 5: bring the object part of the way to where it must go, to the hand-over region that
// costs the team least. `ownAt`, when valid: a region the helper must visit anyway.
void HelpProtocol::offerHandOver(const Message& m, RegionId objAt, RegionId ownAt) {
  const TeamState& view = ctx_.view;
  const Costs& w = ctx_.problem.robot(ctx_.self).costs;
  const RegionId here = view.robotAt[ctx_.self.index()];
  const ObjectId o = m.object;
  const bool carried = view.carrying[ctx_.self.index()] == o;
  // Costs of the helper's own goal (a region to visit, or none) with and without moving o to
  // pk. Without spec constraints the cheapest run is one of three orders, so no search is
  // needed: visit R before the pick, between pick and drop, or after the drop.
  auto d = [&](RegionId x, RegionId y) {
    const std::uint32_t v = ctx_.dist.distance(x, y);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };
  const double ownCost = ownAt.valid() ? d(here, ownAt) * w.move : 0.0;
  if (std::isinf(ownCost)) return;
  // Alg. 5 line 1: reaching the object must not cost more than the requester's whole action.
  const std::uint32_t reach = ctx_.dist.distance(here, objAt);
  if (reach == Workspace::kUnreachable) return;
  const double reachCost = carried ? 0.0 : reach * w.move + w.pick;
  if (std::max(ownCost, reachCost) - ownCost > m.cost) return;
  // Candidate hand-over regions along a shortest path from the object to where it must go
  // (to the requester, for a pick).
  const RegionId reqAt = view.robotAt[m.from.index()];
  const RegionId target = m.region.valid() ? m.region : reqAt;
  std::vector<RegionId> path = shortestPath(ctx_.problem.workspace, ctx_.dist, objAt, target);
  if (carried) path.insert(path.begin(), here);  // putting it down right here
  if (path.empty()) return;
  const Costs& rw = ctx_.problem.robot(m.from).costs;
  const plan::Action reqAction{
      m.from, m.region.valid() ? plan::StepKind::Deliver : plan::StepKind::Pick, o, m.region, 0};
  double best = m.cost - kEps, bestExtra = 0.0;
  RegionId bestAt;
  double prev = kInf;
  for (std::size_t k : spreadPositions(path.size(), ctx_.config.helpCandidates)) {
    const RegionId pk = path[k];
    double both;
    if (carried) {
      both = ownAt.valid() ? std::min(d(here, ownAt) + d(ownAt, pk), d(here, pk) + d(pk, ownAt))
                           : d(here, pk);
      both = both * w.move + w.drop;
    } else {
      double moves = d(here, objAt) + d(objAt, pk);
      if (ownAt.valid())
        moves = std::min({d(here, ownAt) + d(ownAt, objAt) + d(objAt, pk),
                          d(here, objAt) + d(objAt, ownAt) + d(ownAt, pk),
                          d(here, objAt) + d(objAt, pk) + d(pk, ownAt)});
      both = moves * w.move + w.pick + w.drop;
    }
    if (std::isinf(both)) continue;
    const double extra = both - ownCost;
    // Done outright, the requester also keeps what being at the target would have cost it.
    double rest = m.region.valid() && pk == m.region ? -m.extra : 0.0;
    if (m.region.valid() ? pk != m.region : pk != reqAt)
      rest = plan::actionCost(rw, ctx_.dist, reqAt, view.carrying[m.from.index()], pk, reqAction);
    if (!m.region.valid() && pk == reqAt) rest = rw.pick;
    const double total = extra + rest;
    // The thesis stops as soon as moving the object further increases the team cost.
    if (ctx_.config.strictThesis && total > prev + kEps) break;
    prev = total;
    if (total < best - kEps) {
      best = total;
      bestExtra = extra;
      bestAt = pk;
    }
  }
  if (!bestAt.valid()) return;
  Message offer = ctx_.message(Message::Kind::HelpOffer, m.from);
  offer.object = o;
  offer.region = bestAt;
  offer.cost = best;
  offer.extra = bestExtra;
  ctx_.bus.publish(std::move(offer));
}

bool HelpProtocol::hear(const Message& m) {
  using K = Message::Kind;
  const bool mine = m.to == ctx_.self;
  switch (m.kind) {
    case K::HelpOffer:
      if (mine) offers_.push_back(m);
      return false;
    case K::HelpAccept:
      if (mine) {
        goals_.push_back({{ltl::AtomKind::In, m.object, m.region}, m.from, m.afterOwn});
        if (m.swapObject.valid()) {
          // An exchange: the requester does my current action.
          helped_ = Helped::Delegated;
          helper_ = m.from;
        }
      }
      return true;
    case K::HelpDone:
      if (mine && helped_ != Helped::No) {
        helped_ = Helped::No;
        return true;
      }
      return false;
    case K::Left:
      if (helper_ == m.from && helped_ != Helped::No) {
        helped_ = Helped::No;
        requestedFor_ = 0;
      }
      std::erase_if(goals_, [&](const HelpGoal& g) { return g.requester == m.from; });
      return false;
    default:
      return false;
  }
}

bool HelpProtocol::reportDone() {
  if (goals_.empty()) return false;  // without reading the view: called on every event
  bool any = false;
  const bool handsFree = !ctx_.view.carrying[ctx_.self.index()].valid();
  for (auto it = goals_.begin(); it != goals_.end();) {
    if (holds(it->atom, ctx_.self, ctx_.view) && handsFree) {
      Message m = ctx_.message(Message::Kind::HelpDone, it->requester);
      m.object = it->atom.object;
      m.region = it->atom.region;
      ctx_.bus.publish(std::move(m));
      it = goals_.erase(it);
      any = true;
    } else {
      ++it;
    }
  }
  return any;
}

void HelpProtocol::abandon() {
  for (const HelpGoal& g : goals_) {
    Message m = ctx_.message(Message::Kind::HelpDone, g.requester);
    m.object = g.atom.object;
    m.region = g.atom.region;
    m.text = "abandoned";
    ctx_.bus.publish(std::move(m));
  }
  goals_.clear();
}

void HelpProtocol::dropAll() {
  abandon();
  helped_ = Helped::No;
  requestedFor_ = 0;
  offers_.clear();
}

void HelpProtocol::ownActionDone() {
  requestedFor_ = 0;
  helped_ = Helped::No;
  for (HelpGoal& g : goals_) g.afterOwn = false;  // promised help comes next
}

std::vector<ltl::Atom> HelpProtocol::goalAtoms(bool later) const {
  std::vector<ltl::Atom> atoms;
  for (const HelpGoal& g : goals_)
    if (later || !g.afterOwn) atoms.push_back(g.atom);
  return atoms;
}

}  // namespace lockstep::core::coord
