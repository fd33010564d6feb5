#include "core/coord/decentralized.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/coord/agent.hpp"
#include "core/coord/bus.hpp"
#include "core/coord/lasso_team.hpp"
#include "core/coord/team.hpp"

namespace lockstep::core::coord {
namespace {

// The problem everyone plans on: the live copy when there is one. Both operands are const
// lvalues, so the reference is to one of them, never to a temporary copy.
const Problem& planned(const std::optional<Problem>& live, const Problem& p) {
  return live ? *live : p;
}

class Executor {
 public:
  Executor(const Problem& p, const DecentralizedOptions& opt, ActionWorld* world)
      : original_(p),
        live_(world && !p.faults.empty() ? std::optional<Problem>(p) : std::nullopt),
        p_(planned(live_, p)),
        opt_(opt),
        dist_(p_.workspace),
        physical_(world),
        world_(TeamState::initial(p)) {
    // Regions closed during the run change distances: the agents then share this cache.
    if (!opt_.distances || live_) opt_.distances = &dist_;
    std::function<void(const Message&)> trace;
    if (opt_.trace)
      trace = [this](const Message& m) { opt_.trace(toJson(p_, m, traced_++, events_.size())); };
    team_ = opt_.team ? opt_.team(p_, opt_, std::move(trace))
                      : makeLocalTeam(p_, opt_, std::move(trace));
    bus_ = &team_->bus();
  }

  PlanResult run() {
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult res;
    res.planner = "decentralized";
    std::string reason = execute();
    std::string failures;
    for (const auto& [robot, why] : failures_) failures += (failures.empty() ? "" : "; ") + why;
    if (!failures.empty()) reason = reason.empty() ? failures : failures + "; " + reason;
    res.events = events_;
    res.noticed = noticed_;
    res.blocked = blocked_;
    scoreRun(original_, res);  // the events replay on the map as it was when they happened
    for (std::size_t r = 0; r < p_.robots.size(); ++r)
      if (const AgentLink* a = agent(r)) {
        res.statesExpanded += a->statesExpanded();
        notePlanOrder(r, a->planOrder());
      }
    if (!planOrder_.empty()) res.robotPlanOrder = planOrder_;
    res.statesExpanded += retiredExpanded_;
    if (!reason.empty()) {
      res.satisfied = false;
      res.reason = reason;
    } else if (!res.satisfied) {
      res.reason = "the run ended before every spec held";
    }
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  }

 private:
  AgentLink* agent(std::size_t r) const { return team_->agent(RobotId::fromIndex(r)); }

  // The robots whose agents are in the team, in robot order; `active`: only the active ones.
  std::vector<RobotId> present(bool active = false) const {
    std::vector<RobotId> m;
    for (std::size_t r = 0; r < p_.robots.size(); ++r)
      if (const AgentLink* a = agent(r); a && (!active || a->status() == AgentStatus::Active))
        m.push_back(RobotId::fromIndex(r));
    return m;
  }

  std::vector<RobotId> members() const {
    std::vector<RobotId> m;
    for (std::size_t r = 0; r < p_.robots.size(); ++r)
      if (const AgentLink* a = agent(r); a && a->status() != AgentStatus::Gone)
        m.push_back(RobotId::fromIndex(r));
    return m;
  }

  void addAgent(RobotId r) { team_->add(r, world_); }

  // One ordering round: every phase is a round of messages.
  void reorder() {
    ++epoch_;
    const std::vector<RobotId> m = members();
    team_->each(Phase::Announce, m, epoch_, m);
    team_->each(Phase::PairCosts, m);
    team_->each(Phase::Lead, m);
    team_->each(Phase::Coordinate, m);
    team_->each(Phase::ClearReorder, m);
  }

  ActResult act(const Event& e) {
    if (physical_) {
      TeamState after = world_;
      if (auto err = applyEvent(p_, after, e)) return {ActResult::Kind::Refused, *err};
      physical_->start(e, world_);
      return {ActResult::Kind::Started, {}};
    }
    if (auto err = applyEvent(p_, world_, e)) return {ActResult::Kind::Refused, *err};
    events_.push_back(e);
    return {};
  }

  bool reorderWanted() const {
    for (std::size_t r = 0; r < p_.robots.size(); ++r)
      if (const AgentLink* b = agent(r); b && b->wantsReorder()) return true;
    return false;
  }

