#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/coord/action_world.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "physics/actuation.hpp"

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

/// What a robot does in closed loop: nothing, an action of the executor, or a detour of its
/// own (a move out of another robot's way).
enum class Task : std::uint8_t { None, Action, Detour };

/// One robot's task and its standing in the traffic.
struct RobotTask {
  Task task = Task::None;
  core::Event event;
  bool ready = false;                 ///< reported ready, waiting for commit or reject
  std::optional<core::Event> queued;  ///< an action started while a detour was under way
  double holdUntil = 0.0;             ///< seconds; keeps still until then after giving an action up
  ProgressWatch watch;
  bool resolving = false;   ///< a standoff resolution was tried for the current stall
  std::size_t gaveWay = 0;  ///< actions given up since the robot's last own action took effect
  /// After stepping aside for robot `yieldTo`, wait while it is in or heading into `vacated`.
  std::optional<std::size_t> yieldTo;
  core::RegionId vacated;
  double yieldSince = 0.0;  ///< seconds
  Vec heading{0.0, 0.0};    ///< unit direction of the last commanded velocity
};

/// The traffic rules of closed loop (see PhysicalWorld): the velocity each robot is commanded
/// (slowed for robots in its way, sliding around them, making room when idle), and what is
/// done about a robot that makes no progress (the one in its way steps aside, or one of them
/// gives its action up). Works on the actuator's world; both must outlive it.
class Traffic {
 public:
  Traffic(const core::Problem& problem, const TrafficDef& def, Actuator& act);

  std::vector<RobotTask> robots;                          ///< per robot
  std::vector<std::uint8_t> present;                      ///< per robot
  std::vector<core::coord::WorldProgress::Abort> aborts;  ///< to report at the next advance
  const core::TeamState* state = nullptr;  ///< the executor's discrete state (during advance)

  [[nodiscard]] const TrafficDef& def() const { return def_; }
  /// Whether robot r has a task and drives toward it (not holding, not waiting).
  [[nodiscard]] bool moving(std::size_t r) const;
  /// Whether robot r waits for the robot it stepped aside for to get past.
  [[nodiscard]] bool yielding(std::size_t r) const;
  /// The robot nearest to r that stands between r and its target, if any.
  [[nodiscard]] std::optional<std::size_t> inTheWay(std::size_t r) const;
  /// Progress watch of busy robot r this step: resolves a standoff after
  /// TrafficDef::yieldSeconds; why the run ends when r stays blocked (empty otherwise).
  std::string watch(std::size_t r, const core::coord::DetourCheck& mayDetour);
  /// Velocity command of robot r this step (m/s).
  Vec command(std::size_t r);

 private:
  struct Aside {
    core::RegionId cell;
    double ahead;  // how far the cell lies along robot r's way (0: beside it)
  };

  [[nodiscard]] Vec pos(std::size_t r) const;
  [[nodiscard]] const std::string& name(std::size_t r) const;
  [[nodiscard]] double cell() const;
  [[nodiscard]] double radius() const;
  [[nodiscard]] std::optional<Aside> asideCell(std::size_t j, std::size_t r,
                                               const core::coord::DetourCheck& mayDetour) const;
  void startDetour(std::size_t j, core::RegionId to, std::size_t forRobot);
  void giveUp(std::size_t r, const std::string& why, core::RegionId avoid = core::RegionId());
  void resolve(std::size_t r, const core::coord::DetourCheck& mayDetour);
  void resolveBothBusy(std::size_t r, std::size_t j, const core::coord::DetourCheck& mayDetour);
  // Where idle robot r waits: its cell's centre, or aside for a robot passing or working.
  [[nodiscard]] Vec idleCommand(std::size_t r) const;
  [[nodiscard]] std::string describe(std::size_t k) const;
  void note(const std::string& what) const;

  const core::Problem& p_;
  TrafficDef def_;
  Actuator& act_;
};

}  // namespace lockstep::physics
