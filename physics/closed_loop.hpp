#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/coord/action_world.hpp"
#include "core/coord/decentralized.hpp"
#include "core/model/plan_result.hpp"
#include "physics/follower.hpp"
#include "physics/traffic.hpp"

namespace lockstep::physics {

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

/// An executor's run on `world` with the world's record of it: `run` as the plan, the world's
/// result as the simulation, finished when the run is satisfied (its reason otherwise).
ClosedLoopResult closedLoopResult(core::PlanResult run, const PhysicalWorld& world);

}  // namespace lockstep::physics
