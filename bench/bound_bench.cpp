// The certified lower bound (search::teamLowerBound) on the mixed warehouse teams of the
// 22,599-region MovingAI map warehouse-20-40-10-2-1, with its distance tables computed inside
// the loop (as `plan` does).
//   build/bench/lockstep_bench --benchmark_filter=TeamLowerBound --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/search/team_bound.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace {

using namespace lockstep;

core::Problem bigWarehouse(std::size_t robots) {
  const std::filesystem::path map =
      std::filesystem::path(LOCKSTEP_DATA_DIR) / "movingai/warehouse-20-40-10-2-1.map";
  const core::Workspace ws = maps::loadMap(map);
  maps::GenerateOptions g;
  g.robots = robots;
  g.objects = robots;
  g.mix = true;
  g.seed = 1;
  const std::string text = maps::generateScenario(ws, map.string(), g);
  return maps::loadScenarioFromString(text, "warehouse-bench.yaml", map.parent_path());
}

void TeamLowerBound(benchmark::State& state) {
  const core::Problem p = bigWarehouse(static_cast<std::size_t>(state.range(0)));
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
