#include "physics/lasso_run.hpp"

#include <algorithm>
#include <optional>
#include <string>

namespace lockstep::physics {

using core::ActionKind;
using core::Event;
using core::RegionId;
using core::RobotId;

LassoSchedule unrollLasso(const core::PlanResult& plan, std::size_t cycles) {
  LassoSchedule s;
  s.events = plan.events;
  s.lap.assign(plan.events.size(), 0);
  if (!plan.lasso || plan.cycle.empty()) return s;
  s.cycles = cycles;
  for (std::size_t k = 1; k <= cycles; ++k) {
    s.events.insert(s.events.end(), plan.cycle.begin(), plan.cycle.end());
    s.lap.insert(s.lap.end(), plan.cycle.size(), static_cast<std::uint32_t>(k));
  }
  return s;
}

std::vector<std::uint32_t> lapsOf(const LassoSchedule& schedule, const std::vector<Event>& run) {
  std::size_t robots = 0;
  for (const Event& e : schedule.events) robots = std::max(robots, e.robot.index() + 1);
  for (const Event& e : run) robots = std::max(robots, e.robot.index() + 1);
  std::vector<std::vector<std::size_t>> mine(robots);  // schedule indices per robot
  for (std::size_t k = 0; k < schedule.events.size(); ++k)
    mine[schedule.events[k].robot.index()].push_back(k);
  std::vector<std::size_t> next(robots, 0);
  std::uint32_t current = 0;  // the lap of the latest scheduled event so far
  std::vector<std::uint32_t> laps;
  laps.reserve(run.size());
  for (const Event& e : run) {
    const std::size_t r = e.robot.index();
    if (next[r] < mine[r].size() && schedule.events[mine[r][next[r]]] == e) {
      current = std::max(current, schedule.lap[mine[r][next[r]++]]);
      laps.push_back(schedule.lap[mine[r][next[r] - 1]]);
    } else {
      laps.push_back(current);
    }
  }
  return laps;
}

namespace {

// Carries the schedule out on a PhysicalWorld (see runLassoClosedLoop).
class LassoExecutor {
 public:
  LassoExecutor(const core::Problem& p, const LassoSchedule& s, PhysicalWorld& world)
      : p_(p),
        s_(s),
        world_(world),
        state_(core::TeamState::initial(p)),
        done_(s.events.size(), 0),
        robots_(p.robots.size()) {
    for (std::size_t k = 0; k < s.events.size(); ++k)
      robots_[s.events[k].robot.index()].events.push_back(k);
  }

  core::PlanResult run() {
    core::PlanResult res;
    res.planner = "lasso schedule";
    std::string failure;
    while (failure.empty()) {
      startWhatCan();
      if (finished()) break;
      const core::coord::WorldProgress prog =
          world_.advance(state_, [](RobotId, RegionId) { return true; });  // the world's guard
      for (const auto& ab : prog.aborted) robots_[ab.robot.index()].inFlight.reset();
      for (const Event& e : prog.ready) take(e);
      if (!prog.noticed.empty())
        failure = "a physical fault was noticed: a lasso plan is carried out without faults";
      else if (!prog.failure.empty())
        failure = prog.failure;
      else if (!finished() && !world_.busy() && !anyInFlight() && !startWhatCan())
        failure = "no scheduled event can start (the run is stuck)";
    }
    res.events = events_;
    res.satisfied = failure.empty();
    res.reason = failure;
    return res;
  }

 private:
  struct RobotRun {
    std::vector<std::size_t> events;  // schedule indices
    std::size_t next = 0;
    std::vector<Event> back;  // moves back to where it stepped aside from (last first)
    std::optional<Event> inFlight;
  };

  bool finished() const {
    return doneCount_ == s_.events.size() && !world_.busy() &&
           std::all_of(robots_.begin(), robots_.end(),
                       [](const RobotRun& r) { return r.back.empty() && !r.inFlight; });
  }

  bool anyInFlight() const {
    return std::any_of(robots_.begin(), robots_.end(),
                       [](const RobotRun& r) { return r.inFlight.has_value(); });
  }

  // Whether scheduled event k may start now (as in simulatePlan: after every earlier pick
  // and drop; a pick or drop after every earlier event).
  bool startable(std::size_t k) const {
    if (firstOpenObject_ < k) return false;
    return s_.events[k].kind == ActionKind::Move || firstOpen_ >= k;
  }

  // Starts what each idle robot can do next; whether anything started.
  bool startWhatCan() {
    bool started = false;
    for (std::size_t r = 0; r < robots_.size(); ++r) {
      RobotRun& rr = robots_[r];
      if (rr.inFlight) continue;
      std::optional<Event> e;
      if (!rr.back.empty()) {
        e = rr.back.back();  // the world's guard allowed the way there and back
      } else if (rr.next < rr.events.size() && startable(rr.events[rr.next])) {
        e = s_.events[rr.events[rr.next]];
      }
      if (!e) continue;
      core::TeamState after = state_;
      if (core::applyEvent(p_, after, *e)) continue;  // not yet legal: wait
      rr.inFlight = e;
      world_.start(*e, state_);
      started = true;
    }
    return started;
  }

  void take(const Event& e) {
    RobotRun& rr = robots_[e.robot.index()];
    if (core::applyEvent(p_, state_, e)) {
      world_.reject(e);
      if (rr.inFlight == e) rr.inFlight.reset();
      return;
    }
    events_.push_back(e);
    world_.commit(e);
    if (rr.inFlight == e) {
      rr.inFlight.reset();
      if (!rr.back.empty() && rr.back.back() == e) {
        rr.back.pop_back();
      } else {
        const std::size_t k = rr.events[rr.next++];
        done_[k] = 1;
        ++doneCount_;
        while (firstOpen_ < done_.size() && done_[firstOpen_]) ++firstOpen_;
        while (firstOpenObject_ < done_.size() &&
               (done_[firstOpenObject_] || s_.events[firstOpenObject_].kind == ActionKind::Move))
          ++firstOpenObject_;
      }
      return;
    }
    // A move the world made on its own (out of someone's way): come back before going on (and
    // at the end, where the last lap must leave the team as the prefix did).
    rr.back.push_back(Event{e.robot, ActionKind::Move, e.to, e.from, core::ObjectId()});
  }

  const core::Problem& p_;
  const LassoSchedule& s_;
  PhysicalWorld& world_;
  core::TeamState state_;
  std::vector<std::uint8_t> done_;
  std::size_t doneCount_ = 0, firstOpen_ = 0, firstOpenObject_ = 0;
  std::vector<RobotRun> robots_;
  std::vector<Event> events_;
};

}  // namespace

ClosedLoopResult runLassoClosedLoop(const core::Problem& problem, const LassoSchedule& schedule,
                                    const SimulationDef& def, const TrafficDef& traffic) {
  SimulationDef d = def;
  if (d.maxTimeSeconds <= 0.0)
    d.maxTimeSeconds = d.actuation.timeLimitBaseSeconds +
                       d.actuation.timeLimitSecondsPerEvent *
                           static_cast<double>(schedule.events.size() + problem.robots.size());
  PhysicalWorld world(problem, d, traffic);
  return closedLoopResult(LassoExecutor(problem, schedule, world).run(), world);
}

}  // namespace lockstep::physics
