#include "physics/closed_loop.hpp"

#include <algorithm>
#include <cassert>

#include "physics/controller.hpp"
#include "physics/keep_out.hpp"

namespace lockstep::physics {
namespace {

using core::ActionKind;
using core::Event;
using core::RegionId;
using core::RobotId;
using core::coord::WorldProgress;

}  // namespace

struct PhysicalWorld::Impl {
  Impl(const core::Problem& problem, const SimulationDef& d, const TrafficDef& t)
      : p(problem),
        act(problem, d),
        traffic(problem, t, act),
        seen(core::TeamState::initial(problem)),
        guard(problem, seen) {
    stalled.assign(p.robots.size(), 0);
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      traffic.present[r] = p.robots[r].initiallyPresent ? 1 : 0;
      if (!traffic.present[r]) act.world().setActive(RobotId::fromIndex(r), false);
    }
    maxTime = act.timeLimit(p.workspace.regionCount() +
                            d.actuation.closedLoopEventsPerRobot * p.robots.size());
    act.sample(traffic.present);
  }

  const core::Problem& p;
  Actuator act;
  Traffic traffic;
  double maxTime = 0.0;
  core::TeamState seen;  // the run's state as committed, for the guard (when it is active)
  KeepOutGuard guard;    // the safety parts of specs that are not co-safe
  std::vector<std::uint8_t> stalled;   // per robot: noticed with a failed drive
  std::vector<core::ObjectId> fallen;  // noticed slipped off, not yet taken by the executor

  // Faults the world shows by itself: a robot that does not respond to its drive, a load no
  // longer welded to the robot that carried it.
  void notice(const core::TeamState& st, WorldProgress& out) {
    if (p.faults.empty()) return;
    const core::Workspace& ws = p.workspace;
    for (std::size_t r = 0; r < traffic.robots.size(); ++r) {
      if (!traffic.present[r] || stalled[r]) continue;
      const RobotId id = RobotId::fromIndex(r);
      if (const auto o = act.lostLoad(id)) {
        act.lost(*o);
        fallen.push_back(*o);
        const auto lies = cellAt(ws, act.world().objectPosition(*o));
        core::Disturbance d;
        d.kind = core::Disturbance::Kind::Displace;
        d.object = *o;
        d.to = lies ? *lies : st.robotAt[r];
        out.noticed.push_back(d);
        act.logFault("noticed: " + p.objects[o->index()].name + " is no longer on " +
                     p.robots[r].name + "; it lies in " + ws.regionName(d.to));
      }
      if (act.unresponsive(id)) {
        stalled[r] = 1;
        core::Disturbance d;
        d.kind = core::Disturbance::Kind::Stall;
        d.robot = id;
        d.to = st.robotAt[r];
        out.noticed.push_back(d);
        std::string closed;
        for (RegionId c : act.regionsUnder(id)) {
          out.blocked.push_back(c);
          closed += (closed.empty() ? "" : ", ") + ws.regionName(c);
        }
        act.logFault("noticed: " + p.robots[r].name +
                     " does not respond to its drive; it leaves the team and closes " + closed);
      }
    }
  }

  [[nodiscard]] bool busy() const {
    if (!traffic.aborts.empty()) return true;  // still to be reported
    for (std::size_t r = 0; r < traffic.robots.size(); ++r)
      if (traffic.present[r] && traffic.robots[r].task != Task::None) return true;
    return false;
  }

  // Tasks that took effect physically since the last advance.
  void collectReady(WorldProgress& out) {
    for (std::size_t r = 0; r < traffic.robots.size(); ++r) {
      RobotTask& s = traffic.robots[r];
      if (!traffic.present[r] || s.task == Task::None || s.ready) continue;
      if (act.arrived(s.event)) {
        s.ready = true;
        out.ready.push_back(s.event);
      }
    }
    out.aborted.insert(out.aborted.end(), traffic.aborts.begin(), traffic.aborts.end());
    traffic.aborts.clear();
  }

  WorldProgress advance(const core::TeamState& st, const core::coord::DetourCheck& executorCheck) {
    traffic.state = &st;
    // A move the world makes on its own must keep every spec's safety parts (keep-out regions)
    // as well as what the executor asks.
    const core::coord::DetourCheck guarded = [this, &st, &executorCheck](RobotId r, RegionId to) {
      return guard.allows(st, r, to) && executorCheck(r, to);
    };
    const core::coord::DetourCheck& mayDetour = guard.active() ? guarded : executorCheck;
    WorldProgress out;
    World& world = act.world();
    while (true) {
      collectReady(out);
      notice(st, out);
      if (!out.ready.empty() || !out.aborted.empty() || !out.noticed.empty() || !busy()) break;
      if (world.time() > maxTime) {
        out.failure = "the run did not finish within " + std::to_string(maxTime) +
                      " s of simulated time (--max-time)";
        break;
      }
      // Progress watch: resolve standoffs, report what stays blocked.
      for (std::size_t r = 0; r < traffic.robots.size() && out.failure.empty(); ++r) {
        const RobotTask& s = traffic.robots[r];
        if (!traffic.present[r] || s.task == Task::None || s.ready) continue;
        out.failure = traffic.watch(r, mayDetour);
      }
      if (!out.failure.empty()) break;
      if (!traffic.aborts.empty()) continue;  // reported at once
      for (std::size_t r = 0; r < traffic.robots.size(); ++r)
        if (traffic.present[r] && !stalled[r]) act.drive(RobotId::fromIndex(r), traffic.command(r));
      act.step(traffic.present);
    }
    traffic.state = nullptr;
    return out;
  }

