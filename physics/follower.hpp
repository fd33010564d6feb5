#pragma once

#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "physics/world.hpp"

namespace lockstep::physics {

/// How a plan is carried out on the Box2D world.
struct SimulationDef {
  WorldDef world = defaultWorldDef();
  double maxTimeSeconds = 0.0;  ///< 0: 30 s plus 3 s per event of the plan
  double sampleSeconds = 0.1;   ///< trajectory rows at least this often (and after each event)
  double stuckSeconds = 5.0;    ///< no progress for this long: the robot is blocked
  double laneOffset = 0.22;     ///< drive this far right of the centre line (fraction of a cell)
};

/// Default: 1/60 s steps, samples every 0.1 s, blocked after 5 s without progress.
inline SimulationDef defaultSimulationDef() {
  return {};
}

/// Poses of every body at one time.
struct Sample {
  double t = 0.0;  ///< seconds
  std::vector<Vec> robots, objects;
  std::vector<int> holder;            ///< per object: robot index, or -1
  std::vector<std::uint8_t> present;  ///< per robot
};

/// What happened physically.
struct SimulationResult {
  bool finished = false;            ///< every event of the plan took effect
  std::string reason;               ///< when !finished: who is blocked, or the time limit
  std::vector<core::Event> events;  ///< in the order they took effect physically
  std::vector<double> eventTimes;   ///< seconds, per event
  std::vector<Sample> samples;
  double simulatedSeconds = 0.0;
  double wallSeconds = 0.0;
};

/// Carries out a plan's events on a Box2D world, by dependencies rather than by the clock:
/// each robot does its own events in order; an event waits for every earlier pick and drop of
/// the plan, and a pick or drop waits for every earlier event, so each robot sees the labels
/// the plan gave it and the physical order of events is a legal run. A move is done when the
/// robot's centre enters the next cell (driving right of the centre line so opposite traffic
/// passes), a pick when the object is welded to the robot, a drop when it is released.
SimulationResult simulatePlan(const core::Problem& problem, const std::vector<core::Event>& plan,
                              const SimulationDef& def = defaultSimulationDef());

}  // namespace lockstep::physics
