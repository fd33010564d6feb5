#pragma once

#include <optional>

#include "core/model/problem.hpp"
#include "physics/world.hpp"

namespace lockstep::physics {

/// The cell whose square contains `at` (metres), if it is a free cell of the map.
std::optional<core::RegionId> cellAt(const core::Workspace& ws, const Vec& at);

/// A robot knocked out of its way (its centre in neither `home` nor `next`): the centre of
/// the next cell on a shortest way back to `home` (or `home`'s centre when that way is long or
/// the robot is off the free cells). Nothing when it is in `home` or `next`.
std::optional<Vec> wayBack(const core::Workspace& ws, const Vec& at, core::RegionId home,
                           core::RegionId next);

/// Where a robot moving from cell `from` to the neighbouring cell `to` heads: the centre of
/// `to`, shifted right of the direction of travel by `laneOffset` cells, so that opposite
/// traffic in a one-cell corridor passes.
Vec laneTarget(const core::Workspace& ws, core::RegionId from, core::RegionId to,
               double laneOffset);

/// The largest offset from a cell's centre line (in cells) at which a disc of `radius`
/// metres stays inside the cell, with a 2% margin; `wanted` when that fits.
double sideOffset(const core::Workspace& ws, double radius, double wanted);

/// Velocity (m/s) toward `target` that stops there: at most max_speed, and slow enough to
/// brake within max_accel over the remaining distance.
Vec approach(const Vec& at, const Vec& target, const core::PhysicsParams& physics);

/// Euclidean distance (metres).
double distance(const Vec& a, const Vec& b);

/// The direction `d` turned a quarter to the right (clockwise): (d.y, -d.x), same length.
inline Vec rightOf(const Vec& d) {
  return {d.y(), -d.x()};
}

}  // namespace lockstep::physics