  // Closed loop: waits for the world and takes what happened into the discrete state.
  std::optional<std::string> await() {
    const WorldProgress prog = physical_->advance(world_, [this](RobotId r, RegionId to) {
      AgentLink* a = team_->agent(r);
      return a != nullptr && a->acceptsDetour(to);
    });
    for (const WorldProgress::Abort& ab : prog.aborted)
      if (AgentLink* a = team_->agent(ab.robot)) a->aborted(ab.why, ab.avoid);
    for (const Event& e : prog.ready) {
      AgentLink* a = team_->agent(e.robot);
      if (!a) {
        physical_->reject(e);
        continue;
      }
      if (auto err = applyEvent(p_, world_, e)) {
        physical_->reject(e);
        if (a->inFlight() && *a->inFlight() == e)
          a->aborted("could not " + describe(p_, e) + ": " + *err);
        continue;
      }
      events_.push_back(e);
      physical_->commit(e);
      a->completed(e);
      bus_->flush();
      if (disturb() || reorderWanted()) reorder();
    }
    if (!prog.noticed.empty()) {
      notice(prog);
      reorder();
    }
    if (!prog.failure.empty()) return prog.failure;
    return std::nullopt;
  }

  // Takes what the world noticed by itself into the run: a stalled robot leaves the team (it
  // puts down what it carries) and the regions its body stands in close to everyone; a load
  // that slipped off is a displaced object. Moves under way into a closed region are given up,
  // and every robot plans again around the closed regions.
  void notice(const WorldProgress& prog) {
    assert(live_ && "only a problem with faults has a world that notices them");
    for (RegionId b : prog.blocked) {
      if (live_->workspace.blocked(b)) continue;
      live_->workspace.block(b);
      blocked_.push_back(b);
    }
    if (!prog.blocked.empty()) dist_ = DistanceCache(live_->workspace);
    for (RegionId b : prog.blocked) team_->closed(b);
    std::vector<RobotId> leaving;
    for (Disturbance d : prog.noticed) {
      d.after = events_.size();
      noticed_.push_back(d);
      applyDisturbance(world_, d);
      physical_->disturbed(d, world_);
      if (d.kind == Disturbance::Kind::Stall)
        leaving.push_back(d.robot);
      else
        announce(d);
      bus_->flush();
    }
    for (RobotId r : leaving) leave(r);
    for (RobotId r : present()) {
      AgentLink* a = team_->agent(r);
      if (!a->inFlight()) continue;
      const Event e = *a->inFlight();
      if (e.kind != ActionKind::Move || !live_->workspace.blocked(e.to)) continue;
      physical_->reject(e);
      a->aborted(p_.workspace.regionName(e.to) + " is closed (a stalled robot stands in it)", e.to);
    }
    if (prog.blocked.empty()) return;
    team_->each(Phase::Plan, present(true));
  }

  // Applies the disturbances due after the events so far; true when the team must reorder.
  // The disturbances due at one count happen together (as the run's replay has it): robots
  // that leave put down what they still carry after all of them, as their last events.
  bool disturb() {
    bool changed = false;
    while (nextDisturbance_ < p_.disturbances.size() &&
           p_.disturbances[nextDisturbance_].after <= events_.size()) {
      std::vector<RobotId> leaving;
      const std::size_t due = events_.size();
      while (nextDisturbance_ < p_.disturbances.size() &&
             p_.disturbances[nextDisturbance_].after <= due) {
        const Disturbance& d = p_.disturbances[nextDisturbance_++];
        applyDisturbance(world_, d);
        if (physical_) physical_->disturbed(d, world_);
        changed = true;
        if (d.kind == Disturbance::Kind::Leave)
          leaving.push_back(d.robot);
        else
          announce(d);
        bus_->flush();
      }
      for (RobotId r : leaving) leave(r);
    }
    return changed;
  }

  // A robot leaves: it puts down what it carries in its region, and its agent is gone.
  void leave(RobotId robot) {
    AgentLink* a = team_->agent(robot);
    const ObjectId held = world_.carrying[robot.index()];
    if (held.valid()) {
      const RegionId here = world_.robotAt[robot.index()];
      Event drop{robot, ActionKind::Drop, here, here, held};
      [[maybe_unused]] auto err = applyEvent(p_, world_, drop);
      assert(!err && "a robot can always put down what it carries");
      events_.push_back(drop);
      Message m;
      m.kind = Message::Kind::Transition;
      m.from = robot;
      m.event = drop;
      bus_->publish(std::move(m));
    }
    world_.present[robot.index()] = 0;
    if (a) a->leave();
    bus_->flush();
    if (a) retiredExpanded_ += a->statesExpanded();
    if (a) notePlanOrder(robot.index(), a->planOrder());
    if (a) team_->remove(robot);
    bus_->flush();
  }

