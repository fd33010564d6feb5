#pragma once

#include <optional>

#include "core/model/problem.hpp"
#include "physics/world.hpp"

namespace lockstep::physics {

/// The cell whose square contains `at` (metres), if it is a free cell of the map.
std::optional<core::RegionId> cellAt(const core::Workspace& ws, Vec at);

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
Vec approach(Vec at, Vec target, const core::PhysicsParams& physics);

/// Euclidean distance (metres).
double distance(Vec a, Vec b);

/// Watches a robot's progress toward its current target: `stalled` tells how long the
/// distance has not shrunk by `epsilon` metres.
struct ProgressWatch {
  double best = 0.0;          ///< closest approach so far (metres)
  double lastProgress = 0.0;  ///< time of the last improvement (seconds)
  bool armed = false;

  void reset(double now, double dist) {
    best = dist;
    lastProgress = now;
    armed = true;
  }
  /// Seconds without progress, after noting `dist` at time `now`.
  double stalled(double now, double dist, double epsilon = 0.02) {
    if (!armed) reset(now, dist);
    if (dist < best - epsilon) reset(now, dist);
    return now - lastProgress;
  }
};

}  // namespace lockstep::physics
