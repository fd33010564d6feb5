// The `lockstep` command line. See `lockstep --help` and docs/cli.md.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "apps/commands.hpp"
#include "apps/plan_output.hpp"
#include "core/coord/decentralized.hpp"
#include "maps/scenario_loader.hpp"

namespace {

using namespace lockstep;

constexpr int kExitSatisfied = 0;
constexpr int kExitUnsatisfied = 1;
constexpr int kExitBadInput = 2;

constexpr const char* kMainHelp =
    R"(lockstep — multi-robot pick-up and delivery under co-safe LTL specifications

usage: lockstep <command> [options]

commands:
  plan SCENARIO         plan a synchronized run of the team (discrete layer only)
  map info|show FILE    describe a map, or draw it to a PNG
  generate --map FILE   write a random scenario (--robots N --objects K [--mix] --seed S)
  import-kiva MAP TASKS turn MAPD benchmark tasks into a scenario
  simulate SCENARIO     plan, then carry the plan out with Box2D bodies (events, trajectory)
  render SCENARIO       plan and render the run: PNG frames, MP4 (--video), figures
  help [COMMAND]        show help for a command

options:
  -h, --help        show this help
  --version         print the version

Exit status: 0 every spec satisfied, 1 no satisfying run found, 2 bad input.
See docs/ for the scenario format and the planners.
)";

constexpr const char* kPlanHelp = R"(usage: lockstep plan SCENARIO [options]

Plans a synchronized run in which every robot's spec holds and prints it.

options:
  --planner NAME     decentralized (default: the thesis pipeline, robots as agents)
                     centralized   (exact optimum of the team, A* over joint states)
                     selfish       (robots in file order, each alone, one after the other)
  --json             print the contract's JSON object instead of a table
  --horizon N        decentralized: requests per object ordered at a time (default 4)
  --seed N           decentralized: seed of the choice of locked objects (default 1)
  --strict-thesis    decentralized: behave exactly as the thesis (a robot whose spec holds
                     stops, also helping; initial states are not locked)
  --no-help          decentralized: no cooperation (Alg. 5 off)
  --trace FILE       decentralized: write every message between agents to FILE (JSON lines)
  --max-states N     bound on the states one search may store (default 10000000 for
                     centralized and selfish, 2000000 per search for decentralized)
  --no-heuristic     search with Dijkstra instead of A* (same optimum, for comparison)
  -h, --help         show this help

Exit status: 0 every spec satisfied, 1 no satisfying run found (the JSON says why in
"reason"), 2 bad input (one line FILE:LINE:COLUMN: error: ... on stderr).
)";

using apps::parseInt;
using apps::usageError;

int runPlan(const std::vector<std::string>& args) {
  std::string scenario;
  std::string planner = "decentralized";
  bool json = false;
  std::string tracePath;
  core::search::SearchOptions opt = core::search::defaultSearchOptions();
  core::coord::DecentralizedOptions dopt = core::coord::defaultDecentralizedOptions();
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto valueOf = [&](const char* flag) -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      (void)flag;
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kPlanHelp;
      return 0;
    } else if (a == "--json") {
      json = true;
    } else if (a == "--no-heuristic") {
      opt.useHeuristic = false;
      dopt.search.useHeuristic = false;
    } else if (a == "--strict-thesis") {
      dopt.strictThesis = true;
    } else if (a == "--no-help") {
      dopt.helping = false;
    } else if (a == "--trace") {
      auto v = valueOf("--trace");
      if (!v || v->empty()) return usageError("--trace needs a file name", kPlanHelp);
      tracePath = *v;
    } else if (a == "--planner" || a.starts_with("--planner=")) {
      auto v = a == "--planner" ? valueOf("--planner") : std::optional<std::string>(a.substr(10));
      if (!v) return usageError("--planner needs a value", kPlanHelp);
      planner = *v;
    } else if (a == "--max-states" || a == "--horizon" || a == "--seed") {
      auto v = valueOf(a.c_str());
      if (!v) return usageError(a + " needs a value", kPlanHelp);
      auto n = parseInt(*v);
      if (!n || *n < (a == "--seed" ? 0 : 1))
        return usageError(a + " needs a positive integer, not '" + *v + "'", kPlanHelp);
      if (a == "--max-states") {
        opt.maxStates = static_cast<std::size_t>(*n);
        dopt.search.maxStates = opt.maxStates;
      }
      if (a == "--horizon") dopt.horizon = static_cast<std::size_t>(*n);
      if (a == "--seed") dopt.seed = static_cast<std::uint64_t>(*n);
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'", kPlanHelp);
    } else if (scenario.empty()) {
      scenario = a;
    } else {
      return usageError("more than one scenario given ('" + scenario + "' and '" + a + "')",
                        kPlanHelp);
    }
  }
  if (scenario.empty()) return usageError("plan needs a SCENARIO file", kPlanHelp);
  if (!apps::isPlanner(planner))
    return usageError(
        "unknown planner '" + planner + "' (expected decentralized, centralized or selfish)",
        kPlanHelp);

  try {
    const core::Problem problem = maps::loadScenario(scenario);
    if (const std::string why = apps::plannerRefusal(problem, planner); !why.empty())
      return usageError(why, kPlanHelp);
    std::ofstream traceFile;
    if (!tracePath.empty()) {
      traceFile.open(tracePath, std::ios::binary | std::ios::trunc);
      if (!traceFile)
        return usageError("cannot write the trace file '" + tracePath + "'", kPlanHelp);
      dopt.trace = [&traceFile](const std::string& line) { traceFile << line << '\n'; };
    }
    const core::PlanResult result = apps::runPlanner(problem, planner, opt, dopt);
    std::cout << (json ? apps::planJson(problem, result) : apps::planText(problem, result));
    return result.satisfied ? kExitSatisfied : kExitUnsatisfied;
  } catch (const maps::LoadError& e) {
    std::cerr << e.diagnostic().str() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kMainHelp;
    return kExitBadInput;
  }
  const std::string cmd = args[0];
  std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "-h" || cmd == "--help") {
    std::cout << kMainHelp;
    return 0;
  }
  if (cmd == "--version") {
    std::cout << "lockstep 0.1.0\n";
    return 0;
  }
  if (cmd == "help") {
    if (!rest.empty() && rest[0] == "plan")
      std::cout << kPlanHelp;
    else if (!rest.empty() && rest[0] == "render")
      std::cout << apps::kRenderHelp;
    else if (!rest.empty() && rest[0] == "simulate")
      std::cout << apps::kSimulateHelp;
    else
      std::cout << kMainHelp;
    return 0;
  }
  if (cmd == "plan") return runPlan(rest);
  if (cmd == "map") return apps::runMap(rest);
  if (cmd == "generate") return apps::runGenerate(rest);
  if (cmd == "import-kiva") return apps::runImportKiva(rest);
  if (cmd == "render") return apps::runRender(rest);
  if (cmd == "simulate") return apps::runSimulate(rest);
  return usageError("unknown command '" + cmd + "'", kMainHelp);
}
