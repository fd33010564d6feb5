#pragma once

#include <cstddef>
#include <vector>

#include "core/model/run.hpp"

#include "render/scene.hpp"

namespace lockstep::render {

/// Where everything is over time: what the frames of a run show.
class Motion {
 public:
  virtual ~Motion() = default;
  /// Seconds until the run ends.
  [[nodiscard]] virtual double duration() const = 0;
  /// What is seen at time `t` (seconds).
  [[nodiscard]] virtual SceneState at(double t) const = 0;
  /// The state right after the first `k` events of the run (one figure per step).
  [[nodiscard]] virtual SceneState afterEvents(std::size_t k) const = 0;
  [[nodiscard]] virtual std::size_t eventCount() const = 0;
  /// The run's events in effect order.
  [[nodiscard]] virtual const std::vector<core::Event>& events() const = 0;
  /// When each event takes effect (seconds), per robot not decreasing.
  [[nodiscard]] virtual const std::vector<double>& eventTimes() const = 0;
};

}  // namespace lockstep::render
