#pragma once

#include <memory>
#include <optional>

#include "core/model/problem.hpp"

namespace lockstep::physics {

/// How the Box2D world is built and stepped. Units in the names.
/// The time step, masses and floor friction are the scenario's (core::PhysicsParams, the
/// `physics:` block); these are the solver's settings.
struct WorldDef {
  int velocityIterations = 8;
  int positionIterations = 3;
  double lockedWheelFriction = 0.8;  ///< friction coefficient of a robot whose drive failed
};

/// Default world: 8 velocity and 3 position iterations.
inline WorldDef defaultWorldDef() {
  return {};
}

/// A position or velocity in world coordinates (metres, or metres per second); see
/// core/model/workspace.hpp for why a plain Eigen::Vector2d is safe in containers.
using Vec = Eigen::Vector2d;

/// A Box2D world built from a problem: static walls (runs of wall cells merged into boxes,
/// plus the map's bounds), robots and objects as dynamic discs with top-down friction joints
/// to a ground body, zero gravity. Bodies are created in a fixed order and the world runs on
/// one thread with a fixed step: the same input gives the same trajectory, bit for bit.
/// Floor objects do not collide with robots (robots drive over the regions they lie in); a
/// carried object is welded to its robot, so its mass counts.
class World {
 public:
  explicit World(const core::Problem& problem, const WorldDef& def = defaultWorldDef());
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances one fixed step.
  void step();
  /// Simulated seconds so far.
  [[nodiscard]] double time() const;
  [[nodiscard]] double timeStep() const;

  [[nodiscard]] Vec robotPosition(core::RobotId r) const;
  [[nodiscard]] Vec robotVelocity(core::RobotId r) const;
  [[nodiscard]] Vec objectPosition(core::ObjectId o) const;
  /// Mass of the robot and what it carries (kg).
  [[nodiscard]] double robotMass(core::RobotId r) const;

  /// The robot's controller this step: a force toward velocity `v` (m/s), limited by the
  /// scenario's max_speed and max_accel.
  void drive(core::RobotId r, const Vec& v);
  /// Welds object `o` to robot `r` at the robot's centre (the object is moved onto it).
  void attach(core::RobotId r, core::ObjectId o);
  /// Releases what `r` carries where it is.
  void release(core::RobotId r);
  /// Takes a robot out of the world (it left the team) or puts it back.
  void setActive(core::RobotId r, bool active);
  /// Puts object `o` at `at` (someone outside the team moved it).
  void place(core::ObjectId o, const Vec& at);

  /// Faults (see core::Fault). The drive of `r` fails: drive() no longer moves it, and its
  /// locked wheels hold it on the floor with WorldDef::lockedWheelFriction.
  void failDrive(core::RobotId r);
  /// Pushes `r` by `impulse` (N s) at its centre.
  void push(core::RobotId r, const Vec& impulse);

  /// What the world itself tells: the object welded to `r`, if any (what its load sensor
  /// reads; the weld can break without a drop, see core::Fault::Kind::Slip)...
  [[nodiscard]] std::optional<core::ObjectId> load(core::RobotId r) const;
  /// ...and whether `r` touches a wall or another robot now.
  [[nodiscard]] bool touching(core::RobotId r) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lockstep::physics
