#include "physics/controller.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace lockstep::physics {

std::optional<core::RegionId> cellAt(const core::Workspace& ws, const Vec& at) {
  const core::Box bounds = ws.bounds();
  const double s = ws.cellSize();
  const int col = static_cast<int>(std::floor((at.x() - bounds.minX) / s));
  const int row = static_cast<int>(std::floor((bounds.maxY - at.y()) / s));
  return ws.regionAt({row, col});
}

std::optional<Vec> wayBack(const core::Workspace& ws, const Vec& at, core::RegionId home,
                           core::RegionId next) {
  const auto here = cellAt(ws, at);
  if (here && (*here == home || *here == next)) return std::nullopt;
  if (!here) return ws.centre(home);
  // Breadth-first from `home` until the robot's cell: its parent is the way back. A push
  // moves a robot a few cells at most; beyond that, head straight for home.
  constexpr std::size_t kMaxCells = 256;
  std::vector<core::RegionId> queue{home};
  std::unordered_map<std::uint32_t, core::RegionId> towardHome{{home.value, home}};
  for (std::size_t head = 0; head < queue.size() && queue.size() < kMaxCells; ++head) {
    const core::RegionId u = queue[head];
    for (core::RegionId v : ws.neighbours(u)) {
      if (towardHome.count(v.value)) continue;
      towardHome.emplace(v.value, u);
      if (v == *here) return ws.centre(u);
      queue.push_back(v);
    }
  }
  return ws.centre(home);
}

Vec laneTarget(const core::Workspace& ws, core::RegionId from, core::RegionId to,
               double laneOffset) {
  const Vec a = ws.centre(from), b = ws.centre(to);
  const Vec d = b - a;
  const double len = std::hypot(d.x(), d.y());
  if (len <= 0.0) return b;
  const double off = laneOffset * ws.cellSize();
  return b + off * rightOf(d) / len;
}

double sideOffset(const core::Workspace& ws, double radius, double wanted) {
  const double room = 0.5 - radius / ws.cellSize() - core::kCellMarginFraction;
  return std::max(0.0, std::min(wanted, room));
}

Vec approach(const Vec& at, const Vec& target, const core::PhysicsParams& physics) {
  const Vec d = target - at;
  const double dist = std::hypot(d.x(), d.y());
  if (dist <= 1e-6) return Vec::Zero();
  const double speed = std::min(physics.maxSpeed, std::sqrt(2.0 * physics.maxAccel * dist));
  return d / dist * speed;
}

double distance(const Vec& a, const Vec& b) {
  const Vec d = a - b;
  return std::hypot(d.x(), d.y());
}

}  // namespace lockstep::physics
