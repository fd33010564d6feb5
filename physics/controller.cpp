#include "physics/controller.hpp"

#include <algorithm>
#include <cmath>

namespace lockstep::physics {

std::optional<core::RegionId> cellAt(const core::Workspace& ws, Vec at) {
  const core::Box bounds = ws.bounds();
  const double s = ws.cellSize();
  const int col = static_cast<int>(std::floor((at.first - bounds.minX) / s));
  const int row = static_cast<int>(std::floor((bounds.maxY - at.second) / s));
  return ws.regionAt({row, col});
}

Vec laneTarget(const core::Workspace& ws, core::RegionId from, core::RegionId to,
               double laneOffset) {
  const Vec a = ws.centre(from), b = ws.centre(to);
  const double dx = b.first - a.first, dy = b.second - a.second;
  const double len = std::hypot(dx, dy);
  if (len <= 0.0) return b;
  const double off = laneOffset * ws.cellSize();
  // Right of the direction of travel: (dy, -dx).
  return {b.first + off * dy / len, b.second - off * dx / len};
}

double sideOffset(const core::Workspace& ws, double radius, double wanted) {
  const double room = 0.5 - radius / ws.cellSize() - 0.02;
  return std::max(0.0, std::min(wanted, room));
}

Vec approach(Vec at, Vec target, const core::PhysicsParams& physics) {
  const double dx = target.first - at.first, dy = target.second - at.second;
  const double dist = std::hypot(dx, dy);
  if (dist <= 1e-6) return {0.0, 0.0};
  const double speed = std::min(physics.maxSpeed, std::sqrt(2.0 * physics.maxAccel * dist));
  return {dx / dist * speed, dy / dist * speed};
}

double distance(Vec a, Vec b) {
  return std::hypot(a.first - b.first, a.second - b.second);
}

}  // namespace lockstep::physics
