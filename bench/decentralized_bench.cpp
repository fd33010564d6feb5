// Warehouse-scale figures of the decentralized planner: planning plus discrete execution on
// the MovingAI map warehouse-10-20-10-2-1 (5,699 regions) with generated delivery, sequencing
// and until specs. Also reports the selfish baseline's cost on the same scenario when it
// finishes within its state bound.
#include <benchmark/benchmark.h>
#include "bench/warehouse_scenario.hpp"
#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "physics/closed_loop.hpp"
#include "physics/follower.hpp"

namespace {

using namespace lockstep;

core::Problem warehouseScenario(std::size_t robots, std::size_t objects, std::uint64_t seed) {
  return bench::warehouseScenario("warehouse-10-20-10-2-1.map", robots, objects, seed);
}

void BM_DecentralizedWarehouse(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = warehouseScenario(n, n, 1);
  core::PlanResult r;
  for (auto _ : state) {
    r = core::coord::planDecentralized(p);
    const double team = r.cost;
    benchmark::DoNotOptimize(team);
  }
  state.counters["satisfied"] = r.satisfied ? 1 : 0;
  state.counters["team_cost"] = benchmark::Counter(r.cost);
  state.counters["events"] = static_cast<double>(r.events.size());
  state.counters["expanded"] = static_cast<double>(r.statesExpanded);
}
BENCHMARK(BM_DecentralizedWarehouse)->Arg(20)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SelfishWarehouse(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = warehouseScenario(n, n, 1);
  core::search::SearchOptions o;
  o.maxStates = 2'000'000;
  core::PlanResult r;
  for (auto _ : state) {
    r = core::baseline::planSelfish(p, o);
    const double team = r.cost;
    benchmark::DoNotOptimize(team);
  }
  state.counters["satisfied"] = r.satisfied ? 1 : 0;
  state.counters["team_cost"] = benchmark::Counter(r.cost);
}
BENCHMARK(BM_SelfishWarehouse)->Arg(20)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

// Box2D: 50 robots carrying out the decentralized plan of the 50-robot warehouse scenario
// (planning is not timed). Reports simulated seconds per wall second and the wall time of one
// simulation step per robot.
void BM_SimulateWarehouse(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = warehouseScenario(n, n, 1);
  const core::PlanResult plan = core::coord::planDecentralized(p);
  physics::SimulationResult r;
  for (auto _ : state) {
    r = physics::simulatePlan(p, plan.events);
    const double simulated = r.simulatedSeconds;
    benchmark::DoNotOptimize(simulated);
  }
  state.counters["finished"] = r.finished ? 1 : 0;
  state.counters["simulated_s"] = benchmark::Counter(r.simulatedSeconds);
  state.counters["realtime_x"] = benchmark::Counter(r.simulatedSeconds / r.wallSeconds);
  const double steps = r.simulatedSeconds * 60.0;
  state.counters["us_per_robot_step"] =
      benchmark::Counter(r.wallSeconds / steps / static_cast<double>(n) * 1e6);
}
BENCHMARK(BM_SimulateWarehouse)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

// The agents in closed loop with Box2D on the same scenario: planning, execution (Alg. 4-5)
// and physics together, as `lockstep simulate` runs it. Reports the wall time, the simulated
// time, the team cost (including moves made to get out of the way) and those moves' count
// over the discrete run's.
void BM_ClosedLoopWarehouse(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = warehouseScenario(n, n, 1);
  physics::ClosedLoopResult r;
  for (auto _ : state) {
    r = physics::runClosedLoop(p, core::coord::defaultDecentralizedOptions());
    const double simulated = r.simulation.simulatedSeconds;
    benchmark::DoNotOptimize(simulated);
  }
  const core::PlanResult discrete = core::coord::planDecentralized(p);
  state.counters["satisfied"] = r.plan.satisfied ? 1 : 0;
  state.counters["simulated_s"] = benchmark::Counter(r.simulation.simulatedSeconds);
  state.counters["team_cost"] = benchmark::Counter(r.plan.cost);
  state.counters["discrete_cost"] = benchmark::Counter(discrete.cost);
  state.counters["extra_events"] =
      static_cast<double>(r.plan.events.size()) - static_cast<double>(discrete.events.size());
}
BENCHMARK(BM_ClosedLoopWarehouse)->Arg(20)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

namespace {

// The 50-robot warehouse with a quarter of the robots on patrols and shuttles with keep-out
// regions (bench::warehouseLassoScenario): the decentralized lasso plan (each robot's own
// lasso, the executor for the co-safe rest) and, for comparison, the selfish one.
void BM_DecentralizedLassoWarehouse(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = bench::warehouseLassoScenario("warehouse-10-20-10-2-1.map", n, 1);
  core::PlanResult r;
  for (auto _ : state) {
    r = core::coord::planDecentralized(p);
    const double cycle = r.cycleCost;
    benchmark::DoNotOptimize(cycle);
  }
  std::size_t lassoRobots = 0;
  for (const core::RobotDef& robot : p.robots) lassoRobots += !p.formulas.coSafe(robot.spec);
  state.counters["satisfied"] = r.satisfied ? 1 : 0;
  state.counters["lasso_robots"] = static_cast<double>(lassoRobots);
  state.counters["team_cost"] = benchmark::Counter(r.cost);
  state.counters["cycle_cost"] = benchmark::Counter(r.cycleCost);
  state.counters["cycle_events"] = static_cast<double>(r.cycle.size());
  state.counters["expanded"] = static_cast<double>(r.statesExpanded);
}
BENCHMARK(BM_DecentralizedLassoWarehouse)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SelfishLassoWarehouse(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = bench::warehouseLassoScenario("warehouse-10-20-10-2-1.map", n, 1);
  core::PlanResult r;
  for (auto _ : state) {
    r = core::baseline::planSelfish(p);
    const double cycle = r.cycleCost;
    benchmark::DoNotOptimize(cycle);
  }
  state.counters["satisfied"] = r.satisfied ? 1 : 0;
  state.counters["team_cost"] = benchmark::Counter(r.cost);
  state.counters["cycle_cost"] = benchmark::Counter(r.cycleCost);
}
BENCHMARK(BM_SelfishLassoWarehouse)->Arg(50)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
