#include "core/coord/agent.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "core/search/lower_bound.hpp"

namespace lockstep::core::coord {

RobotAgent::RobotAgent(const Problem& problem, RobotId robot, const AgentConfig& config,
                       MessageBus& bus, const TeamState& world)
    : problem_(problem),
      self_(robot),
      config_(config),
      store_(problem.formulas),
      dfa_(store_, problem.robot(robot).spec),
      view_(world),
      ownDist_(config.distances ? nullptr : std::make_unique<DistanceCache>(problem.workspace)),
      dist_(config.distances ? *config.distances : *ownDist_),
      ctx_{problem_, self_, config_, dist_, view_, bus},
      ordering_(ctx_),
      help_(ctx_) {
  qBefore_ = ltl::Dfa::kInitial;
  q_ = dfa_.step(ltl::Dfa::kInitial, letterOf(store_, dfa_, self_, view_));
}

// --- planning --------------------------------------------------------------------------------

bool RobotAgent::needsPlanSearch() const {
  return status_ != Status::Gone && status_ != Status::Failed && !satisfied() && !dfa_.dead(q_);
}

plan::PlanOptions RobotAgent::planOptions() const {
  plan::PlanOptions po;
  po.lockInitialState = !config_.strictThesis;
  po.seed = config_.seed;
  return po;
}

plan::RobotPlan RobotAgent::searchPlan(DistanceCache& distances) {
  const plan::PlanOptions po = planOptions();
  // Objects in another robot's hands are planned as if lying where that robot is: it will
  // have to put them down (and is asked to, see HelpProtocol::answer).
  TeamState planView = view_;
  for (std::size_t r = 0; r < planView.carrying.size(); ++r) {
    const ObjectId o = planView.carrying[r];
    if (!o.valid() || RobotId::fromIndex(r) == self_) continue;
    planView.objectAt[o.index()] = planView.robotAt[r];
    planView.carrying[r] = ObjectId();
  }
  return plan::planRobot(problem_, store_, dfa_, self_, planView, q_, distances, po);
}

void RobotAgent::preparePlan(DistanceCache& distances) {
  prepared_.reset();
  if (needsPlanSearch()) prepared_ = searchPlan(distances);
}

void RobotAgent::plan() {
  std::optional<plan::RobotPlan> prepared = std::move(prepared_);
  prepared_.reset();
  if (status_ == Status::Gone || status_ == Status::Failed) return;
  if (satisfied()) {
    plan_ = {};
    plan_.robot = self_;
    plan_.found = true;
    plan_.states = {plan::planStateOf(view_, self_)};
    plan_.locks = {{}};
    pos_ = 0;
    announceFrom_ = 0;
    finishAll();
    return;
  }
  if (dfa_.dead(q_)) {
    // A spec no run can satisfy was not violated: it cannot become true (an F formula, say).
    if (dfa_.dead(ltl::Dfa::kInitial))
      fail("the spec of " + problem_.robot(self_).name + " can never be satisfied (\"" +
           problem_.robot(self_).specText + "\" is contradictory)");
    else
      fail("the spec of " + problem_.robot(self_).name + " can no longer be satisfied (\"" +
           problem_.robot(self_).specText + "\" was violated)");
    return;
  }
  plan_ = prepared ? std::move(*prepared) : searchPlan(dist_);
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
  planOrder_ = std::max(planOrder_, plan_.order);
  plan::lockPlan(plan_, problem_, store_, dfa_, qBefore_, q_, planOptions());
  pos_ = 0;
  announced_.clear();
  announceFrom_ = 0;
  run_.invalidate();
  help_.forgetRequest();
  status_ = Status::Active;
  publishLocks();
}

const std::vector<ObjectId>& RobotAgent::currentLocks() const {
  static const std::vector<ObjectId> kNone;
  if (status_ != Status::Active || pos_ >= plan_.locks.size()) return kNone;
  return plan_.locks[pos_];
}

void RobotAgent::publishLocks() {
  const std::vector<ObjectId>& now = currentLocks();
  if (now == lastLocks_) return;
  lastLocks_ = now;
  Message m = ctx_.message(Message::Kind::Locks);
  m.objects = now;
  ctx_.bus.publish(std::move(m));
}

// --- ordering rounds -------------------------------------------------------------------------

std::vector<RequestInfo> RobotAgent::remainingRequests() {
  std::vector<RequestInfo> out;
  for (std::size_t k = pos_; k < plan_.actions.size(); ++k) {
    const plan::Action& a = plan_.actions[k];
    RequestInfo r;
    r.action = a;
    const plan::PlanState& before = plan_.states[k];
    r.robotAt = k == pos_ ? view_.robotAt[self_.index()] : before.robotAt;
    r.carrying = k == pos_ ? view_.carrying[self_.index()] : before.carrying;
    r.objectAfter = plan_.states[k + 1].robotAt;
    const RegionId objAt = a.object.valid() ? view_.objectAt[a.object.index()] : RegionId();
    r.cost0 = plan::actionCost(problem_.robot(self_).costs, dist_, r.robotAt, r.carrying, objAt, a);
    r.locksAfter = plan_.locks[k + 1];
    out.push_back(std::move(r));
  }
  return out;
}

void RobotAgent::announce(std::uint32_t epoch, const std::vector<RobotId>& members) {
  ctx_.epoch = epoch;
  Message m = ctx_.message(Message::Kind::Requests);
  m.objects = currentLocks();
  if (status_ == Status::Active) m.requests = remainingRequests();
  ordering_.begin(members, std::move(m));
}

void RobotAgent::coordinate() {
  std::optional<Message> out = ordering_.coordinate();
  if (!out) return;
  onMessage(*out);
  ctx_.bus.publish(std::move(*out));
}

bool RobotAgent::mayStart(const plan::Action& a, bool ignoreHolder) {
  if (std::optional<std::string> why = blockedBy(a, ignoreHolder)) {
    waiting_ = std::move(*why);
    return false;
  }
  return true;
}

std::optional<std::string> RobotAgent::blockedBy(const plan::Action& a, bool ignoreHolder) const {
  if (std::optional<std::string> why = ordering_.waitsFor(a)) return why;
  const RobotId h = view_.holder(a.object);
  if (h.valid() && h != self_ && !ignoreHolder)
    return "waits for " + problem_.robot(h).name + " to put down " + problem_.object(a.object).name;
  return std::nullopt;
}

std::string RobotAgent::waitsForHelper(const plan::Action& a) const {
  return "waits for " + problem_.robot(help_.helper()).name + " to bring " +
         problem_.object(a.object).name;
}

std::optional<std::string> RobotAgent::settled() const {
  // The paths of step() and solicit() that return at once, in their order.
  if (run_.inFlight()) return waiting_;
  if (status_ == Status::Gone || status_ == Status::Failed) return std::string();
  if (run_.putDownDue()) return std::nullopt;
  if (status_ == Status::ShutDown) return std::string();
  const bool helpNow = !help_.goalAtoms(true).empty();
  if (status_ == Status::Idle) return helpNow ? std::nullopt : std::optional(std::string());
  if (pos_ >= plan_.actions.size()) return std::string();
  const plan::Action& a = plan_.actions[pos_];
  if (!a.onObject()) return std::nullopt;
  if (config_.helping && help_.mayAsk(a) && !blockedBy(a, true)) return std::nullopt;  // it asks
  if (helpNow) return std::nullopt;
  if (std::optional<std::string> why = blockedBy(a, false)) return why;
  if (help_.helped() != HelpProtocol::Helped::No) return waitsForHelper(a);
  return std::nullopt;  // it acts
}

bool RobotAgent::hearsTransitionsQuietly() const {
  // heardTransition(): see() and run_.othersEvent() touch only the view, the automaton (an
  // accepting state is `true`, it stays) and the run; progress() says nothing without help
  // goals and changes the status only of an Idle robot under the thesis' rules.
  if (status_ == Status::Gone) return true;
  return status_ != Status::Active && !(status_ == Status::Idle && config_.strictThesis) &&
         dfa_.accepting(q_) && !help_.busy() && !run_.inFlight();
}

void RobotAgent::settle(std::string waiting) {
  assert(settled() == waiting && "settle() only in a settled state, with what settled() says");
  waiting_ = std::move(waiting);
}

// --- hearing ----------------------------------------------------------------------------------

void RobotAgent::see(const Event& e) {
  [[maybe_unused]] auto err = applyEvent(problem_, view_, e);
  assert(!err && "agents hear only legal events");
  if (status_ == Status::Gone) return;
  // Another robot's move, or its pick or drop of an object the spec does not mention, leaves
  // the letter as it was (`at` and `carry` atoms are about this robot): in a large team most
  // events are such, and the automaton's step from the same state with it is remembered.
  const bool same =
      letterKnown_ && e.robot != self_ && (e.kind == ActionKind::Move || !specMentions(e.object));
  ltl::Dfa::State next;
  if (same && stepFrom_ == q_) {
    next = stepTo_;
  } else {
    if (!same) letter_ = letterOf(store_, dfa_, self_, view_);
    letterKnown_ = true;
    next = dfa_.step(q_, letter_);
    stepFrom_ = q_;
    stepTo_ = next;
  }
  qBefore_ = q_;
  q_ = next;
}

bool RobotAgent::specMentions(ObjectId o) {
  if (mentioned_.empty()) {
    mentioned_.assign(problem_.objects.size() + 1, 0);
    mentioned_.back() = 1;  // computed
    for (ltl::AtomId a : dfa_.atoms()) {
      const ltl::Atom& atom = store_.atomInfo(a);
      if (atom.kind != ltl::AtomKind::At && atom.object.valid())
        mentioned_[atom.object.index()] = 1;
    }
  }
  return !o.valid() || o.index() >= problem_.objects.size() || mentioned_[o.index()] != 0;
}

void RobotAgent::onMessage(const Message& m) {
  using K = Message::Kind;
  switch (m.kind) {
    case K::Transition:
      heardTransition(m);
      break;
    case K::Requests:
    case K::PairCosts:
    case K::Sequence:
    case K::Order:
    case K::Locks:
    case K::ActionDone:
      ordering_.hear(m);
      break;
    case K::Deadlock:
      if (m.epoch == ctx_.epoch && status_ == Status::Active && pos_ < plan_.actions.size())
        fail("deadlock: " + m.text);
      break;
    case K::HelpRequest:
      if (!run_.inFlight() && (status_ == Status::Active || status_ == Status::Idle)) {
        const bool acting = status_ == Status::Active && pos_ < plan_.actions.size();
        const OwnActions own{status_ == Status::Idle, acting ? actionAt(pos_) : nullptr,
                             actionAt(pos_ + 1),
                             [this](const plan::Action& a) { return mayStart(a); }};
        help_.answer(m, own);
      }
      break;
    case K::HelpOffer:
    case K::HelpAccept:
    case K::HelpDone:
      if (help_.hear(m)) run_.invalidate();
      break;
    case K::Joined:
      letterKnown_ = false;
      if (m.from.index() < view_.present.size()) {
        view_.present[m.from.index()] = 1;
        view_.robotAt[m.from.index()] = m.region;
      }
      break;
    case K::Left:
      letterKnown_ = false;
      if (m.from.index() < view_.present.size()) view_.present[m.from.index()] = 0;
      ordering_.hear(m);
      help_.hear(m);
      break;
    case K::Displaced:
      heardDisplaced(m);
      break;
  }
}

void RobotAgent::heardTransition(const Message& m) {
  see(m.event);
  // Someone else's pick or drop of an object my run relies on invalidates it.
  run_.othersEvent(m.event);
  if (status_ == Status::Active || status_ == Status::Idle) progress();
  if (status_ == Status::Active && dfa_.dead(q_))
    fail("the spec of " + problem_.robot(self_).name + " was violated by " +
         problem_.robot(m.event.robot).name + "'s " + describe(problem_, m.event));
}

void RobotAgent::heardDisplaced(const Message& m) {
  letterKnown_ = false;
  const RobotId h = view_.holder(m.object);
  if (h.valid()) view_.carrying[h.index()] = ObjectId();
  view_.objectAt[m.object.index()] = m.region;
  if (status_ != Status::Gone) {
    qBefore_ = q_;
    q_ = dfa_.step(q_, letterOf(store_, dfa_, self_, view_));
  }
  run_.invalidate();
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
}

// --- progress ---------------------------------------------------------------------------------

ltl::Atom RobotAgent::atomOf(const plan::Action& a) {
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

void RobotAgent::fail(std::string why) {
  status_ = Status::Failed;
  failure_ = std::move(why);
  lastLocks_.clear();
  ctx_.bus.publish(ctx_.message(Message::Kind::Locks));
}

void RobotAgent::announceDone() {
  const std::vector<ObjectId>& locks = currentLocks();
  const std::size_t done = std::min(pos_, plan_.actions.size());
  for (std::size_t k = announceFrom_; k < done; ++k) {
    const plan::Action& a = plan_.actions[k];
    if (!a.onObject() || announced_.count(a.index) ||
        std::find(locks.begin(), locks.end(), a.object) != locks.end())
      continue;
    announced_.insert(a.index);
    ordering_.ownActionDone(a.index);
    Message m = ctx_.message(Message::Kind::ActionDone);
    m.object = a.object;
    m.index = a.index;
    ctx_.bus.publish(std::move(m));
  }
  // The actions before announceFrom_ are announced (or not on an object): not looked at again.
  while (announceFrom_ < done && (!plan_.actions[announceFrom_].onObject() ||
                                  announced_.count(plan_.actions[announceFrom_].index)))
    ++announceFrom_;
}

void RobotAgent::finishAll() {
  // Whatever is left of the plan is no longer needed: tell the others not to wait for it.
  pos_ = plan_.actions.size();
  announceDone();
  publishLocks();
  run_.invalidate();
  help_.stopBeingHelped();
  // In the thesis a robot shuts down once its spec holds (after any help it is carrying out).
  status_ = config_.strictThesis && help_.goals().empty() ? Status::ShutDown : Status::Idle;
}

void RobotAgent::progress() {
  if (help_.reportDone()) run_.invalidate();
  if (status_ == Status::Idle && config_.strictThesis && help_.goals().empty())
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
    run_.invalidate();
    help_.ownActionDone();
  }
  announceDone();
  publishLocks();
  if (pos_ >= plan_.actions.size() && !satisfied()) {
    // The plan is used up but the spec does not hold (others changed the world): replan.
    plan();
    if (status_ == Status::Active) wantsReorder_ = true;
  }
}

// --- execution --------------------------------------------------------------------------------

bool RobotAgent::execute(const std::vector<ltl::Atom>& goals, const ActFn& act) {
  // The run also completes the own spec (thesis Section 5), which matters only when the spec
  // can still be violated: a spec of eventualities alone is never broken by the goals' run.
  auto findRun = [this, &goals](RegionId avoid) {
    GoalRun o;
    const ltl::FormulaId spec = dfa_.formula(q_);
    if (canBeViolated(store_, spec)) {
      search::SearchOptions withSpec = config_.search;
      if (config_.specSearchStates != 0)
        withSpec.maxStates = std::min(withSpec.maxStates, config_.specSearchStates);
      o = searchRun(problem_, store_, self_, view_, dist_,
                    {goals, spec, avoid, config_.sequencedAfterStates}, withSpec, expanded_);
    }
    if (!o.found) {
      // A run for the goals alone, when the spec needs others too: never one that breaks it.
      o = searchRun(problem_, store_, self_, view_, dist_,
                    {goals, store_.trueF(), avoid, config_.sequencedAfterStates}, config_.search,
                    expanded_);
      limit_ = o.limit;
      if (o.found && breaksSpec(o.events)) {
        o = GoalRun{};
        breaksSpec_ = true;
      }
    }
    return o;
  };
  const RunExecution::Step s = run_.step(findRun, act);
  switch (s.kind) {
    case RunExecution::Step::Kind::NoRun: {
      if (!help_.goals().empty()) {
        // The help can no longer be given (e.g. someone else took the object): say so, and go
        // on with the own action.
        abandonHelp();
        return false;
      }
      std::string what;
      for (const ltl::Atom& g : goals) what += (what.empty() ? "" : " and ") + problem_.atomText(g);
      fail(problem_.robot(self_).name + " cannot make " + what +
           (breaksSpec_      ? " true alone without breaking its spec, and no one helps"
            : limit_.empty() ? " true from where it is"
                             : " true: " + limit_));
      return false;
    }
    case RunExecution::Step::Kind::Empty:
      return false;
    case RunExecution::Step::Kind::Refused:
      waiting_ = "could not " + describe(problem_, s.event) + ": " + s.why;
      return false;
    case RunExecution::Step::Kind::Started:
      return true;
    case RunExecution::Step::Kind::Done:
      took(s.event);
      return true;
  }
  return false;
}

void RobotAgent::took(const Event& e) {
  Message m = ctx_.message(Message::Kind::Transition);
  m.event = e;
  see(e);
  ctx_.bus.publish(std::move(m));
  if (status_ == Status::Active && dfa_.dead(q_)) {
    fail("the spec of " + problem_.robot(self_).name + " was violated by its own " +
         describe(problem_, e));
    return;
  }
  progress();
}

void RobotAgent::completed(const Event& e) {
  assert(e.robot == self_ && "an agent hears of its own events");
  run_.completed(e);
  took(e);
}

bool RobotAgent::breaksSpec(const std::vector<Event>& run) {
  TeamState s = view_;
  ltl::Dfa::State q = q_;
  for (const Event& e : run) {
    if (applyEvent(problem_, s, e)) return true;
    q = dfa_.step(q, letterOf(store_, dfa_, self_, s));
    if (dfa_.dead(q)) return true;
  }
  return false;
}

void RobotAgent::abandonHelp() {
  help_.abandon();
  run_.invalidate();
}

void RobotAgent::dropCooperation() {
  help_.dropAll();
  run_.invalidate();
  run_.putDownFirst(view_.carrying[self_.index()].valid());
}

void RobotAgent::aborted(const std::string& why, RegionId avoid) {
  run_.aborted(avoid);
  waiting_ = why;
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
  if (run_.inFlight()) return false;
  waiting_.clear();
  if (status_ == Status::Gone || status_ == Status::Failed) return false;
  if (run_.takePutDown()) {
    const ObjectId held = view_.carrying[self_.index()];
    const RegionId here = view_.robotAt[self_.index()];
    TeamState after = view_;
    const Event drop{self_, ActionKind::Drop, here, here, held};
    if (held.valid() && !applyEvent(problem_, after, drop) &&
        !dfa_.dead(dfa_.step(q_, letterOf(store_, dfa_, self_, after)))) {
      run_.follow({drop}, {held});
      return execute({}, act);
    }
  }
  if (status_ == Status::ShutDown) return false;
  // Help first when only helping is left, or when the own action is blocked.
  const std::vector<ltl::Atom> help = help_.goalAtoms(true);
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
    if (help_.helped() != HelpProtocol::Helped::No) {
      waiting_ = waitsForHelper(a);
      if (!help.empty()) return execute(help, act);
      return false;
    }
    if (config_.helping && help_.mayAsk(a)) {
      waiting_ = "asks for help";
      return false;  // solicit() asks first, at the start of the next round
    }
  }
  // Help promised for later waits until the own action is done.
  std::vector<ltl::Atom> goals = help_.goalAtoms(false);
  goals.push_back(atomOf(a));
  return execute(goals, act);
}

void RobotAgent::solicit() {
  if (!config_.helping || status_ != Status::Active || pos_ >= plan_.actions.size() ||
      run_.inFlight())
    return;
  // Copies: the bus is flushed while soliciting.
  const plan::Action a = plan_.actions[pos_];
  const std::optional<plan::Action> next =
      actionAt(pos_ + 1) ? std::optional<plan::Action>(*actionAt(pos_ + 1)) : std::nullopt;
  if (!a.onObject() || !help_.mayAsk(a)) return;
  if (!mayStart(a, true)) return;
  help_.solicit(a, next ? &*next : nullptr);
}

void RobotAgent::leave() {
  // Tell the others not to wait for this robot's remaining actions; its locks go with it.
  status_ = Status::Gone;
  pos_ = plan_.actions.size();
  announceDone();
  help_.leave();
  ctx_.bus.publish(ctx_.message(Message::Kind::Left));
}

}  // namespace lockstep::core::coord
