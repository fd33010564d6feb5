#include "apps/commands.hpp"
#include "core/baseline/centralized.hpp"
#include "physics/closed_loop.hpp"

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

PhysicalRun runPhysical(const core::Problem& problem, const std::string& planner,
                        const core::coord::DecentralizedOptions& decentralized,
                        const physics::SimulationDef& def, bool openLoop,
                        const physics::TrafficDef& traffic) {
  PhysicalRun run;
  run.closedLoop = planner == "decentralized" && !openLoop;
  if (run.closedLoop) {
    physics::ClosedLoopResult r = physics::runClosedLoop(problem, decentralized, def, traffic);
    run.plan = std::move(r.plan);
    run.simulation = std::move(r.simulation);
    if (!run.plan.satisfied) {
      core::coord::DecentralizedOptions untraced = decentralized;
      untraced.trace = nullptr;  // the trace is the closed loop's
      core::PlanResult plan = core::coord::planDecentralized(problem, untraced);
      if (plan.satisfied) {
        physics::SimulationResult sim = physics::simulatePlan(problem, plan.events, def);
        if (sim.finished) {
          run.fallbackFrom = run.plan.reason;
          run.plan = std::move(plan);
          run.simulation = std::move(sim);
          run.closedLoop = false;
        }
      }
    }
  } else {
    run.plan = runPlanner(problem, planner, core::search::defaultSearchOptions(), decentralized);
    run.simulation = physics::simulatePlan(problem, run.plan.events, def);
  }
  return run;
}

}  // namespace lockstep::apps
