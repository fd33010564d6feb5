#include "core/coord/agent.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "core/coord/ordering.hpp"

namespace lockstep::core::coord {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

bool contains(const std::vector<ObjectId>& v, ObjectId o) {
  return std::find(v.begin(), v.end(), o) != v.end();
}

}  // namespace

RobotAgent::RobotAgent(const Problem& problem, RobotId robot, const AgentConfig& config,
                       MessageBus& bus, const TeamState& world)
    : problem_(problem),
      self_(robot),
      config_(config),
      bus_(bus),
      store_(problem.formulas),
      dfa_(store_, problem.robot(robot).spec),
      view_(world),
      ownDist_(config.distances ? nullptr : std::make_unique<DistanceCache>(problem.workspace)),
      dist_(config.distances ? *config.distances : *ownDist_) {
  qBefore_ = ltl::Dfa::kInitial;
  q_ = dfa_.step(ltl::Dfa::kInitial, letterOf(store_, dfa_, self_, view_));
}

// --- planning --------------------------------------------------------------------------------

void RobotAgent::plan() {
  if (status_ == Status::Gone || status_ == Status::Failed) return;
  if (satisfied()) {
    plan_ = {};
    plan_.robot = self_;
    plan_.found = true;
    plan_.states = {plan::planStateOf(view_, self_)};
    plan_.locks = {{}};
    pos_ = 0;
    finishAll();
    return;
  }
  if (dfa_.dead(q_)) {
    fail("the spec of " + problem_.robot(self_).name + " can no longer be satisfied (\"" +
         problem_.robot(self_).specText + "\" was violated)");
    return;
  }
  plan::PlanOptions po;
  po.lockInitialState = !config_.strictThesis;
  po.seed = config_.seed;
  // Objects in another robot's hands are planned as if lying where that robot is: it will
  // have to put them down (and is asked to, see answerHelp).
  TeamState planView = view_;
  for (std::size_t r = 0; r < planView.carrying.size(); ++r) {
    const ObjectId o = planView.carrying[r];
    if (!o.valid() || RobotId::fromIndex(r) == self_) continue;
    planView.objectAt[o.index()] = planView.robotAt[r];
    planView.carrying[r] = ObjectId();
  }
  plan_ = plan::planRobot(problem_, store_, dfa_, self_, planView, q_, dist_, po);
  if (!plan_.found) {
    // Say why when a bound can tell (an unreachable region or object), as the other planners do.
    std::vector<RobotId> team;
    for (std::size_t r = 0; r < view_.present.size(); ++r)
      if (view_.present[r] == 1) team.push_back(RobotId::fromIndex(r));
    std::string why;
    const search::Bound b =
        search::lowerBound(problem_, store_, dfa_.formula(q_), self_, view_, team, dist_, &why);
    if ((std::isinf(b.team) || std::isinf(b.own)) && !why.empty())
      fail("the spec of " + problem_.robot(self_).name + " cannot be satisfied: " + why);
    else if (dfa_.dead(ltl::Dfa::kInitial))
      fail("the spec of " + problem_.robot(self_).name + " can never be satisfied (\"" +
           problem_.robot(self_).specText + "\" is contradictory)");
    else
      fail(plan_.reason + " (\"" + problem_.robot(self_).specText + "\")");
    return;
  }
  plan::lockPlan(plan_, problem_, store_, dfa_, qBefore_, q_, po);
  pos_ = 0;
  announced_.clear();
  runValid_ = false;
  requestedFor_ = 0;
  status_ = Status::Active;
  publishLocks();
}

std::vector<ObjectId> RobotAgent::currentLocks() const {
  if (status_ != Status::Active || pos_ >= plan_.locks.size()) return {};
  return plan_.locks[pos_];
}

void RobotAgent::publishLocks() {
  std::vector<ObjectId> now = currentLocks();
  if (now == lastLocks_) return;
  lastLocks_ = now;
  Message m;
  m.kind = Message::Kind::Locks;
  m.from = self_;
  m.epoch = epoch_;
  m.objects = std::move(now);
  bus_.publish(std::move(m));
}

double RobotAgent::requestCost(const plan::Action& a) {
  const RegionId objAt = a.object.valid() ? view_.objectAt[a.object.index()] : RegionId();
  return plan::actionCost(problem_.robot(self_).costs, dist_, view_.robotAt[self_.index()],
                          view_.carrying[self_.index()], objAt, a);
}

