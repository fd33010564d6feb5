#include "apps/commands.hpp"
#include "core/baseline/centralized.hpp"

namespace lockstep::apps {

bool isPlanner(const std::string& name) {
  return name == "decentralized" || name == "centralized" || name == "selfish";
}

std::string plannerRefusal(const core::Problem& problem, const std::string& planner) {
  if (planner != "decentralized" && !problem.disturbances.empty())
    return "the scenario has disturbances; only --planner decentralized handles them";
  return {};
}

core::PlanResult runPlanner(const core::Problem& problem, const std::string& planner,
                            const core::search::SearchOptions& search,
                            const core::coord::DecentralizedOptions& decentralized) {
  if (planner == "centralized") return core::baseline::planCentralized(problem, search);
  if (planner == "selfish") return core::baseline::planSelfish(problem, search);
  return core::coord::planDecentralized(problem, decentralized);
}

}  // namespace lockstep::apps