  // A detour ended (done or rejected) while an action waited: the action is given up, since
  // the robot now starts from elsewhere.
  void dropQueued(RobotTask& s, RobotId r) {
    if (s.task == Task::Detour && s.queued) {
      traffic.aborts.push_back({r, "moved out of the way first", RegionId()});
      s.queued.reset();
    }
  }
};

PhysicalWorld::PhysicalWorld(const core::Problem& problem, const SimulationDef& def,
                             const TrafficDef& traffic)
    : impl_(std::make_unique<Impl>(problem, def, traffic)) {}

PhysicalWorld::~PhysicalWorld() = default;

void PhysicalWorld::start(const Event& e, const core::TeamState&) {
  RobotTask& s = impl_->traffic.robots[e.robot.index()];
  if (s.task == Task::Detour) {
    s.queued = e;  // given up once the detour is done: the robot starts from elsewhere
    return;
  }
  assert(s.task == Task::None && "one action per robot at a time");
  s.task = Task::Action;
  s.event = e;
  s.ready = false;
  s.watch = ProgressWatch{};
  s.resolving = false;
}

core::coord::WorldProgress PhysicalWorld::advance(const core::TeamState& state,
                                                  const core::coord::DetourCheck& mayDetour) {
  return impl_->advance(state, mayDetour);
}

void PhysicalWorld::commit(const Event& e) {
  Impl& w = *impl_;
  if (e.kind == ActionKind::Pick) w.act.pick(e.robot, e.object);
  if (e.kind == ActionKind::Drop) w.act.drop(e.robot, e.object);
  RobotTask& s = w.traffic.robots[e.robot.index()];
  if (s.task == Task::Action && s.event == e) s.gaveWay = 0;
  if (s.task != Task::None && s.event == e) {
    w.dropQueued(s, e.robot);
    s.task = Task::None;
    s.ready = false;
  }
  w.act.record(e);
  w.act.sample(w.traffic.present);
  if (w.guard.active()) {
    [[maybe_unused]] const auto err = core::applyEvent(w.p, w.seen, e);
    assert(!err && "the executor commits legal events");
    w.guard.advance(w.seen);
  }
}

void PhysicalWorld::reject(const Event& e) {
  Impl& w = *impl_;
  RobotTask& s = w.traffic.robots[e.robot.index()];
  if (s.task != Task::None && s.event == e) {
    w.dropQueued(s, e.robot);
    s.task = Task::None;
    s.ready = false;
    s.holdUntil = w.act.world().time() + w.traffic.def().holdSeconds;
  }
}

void PhysicalWorld::disturbed(const core::Disturbance& d, const core::TeamState& state) {
  Impl& w = *impl_;
  using K = core::Disturbance::Kind;
  if (d.kind == K::Leave || d.kind == K::Stall) {
    const std::size_t r = d.robot.index();
    const core::ObjectId held = state.carrying[r];
    if (held.valid()) {
      // The executor records the drop of what the leaving robot carries; so does the world.
      const RegionId here = state.robotAt[r];
      w.act.drop(d.robot, held);
      w.act.record(Event{d.robot, ActionKind::Drop, here, here, held});
    }
    w.traffic.robots[r] = RobotTask{};
    if (d.kind == K::Leave) {
      w.traffic.present[r] = 0;
      w.act.world().setActive(d.robot, false);
    }  // a stalled robot's body stays: the others see it in their way and go around it
  } else if (d.kind == K::Join) {
    w.traffic.present[d.robot.index()] = 1;
    w.act.world().setActive(d.robot, true);
  } else if (const auto f = std::find(w.fallen.begin(), w.fallen.end(), d.object);
             f != w.fallen.end()) {
    w.fallen.erase(f);  // it slipped off: it lies where it fell
  } else {
    w.act.place(d.object, d.to);
  }
  w.act.sample(w.traffic.present);
  if (w.guard.active()) {
    w.seen = state;
    w.guard.advance(w.seen);
  }
}

bool PhysicalWorld::busy() const {
  return impl_->busy();
}

SimulationResult PhysicalWorld::result() const {
  return impl_->act.result(impl_->traffic.present);
}

ClosedLoopResult runClosedLoop(const core::Problem& problem,
                               const core::coord::DecentralizedOptions& options,
                               const SimulationDef& def, const TrafficDef& traffic) {
  PhysicalWorld world(problem, def, traffic);
  core::PlanResult plan = core::coord::runDecentralized(problem, world, options);
  plan.planner = "decentralized";
  return closedLoopResult(std::move(plan), world);
}

ClosedLoopResult closedLoopResult(core::PlanResult run, const PhysicalWorld& world) {
  ClosedLoopResult out;
  out.plan = std::move(run);
  out.simulation = world.result();
  out.simulation.finished = out.plan.satisfied;
  out.simulation.reason = out.plan.reason;
  assert(out.simulation.events == out.plan.events && "the world saw every event of the run");
  return out;
}

}  // namespace lockstep::physics
