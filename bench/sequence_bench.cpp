// One robot's search of a spec with several goals on the 22,599-region MovingAI map
// warehouse-20-40-10-2-1 (the selfish baseline's and the agents' searches of their runs):
// states expanded, with the distance tables made inside the timing (a fresh cache each time).
//   build/bench/lockstep_bench --benchmark_filter=SequencedGoals
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/ltl/dfa.hpp"
#include "core/search/joint_search.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace {

using namespace lockstep;

// One robot and `objects` objects on free cells spread over the map; T1, T2, ... in the spec
// name other free cells.
core::Problem onWarehouse(const std::string& spec, std::size_t objects) {
  const std::filesystem::path map =
      std::filesystem::path(LOCKSTEP_DATA_DIR) / "movingai" / "warehouse-20-40-10-2-1.map";
  const core::Workspace ws = maps::loadMap(map);
  auto free = [&](std::size_t k) {
    return ws.regionName(core::RegionId::fromIndex((k * 7919) % ws.regionCount()));
  };
  std::string yaml = "map: " + map.string() + "\nrobots:\n  - {name: r1, start: " + free(1) +
                     ", spec: \"" + spec + "\"}\nobjects:\n";
  for (std::size_t o = 1; o <= objects; ++o)
    yaml += "  - {name: o" + std::to_string(o) + ", start: " + free(o + 1) + "}\n";
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string key = "T" + std::to_string(k + 1);
    if (const std::size_t at = yaml.find(key); at != std::string::npos)
      yaml.replace(at, key.size(), free(100 + 37 * k));
  }
  return maps::loadScenarioFromString(yaml, "sequence-bench.yaml", map.parent_path());
}

void run(benchmark::State& state, const std::string& spec, std::size_t objects) {
  core::Problem p = onWarehouse(spec, objects);
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  core::search::SearchOptions options;
  options.maxStates = 2'000'000;
  core::search::SearchResult last;
  for (auto _ : state) {
    core::ltl::Dfa dfa(p.formulas, p.robots[0].spec);
    core::search::SearchTask t;
    t.start = core::TeamState::initial(p);
    t.active = t.tracked = {r1};
    t.dfaStart = {dfa.step(core::ltl::Dfa::kInitial, letterOf(p.formulas, dfa, r1, t.start))};
    last = core::search::searchRobot(p, p.formulas, dfa, t, options);
  }
  state.counters["expanded"] = static_cast<double>(last.stats.expanded);
  state.counters["run_cost"] = last.cost;
  state.counters["found"] = last.status == core::search::SearchStatus::Found ? 1 : 0;
}

void SequencedGoalsTwoDeliveries(benchmark::State& s) {
  run(s, "F in(o1, T1) & F in(o2, T2)", 2);
}
void SequencedGoalsVisitAndDelivery(benchmark::State& s) {
  run(s, "F at(T1) & F in(o1, T2)", 1);
}
void SequencedGoalsThreeDeliveries(benchmark::State& s) {
  run(s, "F in(o1, T1) & F in(o2, T2) & F in(o3, T3)", 3);
}
void SequencedGoalsUntilAndDelivery(benchmark::State& s) {
  run(s, "(!at(T3) U in(o1, T1)) & F in(o2, T2)", 2);
}

}  // namespace

BENCHMARK(SequencedGoalsTwoDeliveries)->Unit(benchmark::kMillisecond);
BENCHMARK(SequencedGoalsVisitAndDelivery)->Unit(benchmark::kMillisecond);
BENCHMARK(SequencedGoalsThreeDeliveries)->Unit(benchmark::kMillisecond);
BENCHMARK(SequencedGoalsUntilAndDelivery)->Unit(benchmark::kMillisecond);
