#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/plan_result.hpp"
#include "physics/closed_loop.hpp"
#include "physics/follower.hpp"
#include "physics/traffic.hpp"

namespace lockstep::physics {

/// Laps of the cycle `simulate` and `render` carry out after the prefix of a lasso plan when
/// `--cycles` is not given (a plan with an empty cycle has none to carry out).
inline constexpr std::size_t kDefaultCycles = 2;

/// A lasso plan unrolled for a finite run: the prefix, then `cycles` laps of the cycle.
struct LassoSchedule {
  std::vector<core::Event> events;
  /// Per event of `events`: 0 in the prefix, k in the k-th lap of the cycle (from 1).
  std::vector<std::uint32_t> lap;
  std::size_t cycles = 0;  ///< laps unrolled (0 when the cycle is empty)
};

/// The prefix (`plan.events`) and `cycles` laps of `plan.cycle`; a plan that is not a lasso
/// or whose cycle is empty gives its events alone (lap 0, cycles 0).
LassoSchedule unrollLasso(const core::PlanResult& plan, std::size_t cycles);

/// The lap of each event of a run that carried `schedule` out (each robot's scheduled events
/// in their order, any extra moves a robot made to get out of the way in between): a scheduled
/// event has its own lap, an extra move the lap the run is in (that of the latest scheduled
/// event before it).
std::vector<std::uint32_t> lapsOf(const LassoSchedule& schedule,
                                  const std::vector<core::Event>& run);

/// Carries a lasso schedule out on the Box2D world in closed loop (PhysicalWorld): each robot
/// does its scheduled events in order, an event waits as in simulatePlan for the earlier
/// picks and drops (a pick or drop for every earlier event), and the world resolves standoffs
/// (robots slow down, step aside, give an action up and try again). A robot that stepped aside
/// moves back before its next scheduled event. Every move the world makes on its own is checked
/// against the specs' safety parts (KeepOutGuard) and refused when it would break one.
/// `plan.events` is the run as it happened, `plan.satisfied` whether every scheduled event took
/// effect (no faults: a stalled robot or a load that slipped off ends the run).
ClosedLoopResult runLassoClosedLoop(const core::Problem& problem, const LassoSchedule& schedule,
                                    const SimulationDef& def = defaultSimulationDef(),
                                    const TrafficDef& traffic = defaultTrafficDef());

}  // namespace lockstep::physics