  // Tells the team of a robot that joined or an object displaced.
  void announce(const Disturbance& d) {
    Message m;
    if (d.kind == Disturbance::Kind::Join) {
      addAgent(d.robot);
      m.kind = Message::Kind::Joined;
      m.from = d.robot;
      m.region = world_.robotAt[d.robot.index()];
      bus_->publish(std::move(m));
      bus_->flush();
      team_->agent(d.robot)->plan();
      return;
    }
    m.kind = Message::Kind::Displaced;
    m.object = d.object;
    m.region = d.to;
    bus_->publish(std::move(m));
    bus_->flush();
  }

  bool allDone() const {
    for (RobotId r : present()) {
      const AgentLink* a = team_->agent(r);
      if (a->status() == AgentStatus::Gone) continue;
      if (!a->satisfied() || a->busy()) return false;
    }
    return true;
  }

  std::string execute() {
    for (std::size_t r = 0; r < p_.robots.size(); ++r)
      if (p_.robots[r].initiallyPresent) addAgent(RobotId::fromIndex(r));
    team_->each(Phase::Plan, present());
    disturb();  // those due before the first event (a joining robot plans when it joins)
    reorder();
    std::size_t maxRounds = opt_.maxRounds;
    if (maxRounds == 0) maxRounds = 1000 + 20 * p_.workspace.regionCount() + 100 * p_.robots.size();
    // In closed loop a round ends when the world reports progress, often one event.
    if (physical_ && opt_.maxRounds == 0) maxRounds *= p_.robots.size() + 1;
    std::size_t stalls = 0;
    for (std::size_t round = 0; round < maxRounds; ++round) {
      if (std::chrono::steady_clock::now() >= opt_.search.deadline)
        return "the time limit was reached after " + std::to_string(events_.size()) +
               " events (--time-limit)";
      if (retireFailed()) reorder();
      if (rejoin()) reorder();
      const bool moving = physical_ && physical_->busy();
      if (allDone() && !moving && nextDisturbance_ >= p_.disturbances.size()) return {};
      bool acted = false;
      for (RobotId r : present()) {
        team_->agent(r)->solicit();
        bus_->flush();
      }
      for (std::size_t r = 0; r < p_.robots.size(); ++r) {
        if (disturb()) reorder();
        AgentLink* a = agent(r);
        if (!a) continue;
        const std::size_t before = events_.size();
        a->step([this](const Event& e) { return act(e); });
        bus_->flush();
        if (events_.size() != before) acted = true;
        if (reorderWanted()) reorder();
      }
      if (physical_ && physical_->busy()) {
        if (auto why = await()) return *why;
        stalls = 0;
        continue;
      }
      if (disturb()) {
        reorder();
        acted = true;
      }
      if (acted) {
        stalls = 0;
        continue;
      }
      // Every spec holds and nobody acts: disturbances still pending would need events that
      // will never happen.
      if (allDone()) return {};
      ++stalls;
      if (stalls <= 2) {
        // Nobody can act: replan from the current state and order again; the second time
        // after giving up every help arrangement (a cycle of robots waiting for help).
        if (stalls == 2) team_->each(Phase::DropCooperation, present());
        team_->each(Phase::Plan, present(true));
        reorder();
        continue;
      }
      std::string why = "no robot can act:";
      for (std::size_t r = 0; r < p_.robots.size(); ++r) {
        const AgentLink* a = agent(r);
        if (!a || a->satisfied()) continue;
        std::string what = a->waiting().empty() ? "has nothing left to do" : a->waiting();
        if (a->inFlight()) what = "is still carrying out " + describe(p_, *a->inFlight());
        why += " " + p_.robots[r].name + " " + what + ";";
      }
      why.pop_back();
      return "deadlock: " + why;
    }
    return "the run stopped after " + std::to_string(maxRounds) + " rounds";
  }

