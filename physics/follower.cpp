#include "physics/follower.hpp"

#include "physics/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

namespace lockstep::physics {
namespace {

struct Cursor {
  std::vector<std::size_t> events;  // plan indices of this robot's events
  std::size_t next = 0;
  double best = std::numeric_limits<double>::infinity();           // closest approach to the target
  double lastProgress = 0.0;                                       // time of the last improvement
  std::size_t tracking = std::numeric_limits<std::size_t>::max();  // event being tracked
};

}  // namespace

SimulationResult simulatePlan(const core::Problem& p, const std::vector<core::Event>& plan,
                              const SimulationDef& def) {
  const auto wall0 = std::chrono::steady_clock::now();
  SimulationResult res;
  World world(p, def.world);
  const core::Workspace& ws = p.workspace;
  const double s = ws.cellSize();
  const core::PhysicsParams& ph = p.physics;
  const std::size_t nr = p.robots.size(), no = p.objects.size();

  // Right of the centre line, as far as the disc stays in the cell.
  const double lane = sideOffset(ws, ph.robotRadius, def.laneOffset);
  std::vector<Cursor> cursor(nr);
  for (std::size_t k = 0; k < plan.size(); ++k) cursor[plan[k].robot.index()].events.push_back(k);
  std::vector<std::uint8_t> emitted(plan.size(), 0);
  std::size_t emittedCount = 0;
  // Earliest plan index not yet emitted, over all events and over picks and drops.
  std::size_t firstOpen = 0, firstOpenObject = 0;
  auto advanceOpen = [&] {
    while (firstOpen < plan.size() && emitted[firstOpen]) ++firstOpen;
    while (firstOpenObject < plan.size() &&
           (emitted[firstOpenObject] || plan[firstOpenObject].kind == core::ActionKind::Move))
      ++firstOpenObject;
  };
  advanceOpen();
  core::TeamState state = core::TeamState::initial(p);
  std::vector<int> holder(no, -1);
  std::size_t nextDisturbance = 0;
  auto disturb = [&] {
    while (nextDisturbance < p.disturbances.size() &&
           p.disturbances[nextDisturbance].after <= emittedCount) {
      const core::Disturbance& d = p.disturbances[nextDisturbance++];
      core::applyDisturbance(state, d);
      if (d.kind == core::Disturbance::Kind::Join) world.setActive(d.robot, true);
      if (d.kind == core::Disturbance::Kind::Displace) {
        holder[d.object.index()] = -1;
        world.place(d.object, ws.centre(d.to));
      }
    }
    for (std::size_t r = 0; r < nr; ++r)
      if (state.present[r] == 0 && p.robots[r].initiallyPresent)
        world.setActive(core::RobotId::fromIndex(r), false);
  };
  disturb();

  auto cellAt = [&](Vec at) { return physics::cellAt(ws, at); };
  auto startable = [&](std::size_t k) {
    if (firstOpenObject < k) return false;  // an earlier pick or drop is still to come
    if (plan[k].kind != core::ActionKind::Move && firstOpen < k) return false;
    for (std::size_t i = nextDisturbance; i < p.disturbances.size(); ++i)
      if (p.disturbances[i].after <= k) return false;  // a disturbance comes first
    return true;
  };
  auto sample = [&] {
    Sample smp;
    smp.t = world.time();
    for (std::size_t r = 0; r < nr; ++r) {
      smp.robots.push_back(world.robotPosition(core::RobotId::fromIndex(r)));
      smp.present.push_back(state.present[r]);
    }
    for (std::size_t o = 0; o < no; ++o) {
      smp.objects.push_back(world.objectPosition(core::ObjectId::fromIndex(o)));
      smp.holder.push_back(holder[o]);
    }
    res.samples.push_back(std::move(smp));
  };
  auto emit = [&](std::size_t k) {
    const core::Event& e = plan[k];
    [[maybe_unused]] auto err = core::applyEvent(p, state, e);
    emitted[k] = 1;
    ++emittedCount;
    res.events.push_back(e);
    res.eventTimes.push_back(world.time());
    advanceOpen();
    disturb();
    sample();  // the state right after each event is a keyframe too
  };

  const double maxTime =
      def.maxTimeSeconds > 0 ? def.maxTimeSeconds : 30.0 + 3.0 * static_cast<double>(plan.size());
  const auto sampleEvery = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::llround(def.sampleSeconds / world.timeStep())));
  std::uint64_t stepCount = 0;
  sample();
  while (emittedCount < plan.size()) {
    if (world.time() > maxTime) {
      res.reason =
          "the plan was not carried out within " + std::to_string(maxTime) + " s of simulated time";
      break;
    }
    for (std::size_t r = 0; r < nr; ++r) {
      const core::RobotId id = core::RobotId::fromIndex(r);
      Cursor& c = cursor[r];
      const Vec at = world.robotPosition(id);
      Vec target = at;
      bool active = false;
      if (c.next < c.events.size() && startable(c.events[c.next])) {
        const std::size_t k = c.events[c.next];
        const core::Event& e = plan[k];
        active = true;
        if (e.kind == core::ActionKind::Move) {
          if (cellAt(at) == e.to) {
            emit(k);
            ++c.next;
            continue;
          }
          target = laneTarget(ws, e.from, e.to, lane);
        } else {
          const Vec spot =
              e.kind == core::ActionKind::Pick ? world.objectPosition(e.object) : ws.centre(e.from);
          const double d = std::hypot(spot.first - at.first, spot.second - at.second);
          const Vec v = world.robotVelocity(id);
          const bool still = std::hypot(v.first, v.second) < 0.15;
          if ((d < 0.06 * s && still) || (e.kind == core::ActionKind::Drop && d < 0.3 * s)) {
            if (e.kind == core::ActionKind::Pick) {
              world.attach(id, e.object);
              holder[e.object.index()] = static_cast<int>(r);
            } else {
              world.release(id);
              holder[e.object.index()] = -1;
            }
            emit(k);
            ++c.next;
            world.drive(id, {0.0, 0.0});
            continue;
          }
          target = spot;
        }
        // Progress watch: a robot that gets no closer for stuckSeconds is blocked.
        const double dist = std::hypot(target.first - at.first, target.second - at.second);
        if (c.tracking != k) {
          c.tracking = k;
          c.best = dist;
          c.lastProgress = world.time();
        } else if (dist < c.best - 0.02) {
          c.best = dist;
          c.lastProgress = world.time();
        } else if (world.time() - c.lastProgress > def.stuckSeconds) {
          res.reason = p.robots[r].name + " is blocked: no progress for " +
                       std::to_string(def.stuckSeconds) + " s on its way to " +
                       ws.regionName(e.kind == core::ActionKind::Move ? e.to : e.from) + " (from " +
                       (cellAt(at) ? ws.regionName(*cellAt(at)) : "outside the map") + ")";
          break;
        }
      }
      world.drive(id, active ? approach(at, target, ph) : Vec{0.0, 0.0});
    }
    if (!res.reason.empty()) break;
    world.step();
    if (++stepCount % sampleEvery == 0) sample();
  }
  sample();
  res.finished = emittedCount == plan.size();
  res.simulatedSeconds = world.time();
  res.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return res;
}

}  // namespace lockstep::physics
