#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/coord/action_world.hpp"
#include "core/coord/decentralized.hpp"
#include "core/model/plan_result.hpp"
#include "physics/follower.hpp"

namespace lockstep::physics {

/// How robots share the floor in closed loop. Distances in cells, times in seconds.
struct TrafficDef {
  /// Slow down for a robot ahead (in the way of the own disc) closer than this.
  double lookaheadCells = 0.9;
  /// A robot slowed down for one in its way slides around it (to the right of its way, or to
  /// the left when the other is on its right) at up to this fraction of max_speed.
  double slideSpeedFraction = 0.4;
  /// No progress for this long: resolve the standoff (the robot in the way yields, or the
  /// one of lower priority gives its action up and backs off).
  double yieldSeconds = 1.5;
  /// After giving an action up, a robot waits this long before it starts again.
  double holdSeconds = 1.0;
  /// An idle robot in a cell another robot drives into or out of moves this far left of that
  /// robot's centre line, so that it passes (it drives right of it).
  double makeRoomCells = 0.25;
  /// An idle robot in a cell where another robot picks or drops moves this far from the
  /// centre, toward the neighbouring cell farthest from that robot (staying in its own cell).
  double standAsideCells = 0.45;
  /// Receives one line per standoff resolution (who waited, who was in the way, what was
  /// decided), when set.
  std::function<void(const std::string&)> log;
};

/// Default traffic rules.
inline TrafficDef defaultTrafficDef() {
  return {};
}

/// The Box2D world as an ActionWorld for the decentralized executor: an action starts a
/// low-level controller (moves along lanes, picks, drops); a move is ready when the robot's
/// centre enters the next cell, a pick when it stands still on the object, a drop when it is
/// in its cell; the object is welded or released only when the executor commits the event.
/// Robots slow down for robots in their way, and an idle robot makes room inside its cell for
/// one passing through; when a robot makes no progress, the robot in its way yields to a free
/// neighbouring cell (aside rather than ahead; a real move, reported as an event), or, when
/// both are busy, the one of lower priority (higher index) gives its action up and backs off. What
/// cannot be resolved within SimulationDef::stuckSeconds ends the run with a reason.
class PhysicalWorld final : public core::coord::ActionWorld {
 public:
  PhysicalWorld(const core::Problem& problem, const SimulationDef& def = defaultSimulationDef(),
                const TrafficDef& traffic = defaultTrafficDef());
  ~PhysicalWorld() override;

  void start(const core::Event& e, const core::TeamState& state) override;
  core::coord::WorldProgress advance(const core::TeamState& state,
                                     const core::coord::DetourCheck& mayDetour) override;
  void commit(const core::Event& e) override;
  void reject(const core::Event& e) override;
  void disturbed(const core::Disturbance& d, const core::TeamState& state) override;
  [[nodiscard]] bool busy() const override;

  /// What happened physically so far: committed events with their times, sampled poses.
  [[nodiscard]] SimulationResult result() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Plans and executes at once: the decentralized executor (Alg. 4-5) in closed loop with the
/// physical world. `plan` is the run as it happened (events in effect order, cost including
/// moves made to get out of the way); `simulation` its physical record.
struct ClosedLoopResult {
  core::PlanResult plan;
  SimulationResult simulation;
};
ClosedLoopResult runClosedLoop(const core::Problem& problem,
                               const core::coord::DecentralizedOptions& options,
                               const SimulationDef& def = defaultSimulationDef(),
                               const TrafficDef& traffic = defaultTrafficDef());

}  // namespace lockstep::physics
