#include "core/coord/team.hpp"

#include "core/coord/agent.hpp"

namespace lockstep::core::coord {

void callPhase(AgentLink& agent, Phase phase, std::uint32_t epoch,
               const std::vector<RobotId>& members) {
  switch (phase) {
    case Phase::Plan:
      agent.plan();
      return;
    case Phase::Announce:
      agent.announce(epoch, members);
      return;
    case Phase::PairCosts:
      agent.sendPairCosts();
      return;
    case Phase::Lead:
      agent.lead();
      return;
    case Phase::Coordinate:
      agent.coordinate();
      return;
    case Phase::ClearReorder:
      agent.clearReorder();
      return;
    case Phase::DropCooperation:
      agent.dropCooperation();
      return;
  }
}

void Team::each(Phase phase, const std::vector<RobotId>& robots, std::uint32_t epoch,
                const std::vector<RobotId>& members) {
  for (RobotId r : robots)
    if (AgentLink* a = agent(r)) callPhase(*a, phase, epoch, members);
  bus().flush();
}

namespace {

class LocalTeam final : public Team {
 public:
  LocalTeam(const Problem& problem, const AgentConfig& config,
            std::function<void(const Message&)> trace)
      : problem_(problem),
        config_(config),
        agents_(problem.robots.size()),
        bus_(
            [this](RobotId r) -> Endpoint* {
              return r.index() < agents_.size() ? agents_[r.index()].get() : nullptr;
            },
            problem.robots.size(), std::move(trace)) {}

  MessageBus& bus() override { return bus_; }
  void add(RobotId r, const TeamState& world) override {
    agents_[r.index()] = std::make_unique<RobotAgent>(problem_, r, config_, bus_, world);
  }
  void remove(RobotId r) override { agents_[r.index()].reset(); }
  AgentLink* agent(RobotId r) override {
    return r.index() < agents_.size() ? agents_[r.index()].get() : nullptr;
  }

 private:
  const Problem& problem_;
  const AgentConfig& config_;
  std::vector<std::unique_ptr<RobotAgent>> agents_;
  InProcessBus bus_;
};

}  // namespace

std::unique_ptr<Team> makeLocalTeam(const Problem& problem, const AgentConfig& config,
                                    std::function<void(const Message&)> trace) {
  return std::make_unique<LocalTeam>(problem, config, std::move(trace));
}

}  // namespace lockstep::core::coord
