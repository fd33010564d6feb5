// The certified lower bound (search::teamLowerBound) on the mixed warehouse teams of the
// 22,599-region MovingAI map warehouse-20-40-10-2-1, with its distance tables computed inside
// the loop (as `plan` does).
//   build/bench/lockstep_bench --benchmark_filter=TeamLowerBound --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "bench/warehouse_scenario.hpp"
#include "core/search/team_bound.hpp"

namespace {

using namespace lockstep;

void TeamLowerBound(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const core::Problem p = bench::warehouseScenario("warehouse-20-40-10-2-1.map", n, n, 1);
  double bound = 0.0;
  for (auto _ : state) {
    core::DistanceCache dist(p.workspace);
    bound = core::search::teamLowerBound(p, dist).value_or(0.0);
    benchmark::DoNotOptimize(bound);
  }
  state.counters["lower_bound"] = bound;
}
BENCHMARK(TeamLowerBound)->Arg(20)->Arg(50)->Arg(500)->Unit(benchmark::kMillisecond);

}  // namespace
