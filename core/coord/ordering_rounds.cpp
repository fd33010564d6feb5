#include "core/coord/ordering_rounds.hpp"

#include <algorithm>
#include <limits>

#include "core/coord/ordering.hpp"

namespace lockstep::core::coord {

void OrderingRounds::begin(const std::vector<RobotId>& members, Message mine) {
  members_ = members;
  heard_.clear();
  pairCosts_.clear();
  sequences_.clear();
  order_.clear();
  ordered_ = false;
  done_.clear();
  heard_[ctx_.self] = mine;
  ctx_.bus.publish(std::move(mine));
}

RobotId OrderingRounds::leaderOf(ObjectId o) const {
  for (const auto& [r, m] : heard_)
    for (const RequestInfo& q : m.requests)
      if (q.action.onObject() && q.action.object == o) return r;
  return {};
}

double OrderingRounds::pairCost(const RequestInfo& j, RobotId before, const RequestInfo& i) const {
  const Costs& w = ctx_.problem.robot(ctx_.self).costs;
  const ObjectId o = j.action.object;
  if (i.action.kind == plan::StepKind::Pick && before == ctx_.self)
    return plan::actionCost(w, ctx_.dist, j.robotAt, o, RegionId(), j.action);
  const RegionId place = i.action.kind == plan::StepKind::Deliver ? i.action.region : i.objectAfter;
  return plan::actionCost(w, ctx_.dist, j.robotAt, j.carrying == o ? ObjectId() : j.carrying, place,
                          j.action);
}

void OrderingRounds::sendPairCosts() {
  const auto own = heard_.find(ctx_.self);
  if (own == heard_.end()) return;
  std::map<ObjectId, std::vector<Message::PairCost>> perObject;
  for (const RequestInfo& j : own->second.requests) {
    if (!j.action.onObject()) continue;
    const ObjectId o = j.action.object;
    std::vector<Message::PairCost>& out = perObject[o];
    for (const auto& [r, m] : heard_)
      for (const RequestInfo& i : m.requests) {
        if (!i.action.onObject() || i.action.object != o) continue;
        if (r == ctx_.self && i.action.index == j.action.index) continue;
        out.push_back({r, i.action.index, ctx_.self, j.action.index, pairCost(j, r, i)});
      }
  }
  for (auto& [o, costs] : perObject) {
    Message m = ctx_.message(Message::Kind::PairCosts, leaderOf(o));
    m.object = o;
    if (m.to == ctx_.self) {  // the leader keeps its own costs
      auto& v = pairCosts_[o];
      v.insert(v.end(), costs.begin(), costs.end());
      continue;
    }
    m.costs = std::move(costs);
    ctx_.bus.publish(std::move(m));
  }
}

void OrderingRounds::lead() {
  // Objects this robot leads: the lowest robot with a request on it (leaderOf, for every
  // object in one pass over the requests).
  std::map<ObjectId, RobotId> leaders;
  for (const auto& [r, m] : heard_)
    for (const RequestInfo& q : m.requests)
      if (q.action.onObject()) leaders.emplace(q.action.object, r);
  for (const auto& [o, leader] : leaders) {
    if (leader != ctx_.self) continue;
    ObjectRequests req;
    std::map<std::pair<RobotId, std::uint32_t>, std::size_t> slot;  // (robot, index) -> request
    for (const auto& [r, m] : heard_)
      for (const RequestInfo& q : m.requests)
        if (q.action.onObject() && q.action.object == o) {
          slot[{r, q.action.index}] = req.who.size();
          req.who.push_back({r, q.action.index});
          req.cost0.push_back(q.cost0);
        }
    const std::size_t n = req.who.size();
    req.after.assign(n, std::vector<double>(n, std::numeric_limits<double>::infinity()));
    if (const auto costs = pairCosts_.find(o); costs != pairCosts_.end())
      for (const Message::PairCost& c : costs->second) {
        const auto i = slot.find({c.before, c.beforeIndex});
        const auto j = slot.find({c.robot, c.index});
        if (i != slot.end() && j != slot.end()) req.after[i->second][j->second] = c.cost;
      }
    double cost = 0.0;
    const std::vector<std::size_t> order = orderRequests(req, ctx_.config.horizon, &cost);
    Message s = ctx_.message(Message::Kind::Sequence);
    s.object = o;
    s.cost = cost;
    for (std::size_t k : order)
      s.order.push_back({req.who[k].first, static_cast<std::uint32_t>(req.who[k].second)});
    sequences_[o] = s;
    ctx_.bus.publish(std::move(s));
  }
}

std::optional<Message> OrderingRounds::coordinate() const {
  if (members_.empty() || members_.front() != ctx_.self) return std::nullopt;
  // Alg. 3 works on member slots and positions in each member's remaining actions.
  std::vector<RobotSchedule> robots(members_.size());
  std::vector<std::vector<std::uint32_t>> indexAt(members_.size());
  for (std::size_t k = 0; k < members_.size(); ++k) {
    auto it = heard_.find(members_[k]);
    robots[k].locks.push_back(it == heard_.end() ? std::vector<ObjectId>{} : it->second.objects);
    if (it == heard_.end()) continue;
    for (const RequestInfo& q : it->second.requests) {
      robots[k].object.push_back(q.action.onObject() ? q.action.object : ObjectId());
      robots[k].locks.push_back(q.locksAfter);
      indexAt[k].push_back(q.action.index);
    }
  }
  auto slotOf = [&](RobotId r) {
    return static_cast<std::size_t>(std::find(members_.begin(), members_.end(), r) -
                                    members_.begin());
  };
  std::vector<ObjectId> objectIds;
  std::vector<std::vector<std::pair<RobotId, std::size_t>>> seqs;
  for (const auto& [o, s] : sequences_) {
    objectIds.push_back(o);
    std::vector<std::pair<RobotId, std::size_t>> seq;
    for (const auto& [r, idx] : s.order) {
      const std::size_t k = slotOf(r);
      const auto& ix = indexAt[k];
      const std::size_t pos =
          static_cast<std::size_t>(std::find(ix.begin(), ix.end(), idx) - ix.begin());
      seq.push_back({RobotId::fromIndex(k), pos});
    }
    seqs.push_back(std::move(seq));
  }
  const DeadlockResult res = removeDeadlocks(robots, seqs);
  if (!res.ok) {
    Message out = ctx_.message(Message::Kind::Deadlock);
    out.text = res.reason;
    return out;
  }
  Message out = ctx_.message(Message::Kind::Order);
  for (std::size_t i = 0; i < objectIds.size(); ++i) {
    std::vector<std::pair<RobotId, std::uint32_t>> seq;
    for (const auto& [slot, pos] : res.sequences[i])
      seq.push_back({members_[slot.index()], indexAt[slot.index()][pos]});
    out.orders.push_back({objectIds[i], std::move(seq)});
  }
  return out;
}

void OrderingRounds::hear(const Message& m) {
  using K = Message::Kind;
  const bool thisRound = m.epoch == ctx_.epoch;
  switch (m.kind) {
    case K::Requests:
      if (thisRound) heard_[m.from] = m;
      break;
    case K::PairCosts:
      if (thisRound) {
        auto& v = pairCosts_[m.object];
        v.insert(v.end(), m.costs.begin(), m.costs.end());
      }
      break;
    case K::Sequence:
      if (thisRound) sequences_[m.object] = m;
      break;
    case K::Order:
      if (thisRound) {
        order_.clear();
        for (const auto& [o, seq] : m.orders) order_[o] = seq;
        ordered_ = true;
      }
      break;
    case K::Locks:
      lockedBy_[m.from] = m.objects;
      break;
    case K::ActionDone:
      done_.insert({m.from, m.index});
      break;
    case K::Left:
      lockedBy_.erase(m.from);
      break;
    default:
      break;
  }
}

std::optional<std::string> OrderingRounds::waitsFor(const plan::Action& a) const {
  const Problem& p = ctx_.problem;
  const std::string& on = p.object(a.object).name;
  if (!ordered_) return "waits for the ordering of its actions";
  auto it = order_.find(a.object);
  if (it == order_.end()) return "waits for an order on " + on;
  for (const auto& [r, idx] : it->second) {
    if (r == ctx_.self && idx == a.index) break;
    if (!done_.count({r, idx}))
      return "waits for " + p.robot(r).name + " to finish its action on " + on;
  }
  for (const auto& [r, locks] : lockedBy_)
    if (r != ctx_.self && std::find(locks.begin(), locks.end(), a.object) != locks.end())
      return "waits for " + p.robot(r).name + " to unlock " + on;
  return std::nullopt;
}

std::vector<std::pair<RobotId, std::uint32_t>> OrderingRounds::orderOf(ObjectId o) const {
  const auto it = order_.find(o);
  return it == order_.end() ? std::vector<std::pair<RobotId, std::uint32_t>>{} : it->second;
}

}  // namespace lockstep::core::coord
