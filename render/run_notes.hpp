#pragma once

#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "render/scene.hpp"

namespace lockstep::render {

/// What the frames explain about a run beyond where things are: each robot's status and the
/// cells it moves through until its next pick or drop, read from the run's events and the
/// times they take effect.
class RunNotes {
 public:
  /// `events` in effect order, `times` (seconds) when each takes effect; per robot the times
  /// do not decrease. A lasso run (`cycles` > 0) gives each event's lap in `laps` (0 in the
  /// prefix): the notes then set SceneState::cycle, a robot whose spec is not co-safe is
  /// "patrolling" while it moves in a lap, and "holds" (its spec satisfied) once it has
  /// nothing left to do.
  RunNotes(const core::Problem& problem, const std::vector<core::Event>& events,
           const std::vector<double>& times, std::vector<std::uint32_t> laps = {},
           std::size_t cycles = 0);

  /// Sets `s.robotStatus` and `s.robotPath` for time `s.time`; `before` (the frame before, or
  /// null) tells a robot that moves from one that waits.
  void annotate(SceneState& s, const SceneState* before) const;
  /// The same for the state right after the first `k` events (a figure).
  void annotateAfter(SceneState& s, std::size_t k) const;

 private:
  // `done`: events of the run taken effect so far (disturbances due by then apply).
  void fill(SceneState& s, std::size_t r, std::size_t next, bool moving, std::size_t done) const;

  const core::Problem* problem_;
  std::vector<core::Event> events_;
  std::vector<std::vector<std::size_t>> ofRobot_;  // per robot: its events, in order
  std::vector<std::vector<double>> timesOf_;       // per robot: their times
  std::vector<std::vector<std::size_t>> owners_;   // per object: robots whose spec names it
  std::vector<double> times_;                      // of every event, in effect order
  // Per robot: the event count from which it stalled (its drive failed) or left, if it did.
  std::vector<std::size_t> stalledFrom_, leftFrom_;
  std::vector<std::uint32_t> laps_;  // a lasso run's: per event, its lap
  std::size_t cycles_ = 0;
  std::vector<std::uint8_t> lassoSpec_;  // per robot: its spec is not co-safe
  // A lasso run: sets the lap under way and the satisfaction of specs that are not co-safe.
  void lapNotes(SceneState& s, std::size_t done) const;
};

/// Where each robot was over the last `seconds`, one point per `step` seconds, for the trails
/// of frames drawn in time order.
class Trails {
 public:
  Trails(std::size_t robots, double seconds, double step)
      : seconds_(seconds), step_(step), points_(robots) {}
  /// Records the robots' positions at `s.time` (later than the last call's).
  void add(const SceneState& s);
  /// Sets `s.robotTrail` (nothing when the trails are 0 seconds long).
  void fill(SceneState& s) const;

 private:
  double seconds_, step_, last_ = -1e300;
  std::vector<std::deque<std::pair<double, Eigen::Vector2d>>> points_;
};

}  // namespace lockstep::render
