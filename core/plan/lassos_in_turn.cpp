#include "core/plan/lassos_in_turn.hpp"

#include <algorithm>

#include "core/plan/sub_problem.hpp"

namespace lockstep::core::plan {

LassosInTurn lassosInTurn(const Problem& p, const RobotLassoOptions& options) {
  LassosInTurn out;
  TeamState now = TeamState::initial(p);
  for (std::size_t i = 0; i < p.robots.size(); ++i) {
    out.failed = i;
    const RobotDef& robot = p.robots[i];
    const std::vector<ObjectId> objects = objectsOf(p.formulas, robot.spec);
    for (ObjectId o : objects)
      if (!now.objectAt[o.index()].valid()) {
        out.reason = p.object(o).name + ", which the spec of " + robot.name +
                     " names, is still carried by " + p.robot(now.holder(o)).name +
                     " after the earlier robots' prefixes";
        out.carried = true;
        return out;
      }
    const RobotId id = RobotId::fromIndex(i);
    const ltl::FormulaId spec = robot.spec;
    const SubProblem sub = subProblem(p, p.formulas, {&id, 1}, {&spec, 1}, objects, now);
    // It moves only the objects its spec does not merely keep in (or out of) places.
    RobotLassoOptions own = options;
    own.movable.clear();
    const std::vector<ObjectId> moved = specParts(p.formulas, robot.spec).moved;
    for (ObjectId o : objects)
      own.movable.push_back(std::find(moved.begin(), moved.end(), o) != moved.end());
    const RobotLasso l = planRobotLasso(sub.problem, own);
    out.expanded += l.expanded;
    out.stored += l.stored;
    if (l.status != search::SearchStatus::Found) {
      out.reason = l.reason;
      return out;
    }
    for (const Event& e : l.prefix) {
      out.prefix.push_back(sub.widen(e));
      [[maybe_unused]] auto err = applyEvent(p, now, out.prefix.back());
    }
    for (const Event& e : l.cycle) out.cycle.push_back(sub.widen(e));
  }
  out.found = true;
  return out;
}

}  // namespace lockstep::core::plan