  // Robots whose agents left the team without meaning to (a process that died) and are back
  // join again, as a robot that joins does, where they stood when they left: the team hears
  // it, and they plan again from the world as it is now (their spec evaluated afresh, from
  // the moment they join). In the closed loop a robot's region may hold another body: it
  // waits for a round where no other robot stands in it or moves into it. The run no longer
  // fails for their leaving. True when one joined.
  bool rejoin() {
    bool any = false;
    for (RobotId r : team_->returning()) {
      if (agent(r.index()) != nullptr || world_.present[r.index()] != 0) continue;
      const RegionId at = world_.robotAt[r.index()];
      if (physical_ && regionTaken(r, at)) continue;
      Disturbance d;
      d.kind = Disturbance::Kind::Join;
      d.robot = r;
      d.to = at;
      d.after = events_.size();
      noticed_.push_back(d);
      applyDisturbance(world_, d);
      if (physical_) physical_->disturbed(d, world_);
      std::erase_if(failures_, [r](const auto& f) { return f.first == r; });
      announce(d);
      any = true;
    }
    return any;
  }

  // Whether a robot but `r` stands in region `b` or is moving into it.
  bool regionTaken(RobotId r, RegionId b) const {
    for (RobotId o : present()) {
      if (o == r) continue;
      if (world_.robotAt[o.index()] == b) return true;
      const auto& e = team_->agent(o)->inFlight();
      if (e && e->kind == ActionKind::Move && e->to == b) return true;
    }
    return false;
  }

  // A robot whose spec can no longer hold leaves the team (it puts down what it carries, as a
  // robot that leaves does) so that the others finish theirs; the run ends unsatisfied with
  // its reason. True when one left.
  bool retireFailed() {
    bool any = false;
    for (std::size_t r = 0; r < p_.robots.size(); ++r) {
      AgentLink* a = agent(r);
      if (!a || a->status() != AgentStatus::Failed) continue;
      failures_.emplace_back(RobotId::fromIndex(r), a->failure());
      Disturbance d;
      d.kind = Disturbance::Kind::Leave;
      d.robot = RobotId::fromIndex(r);
      d.to = world_.robotAt[r];  // where it was when it left
      d.after = events_.size();
      noticed_.push_back(d);
      applyDisturbance(world_, d);
      if (physical_) physical_->disturbed(d, world_);
      leave(d.robot);
      any = true;
    }
    return any;
  }

  const Problem& original_;
  // A copy of the problem whose map closes the regions of stalled robots (only when the
  // problem has physical faults and the run has a world); what everyone plans on.
  std::optional<Problem> live_;
  const Problem& p_;
  DecentralizedOptions opt_;
  DistanceCache dist_;     // shared by the agents unless the options bring their own
  ActionWorld* physical_;  // null: events take effect at once
  TeamState world_;
  std::vector<Event> events_;
  std::size_t traced_ = 0;
  std::unique_ptr<Team> team_;
  MessageBus* bus_ = nullptr;  // the team's
  std::uint32_t epoch_ = 0;
  std::size_t nextDisturbance_ = 0;
  std::size_t retiredExpanded_ = 0;
  std::vector<Disturbance> noticed_;  // what the world noticed, with event counts
  std::vector<RegionId> blocked_;
  // Why robots whose specs could no longer hold left, in the order they left.
  std::vector<std::pair<RobotId, std::string>> failures_;
  std::vector<std::string> planOrder_;  // per robot, once some plan was not searched

  void notePlanOrder(std::size_t robot, plan::RobotPlan::Order order) {
    if (order == plan::RobotPlan::Order::Searched) return;
    planOrder_.resize(p_.robots.size());
    const char* name = order == plan::RobotPlan::Order::Subsets ? "subsets" : "heuristic";
    if (planOrder_[robot] != "heuristic") planOrder_[robot] = name;
  }
};

}  // namespace

PlanResult planDecentralized(const Problem& problem, const DecentralizedOptions& options) {
  const bool coSafe =
      std::all_of(problem.robots.begin(), problem.robots.end(),
                  [&](const RobotDef& r) { return problem.formulas.coSafe(r.spec); });
  if (!coSafe) return planLassoTeam(problem, options);
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult plan = Executor(problem, options, nullptr).run();
  if (options.improve.enabled && !options.strictThesis && plan.satisfied) {
    ImproveOptions improve = options.improve;
    improve.deadline = std::min(improve.deadline, options.search.deadline);
    improvePlan(problem, plan, improve, options.distances);
    plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return plan;
}

PlanResult runDecentralized(const Problem& problem, ActionWorld& world,
                            const DecentralizedOptions& options) {
  return Executor(problem, options, &world).run();
}

}  // namespace lockstep::core::coord
