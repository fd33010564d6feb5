// Batches of deliveries (import-kiva specs): ordering the deliveries of one robot, by the
// heuristic and by dynamic programming over subsets, and the search of T' they replace.
//   build/bench/lockstep_bench --benchmark_filter=Kiva --benchmark_counters_tabular=true
// Counters: `visits` per robot; `vs_exact` the mean (and `worst`) ratio of the heuristic
// order's cost to the cheapest order's, over the 10 robots (orders of up to 16 visits).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "core/model/run.hpp"
#include "core/plan/delivery_order.hpp"
#include "core/plan/robot_plan.hpp"
#include "maps/kiva.hpp"
#include "maps/scenario_loader.hpp"

namespace {

using namespace lockstep;
namespace ltl = lockstep::core::ltl;

core::Problem kiva(std::size_t tasks) {
  const auto dir = std::filesystem::path(LOCKSTEP_DATA_DIR) / "mapd";
  const std::string text = maps::kivaScenario(dir / "kiva-10-500-5.map", dir / "kiva-1.task", tasks,
                                              "kiva-10-500-5.map");
  return maps::loadScenarioFromString(text, "kiva.yaml", dir);
}

// Each robot's batch in the initial state, with its order costs.
struct Batches {
  core::Problem p;
  ltl::FormulaStore store;
  std::vector<ltl::Dfa> dfas;
  std::vector<ltl::Dfa::State> q;
  std::vector<core::plan::VisitCosts> costs;
  core::DistanceCache dist;

  explicit Batches(std::size_t tasks) : p(kiva(tasks)), store(p.formulas), dist(p.workspace) {
    const core::TeamState s = core::TeamState::initial(p);
    dfas.reserve(p.robots.size());
    for (std::size_t i = 0; i < p.robots.size(); ++i) {
      const core::RobotId r = core::RobotId::fromIndex(i);
      ltl::Dfa& d = dfas.emplace_back(store, p.robots[i].spec);
      q.push_back(d.step(ltl::Dfa::kInitial, core::letterOf(store, d, r, s)));
      const auto visits = core::plan::batchVisits(store, d.formula(q.back()));
      costs.emplace_back(*visits, p.robots[i].costs, s.robotAt[i], core::ObjectId(), s.objectAt,
                         dist);
    }
  }
};

void KivaHeuristicOrder(benchmark::State& state) {
  Batches b(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state)
    for (const auto& c : b.costs) benchmark::DoNotOptimize(core::plan::heuristicOrder(c));
  state.counters["visits"] = static_cast<double>(b.costs[0].size());
  if (b.costs[0].size() > core::plan::kMaxExactVisits) return;
  double sum = 0.0, worst = 1.0;
  for (const auto& c : b.costs) {
    const double ratio = c.cost(core::plan::heuristicOrder(c)) / c.cost(core::plan::exactOrder(c));
    sum += ratio;
    worst = std::max(worst, ratio);
  }
  state.counters["vs_exact"] = sum / static_cast<double>(b.costs.size());
  state.counters["worst"] = worst;
}
BENCHMARK(KivaHeuristicOrder)
    ->Arg(100)
    ->Arg(120)
    ->Arg(140)
    ->Arg(160)
    ->Arg(200)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond);

void KivaSubsetOrder(benchmark::State& state) {
  Batches b(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state)
    for (const auto& c : b.costs) benchmark::DoNotOptimize(core::plan::exactOrder(c));
  state.counters["visits"] = static_cast<double>(b.costs[0].size());
}
BENCHMARK(KivaSubsetOrder)->Arg(100)->Arg(120)->Unit(benchmark::kMillisecond);

// The search of T' for every robot's batch (what planRobot did before batches were ordered),
// on batches small enough for it.
void KivaSearchedPlans(benchmark::State& state) {
  Batches b(static_cast<std::size_t>(state.range(0)));
  core::plan::PlanOptions o;
  o.maxSearchedVisits = 1000;
  o.maxNodes = 5'000'000;
  const core::TeamState s = core::TeamState::initial(b.p);
  std::size_t nodes = 0;
  double searched = 0.0, ordered = 0.0;
  for (auto _ : state) {
    nodes = 0;
    searched = ordered = 0.0;
    for (std::size_t i = 0; i < b.p.robots.size(); ++i) {
      const core::RobotId r = core::RobotId::fromIndex(i);
      const auto plan = core::plan::planRobot(b.p, b.store, b.dfas[i], r, s, b.q[i], b.dist, o);
      nodes += plan.nodes;
      searched += plan.cost;
      ordered += b.costs[i].cost(core::plan::heuristicOrder(b.costs[i]));
    }
  }
  state.counters["visits"] = static_cast<double>(b.costs[0].size());
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["heuristic_vs_search"] = ordered / searched;
}
BENCHMARK(KivaSearchedPlans)->Arg(50)->Arg(60)->Arg(70)->Arg(80)->Unit(benchmark::kMillisecond);

}  // namespace