void RobotAgent::announce(std::uint32_t epoch, const std::vector<RobotId>& members) {
  epoch_ = epoch;
  members_ = members;
  heard_.clear();
  pairCosts_.clear();
  sequences_.clear();
  order_.clear();
  ordered_ = false;
  done_.clear();
  Message m;
  m.kind = Message::Kind::Requests;
  m.from = self_;
  m.epoch = epoch;
  m.objects = currentLocks();
  if (status_ == Status::Active) {
    for (std::size_t k = pos_; k < plan_.actions.size(); ++k) {
      const plan::Action& a = plan_.actions[k];
      RequestInfo r;
      r.action = a;
      const plan::PlanState& before = plan_.states[k];
      r.robotAt = k == pos_ ? view_.robotAt[self_.index()] : before.robotAt;
      r.carrying = k == pos_ ? view_.carrying[self_.index()] : before.carrying;
      r.objectAfter = plan_.states[k + 1].robotAt;
      const RegionId objAt = a.object.valid() ? view_.objectAt[a.object.index()] : RegionId();
      r.cost0 =
          plan::actionCost(problem_.robot(self_).costs, dist_, r.robotAt, r.carrying, objAt, a);
      r.locksAfter = plan_.locks[k + 1];
      m.requests.push_back(std::move(r));
    }
  }
  heard_[self_.value] = m;
  bus_.publish(std::move(m));
}

namespace {
RobotId leaderOf(const std::map<std::uint32_t, Message>& heard, ObjectId o) {
  for (const auto& [r, m] : heard)
    for (const RequestInfo& q : m.requests)
      if (q.action.onObject() && q.action.object == o) return RobotId(r);
  return {};
}
}  // namespace

void RobotAgent::sendPairCosts() {
  if (!heard_.count(self_.value)) return;
  const Message& mine = heard_[self_.value];
  std::map<std::uint32_t, Message> perObject;
  for (const RequestInfo& j : mine.requests) {
    if (!j.action.onObject()) continue;
    const ObjectId o = j.action.object;
    Message& out = perObject[o.value];
    for (const auto& [r, m] : heard_)
      for (const RequestInfo& i : m.requests) {
        if (!i.action.onObject() || i.action.object != o) continue;
        if (RobotId(r) == self_ && i.action.index == j.action.index) continue;
        double c;
        if (i.action.kind == plan::StepKind::Pick && RobotId(r) == self_) {
          c = plan::actionCost(problem_.robot(self_).costs, dist_, j.robotAt, o, RegionId(),
                               j.action);
        } else {
          RegionId place =
              i.action.kind == plan::StepKind::Deliver ? i.action.region : i.objectAfter;
          c = plan::actionCost(problem_.robot(self_).costs, dist_, j.robotAt,
                               j.carrying == o ? ObjectId() : j.carrying, place, j.action);
        }
        out.costs.push_back({RobotId(r), i.action.index, self_, j.action.index, c});
      }
  }
  for (auto& [o, m] : perObject) {
    m.kind = Message::Kind::PairCosts;
    m.from = self_;
    m.epoch = epoch_;
    m.object = ObjectId(o);
    m.to = leaderOf(heard_, ObjectId(o));
    if (m.to == self_) {  // the leader keeps its own costs
      auto& v = pairCosts_[o];
      v.insert(v.end(), m.costs.begin(), m.costs.end());
      continue;
    }
    bus_.publish(std::move(m));
  }
}

void RobotAgent::lead() {
  // Objects this robot leads: the lowest robot with a request on it.
  std::set<std::uint32_t> objects;
  for (const auto& [r, m] : heard_)
    for (const RequestInfo& q : m.requests)
      if (q.action.onObject()) objects.insert(q.action.object.value);
  for (std::uint32_t ov : objects) {
    const ObjectId o(ov);
    if (leaderOf(heard_, o) != self_) continue;
    ObjectRequests req;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> slot;  // (robot, index)
    for (const auto& [r, m] : heard_)
      for (const RequestInfo& q : m.requests)
        if (q.action.onObject() && q.action.object == o) {
          slot[{r, q.action.index}] = req.who.size();
          req.who.push_back({RobotId(r), q.action.index});
          req.cost0.push_back(q.cost0);
        }
    const std::size_t n = req.who.size();
    req.after.assign(n, std::vector<double>(n, kInf));
    for (const Message::PairCost& c : pairCosts_[ov]) {
      const auto i = slot.find({c.before.value, c.beforeIndex});
      const auto j = slot.find({c.robot.value, c.index});
      if (i != slot.end() && j != slot.end()) req.after[i->second][j->second] = c.cost;
    }
    double cost = 0.0;
    const std::vector<std::size_t> order = orderRequests(req, config_.horizon, &cost);
    Message s;
    s.kind = Message::Kind::Sequence;
    s.from = self_;
    s.epoch = epoch_;
    s.object = o;
    s.cost = cost;
    for (std::size_t k : order)
      s.order.push_back({req.who[k].first, static_cast<std::uint32_t>(req.who[k].second)});
    sequences_[ov] = s;
    bus_.publish(std::move(s));
  }
}

