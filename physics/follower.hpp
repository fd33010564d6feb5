#pragma once

#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "physics/actuation.hpp"

namespace lockstep::physics {

/// Carries out a plan's events on a Box2D world, by dependencies rather than by the clock:
/// each robot does its own events in order; an event waits for every earlier pick and drop of
/// the plan, and a pick or drop waits for every earlier event, so each robot sees the labels
/// the plan gave it and the physical order of events is a legal run. A move is done when the
/// robot's centre enters the next cell (driving right of the centre line so opposite traffic
/// passes), a pick when the object is welded to the robot, a drop when it is released.
SimulationResult simulatePlan(const core::Problem& problem, const std::vector<core::Event>& plan,
                              const SimulationDef& def = defaultSimulationDef());

}  // namespace lockstep::physics
