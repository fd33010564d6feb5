#include "maps/scenario_physics.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <string_view>

namespace lockstep::maps::detail {
namespace {

/// One key of the `physics:` block and its documented range (inclusive).
struct Rule {
  std::string_view key;
  std::string_view unit;
  double min;
  double max;
  double core::PhysicsParams::*field;
  bool radius;  ///< a disc that must also fit a cell
};

// Lower limits: discs below 1 cm are under twice Box2D's linear slop (0.005 m), so contacts
// are not resolved faithfully; speeds and accelerations below 1 cm/s and 1 cm/s^2 are not a
// moving robot. Upper limits: a 4 m wide robot or object, 10 m/s (1/6 m per 1/60 s physics
// step, far under Box2D's 2 m per step), 20 m/s^2 (about 2 g, more than tyre friction gives a
// wheeled robot).
// Masses: 0.1 kg (a small tote) to 2,000 kg (a loaded pallet robot); below, contacts with
// 10 kg robots become stiff. Friction coefficients: 0 (none) to 2 (rubber on a rough floor).
// The time step: 1/1000 s to 1/20 s; beyond 1/20 s a robot at top speed crosses a fair part of
// a cell in one step and contacts are found late.
constexpr std::array<Rule, 9> kRules{{
    {"robot_radius", "m", 0.01, 2.0, &core::PhysicsParams::robotRadius, true},
    {"object_radius", "m", 0.01, 2.0, &core::PhysicsParams::objectRadius, true},
    {"max_speed", "m/s", 0.01, 10.0, &core::PhysicsParams::maxSpeed, false},
    {"max_accel", "m/s^2", 0.01, 20.0, &core::PhysicsParams::maxAccel, false},
    {"robot_mass", "kg", 0.1, 2000.0, &core::PhysicsParams::robotMassKg, false},
    {"object_mass", "kg", 0.1, 2000.0, &core::PhysicsParams::objectMassKg, false},
    {"robot_friction", "", 0.0, 2.0, &core::PhysicsParams::robotFriction, false},
    {"object_friction", "", 0.0, 2.0, &core::PhysicsParams::objectFriction, false},
    {"time_step", "s", 0.001, 0.05, &core::PhysicsParams::timeStepSeconds, false},
}};

// Shortest form with 6 significant digits: 0.48, 1, 0.144.
std::string text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string withUnit(double v, std::string_view unit) {
  return unit.empty() ? text(v) : text(v) + " " + std::string(unit);
}

std::string allowed(const Rule& r) {
  return "allowed " + text(r.min) + " to " + withUnit(r.max, r.unit);
}

// The radius a disc may have in a cell of `cellSizeM` metres, and the message tail that says why.
double fitLimit(double cellSizeM) {
  return cellSizeM * (0.5 - core::kCellMarginFraction);
}
std::string fitReason(double cellSizeM) {
  return "at most " + withUnit(fitLimit(cellSizeM), "m") + " (cell_size/2 - lane margin " +
         withUnit(cellSizeM * core::kCellMarginFraction, "m") + ")";
}
bool fits(double radiusM, double cellSizeM) {
  return radiusM <= fitLimit(cellSizeM) * (1.0 + 1e-9);  // rounding of the product only
}

double checked(const YamlSource& src, const YAML::Node& node, const Rule& r, double cellSizeM) {
  const double v = src.anyNumber(node, r.key);
  const std::string given = std::string(r.key) + " " + node.Scalar();
  const std::string givenUnit = r.unit.empty() ? given : given + " " + std::string(r.unit);
  if (!std::isfinite(v)) src.fail(node, given + " is not a finite number: " + allowed(r));
  if (v < r.min)
    src.fail(node, givenUnit + " is below the lower limit: at least " + withUnit(r.min, r.unit) +
                       " (" + allowed(r) + ")");
  if (v > r.max)
    src.fail(node, givenUnit + " is above the upper limit: at most " + withUnit(r.max, r.unit) +
                       " (" + allowed(r) + ")");
  if (r.radius && !fits(v, cellSizeM))
    src.fail(node, given + " m does not fit a " + withUnit(cellSizeM, "m") +
                       " cell: " + fitReason(cellSizeM));
  return v;
}

}  // namespace

core::PhysicsParams readPhysics(const YamlSource& src, const YAML::Node& root,
                                const YAML::Node& mapNode, double cellSizeM) {
  core::PhysicsParams params;
  const YAML::Node ph = YamlSource::get(root, "physics");
  if (ph.IsDefined())
    src.checkMapping(ph, "physics",
                     {"robot_radius", "object_radius", "max_speed", "max_accel", "robot_mass",
                      "object_mass", "robot_friction", "object_friction", "time_step"});
  for (const Rule& r : kRules) {
    const YAML::Node v =
        ph.IsDefined() ? YamlSource::get(ph, r.key) : YAML::Node(YAML::NodeType::Undefined);
    if (v.IsDefined()) {
      params.*r.field = checked(src, v, r, cellSizeM);
    } else if (r.radius && !fits(params.*r.field, cellSizeM)) {
      src.fail(mapNode, "the default " + std::string(r.key) + " " + withUnit(params.*r.field, "m") +
                            " does not fit a " + withUnit(cellSizeM, "m") +
                            " cell of this map: " + fitReason(cellSizeM) +
                            "; set a smaller physics: " + std::string(r.key));
    }
  }
  return params;
}

}  // namespace lockstep::maps::detail
