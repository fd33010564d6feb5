#pragma once

#include <cstdint>

#include "core/base/ids.hpp"
#include "core/coord/agent_config.hpp"
#include "core/coord/bus.hpp"
#include "core/coord/messages.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/model/workspace.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::coord {

/// What the protocol parts of one robot's agent (OrderingRounds, HelpProtocol) share: the
/// problem, the robot, its configuration and distance tables, its view of the world, and the
/// bus it talks on. Everything referred to is owned elsewhere (by the agent, or by a test) and
/// must outlive the parts; the parts only read the view.
struct AgentContext {
  const Problem& problem;
  RobotId self;
  const AgentConfig& config;
  DistanceCache& dist;
  const TeamState& view;
  MessageBus& bus;
  std::uint32_t epoch = 0;  ///< the ordering round the robot's messages belong to

  /// A message of kind `k` from this robot in the current round, to `to` (invalid: broadcast).
  [[nodiscard]] Message message(Message::Kind k, RobotId to = RobotId()) const {
    Message m;
    m.kind = k;
    m.from = self;
    m.to = to;
    m.epoch = epoch;
    return m;
  }
  /// What action `a` costs this robot from where it stands now, with what it carries (Def. 17).
  [[nodiscard]] double actionCost(const plan::Action& a) const {
    const RegionId objAt = a.object.valid() ? view.objectAt[a.object.index()] : RegionId();
    return plan::actionCost(problem.robot(self).costs, dist, view.robotAt[self.index()],
                            view.carrying[self.index()], objAt, a);
  }
};

}  // namespace lockstep::core::coord
