#include <cmath>

#include "core/plan/delivery_order.hpp"
#include "core/plan/robot_plan.hpp"

namespace lockstep::core::plan {

RobotPlan planBatch(const Problem& problem, const ltl::FormulaStore& store, ltl::Dfa& dfa,
                    RobotId robot, const TeamState& s, ltl::Dfa::State q0, DistanceCache& distances,
                    std::size_t maxSubsetVisits) {
  RobotPlan plan;
  plan.robot = robot;
  const auto visits = batchVisits(store, dfa.formula(q0));
  if (!visits) {
    plan.reason = "the spec is no batch of deliveries";
    return plan;
  }
  const ObjectId held = s.carrying[robot.index()];
  const VisitCosts costs(*visits, problem.robot(robot).costs, s.robotAt[robot.index()], held,
                         s.objectAt, distances);
  if (held.valid() && costs.forcedFirst() == costs.size()) {
    plan.reason = "the robot carries an object its batch does not deliver";
    return plan;
  }
  const bool exact = costs.size() <= std::min(maxSubsetVisits, kMaxExactVisits);
  const std::vector<std::size_t> order = exact ? exactOrder(costs) : heuristicOrder(costs);
  plan.cost = costs.cost(order);
  if (std::isinf(plan.cost)) {
    plan.reason = "a visit of its batch cannot be reached";
    return plan;
  }
  // The run of T': one Deliver or Go transition per visit, checked on the automaton.
  PlanState cur = planStateOf(s, robot);
  plan.states.push_back(cur);
  ltl::Dfa::State q = q0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const Visit& v = (*visits)[order[k]];
    cur.robotAt = v.region;
    Action a{robot, StepKind::Go, {}, v.region, static_cast<std::uint32_t>(k + 1)};
    if (v.object.valid()) {
      a.kind = StepKind::Deliver;
      a.object = v.object;
      cur.carrying = ObjectId();
      cur.objectAt[v.object.index()] = v.region;
    }
    plan.states.push_back(cur);
    plan.actions.push_back(a);
    q = dfa.step(q, letterOf(store, dfa, cur));
    if (dfa.dead(q)) break;
  }
  if (!dfa.accepting(q)) {
    // A visit undid another's proposition (no batch of `F` conjuncts can), or a bug.
    plan = RobotPlan{};
    plan.robot = robot;
    plan.reason = "the order of its batch does not satisfy the spec";
    return plan;
  }
  plan.locks.assign(plan.states.size(), {});
  plan.order = exact ? RobotPlan::Order::Subsets : RobotPlan::Order::Heuristic;
  plan.found = true;
  return plan;
}

}  // namespace lockstep::core::plan
