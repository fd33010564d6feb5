#pragma once

#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "render/motion.hpp"

namespace lockstep::render {

/// Motion from recorded poses (e.g. the physics layer's samples), interpolated linearly
/// between keyframes; the cost and the spec status follow the run's events and their times.
class SampledMotion final : public Motion {
 public:
  /// `keyframes` sorted by time (their `time` field; positions, holders, presence set);
  /// `events` in effect order with `eventTimes` in seconds.
  SampledMotion(const core::Problem& problem, std::vector<SceneState> keyframes,
                std::vector<core::Event> events, std::vector<double> eventTimes);

  [[nodiscard]] double duration() const override;
  [[nodiscard]] SceneState at(double t) const override;
  [[nodiscard]] SceneState afterEvents(std::size_t k) const override;
  [[nodiscard]] std::size_t eventCount() const override { return events_.size(); }
  [[nodiscard]] const std::vector<core::Event>& events() const override { return events_; }
  [[nodiscard]] const std::vector<double>& eventTimes() const override { return times_; }

 private:
  std::vector<SceneState> keys_;
  SceneState initial_;  // the problem's initial state, before any event
  std::vector<core::Event> events_;
  std::vector<double> times_;
  std::vector<double> costAfter_;    // team cost after each event
  std::vector<double> satisfiedAt_;  // per robot: seconds from which its spec holds
  std::vector<std::uint8_t> satisfiedFirst_;  // per robot: its spec holds before any event
};

}  // namespace lockstep::render
