// Exact joint search throughput: states expanded per second and bytes per stored state.
//   build/bench/lockstep_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "bench/warehouse_scenario.hpp"
#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"

namespace {

using namespace lockstep;
namespace ltl = lockstep::core::ltl;

// 5x5 free grid, 3 robots, 1 object. r1 wants o1 to arrive in p13 while it stands in p25
// itself, then to come back to p1: another robot must carry o1 to p13 and drop it at the right
// moment. The optimum (22) lies deep, so Dijkstra stores most of the reachable joint states.
const char* kExhaustive = R"yaml(
name: bench-5x5-exhaustive
map: {grid: ".....\n.....\n.....\n.....\n....."}
robots:
  - {name: r1, start: p1, spec: "!in(o1, p13) U (in(o1, p13) & at(p25) & F at(p1))"}
  - {name: r2, start: p13, spec: "true"}
  - {name: r3, start: p25, spec: "true"}
objects:
  - {name: o1, start: p7}
)yaml";

// The same team with a satisfiable mix of delivery and sequencing specs.
const char* kFeasible = R"yaml(
name: bench-5x5
map: {grid: ".....\n.....\n.....\n.....\n....."}
robots:
  - {name: r1, start: p1, spec: "F (in(o1, p25) & at(p1))"}
  - {name: r2, start: p13, spec: "F at(p21) & F at(p5)"}
  - {name: r3, start: p25, spec: "!at(p13) U at(p3)"}
objects:
  - {name: o1, start: p7}
)yaml";

core::Problem load(const char* yaml) {
  return maps::loadScenarioFromString(yaml, "bench.yaml", ".");
}

void run(benchmark::State& state, const char* yaml, bool heuristic) {
  const core::Problem p = load(yaml);
  core::search::SearchOptions opt;
  opt.useHeuristic = heuristic;
  std::size_t expanded = 0, stored = 0, bytes = 0, generated = 0;
  for (auto _ : state) {
    ltl::FormulaStore s = p.formulas;
    std::vector<ltl::Dfa> dfas;
    for (const auto& r : p.robots) dfas.emplace_back(s, r.spec);
    core::search::SearchTask task;
    task.start = core::TeamState::initial(p);
    for (std::size_t i = 0; i < p.robots.size(); ++i) {
      const core::RobotId r = core::RobotId::fromIndex(i);
      task.active.push_back(r);
      task.tracked.push_back(r);
      task.dfaStart.push_back(
          dfas[i].step(ltl::Dfa::kInitial, core::letterOf(s, dfas[i], r, task.start)));
    }
    const auto res = core::search::searchJoint(p, s, dfas, task, opt);
    benchmark::DoNotOptimize(res.cost);
    expanded += res.stats.expanded;
    generated += res.stats.generated;
    stored = res.stats.stored;
    bytes = res.stats.bytes;
  }
  state.counters["expanded/s"] =
      benchmark::Counter(static_cast<double>(expanded), benchmark::Counter::kIsRate);
  state.counters["generated/s"] =
      benchmark::Counter(static_cast<double>(generated), benchmark::Counter::kIsRate);
  state.counters["states"] = static_cast<double>(stored);
  state.counters["bytes/state"] = static_cast<double>(bytes) / static_cast<double>(stored);
}

void BM_ExhaustiveDijkstra(benchmark::State& s) {
  run(s, kExhaustive, false);
}
void BM_ExhaustiveAStar(benchmark::State& s) {
  run(s, kExhaustive, true);
}
void BM_FeasibleDijkstra(benchmark::State& s) {
  run(s, kFeasible, false);
}
void BM_FeasibleAStar(benchmark::State& s) {
  run(s, kFeasible, true);
}

BENCHMARK(BM_ExhaustiveDijkstra)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExhaustiveAStar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeasibleDijkstra)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FeasibleAStar)->Unit(benchmark::kMillisecond);

// The exact planner on a real map: n robots and n objects with mixed specs on MovingAI's
// random-32-32-10 (`lockstep generate --map data/movingai/random-32-32-10.map --robots n
// --objects n --mix --seed 3`, `lockstep plan --planner centralized`).
void BM_ExactOnRandom32(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = bench::warehouseScenario("random-32-32-10.map", n, n, 3);
  core::search::SearchOptions opt = core::search::defaultSearchOptions();
  opt.maxStates = 100'000'000;
  core::PlanResult r;
  for (auto _ : state) {
    r = core::baseline::planCentralized(p, opt);
    benchmark::DoNotOptimize(r.cost);
  }
  if (!r.satisfied) state.SkipWithError(r.reason.c_str());
  state.counters["cost"] = r.cost;
  state.counters["expanded"] = static_cast<double>(r.statesExpanded);
  state.counters["stored"] = static_cast<double>(r.statesStored);
}
BENCHMARK(BM_ExactOnRandom32)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
