#include "core/baseline/selfish_lasso.hpp"

#include <chrono>
#include <string>
#include <vector>

#include "core/plan/lasso_score.hpp"
#include "core/plan/lassos_in_turn.hpp"

namespace lockstep::core::baseline {

PlanResult planSelfishLasso(const Problem& p, const search::SearchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult res;
  res.planner = "selfish";
  DistanceCache dist(p.workspace);
  std::vector<Event> cycles;
  auto finish = [&](std::string reason) {
    res.cycle = cycles;
    res.reason = std::move(reason);
    plan::scoreLasso(p, res);
    if (!res.reason.empty() && res.reason.rfind("selfish run: ", 0) != 0)
      res.reason = "selfish run: " + res.reason;
    res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  if (!p.disturbances.empty())
    return finish(
        "selfish run: specs that are not co-safe are planned for runs without "
        "disturbances");
  plan::RobotLassoOptions o;
  o.maxStates = options.maxStates;
  o.deadline = options.deadline;
  o.distances = &dist;
  const plan::LassosInTurn turns = plan::lassosInTurn(p, o);
  res.statesExpanded = turns.expanded;
  res.statesStored = turns.stored;
  res.events = turns.prefix;
  cycles = turns.cycle;
  if (!turns.found) {
    return finish("selfish run: " +
                  (turns.carried
                       ? turns.reason
                       : p.robots[turns.failed].name + " has no lasso alone" +
                             (turns.failed > 0 ? " after the earlier robots' prefixes" : "") +
                             " (" + turns.reason + ")"));
  }
  return finish({});
}

}  // namespace lockstep::core::baseline
