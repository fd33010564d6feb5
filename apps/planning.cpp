#include "apps/planning.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "physics/closed_loop.hpp"

namespace lockstep::apps {
namespace {

core::PlanResult runDecentralized(const core::Problem& problem, const PlannerOptions& options) {
  return core::coord::planDecentralized(problem, options.decentralized);
}

core::PlanResult runCentralized(const core::Problem& problem, const PlannerOptions& options) {
  return core::baseline::planCentralized(problem, options.search);
}

core::PlanResult runSelfish(const core::Problem& problem, const PlannerOptions& options) {
  return core::baseline::planSelfish(problem, options.search);
}

constexpr std::array<Planner, 3> kPlanners{{
    {"decentralized", "the thesis pipeline, robots as agents", true, true, runDecentralized},
    {"centralized", "exact optimum of the team, A* over joint states", false, false,
     runCentralized},
    {"selfish", "robots in file order, each alone, one after the other", false, false, runSelfish},
}};

// "a, b or c" (`names` not empty).
std::string listed(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

}  // namespace

std::span<const Planner> planners() {
  return kPlanners;
}

const Planner& defaultPlanner() {
  return kPlanners.front();
}

const Planner* findPlanner(std::string_view name) {
  for (const Planner& p : kPlanners)
    if (p.name == name) return &p;
  return nullptr;
}

std::string plannerNames() {
  std::vector<std::string> names;
  for (const Planner& p : kPlanners) names.emplace_back(p.name);
  return listed(names);
}

Option plannerOption(const Planner*& target) {
  return valueOption("--planner", [&target](const std::string& name) {
    target = findPlanner(name);
    if (!target) return "unknown planner '" + name + "' (expected " + plannerNames() + ")";
    return std::string();
  });
}

std::string plannerRefusal(const core::Problem& problem, const Planner& planner) {
  if (planner.handlesDisturbances || problem.disturbances.empty()) return {};
  std::vector<std::string> able;
  for (const Planner& p : kPlanners)
    if (p.handlesDisturbances) able.push_back("--planner " + std::string(p.name));
  return "the scenario has disturbances; only " + listed(able) +
         (able.size() == 1 ? " handles them" : " handle them");
}

bool allCoSafe(const core::Problem& problem) {
  return std::all_of(problem.robots.begin(), problem.robots.end(),
                     [&](const core::RobotDef& r) { return problem.formulas.coSafe(r.spec); });
}

core::TeamSplit splitForPlanning(const core::Problem& problem) {
  if (allCoSafe(problem)) return core::splitTeam(problem);
  core::TeamSplit whole;
  whole.leftOut.resize(problem.robots.size());
  for (std::size_t i = 0; i < problem.robots.size(); ++i)
    whole.keptIds.push_back(core::RobotId::fromIndex(i));
  return whole;
}

core::PlanResult planTeam(const core::Problem& problem, const core::TeamSplit& split,
                          const Planner& planner, const PlannerOptions& options) {
  if (split.keptIds.empty()) {
    core::PlanResult none;
    none.planner = std::string(planner.name);
    return core::widenResult(problem, split, std::move(none));
  }
  return core::widenResult(problem, split, planner.run(split.planned(problem), options));
}

namespace {

// A lasso plan's prefix and `cycles` laps: in closed loop (unless `openLoop`), falling back to
// the run by dependencies when the closed loop does not finish and that one does.
PhysicalRun runLasso(const core::Problem& problem, core::PlanResult plan,
                     const physics::SimulationDef& def, bool openLoop,
                     const physics::TrafficDef& traffic, std::size_t cycles) {
  PhysicalRun run;
  run.plan = std::move(plan);
  run.schedule = physics::unrollLasso(run.plan, cycles);
  if (!run.plan.satisfied) run.schedule = {};  // nothing to carry out
  if (!openLoop) {
    physics::ClosedLoopResult r = physics::runLassoClosedLoop(problem, run.schedule, def, traffic);
    run.simulation = std::move(r.simulation);
    run.closedLoop = true;
    if (!r.plan.satisfied) {
      physics::SimulationResult sim = physics::simulatePlan(problem, run.schedule.events, def);
      if (sim.finished) {
        run.fallbackFrom = r.plan.reason;
        run.simulation = std::move(sim);
        run.closedLoop = false;
      }
    }
  } else {
    run.simulation = physics::simulatePlan(problem, run.schedule.events, def);
  }
  run.laps = physics::lapsOf(run.schedule, run.simulation.events);
  return run;
}

}  // namespace

PhysicalRun runPhysical(const core::Problem& problem, const Planner& planner,
                        const core::coord::DecentralizedOptions& decentralized,
                        const physics::SimulationDef& def, bool openLoop,
                        const physics::TrafficDef& traffic, std::size_t cycles) {
  if (!allCoSafe(problem)) {
    PlannerOptions options;
    options.decentralized = decentralized;
    return runLasso(problem, planner.run(problem, options), def, openLoop, traffic, cycles);
  }
  PhysicalRun run;
  run.closedLoop = planner.closedLoop && !openLoop;
  PlannerOptions options;
  options.decentralized = decentralized;
  if (!run.closedLoop) {
    run.plan = planner.run(problem, options);
    run.simulation = physics::simulatePlan(problem, run.plan.events, def);
    return run;
  }
  physics::ClosedLoopResult r = physics::runClosedLoop(problem, decentralized, def, traffic);
  run.plan = std::move(r.plan);
  run.simulation = std::move(r.simulation);
  if (run.plan.satisfied) return run;
  options.decentralized.trace = nullptr;  // the trace is the closed loop's
  core::PlanResult plan = planner.run(problem, options);
  if (!plan.satisfied) return run;
  physics::SimulationResult sim = physics::simulatePlan(problem, plan.events, def);
  if (sim.finished) {
    run.fallbackFrom = run.plan.reason;
    run.plan = std::move(plan);
    run.simulation = std::move(sim);
    run.closedLoop = false;
  }
  return run;
}

core::PlanResult scorePhysical(const core::Problem& problem, const PhysicalRun& run) {
  const core::PlanResult& plan = run.plan;
  const physics::SimulationResult& sim = run.simulation;
  core::PlanResult physical;
  physical.planner = plan.planner;
  physical.events = sim.events;
  if (plan.lasso) {
    core::scoreRun(problem, physical);  // the cost of what was carried out
    physical.lasso = true;
    physical.cycle = plan.cycle;
    physical.cycleCost = plan.cycleCost;
    physical.robotCycleCost = plan.robotCycleCost;
    physical.seconds = sim.wallSeconds;
    physical.satisfied = plan.satisfied && sim.finished;
    physical.robotSatisfied.assign(problem.robots.size(), physical.satisfied);
    if (!plan.satisfied)
      physical.reason = "the plan does not satisfy every spec: " + plan.reason;
    else if (!sim.finished)
      physical.reason = sim.reason;
    return physical;
  }
  if (run.closedLoop) {
    physical.noticed = plan.noticed;
    physical.blocked = plan.blocked;
  }
  core::scoreRun(problem, physical);
  physical.seconds = sim.wallSeconds;
  if (run.closedLoop) {
    if (!plan.satisfied || !plan.reason.empty()) {
      physical.satisfied = false;
      physical.reason = plan.reason.empty() ? "the run ended before every spec held" : plan.reason;
    }
  } else if (!plan.satisfied) {
    physical.satisfied = false;
    physical.reason = "the plan does not satisfy every spec: " + plan.reason;
  } else if (!sim.finished) {
    physical.satisfied = false;
    physical.reason = sim.reason;
  }
  return physical;
}

}  // namespace lockstep::apps
