#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::coord {

/// What happened in an ActionWorld since the executor last asked.
struct WorldProgress {
  /// Events ready to take effect, in the order they happened: started actions whose effect
  /// is there (a robot's centre entered the next cell, a robot stands still on the object or
  /// on its drop spot), and moves the world made a robot do to get out of someone's way.
  std::vector<Event> ready;
  /// Started actions the world gave up (the robot is still where the action started).
  struct Abort {
    RobotId robot;
    std::string why;
    RegionId avoid;  ///< when valid: the robot should look for a way that keeps out of it
  };
  std::vector<Abort> aborted;
  /// Changes the world noticed by itself (physical faults): a robot whose drive stopped
  /// responding (Kind::Stall, `to` its region), a load that slipped off (Kind::Displace).
  /// The executor takes them as disturbances at the current event count.
  std::vector<Disturbance> noticed;
  /// Regions a stalled robot's body stands in: closed to every robot from now on.
  std::vector<RegionId> blocked;
  /// Set when the world cannot go on (a robot blocked for good, the time limit): the run ends.
  std::string failure;
};

/// Asks whether robot `r` may move to neighbouring region `to` only to get out of the way
/// (its spec stays satisfiable).
using DetourCheck = std::function<bool(RobotId r, RegionId to)>;

/// A world in which the decentralized executor's events take time, e.g. a physics
/// simulation (physics::PhysicalWorld). The executor starts events, waits for progress, and
/// takes ready events into the discrete state one at a time, broadcasting each as a
/// synchronized transition. The world never changes the discrete state by itself.
class ActionWorld {
 public:
  virtual ~ActionWorld() = default;
  /// Robot e.robot begins event `e`, legal in `state` (the discrete state now).
  virtual void start(const Event& e, const TeamState& state) = 0;
  /// Runs until something is ready, aborted or failed, or until nothing is under way.
  virtual WorldProgress advance(const TeamState& state, const DetourCheck& mayDetour) = 0;
  /// The executor took ready event `e` into the discrete state (a pick attaches the object
  /// now, a drop releases it).
  virtual void commit(const Event& e) = 0;
  /// The executor could not take ready event `e` (the discrete state no longer allows it):
  /// the robot gives the action up.
  virtual void reject(const Event& e) = 0;
  /// A disturbance was applied; `state` is the discrete state after it.
  virtual void disturbed(const Disturbance& d, const TeamState& state) = 0;
  /// Whether any started action or detour is still under way.
  [[nodiscard]] virtual bool busy() const = 0;
};

}  // namespace lockstep::core::coord
