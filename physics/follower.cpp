#include "physics/follower.hpp"

#include <limits>

#include "physics/controller.hpp"

namespace lockstep::physics {
namespace {

// One robot's events of the plan and how far it got.
struct Cursor {
  std::vector<std::size_t> events;  // plan indices of this robot's events
  std::size_t next = 0;
  ProgressWatch watch;                                             // toward the tracked event
  std::size_t tracking = std::numeric_limits<std::size_t>::max();  // event being tracked
};

// Carries a plan out (see simulatePlan): which events may start, what they do when they take
// effect, and the robots' controllers step by step.
class Follower {
 public:
  Follower(const core::Problem& p, const std::vector<core::Event>& plan, const SimulationDef& def)
      : p_(p),
        plan_(plan),
        act_(p, def),
        cursor_(p.robots.size()),
        emitted_(plan.size(), 0),
        state_(core::TeamState::initial(p)) {
    for (std::size_t k = 0; k < plan.size(); ++k)
      cursor_[plan[k].robot.index()].events.push_back(k);
    advanceOpen();
    disturb();
  }

  SimulationResult run() {
    World& world = act_.world();
    const double maxTime = act_.timeLimit(plan_.size());
    std::string reason;
    act_.sample(state_.present);
    while (emittedCount_ < plan_.size()) {
      if (world.time() > maxTime) {
        reason = "the plan was not carried out within " + std::to_string(maxTime) +
                 " s of simulated time";
        break;
      }
      for (std::size_t r = 0; r < p_.robots.size() && reason.empty(); ++r) reason = control(r);
      if (!reason.empty()) break;
      act_.step(state_.present);
    }
    SimulationResult res = act_.finish(state_.present);
    res.finished = emittedCount_ == plan_.size();
    res.reason = std::move(reason);
    return res;
  }

 private:
  // Earliest plan index not yet emitted, over all events and over picks and drops.
  void advanceOpen() {
    while (firstOpen_ < plan_.size() && emitted_[firstOpen_]) ++firstOpen_;
    while (firstOpenObject_ < plan_.size() &&
           (emitted_[firstOpenObject_] || plan_[firstOpenObject_].kind == core::ActionKind::Move))
      ++firstOpenObject_;
  }

  // The disturbances due after the events emitted so far.
  void disturb() {
    World& world = act_.world();
    while (nextDisturbance_ < p_.disturbances.size() &&
           p_.disturbances[nextDisturbance_].after <= emittedCount_) {
      const core::Disturbance& d = p_.disturbances[nextDisturbance_++];
      core::applyDisturbance(state_, d);
      if (d.kind == core::Disturbance::Kind::Join) world.setActive(d.robot, true);
      if (d.kind == core::Disturbance::Kind::Displace) act_.place(d.object, d.to);
    }
    for (std::size_t r = 0; r < p_.robots.size(); ++r)
      if (state_.present[r] == 0 && p_.robots[r].initiallyPresent)
        world.setActive(core::RobotId::fromIndex(r), false);
  }

  [[nodiscard]] bool startable(std::size_t k) const {
    if (firstOpenObject_ < k) return false;  // an earlier pick or drop is still to come
    if (plan_[k].kind != core::ActionKind::Move && firstOpen_ < k) return false;
    for (std::size_t i = nextDisturbance_; i < p_.disturbances.size(); ++i)
      if (p_.disturbances[i].after <= k) return false;  // a disturbance comes first
    return true;
  }

  void emit(std::size_t k) {
    const core::Event& e = plan_[k];
    [[maybe_unused]] auto err = core::applyEvent(p_, state_, e);
    emitted_[k] = 1;
    ++emittedCount_;
    act_.record(e);
    advanceOpen();
    disturb();
    act_.sample(state_.present);  // the state right after each event is a keyframe too
  }

  // Robot r's controller this step; why the run ends when it is blocked.
  std::string control(std::size_t r) {
    World& world = act_.world();
    const core::RobotId id = core::RobotId::fromIndex(r);
    Cursor& c = cursor_[r];
    const Vec at = world.robotPosition(id);
    // A plan fixed in advance cannot work around a fault (the closed loop can).
    if (act_.unresponsive(id))
      return p_.robots[r].name + " does not respond to its drive (a stall): the plan cannot go on";
    if (const auto o = act_.lostLoad(id))
      return p_.objects[o->index()].name + " slipped off " + p_.robots[r].name +
             ": the plan cannot go on";
    if (c.next >= c.events.size() || !startable(c.events[c.next])) {
      act_.drive(id, Vec::Zero());
      return {};
    }
    const std::size_t k = c.events[c.next];
    const core::Event& e = plan_[k];
    if (act_.arrived(e)) {
      if (e.kind == core::ActionKind::Pick) act_.pick(id, e.object);
      if (e.kind == core::ActionKind::Drop) act_.drop(id, e.object);
      emit(k);
      ++c.next;
      if (e.kind != core::ActionKind::Move) act_.drive(id, Vec::Zero());
      return {};
    }
    const Vec target = act_.steer(e);
    // Progress watch: a robot that gets no closer for stuckSeconds is blocked.
    if (c.tracking != k) {
      c.tracking = k;
      c.watch = ProgressWatch{};
    }
    const double dist = distance(target, at);
    c.watch.aimAt(target, world.time(), dist);
    if (c.watch.stalled(world.time(), dist, act_.def().actuation.progressMetres) >
        act_.def().stuckSeconds)
      return act_.blockedReason(e);
    act_.drive(id, approach(at, target, p_.physics));
    return {};
  }

  const core::Problem& p_;
  const std::vector<core::Event>& plan_;
  Actuator act_;
  std::vector<Cursor> cursor_;
  std::vector<std::uint8_t> emitted_;
  std::size_t emittedCount_ = 0;
  std::size_t firstOpen_ = 0, firstOpenObject_ = 0;
  std::size_t nextDisturbance_ = 0;
  core::TeamState state_;
};

}  // namespace

SimulationResult simulatePlan(const core::Problem& p, const std::vector<core::Event>& plan,
                              const SimulationDef& def) {
  return Follower(p, plan, def).run();
}

}  // namespace lockstep::physics
