#pragma once

#include <functional>
#include <string>
#include <vector>

#include "core/coord/agent_context.hpp"
#include "core/coord/bus.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::testing {

/// A bus that keeps what is published; `onFlush`, when set, runs at each flush (to deliver
/// scripted answers).
class RecordingBus final : public core::coord::MessageBus {
 public:
  void publish(core::coord::Message m) override { sent.push_back(std::move(m)); }
  void flush() override {
    if (onFlush) onFlush();
  }
  /// The messages of kind `k` published so far, in order.
  [[nodiscard]] std::vector<core::coord::Message> of(core::coord::Message::Kind k) const {
    std::vector<core::coord::Message> out;
    for (const auto& m : sent)
      if (m.kind == k) out.push_back(m);
    return out;
  }
  std::vector<core::coord::Message> sent;
  std::function<void()> onFlush;
};

/// One robot's agent context on a scenario given as text, with a view of the initial state
/// the test may change, and a recording bus.
struct PartFixture {
  explicit PartFixture(const std::string& yaml, std::size_t robot = 0,
                       core::coord::AgentConfig cfg = {})
      : problem(scenarioFromText(yaml)),
        config(cfg),
        view(core::TeamState::initial(problem)),
        dist(problem.workspace),
        ctx{problem, core::RobotId::fromIndex(robot), config, dist, view, bus} {}
  PartFixture(const PartFixture&) = delete;
  PartFixture& operator=(const PartFixture&) = delete;

  [[nodiscard]] core::RegionId region(const std::string& name) const {
    return *problem.workspace.findRegion(name);
  }

  core::Problem problem;
  core::coord::AgentConfig config;
  core::TeamState view;
  core::DistanceCache dist;
  RecordingBus bus;
  core::coord::AgentContext ctx;
};

}  // namespace lockstep::testing
