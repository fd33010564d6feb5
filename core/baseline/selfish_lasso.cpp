#include "core/baseline/selfish_lasso.hpp"

#include <chrono>
#include <string>
#include <vector>

#include "core/plan/lasso_score.hpp"
#include "core/plan/robot_lasso.hpp"
#include "core/plan/sub_problem.hpp"

namespace lockstep::core::baseline {

PlanResult planSelfishLasso(const Problem& p, const search::SearchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult res;
  res.planner = "selfish";
  DistanceCache dist(p.workspace);
  TeamState now = TeamState::initial(p);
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
    return finish("selfish run: specs that are not co-safe are planned for runs without "
                  "disturbances");
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    const RobotDef& robot = p.robots[i];
    const std::vector<ObjectId> objects = plan::objectsOf(p.formulas, robot.spec);
    for (ObjectId o : objects)
      if (!now.objectAt[o.index()].valid())
        return finish("selfish run: " + p.object(o).name + ", which the spec of " + robot.name +
                      " names, is still carried by " + p.robot(now.holder(o)).name +
                      " after the earlier robots' prefixes");
    const RobotId id = RobotId::fromIndex(i);
    const ltl::FormulaId spec = robot.spec;
    const plan::SubProblem sub = plan::subProblem(p, p.formulas, {&id, 1}, {&spec, 1}, objects, now);
    plan::RobotLassoOptions o;
    o.maxStates = options.maxStates;
    o.deadline = options.deadline;
    o.distances = &dist;
    const plan::RobotLasso l = plan::planRobotLasso(sub.problem, o);
    res.statesExpanded += l.expanded;
    res.statesStored += l.stored;
    if (l.status != search::SearchStatus::Found)
      return finish("selfish run: " + robot.name + " has no lasso alone" +
                    (i > 0 ? " after the earlier robots' prefixes" : "") + " (" + l.reason + ")");
    for (const Event& e : l.prefix) {
      res.events.push_back(sub.widen(e));
      [[maybe_unused]] auto err = applyEvent(p, now, res.events.back());
    }
    for (const Event& e : l.cycle) cycles.push_back(sub.widen(e));
  }
  return finish({});
}

}  // namespace lockstep::core::baseline
