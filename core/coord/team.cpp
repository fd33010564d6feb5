#include "core/coord/team.hpp"

#include "core/base/thread_pool.hpp"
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
            problem.robots.size(), std::move(trace)),
        pool_(config.threads) {
    resetWorkerDistances();
  }

  MessageBus& bus() override { return bus_; }
  void add(RobotId r, const TeamState& world) override {
    agents_[r.index()] = std::make_unique<RobotAgent>(problem_, r, config_, bus_, world);
  }
  void remove(RobotId r) override { agents_[r.index()].reset(); }
  AgentLink* agent(RobotId r) override {
    return r.index() < agents_.size() ? agents_[r.index()].get() : nullptr;
  }
  // Plans: the agents' searches run on the pool, each on its worker's distance cache
  // (distances are exact, so any cache gives the same plan); the plans are then taken, with
  // what that publishes, in the order of `robots`.
  void each(Phase phase, const std::vector<RobotId>& robots, std::uint32_t epoch,
            const std::vector<RobotId>& members) override {
    if (phase != Phase::Plan || pool_.size() == 1 || !config_.distances)
      return Team::each(phase, robots, epoch, members);
    std::vector<RobotAgent*> who;
    for (RobotId r : robots)
      if (r.index() < agents_.size() && agents_[r.index()]) who.push_back(agents_[r.index()].get());
    if (who.size() > 1)
      pool_.forEach(who.size(), [&](std::size_t i, std::size_t worker) {
        who[i]->preparePlan(worker == 0 ? *config_.distances : *workerDist_[worker - 1]);
      });
    for (RobotAgent* a : who) a->plan();
    bus_.flush();
  }
  // The map changed: the workers' caches are made anew (the shared one is the executor's).
  void closed(RegionId /*b*/) override { resetWorkerDistances(); }

 private:
  void resetWorkerDistances() {
    workerDist_.clear();
    for (std::size_t w = 1; w < pool_.size(); ++w)
      workerDist_.push_back(std::make_unique<DistanceCache>(problem_.workspace));
  }

  const Problem& problem_;
  const AgentConfig& config_;
  std::vector<std::unique_ptr<RobotAgent>> agents_;
  InProcessBus bus_;
  ThreadPool pool_;                                         // the agents' plan searches
  std::vector<std::unique_ptr<DistanceCache>> workerDist_;  // per pool worker but the first
};

}  // namespace

std::unique_ptr<Team> makeLocalTeam(const Problem& problem, const AgentConfig& config,
                                    std::function<void(const Message&)> trace) {
  return std::make_unique<LocalTeam>(problem, config, std::move(trace));
}

}  // namespace lockstep::core::coord
