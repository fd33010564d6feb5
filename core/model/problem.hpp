#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/ids.hpp"
#include "core/ltl/formula.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core {

/// Positive weights of a robot's transitions (cost units per action).
struct Costs {
  double move = 1.0;
  double pick = 1.0;
  double drop = 1.0;
};

/// Physical parameters from the scenario (used by physics/ and render/).
struct PhysicsParams {
  double robotRadius = 0.2;             ///< metres
  double objectRadius = 0.12;           ///< metres
  double maxSpeed = 1.0;                ///< m/s
  double maxAccel = 2.0;                ///< m/s^2
  double robotMassKg = 10.0;            ///< kg, a robot's body without its load
  double objectMassKg = 2.0;            ///< kg
  double robotFriction = 0.05;          ///< rolling resistance of robots on the floor (coefficient)
  double objectFriction = 0.6;          ///< friction coefficient of objects on the floor
  double timeStepSeconds = 1.0 / 60.0;  ///< s, the fixed step of the physics engine
};

/// Room (a fraction of the cell size) the physics layer keeps between a robot's disc and the
/// side of its cell when it picks a lane (physics::sideOffset uses it). A disc of radius r fits a
/// cell of s metres when
/// r <= s * (0.5 - kCellMarginFraction); the scenario loader enforces it.
inline constexpr double kCellMarginFraction = 0.02;

/// A robot of the team: where it starts, what it must achieve, what its actions cost.
struct RobotDef {
  std::string name;
  RegionId start;
  ltl::FormulaId spec;   ///< in Problem::formulas
  std::string specText;  ///< as written in the scenario
  Costs costs;
  /// False for a robot that joins the team later through a Disturbance.
  bool initiallyPresent = true;
};

/// A movable object and the region it starts in.
struct ObjectDef {
  std::string name;
  RegionId start;
};

/// A change to the team or the world while the team runs (a scenario extension, see
/// docs/scenario-format.md): applied once `after` events of the run have taken effect.
struct Disturbance {
  enum class Kind : std::uint8_t {
    Leave,     ///< `robot` leaves; it first drops what it carries in its region
    Join,      ///< `robot` (initiallyPresent == false) joins at its start region
    Displace,  ///< someone outside the team puts `object` into region `to`
    /// `robot`'s drive failed (noticed by the closed loop, never written in a scenario): it
    /// leaves as with Leave, but its body stays in region `to` as an obstacle.
    Stall,
  };
  std::size_t after = 0;  ///< number of events of the run before it happens
  Kind kind = Kind::Leave;
  RobotId robot;
  ObjectId object;
  RegionId to;
};

/// A physical fault at a simulated time (a scenario extension, see docs/scenario-format.md):
/// only the physics layer acts on it, and the closed loop has to notice what it did.
struct Fault {
  enum class Kind : std::uint8_t {
    Stall,  ///< `robot`'s drive fails: it coasts to rest with its wheels locked and stays there
    Slip,   ///< what `robot` carries slips off and falls to the floor where it is
    Push,   ///< `robot` is pushed by `impulse`
  };
  double timeSeconds = 0.0;  ///< simulated seconds from the start of the run
  Kind kind = Kind::Stall;
  RobotId robot;
  Eigen::Vector2d impulse{0.0, 0.0};  ///< N s, world frame (x east, y north); Push only
};

/// "stall", "slip" or "push".
const char* faultName(Fault::Kind k);

/// Problem 1 of the thesis: a workspace, a team with co-safe specs, objects. A plain value;
/// planners copy `formulas` when they need to progress formulas.
struct Problem {
  std::string name;
  Workspace workspace;
  std::vector<RobotDef> robots;
  std::vector<ObjectDef> objects;
  ltl::FormulaStore formulas;
  PhysicsParams physics;
  /// Changes during the run, sorted by `after` (stable: file order among equal counts).
  std::vector<Disturbance> disturbances;
  /// Physical faults, sorted by time (stable: file order among equal times). Planners without
  /// a physical world ignore them.
  std::vector<Fault> faults;

  [[nodiscard]] std::optional<RobotId> findRobot(std::string_view n) const;
  [[nodiscard]] std::optional<ObjectId> findObject(std::string_view n) const;
  [[nodiscard]] const RobotDef& robot(RobotId r) const { return robots[r.index()]; }
  [[nodiscard]] const ObjectDef& object(ObjectId o) const { return objects[o.index()]; }
  /// The cheapest move, pick and drop weights among `team` (each taken separately; infinite
  /// when `team` is empty).
  [[nodiscard]] Costs cheapestCosts(const std::vector<RobotId>& team) const;
  /// An atom in the contract's syntax, e.g. `in(o1, p3)`.
  [[nodiscard]] std::string atomText(const ltl::Atom& a) const;
  /// A formula of `store` (this problem's or a copy of it) in the contract's syntax.
  [[nodiscard]] std::string formulaText(const ltl::FormulaStore& store, ltl::FormulaId f) const;
};

/// `p` with `noticed` (changes an executor noticed during a run, each with its event count)
/// merged into its disturbances, after those due at the same count: what a replay of that
/// run needs.
Problem withNoticed(Problem p, const std::vector<Disturbance>& noticed);

}  // namespace lockstep::core
