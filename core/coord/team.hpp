#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/base/ids.hpp"
#include "core/coord/agent_config.hpp"
#include "core/coord/bus.hpp"
#include "core/coord/messages.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::coord {

/// Where an agent stands, as the executor sees it.
enum class AgentStatus : std::uint8_t { Active, Idle, ShutDown, Failed, Gone };

/// What the executor asks of one robot's agent (thesis Alg. 1-5, see RobotAgent). The
/// in-process implementation is RobotAgent itself; a networked team implements it by messages
/// to an agent in another process. The queries answer from what the agent last reported.
class AgentLink {
 public:
  virtual ~AgentLink() = default;

  virtual void plan() = 0;
  virtual void announce(std::uint32_t epoch, const std::vector<RobotId>& members) = 0;
  virtual void sendPairCosts() = 0;
  virtual void lead() = 0;
  virtual void coordinate() = 0;
  virtual void clearReorder() = 0;
  virtual void solicit() = 0;
  virtual bool step(const ActFn& act) = 0;
  virtual void leave() = 0;
  virtual void completed(const Event& e) = 0;
  virtual void aborted(const std::string& why, RegionId avoid = RegionId()) = 0;
  virtual void dropCooperation() = 0;
  virtual bool acceptsDetour(RegionId to) = 0;

  [[nodiscard]] virtual AgentStatus status() const = 0;
  [[nodiscard]] virtual bool satisfied() const = 0;
  [[nodiscard]] virtual bool wantsReorder() const = 0;
  [[nodiscard]] virtual bool busy() const = 0;
  [[nodiscard]] virtual const std::optional<Event>& inFlight() const = 0;
  [[nodiscard]] virtual const std::string& failure() const = 0;
  [[nodiscard]] virtual const std::string& waiting() const = 0;
  [[nodiscard]] virtual std::size_t statesExpanded() const = 0;
  [[nodiscard]] virtual plan::RobotPlan::Order planOrder() const = 0;
};

/// A call the executor makes on several agents in a row (see Team::each).
enum class Phase : std::uint8_t {
  Plan,
  Announce,
  PairCosts,
  Lead,
  Coordinate,
  ClearReorder,
  DropCooperation
};

/// Calls `phase` on one agent (`epoch` and `members` for Announce).
void callPhase(AgentLink& agent, Phase phase, std::uint32_t epoch,
               const std::vector<RobotId>& members);

/// The agents of a run and the bus between them, as the executor uses them.
class Team {
 public:
  virtual ~Team() = default;
  /// The bus of the executor's own messages (a robot's drop when it leaves, joins, displaced
  /// objects) and of the flushes between calls.
  virtual MessageBus& bus() = 0;
  /// Robot `r`'s agent joins, seeing the world as `world`.
  virtual void add(RobotId r, const TeamState& world) = 0;
  /// Robot `r`'s agent is gone (after its leave()).
  virtual void remove(RobotId r) = 0;
  /// Robot `r`'s agent, or null when it is not in the team.
  [[nodiscard]] virtual AgentLink* agent(RobotId r) = 0;
  /// Calls `phase` on each of `robots` in order and flushes the bus. The calls do not talk
  /// to each other (they only publish), so a networked team may make them at once.
  virtual void each(Phase phase, const std::vector<RobotId>& robots, std::uint32_t epoch = 0,
                    const std::vector<RobotId>& members = {});
  /// Region `b` was closed (a stalled robot stands in it): agents that plan on their own copy
  /// of the map close it too. The in-process agents share the executor's map.
  virtual void closed(RegionId b) { (void)b; }
  /// Robots that left the team without meaning to (their agent's process died or hung, see
  /// net/) and whose agents are back, ready to join again; asked at the start of every round,
  /// where the executor admits them (a robot whose agent is still in the team is not one).
  /// Never any in-process.
  [[nodiscard]] virtual std::vector<RobotId> returning() { return {}; }
};

/// Makes the team of a run: `problem` and `config` outlive it; `trace`, when set, receives
/// every message published on the bus, in publication order.
using TeamFactory = std::function<std::unique_ptr<Team>(
    const Problem& problem, const AgentConfig& config, std::function<void(const Message&)> trace)>;

/// The in-process team: RobotAgents on an InProcessBus (deterministic).
std::unique_ptr<Team> makeLocalTeam(const Problem& problem, const AgentConfig& config,
                                    std::function<void(const Message&)> trace);

}  // namespace lockstep::core::coord
