#pragma once

#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "render/motion.hpp"
#include "render/scene.hpp"

namespace lockstep::render {

/// Timing of a discrete run for drawing (until poses come from the physics layer).
struct TimelineDef {
  double moveSeconds = 0.0;    ///< one move; 0: a cell at the scenario's max_speed
  double handleSeconds = 0.5;  ///< one pick or drop
};

/// Default timing: moves at max_speed, 0.5 s per pick or drop.
inline TimelineDef defaultTimelineDef() {
  return {};
}

/// The events of a run laid out in time: each robot does its events one after the other;
/// moves of different robots overlap, and picks and drops keep their order in the run (each
/// starts once the previous pick or drop has ended), so what the frames show is a legal run.
/// Robots glide between cell centres during a move.
class Timeline final : public Motion {
 public:
  Timeline(const core::Problem& problem, std::vector<core::Event> events,
           const TimelineDef& def = defaultTimelineDef());

  /// Seconds until the last event ends.
  [[nodiscard]] double duration() const override { return duration_; }
  /// What is seen at time `t` (seconds).
  [[nodiscard]] SceneState at(double t) const override;
  /// The state right after the first `k` events (one per figure).
  [[nodiscard]] SceneState afterEvents(std::size_t k) const override;
  [[nodiscard]] std::size_t eventCount() const override { return events_.size(); }
  [[nodiscard]] const std::vector<core::Event>& events() const override { return events_; }
  [[nodiscard]] const std::vector<double>& eventTimes() const override { return end_; }

 private:
  SceneState stateOf(const core::TeamState& s, double time, double cost,
                     const std::vector<std::uint8_t>& satisfied) const;

  struct Move {
    double t0, t1;
    Eigen::Vector2d from, to;
  };
  struct Change {  // from `time` on: carried by `holder`, or lying at `at`
    double time;
    int holder;
    Eigen::Vector2d at;
  };

  const core::Problem* problem_;
  std::vector<core::Event> events_;
  std::vector<double> end_;                  // per event, seconds
  std::vector<core::TeamState> before_;      // team state before each event, and after all
  std::vector<double> costBefore_;           // team cost before each event, and after all
  std::vector<std::size_t> satisfiedAfter_;  // per robot: events after which its spec holds
  std::vector<double> satisfiedAt_;          // per robot: seconds from which its spec holds
  std::vector<std::vector<Move>> moves_;     // per robot
  std::vector<std::vector<std::pair<double, std::uint8_t>>> presence_;  // per robot
  std::vector<std::vector<Change>> objects_;                            // per object
  std::vector<std::pair<double, double>> costAt_;  // (end time, cost) sorted by time
  double duration_ = 0.0;
};

}  // namespace lockstep::render