void RobotAgent::coordinate() {
  if (members_.empty() || members_.front() != self_) return;
  std::vector<RobotSchedule> robots(members_.size());
  std::vector<std::vector<std::uint32_t>> indexAt(members_.size());
  for (std::size_t k = 0; k < members_.size(); ++k) {
    auto it = heard_.find(members_[k].value);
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
  for (const auto& [ov, s] : sequences_) {
    objectIds.push_back(ObjectId(ov));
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
  Message out;
  out.from = self_;
  out.epoch = epoch_;
  if (!res.ok) {
    out.kind = Message::Kind::Deadlock;
    out.text = res.reason;
  } else {
    out.kind = Message::Kind::Order;
    for (std::size_t i = 0; i < objectIds.size(); ++i) {
      std::vector<std::pair<RobotId, std::uint32_t>> seq;
      for (const auto& [slot, pos] : res.sequences[i])
        seq.push_back({members_[slot.index()], indexAt[slot.index()][pos]});
      out.orders.push_back({objectIds[i], std::move(seq)});
    }
  }
  onMessage(out);
  bus_.publish(std::move(out));
}

// --- hearing ----------------------------------------------------------------------------------

void RobotAgent::see(const Event& e) {
  [[maybe_unused]] auto err = applyEvent(problem_, view_, e);
  assert(!err && "agents hear only legal events");
  if (status_ == Status::Gone) return;
  const ltl::Dfa::State next = dfa_.step(q_, letterOf(store_, dfa_, self_, view_));
  qBefore_ = q_;
  q_ = next;
}

void RobotAgent::onMessage(const Message& m) {
  using K = Message::Kind;
  switch (m.kind) {
    case K::Transition: {
      see(m.event);
      // Someone else's pick or drop of an object my run relies on invalidates it.
      if (m.event.kind != ActionKind::Move &&
          std::binary_search(runObjects_.begin(), runObjects_.end(), m.event.object))
        runValid_ = false;
      if (status_ == Status::Active || status_ == Status::Idle) progress();
      if (status_ == Status::Active && dfa_.dead(q_))
        fail("the spec of " + problem_.robot(self_).name + " was violated by " +
             problem_.robot(m.event.robot).name + "'s " +
             (m.event.kind == ActionKind::Pick ? "pick" : "drop") + " of " +
             problem_.object(m.event.object).name);
      break;
    }
    case K::Requests:
      if (m.epoch == epoch_) heard_[m.from.value] = m;
      break;
    case K::PairCosts:
      if (m.epoch == epoch_) {
        auto& v = pairCosts_[m.object.value];
        v.insert(v.end(), m.costs.begin(), m.costs.end());
      }
      break;
    case K::Sequence:
      if (m.epoch == epoch_) sequences_[m.object.value] = m;
      break;
    case K::Order:
      if (m.epoch == epoch_) {
        order_.clear();
        for (const auto& [o, seq] : m.orders) order_[o.value] = seq;
        ordered_ = true;
      }
      break;
    case K::Deadlock:
      if (m.epoch == epoch_ && status_ == Status::Active && pos_ < plan_.actions.size())
        fail("deadlock: " + m.text);
      break;
    case K::Locks:
      lockedBy_[m.from.value] = m.objects;
      break;
    case K::ActionDone:
      done_.insert({m.from.value, m.index});
      break;
    case K::HelpRequest:
      answerHelp(m);
      break;
    case K::HelpOffer:
      if (m.to == self_) offers_.push_back(m);
      break;
    case K::HelpAccept:
      if (m.to == self_) {
        helpGoals_.push_back({{ltl::AtomKind::In, m.object, m.region}, m.from, m.afterOwn});
        if (m.swapObject.valid()) {
          // An exchange: the requester does my current action.
          helped_ = Helped::Delegated;
          helper_ = m.from;
        }
      }
      runValid_ = false;
      break;
    case K::HelpDone:
      if (m.to == self_ && helped_ != Helped::No) {
        helped_ = Helped::No;
        runValid_ = false;
      }
      break;
    case K::Joined:
      if (m.from.index() < view_.present.size()) {
        view_.present[m.from.index()] = 1;
        view_.robotAt[m.from.index()] = m.region;
      }
      break;
    case K::Left:
      if (m.from.index() < view_.present.size()) view_.present[m.from.index()] = 0;
      lockedBy_.erase(m.from.value);
      if (helper_ == m.from && helped_ != Helped::No) {
        helped_ = Helped::No;
        requestedFor_ = 0;
      }
      std::erase_if(helpGoals_, [&](const Goal& g) { return g.requester == m.from; });
      break;
    case K::Displaced: {
      const RobotId h = view_.holder(m.object);
      if (h.valid()) view_.carrying[h.index()] = ObjectId();
      view_.objectAt[m.object.index()] = m.region;
      if (status_ != Status::Gone) {
        qBefore_ = q_;
        q_ = dfa_.step(q_, letterOf(store_, dfa_, self_, view_));
      }
      runValid_ = false;
      if (status_ == Status::Active) {
        // Noticed: replan when the plan involves the object.
        bool involved = false;
        for (ltl::AtomId a : dfa_.atoms())
          if (store_.atomInfo(a).kind != ltl::AtomKind::At && store_.atomInfo(a).object == m.object)
            involved = true;
        if (involved || h == self_) {
          plan();
          wantsReorder_ = true;
        }
      }
      if (status_ == Status::Active || status_ == Status::Idle) progress();
      break;
    }
  }
}

// --- execution --------------------------------------------------------------------------------

ltl::Atom RobotAgent::atomOf(const plan::Action& a) const {
  switch (a.kind) {
    case plan::StepKind::Go:
      return {ltl::AtomKind::At, {}, a.region};
    case plan::StepKind::Deliver:
      return {ltl::AtomKind::In, a.object, a.region};
    case plan::StepKind::Pick:
      return {ltl::AtomKind::Carry, a.object, {}};
  }
  return {};
}

bool RobotAgent::busy() const {
  return !helpGoals_.empty() || helped_ != Helped::No || inFlight_.has_value();
}

void RobotAgent::fail(std::string why) {
  status_ = Status::Failed;
  failure_ = std::move(why);
  lastLocks_.clear();
  Message m;
  m.kind = Message::Kind::Locks;
  m.from = self_;
  m.epoch = epoch_;
  bus_.publish(std::move(m));
}

void RobotAgent::announceDone() {
  const std::vector<ObjectId> locks = currentLocks();
  for (std::size_t k = 0; k < pos_ && k < plan_.actions.size(); ++k) {
    const plan::Action& a = plan_.actions[k];
    if (!a.onObject() || announced_.count(a.index) || contains(locks, a.object)) continue;
    announced_.insert(a.index);
    done_.insert({self_.value, a.index});
    Message m;
    m.kind = Message::Kind::ActionDone;
    m.from = self_;
    m.epoch = epoch_;
    m.object = a.object;
    m.index = a.index;
    bus_.publish(std::move(m));
  }
}

void RobotAgent::finishAll() {
  // Whatever is left of the plan is no longer needed: tell the others not to wait for it.
  const std::size_t end = plan_.actions.size();
  pos_ = end;
  announceDone();
  publishLocks();
  runValid_ = false;
  helped_ = Helped::No;
  // In the thesis a robot shuts down once its spec holds (after any help it is carrying out).
  status_ = config_.strictThesis && helpGoals_.empty() ? Status::ShutDown : Status::Idle;
}

void RobotAgent::progress() {
  // Help goals that now hold are reported.
  for (auto it = helpGoals_.begin(); it != helpGoals_.end();) {
    if (holds(it->atom, self_, view_) && !view_.carrying[self_.index()].valid()) {
      Message m;
      m.kind = Message::Kind::HelpDone;
      m.from = self_;
      m.to = it->requester;
      m.epoch = epoch_;
      m.object = it->atom.object;
      m.region = it->atom.region;
      bus_.publish(std::move(m));
      it = helpGoals_.erase(it);
      runValid_ = false;
    } else {
      ++it;
    }
  }
  if (status_ == Status::Idle && config_.strictThesis && helpGoals_.empty())
    status_ = Status::ShutDown;
  if (status_ != Status::Active) return;
  if (satisfied()) {
    finishAll();
    return;
  }
  while (pos_ < plan_.actions.size()) {
    const plan::Action& a = plan_.actions[pos_];
    if (!holds(atomOf(a), self_, view_)) break;
    // A Deliver is done once the object lies there (by this robot's drop or a helper's).
    ++pos_;
    runValid_ = false;
    requestedFor_ = 0;
    helped_ = Helped::No;
    for (Goal& g : helpGoals_) g.afterOwn = false;  // promised help comes next
  }
  announceDone();
  publishLocks();
  if (pos_ >= plan_.actions.size() && !satisfied()) {
    // The plan is used up but the spec does not hold (others changed the world): replan.
    plan();
    if (status_ == Status::Active) wantsReorder_ = true;
  }
}

bool RobotAgent::mayStart(const plan::Action& a, bool ignoreHolder) {
  const std::string& on = problem_.object(a.object).name;
  if (!ordered_) {
    waiting_ = "waits for the ordering of its actions";
    return false;
  }
  auto it = order_.find(a.object.value);
  if (it == order_.end()) {
    waiting_ = "waits for an order on " + on;
    return false;
  }
  for (const auto& [r, idx] : it->second) {
    if (r == self_ && idx == a.index) break;
    if (!done_.count({r.value, idx})) {
      waiting_ = "waits for " + problem_.robot(r).name + " to finish its action on " + on;
      return false;
    }
  }
  for (const auto& [r, locks] : lockedBy_)
    if (RobotId(r) != self_ && contains(locks, a.object)) {
      waiting_ = "waits for " + problem_.robot(RobotId(r)).name + " to unlock " + on;
      return false;
    }
  const RobotId h = view_.holder(a.object);
  if (h.valid() && h != self_ && !ignoreHolder) {
    waiting_ = "waits for " + problem_.robot(h).name + " to put down " + on;
    return false;
  }
  return true;
}

bool RobotAgent::canBeViolated(ltl::FormulaId f) const {
  using ltl::Op;
  const Op op = store_.op(f);
  if (op == Op::NotAtom || op == Op::Until) return true;
  for (ltl::FormulaId k : store_.kids(f))
    if (canBeViolated(k)) return true;
  return false;
}

RobotAgent::SearchOutcome RobotAgent::searchGoals(const std::vector<ltl::Atom>& goals,
                                                  bool withSpec, std::size_t maxStates,
                                                  RegionId avoid) {
  SearchOutcome out;
  std::vector<ObjectId> movable;
  for (const ltl::Atom& g : goals)
    if (g.kind != ltl::AtomKind::At) movable.push_back(g.object);
  std::vector<ObjectId> goalObjects = movable;
  const ltl::FormulaId spec = withSpec ? dfa_.formula(q_) : store_.trueF();
  if (withSpec)
    for (ltl::AtomId a : store_.atomsOf(spec))
      if (store_.atomInfo(a).kind != ltl::AtomKind::At)
        movable.push_back(store_.atomInfo(a).object);
  std::sort(movable.begin(), movable.end());
  movable.erase(std::unique(movable.begin(), movable.end()), movable.end());
  // Do not touch other objects until the goals hold (thesis: (AND !carry(o_k)) U goal).
  std::vector<ltl::FormulaId> guard;
  for (ObjectId o : movable)
    if (!contains(goalObjects, o)) guard.push_back(store_.notAtom({ltl::AtomKind::Carry, o, {}}));
  const ltl::FormulaId g = store_.andOf(guard);
  std::vector<ltl::FormulaId> parts{spec};
  for (const ltl::Atom& goal : goals) parts.push_back(store_.until(g, store_.atom(goal)));
  const ltl::FormulaId f = store_.andOf(parts);
  if (f == store_.falseF()) return out;
  ltl::Dfa dfa(store_, f);
  search::SearchTask task;
  task.start = view_;
  task.active = {self_};
  task.tracked = {self_};
  task.dfaStart = {dfa.step(ltl::Dfa::kInitial, letterOf(store_, dfa, self_, view_))};
  task.movable = movable;
  task.restrictObjects = true;
  task.distances = &dist_;
  if (avoid.valid()) task.avoid.push_back({self_, avoid});
  search::SearchOptions opt = config_.search;
  if (maxStates != 0) opt.maxStates = std::min(opt.maxStates, maxStates);
  search::SearchResult r = search::searchRobot(problem_, store_, dfa, task, opt);
  expanded_ += r.stats.expanded;
  if (r.status != search::SearchStatus::Found) return out;
  out.found = true;
  out.objects = movable;
  out.cost = r.cost;
  out.events = std::move(r.events);
  return out;
}

void RobotAgent::answerHelp(const Message& m) {
  if (!config_.helping || m.from == self_ || inFlight_) return;
  if (status_ != Status::Active && status_ != Status::Idle) return;
  const Costs& w = problem_.robot(self_).costs;
  const RegionId here = view_.robotAt[self_.index()];
  const ObjectId o = m.object;
  const ObjectId held = view_.carrying[self_.index()];
  if (busy() || (held.valid() && (held != o || status_ != Status::Idle || config_.strictThesis)))
    return;
  // A robot done with its spec that holds the object brings it along (or puts it down).
  const RegionId objAt = held == o ? here : view_.objectAt[o.index()];
  if (!objAt.valid()) return;
  // My current goal, if any, and its cost alone.
  std::vector<ltl::Atom> own;
  if (status_ == Status::Active && pos_ < plan_.actions.size()) {
    const plan::Action& a = plan_.actions[pos_];
    if (a.onObject() && a.object == o) return;
    own.push_back(atomOf(a));
  }
  if (!own.empty() && own.front().kind != ltl::AtomKind::At) {
    // Busy with an object of its own: offer an exchange of the two actions when that is
    // cheaper for the team (beyond the thesis).
    // Busy with an object of its own. Beyond the thesis, two offers: exchange the two actions,
    // or do the requester's action after its own (the requester then stays where it is).
    if (config_.strictThesis) return;  // a thesis helper only helps with moves of its own
    const plan::Action mine = plan_.actions[pos_];
    if (mine.kind != plan::StepKind::Deliver || !m.region.valid()) return;
    const plan::Action theirs{m.from, plan::StepKind::Deliver, o, m.region, 0};
    Message offer;
    offer.kind = Message::Kind::HelpOffer;
    offer.from = self_;
    offer.to = m.from;
    offer.epoch = epoch_;
    offer.object = o;
    offer.region = m.region;
    offer.cost = m.cost - kEps;
    // How much more my next move costs when I end in `end` instead of my own target.
    auto nextMoveDelta = [&](RegionId end) {
      if (pos_ + 1 >= plan_.actions.size() || plan_.actions[pos_ + 1].kind != plan::StepKind::Go)
        return 0.0;
      const RegionId next = plan_.actions[pos_ + 1].region;
      return (static_cast<double>(dist_.distance(end, next)) -
              static_cast<double>(dist_.distance(mine.region, next))) *
             w.move;
    };
    if (mayStart(mine)) {
      const double myOwn = requestCost(mine);
      const double iDoTheirs = requestCost(theirs);
      const RegionId myObjAt = view_.objectAt[mine.object.index()];
      const double theyDoMine =
          plan::actionCost(problem_.robot(m.from).costs, dist_, view_.robotAt[m.from.index()],
                           view_.carrying[m.from.index()], myObjAt, mine);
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
    const double after = plan::actionCost(w, dist_, mine.region, ObjectId(), objAt, theirs) +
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
    if (offer.cost - slack < m.cost - kEps) bus_.publish(std::move(offer));
    return;
  }
  // Costs of the helper's own goal (a region to visit, or none) with and without moving o to
  // pk. Without spec constraints the cheapest run is one of three orders, so no search is
  // needed: visit R before the pick, between pick and drop, or after the drop.
  auto d = [&](RegionId x, RegionId y) {
    const std::uint32_t v = dist_.distance(x, y);
    return v == Workspace::kUnreachable ? kInf : static_cast<double>(v);
  };
  const RegionId ownAt = own.empty() ? RegionId() : own.front().region;
  const double ownCost = ownAt.valid() ? d(here, ownAt) * w.move : 0.0;
  if (std::isinf(ownCost)) return;
  // Alg. 5 line 1: reaching the object must not cost more than the requester's whole action.
  const std::uint32_t reach = dist_.distance(here, objAt);
  if (reach == Workspace::kUnreachable) return;
  const double reachCost = held == o ? 0.0 : reach * w.move + w.pick;
  if (std::max(ownCost, reachCost) - ownCost > m.cost) return;
  // Candidate hand-over regions along a shortest path from the object to where it must go
  // (to the requester, for a pick).
  const RegionId target = m.region.valid() ? m.region : view_.robotAt[m.from.index()];
  std::vector<RegionId> path;
  {
    const DistanceCache::Row toTarget = dist_.table(target);
    RegionId cur = objAt;
    while (cur != target && toTarget[cur.index()] != Workspace::kUnreachable) {
      RegionId next;
      for (RegionId nb : problem_.workspace.neighbours(cur))
        if (toTarget[nb.index()] + 1 == toTarget[cur.index()]) {
          next = nb;
          break;
        }
      if (!next.valid()) break;
      path.push_back(next);
      cur = next;
    }
  }
  if (held == o) path.insert(path.begin(), here);  // putting it down right here
  if (path.empty()) return;
  const Costs& rw = problem_.robot(m.from).costs;
  const RegionId reqAt = view_.robotAt[m.from.index()];
  plan::Action reqAction{m.from, m.region.valid() ? plan::StepKind::Deliver : plan::StepKind::Pick,
                         o, m.region, 0};
  std::vector<std::size_t> tryIdx;
  const std::size_t limit = std::max<std::size_t>(config_.helpCandidates, 1);
  if (path.size() <= limit) {
    for (std::size_t k = 0; k < path.size(); ++k) tryIdx.push_back(k);
  } else {
    for (std::size_t k = 0; k < limit - 1; ++k) tryIdx.push_back(k * path.size() / (limit - 1));
    tryIdx.push_back(path.size() - 1);
  }
  double best = m.cost - kEps, bestExtra = 0.0;
  RegionId bestAt;
  double prev = kInf;
  for (std::size_t k : tryIdx) {
    const RegionId pk = path[k];
    double both;
    if (held == o) {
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
      rest = plan::actionCost(rw, dist_, reqAt, view_.carrying[m.from.index()], pk, reqAction);
    if (!m.region.valid() && pk == reqAt) rest = rw.pick;
    const double total = extra + rest;
    // The thesis stops as soon as moving the object further increases the team cost.
    if (config_.strictThesis && total > prev + kEps) break;
    prev = total;
    if (total < best - kEps) {
      best = total;
      bestExtra = extra;
      bestAt = pk;
    }
  }
  if (!bestAt.valid()) return;
  Message offer;
  offer.kind = Message::Kind::HelpOffer;
  offer.from = self_;
  offer.to = m.from;
  offer.epoch = epoch_;
  offer.object = o;
  offer.region = bestAt;
  offer.cost = best;
  offer.extra = bestExtra;
  bus_.publish(std::move(offer));
}

bool RobotAgent::execute(const std::vector<ltl::Atom>& goals, const ActFn& act) {
  if (!runValid_ || runPos_ >= run_.size()) {
    // The run also completes the own spec (thesis Section 5), which matters only when the spec
    // can still be violated: a spec of eventualities alone is never broken by the goals' run.
    auto attempt = [&](RegionId avoid) {
      SearchOutcome o;
      if (canBeViolated(dfa_.formula(q_)))
        o = searchGoals(goals, true, config_.specSearchStates, avoid);
      if (!o.found) o = searchGoals(goals, false, 0, avoid);
      return o;
    };
    // After giving way, a way around the robot in the way first; else the usual run.
    SearchOutcome s;
    if (avoidNext_.valid()) s = attempt(avoidNext_);
    if (!s.found) s = attempt(RegionId());
    avoidNext_ = RegionId();
    if (!s.found && !helpGoals_.empty()) {
      // The help can no longer be given (e.g. someone else took the object): say so, and go
      // on with the own action.
      abandonHelp();
      return false;
    }
    if (!s.found) {
      std::string what;
      for (const ltl::Atom& g : goals) what += (what.empty() ? "" : " and ") + problem_.atomText(g);
      fail(problem_.robot(self_).name + " cannot make " + what + " true from where it is");
      return false;
    }
    run_ = std::move(s.events);
    runObjects_ = std::move(s.objects);
    runPos_ = 0;
    runValid_ = true;
    ++runId_;
    if (run_.empty()) {
      runValid_ = false;
      return false;
    }
  }
  const Event e = run_[runPos_];
  const ActResult r = act(e);
  if (r.kind == ActResult::Kind::Refused) {
    runValid_ = false;
    waiting_ = "could not " + describe(problem_, e) + ": " + r.why;
    return false;
  }
  if (r.kind == ActResult::Kind::Started) {
    inFlight_ = e;
    inFlightRun_ = runId_;
    return true;
  }
  ++runPos_;
  took(e);
  return true;
}

void RobotAgent::took(const Event& e) {
  Message m;
  m.kind = Message::Kind::Transition;
  m.from = self_;
  m.epoch = epoch_;
  m.event = e;
  see(e);
  bus_.publish(std::move(m));
  progress();
}

void RobotAgent::completed(const Event& e) {
  assert(e.robot == self_ && "an agent hears of its own events");
  const bool planned = inFlight_ && *inFlight_ == e;
  if (planned && runValid_ && inFlightRun_ == runId_ && runPos_ < run_.size() && run_[runPos_] == e)
    ++runPos_;
  else
    runValid_ = false;  // a detour, or the run changed meanwhile: search again from here
  if (planned) inFlight_.reset();
  took(e);
  if (status_ == Status::Active && dfa_.dead(q_))
    fail("the spec of " + problem_.robot(self_).name + " was violated by its own " +
         describe(problem_, e));
}

void RobotAgent::abandonHelp() {
  for (const Goal& g : helpGoals_) {
    Message m;
    m.kind = Message::Kind::HelpDone;
    m.from = self_;
    m.to = g.requester;
    m.epoch = epoch_;
    m.object = g.atom.object;
    m.region = g.atom.region;
    m.text = "abandoned";
    bus_.publish(std::move(m));
  }
  helpGoals_.clear();
  runValid_ = false;
}

void RobotAgent::dropCooperation() {
  abandonHelp();
  helped_ = Helped::No;
  requestedFor_ = 0;
  offers_.clear();
  runValid_ = false;
  putDown_ = view_.carrying[self_.index()].valid();
}

void RobotAgent::aborted(const std::string& why, RegionId avoid) {
  inFlight_.reset();
  runValid_ = false;
  waiting_ = why;
  avoidNext_ = avoid;
}

bool RobotAgent::acceptsDetour(RegionId to) {
  if (status_ == Status::Gone || status_ == Status::Failed) return false;
  TeamState next = view_;
  const RegionId here = view_.robotAt[self_.index()];
  if (applyEvent(problem_, next, Event{self_, ActionKind::Move, here, to, ObjectId()}))
    return false;
  return !dfa_.dead(dfa_.step(q_, letterOf(store_, dfa_, self_, next)));
}

bool RobotAgent::step(const ActFn& act) {
  if (inFlight_) return false;
  waiting_.clear();
  if (status_ == Status::Gone || status_ == Status::Failed) return false;
  if (putDown_) {
    putDown_ = false;
    const ObjectId held = view_.carrying[self_.index()];
    const RegionId here = view_.robotAt[self_.index()];
    TeamState after = view_;
    const Event drop{self_, ActionKind::Drop, here, here, held};
    if (held.valid() && !applyEvent(problem_, after, drop) &&
        !dfa_.dead(dfa_.step(q_, letterOf(store_, dfa_, self_, after)))) {
      run_ = {drop};
      runObjects_ = {held};
      runPos_ = 0;
      runValid_ = true;
      ++runId_;
      return execute({}, act);
    }
  }
  if (status_ == Status::ShutDown) return false;
  // Help first when only helping is left, or when the own action is blocked.
  std::vector<ltl::Atom> help;
  for (const Goal& g : helpGoals_) help.push_back(g.atom);
  if (status_ == Status::Idle) {
    if (help.empty()) return false;
    return execute(help, act);
  }
  if (pos_ >= plan_.actions.size()) return false;
  const plan::Action a = plan_.actions[pos_];
  if (a.onObject()) {
    if (!mayStart(a)) {
      if (!help.empty()) return execute(help, act);
      return false;
    }
    if (helped_ != Helped::No) {
      waiting_ = "waits for " + problem_.robot(helper_).name + " to bring " +
                 problem_.object(a.object).name;
      if (!help.empty()) return execute(help, act);
      return false;
    }
    if (config_.helping && requestedFor_ != a.index) {
      waiting_ = "asks for help";
      return false;  // solicit() asks first, at the start of the next round
    }
  }
  // Help promised for later waits until the own action is done.
  std::vector<ltl::Atom> goals;
  for (const Goal& g : helpGoals_)
    if (!g.afterOwn) goals.push_back(g.atom);
  goals.push_back(atomOf(a));
  return execute(goals, act);
}

void RobotAgent::solicit() {
  if (!config_.helping || status_ != Status::Active || pos_ >= plan_.actions.size() || inFlight_)
    return;
  const plan::Action a = plan_.actions[pos_];
  if (!a.onObject() || requestedFor_ == a.index || helped_ != Helped::No) return;
  if (!mayStart(a, true)) return;
  const RobotId holder = view_.holder(a.object);
  if (holder.valid() && holder != self_) {
    // Ask (again each round) for the object another robot holds.
  } else {
    requestedFor_ = a.index;
  }
  if (view_.carrying[self_.index()].valid()) return;
  const double cost = requestCost(a);
  offers_.clear();
  Message m;
  m.kind = Message::Kind::HelpRequest;
  m.from = self_;
  m.epoch = epoch_;
  m.object = a.object;
  m.region = a.kind == plan::StepKind::Deliver ? a.region : RegionId();
  m.cost = cost;
  // What this robot gains if someone else does the whole delivery: its next move starts from
  // where it stands instead of from the target.
  if (!config_.strictThesis && a.kind == plan::StepKind::Deliver &&
      pos_ + 1 < plan_.actions.size() && plan_.actions[pos_ + 1].kind == plan::StepKind::Go) {
    const RegionId next = plan_.actions[pos_ + 1].region;
    const RegionId here = view_.robotAt[self_.index()];
    m.extra = (static_cast<double>(dist_.distance(a.region, next)) -
               static_cast<double>(dist_.distance(here, next))) *
              problem_.robot(self_).costs.move;
  }
  bus_.publish(std::move(m));
  bus_.flush();
  // An exchange leaves this robot in the other robot's target: its next move changes by that.
  auto effective = [&](const Message& o) {
    if (!o.swapObject.valid() || pos_ + 1 >= plan_.actions.size() ||
        plan_.actions[pos_ + 1].kind != plan::StepKind::Go)
      return o.cost;
    const RegionId next = plan_.actions[pos_ + 1].region;
    return o.cost + (static_cast<double>(dist_.distance(o.swapRegion, next)) -
                     static_cast<double>(dist_.distance(a.region, next))) *
                        problem_.robot(self_).costs.move;
  };
  const Message* best = nullptr;
  double bestCost = cost - kEps;
  for (const Message& o : offers_)
    if (const double c = effective(o); c < bestCost - kEps) {
      best = &o;
      bestCost = c;
    }
  if (best) {
    Message acc;
    acc.kind = Message::Kind::HelpAccept;
    acc.from = self_;
    acc.to = best->from;
    acc.epoch = epoch_;
    acc.object = best->object;
    acc.region = best->region;
    acc.swapObject = best->swapObject;
    acc.swapRegion = best->swapRegion;
    acc.afterOwn = best->afterOwn;
    helper_ = best->from;
    helped_ = (a.kind == plan::StepKind::Deliver && best->region == a.region) ? Helped::Delegated
                                                                              : Helped::Partial;
    if (best->swapObject.valid())
      helpGoals_.push_back({{ltl::AtomKind::In, best->swapObject, best->swapRegion}, best->from});
    bus_.publish(std::move(acc));
  }
  offers_.clear();
}

void RobotAgent::leave() {
  // Tell the others not to wait for this robot's remaining actions; its locks go with it.
  status_ = Status::Gone;
  pos_ = plan_.actions.size();
  announceDone();
  helpGoals_.clear();
  Message l;
  l.kind = Message::Kind::Left;
  l.from = self_;
  l.epoch = epoch_;
  bus_.publish(std::move(l));
}

}  // namespace lockstep::core::coord
