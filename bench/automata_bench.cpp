// Full LTL: the Büchi automata of specs of the size people write, built whole, and the exact
// lasso planner on the library's full-LTL scenarios.
//   build/bench/lockstep_bench --benchmark_filter='Buchi|Lasso' --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <deque>
#include <filesystem>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/ltl/buchi.hpp"
#include "maps/scenario_loader.hpp"

namespace {

using namespace lockstep;
namespace ltl = lockstep::core::ltl;

// Three specs of 10 temporal operators (G F counts two) over 9 to 12 atoms (regions of a 3x4 grid,
// two totes): patrols, keep-out regions, a fragile tote, a delivery, a response, weak and strong
// untils.
const char* kSpecs = R"yaml(
name: bench-automata
map: {grid: "....\n....\n...."}
robots:
  - name: r1
    start: p1
    spec: "G F at(p1) & G F at(p12) & G !at(p6) & G (carry(o1) -> !at(p7)) & F in(o1, p9) & (!at(p5) U at(p2)) & G (at(p3) -> !carry(o2)) & at(p4) W in(o2, p10)"
  - name: r2
    start: p2
    spec: "G (at(p1) -> F at(p2)) & G (at(p3) -> F at(p4)) & G F in(o1, p5) & G F in(o1, p6) & G !at(p7) & (!at(p8) U carry(o2))"
  - name: r3
    start: p3
    spec: "F G at(p12) & G (carry(o1) -> F in(o1, p11)) & G !in(o2, p10) & (at(p1) R !at(p2)) & G F at(p3) & F (at(p4) & F at(p5))"
objects:
  - {name: o1, start: p9}
  - {name: o2, start: p10}
)yaml";

// Every letter a robot state can produce over `atoms`: at most one region, at most one object
// carried, each object in at most one place (all letters when `everyMask`).
std::vector<std::uint64_t> lettersOf(const ltl::FormulaStore& s, std::span<const ltl::AtomId> atoms,
                                     bool everyMask) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t m = 0; m < (std::uint64_t{1} << atoms.size()); ++m) {
    bool ok = true;
    for (std::size_t i = 0; i < atoms.size() && ok && !everyMask; ++i)
      for (std::size_t j = i + 1; j < atoms.size() && ok; ++j)
        if (((m >> i) & 1) && ((m >> j) & 1) &&
            ltl::mutuallyExclusive(s.atomInfo(atoms[i]), s.atomInfo(atoms[j])))
          ok = false;
    if (ok) out.push_back(m);
  }
  return out;
}

// The whole automaton: every state reachable from the initial one over `letters`.
std::size_t explore(ltl::Buchi& b, const std::vector<std::uint64_t>& letters, std::size_t& edges) {
  std::deque<ltl::Buchi::State> todo{ltl::Buchi::kInitial};
  std::vector<std::uint8_t> seen(1, 1);
  while (!todo.empty()) {
    const ltl::Buchi::State q = todo.front();
    todo.pop_front();
    for (std::uint64_t l : letters)
      for (const ltl::Buchi::Edge& e : b.step(q, l)) {
        ++edges;
        if (e.to >= seen.size()) seen.resize(e.to + 1, 0);
        if (!seen[e.to]) {
          seen[e.to] = 1;
          todo.push_back(e.to);
        }
      }
  }
  return b.size();
}

void buildBuchi(benchmark::State& state, bool everyMask) {
  const core::Problem p =
      maps::loadScenarioFromString(kSpecs, "bench.yaml", ".", {.fullLtl = true});
  const auto r = static_cast<std::size_t>(state.range(0));
  std::size_t states = 0, edges = 0, atoms = 0, letters = 0;
  for (auto _ : state) {
    ltl::FormulaStore s = p.formulas;
    ltl::Buchi b(s, p.robots[r].spec);
    const std::vector<std::uint64_t> ls = lettersOf(s, b.atoms(), everyMask);
    edges = 0;
    states = explore(b, ls, edges);
    atoms = b.atoms().size();
    letters = ls.size();
    benchmark::DoNotOptimize(states);
  }
  state.counters["atoms"] = static_cast<double>(atoms);
  state.counters["letters"] = static_cast<double>(letters);
  state.counters["states"] = static_cast<double>(states);
  state.counters["edges"] = static_cast<double>(edges);
}

// Over the letters a robot state can produce (what the planners read).
void BM_BuchiWholeAutomaton(benchmark::State& state) {
  buildBuchi(state, false);
}
BENCHMARK(BM_BuchiWholeAutomaton)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Over all 2^atoms letters (an upper bound on the construction's work).
void BM_BuchiEveryLetter(benchmark::State& state) {
  buildBuchi(state, true);
}
BENCHMARK(BM_BuchiEveryLetter)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

const char* const kLassoScenarios[] = {"patrol.yaml", "keepout.yaml", "shuttle.yaml", "mixed.yaml"};

// The exact least lasso (planCentralized on a team with specs that are not co-safe).
void BM_LassoPlanLibrary(benchmark::State& state) {
  const char* file = kLassoScenarios[state.range(0)];
  state.SetLabel(file);
  const core::Problem p =
      maps::loadScenario(std::filesystem::path(LOCKSTEP_LIBRARY_DIR) / file, {.fullLtl = true});
  core::PlanResult r;
  for (auto _ : state) {
    r = core::baseline::planCentralized(p);
    benchmark::DoNotOptimize(r.cycle.data());
  }
  if (!r.satisfied) state.SkipWithError(r.reason.c_str());
  state.counters["prefix_cost"] = r.cost;
  state.counters["cycle_cost"] = r.cycleCost;
  state.counters["expanded"] = static_cast<double>(r.statesExpanded);
  state.counters["stored"] = static_cast<double>(r.statesStored);
}
BENCHMARK(BM_LassoPlanLibrary)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
