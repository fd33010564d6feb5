// `lockstep plan SCENARIO [options]`
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>

#include "apps/bus_team.hpp"
#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "apps/plan_output.hpp"
#include "apps/planning.hpp"
#include "core/search/team_bound.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::apps {

namespace {

constexpr const char* kPlanUsage = R"(usage: lockstep plan SCENARIO [options]

Plans a synchronized run in which every robot's spec holds and prints it.

options:
)";

constexpr const char* kPlanOptions =
    R"(  --json             print the contract's JSON object instead of a table
  --horizon N        decentralized: requests per object ordered at a time (default 4)
  --seed N           decentralized: seed of the choice of locked objects (default 1)
  --strict-thesis    decentralized: behave exactly as the thesis (a robot whose spec holds
                     stops, also helping; initial states are not locked)
  --no-help          decentralized: no cooperation (Alg. 5 off)
  --no-improve       decentralized: skip the improvement pass once the plan is complete
                     (deliveries exchanged between robots, small groups of robots re-solved
                     exactly; each change kept only when cheaper)
  --trace FILE       decentralized: write every message between agents to FILE (JSON lines)
  --threads N        decentralized: threads the agents' plan searches run on (default: one
                     per hardware thread; the plan is the same for any N)
  --max-states N     bound on the states one search may store (default 10000000 for
                     centralized and selfish, 2000000 per search for decentralized)
  --no-heuristic     search with Dijkstra instead of A* (same optimum, for comparison)
  --time-limit S     stop planning after S seconds of wall time: the reason says so, the run
                     found so far is printed, exit status 1
  --memory-limit MB  stop a search that holds more than MB MiB of joint states (each
                     search of the decentralized agents on its own), same outcome
  -h, --help         show this help

A robot whose spec cannot hold whatever the others do (e.g. F (in(o1, p1) & in(o1, p5))) is
left out, with the reason, and the rest of the team is planned.

Exit status: 0 every spec satisfied, 1 no satisfying run found or robots left out (the JSON
says why in "reason"), 2 bad input (one line FILE:LINE:COLUMN: error: ... on stderr).
)";

// "  --planner NAME     decentralized (default: ...)" and one line per other planner.
std::string plannerLines() {
  std::string s;
  for (const Planner& p : planners()) {
    std::string name(p.name);
    name.resize(std::max<std::size_t>(name.size(), 13), ' ');
    s += (s.empty() ? "  --planner NAME     " : "                     ") + name + " (" +
         (&p == &defaultPlanner() ? "default: " : "") + std::string(p.description) + ")\n";
  }
  return s;
}

struct PlanArgs {
  std::string scenario;
  const Planner* planner = &defaultPlanner();
  bool json = false;
  std::string tracePath;
  PlannerOptions options;
  double timeLimitSeconds = 0.0;  // 0: none
  BusArgs bus;
};

OptionParser planParser(PlanArgs& a) {
  constexpr long long kMax = std::numeric_limits<long long>::max();
  const std::string positive = "a positive integer";
  std::vector<Option> options{
      plannerOption(a.planner),
      flagOption("--json", a.json),
      flagOption("--no-heuristic",
                 [&a] {
                   a.options.search.useHeuristic = false;
                   a.options.decentralized.search.useHeuristic = false;
                 }),
      flagOption("--strict-thesis", a.options.decentralized.strictThesis),
      flagOption("--no-help", [&a] { a.options.decentralized.helping = false; }),
      flagOption("--no-improve", [&a] { a.options.decentralized.improve.enabled = false; }),
      textOption("--trace", a.tracePath),
      integerOption("--max-states", 1, kMax, positive, QuoteValue::Yes,
                    [&a](long long n) {
                      a.options.search.maxStates = static_cast<std::size_t>(n);
                      a.options.decentralized.search.maxStates = a.options.search.maxStates;
                    }),
      numberOption("--time-limit", 0.001, "seconds (at least 0.001)",
                   [&a](double s) { a.timeLimitSeconds = s; }),
      integerOption("--memory-limit", 1, std::int64_t{1} << 40 >> 20, "whole MiB", QuoteValue::Yes,
                    [&a](long long mb) {
                      a.options.search.maxBytes = static_cast<std::size_t>(mb) << 20;
                      a.options.decentralized.search.maxBytes = a.options.search.maxBytes;
                    }),
      integerOption(
          "--horizon", 1, kMax, positive, QuoteValue::Yes,
          [&a](long long n) { a.options.decentralized.horizon = static_cast<std::size_t>(n); }),
      integerOption(
          "--threads", 1, 4096, "a whole number from 1 to 4096", QuoteValue::Yes,
          [&a](long long n) { a.options.decentralized.threads = static_cast<std::size_t>(n); }),
      integerOption(
          "--seed", 0, kMax, positive, QuoteValue::Yes,
          [&a](long long n) { a.options.decentralized.seed = static_cast<std::uint64_t>(n); }),
  };
  for (Option& o : busOptions(a.bus, true)) options.push_back(std::move(o));
  return OptionParser(planHelp(), std::move(options), [&a](const std::string& arg) -> std::string {
    if (!a.scenario.empty())
      return "more than one scenario given ('" + a.scenario + "' and '" + arg + "')";
    a.scenario = arg;
    return {};
  });
}

}  // namespace

// The scenario, with specs in full LTL (every planner plans them, as lasso plans) unless
// --strict-thesis is given: then the thesis' co-safety error stays as it is.
core::Problem loadForPlanner(const std::string& file, const Planner& /*planner*/, bool strict) {
  if (strict) return maps::loadScenario(file);
  return maps::loadScenario(file, {.fullLtl = true});
}

const std::string& planHelp() {
  static const std::string help = kPlanUsage + plannerLines() + kPlanOptions +
                                  "\nbus options (docs/bus.md):\n" + kBusOptionsHelp;
  return help;
}

ExitCode runPlan(const std::vector<std::string>& args) {
  PlanArgs a;
  if (const auto stop = planParser(a).parse(args)) return *stop;
  if (a.scenario.empty()) return usageError("plan needs a SCENARIO file", planHelp());
  net::BusSettings bus;
  if (const std::string why = busSettings(a.bus, bus); !why.empty())
    return usageError(why, planHelp());
  if (!a.bus.url.empty() && a.planner->name != "decentralized")
    return usageError("--bus needs the decentralized planner", planHelp());
  if (!a.bus.url.empty()) a.options.decentralized.team = busTeamFactory(a.bus, bus, a.scenario);
  try {
    const core::Problem problem =
        loadForPlanner(a.scenario, *a.planner, a.options.decentralized.strictThesis);
    if (const std::string why = plannerRefusal(problem, *a.planner); !why.empty())
      return usageError(why, planHelp());
    if (!problem.faults.empty())
      std::fprintf(stderr,
                   "note: %zu physical fault(s) ('time:' entries of disturbances) take effect "
                   "only on Box2D (simulate, render); the plan ignores them\n",
                   problem.faults.size());
    std::ofstream traceFile;
    if (!a.tracePath.empty() && !openTrace(a.tracePath, traceFile, a.options.decentralized))
      return inputError("cannot write the trace file '" + a.tracePath + "'" + systemReason());
    if (a.timeLimitSeconds > 0.0) {
      const auto deadline = std::chrono::steady_clock::now() +
                            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(a.timeLimitSeconds));
      a.options.search.deadline = a.options.decentralized.search.deadline = deadline;
    }
    const bool coSafe = std::all_of(problem.robots.begin(), problem.robots.end(),
                                    [&](auto& r) { return problem.formulas.coSafe(r.spec); });
    core::PlanResult result;
    if (coSafe) {
      const core::TeamSplit split = core::splitTeam(problem);
      result = planTeam(problem, split, *a.planner, a.options);
      // A bound on the optimum of the robots planned (those whose specs can hold).
      core::DistanceCache distances(problem.workspace);
      result.lowerBound = core::search::teamLowerBound(split.planned(problem), distances);
    } else {
      // The team split's checks and the lower bound are co-safe ones: a lasso plan takes the
      // whole team.
      result = a.planner->run(problem, a.options);
    }
    std::cout << (a.json ? planJson(problem, result) : planText(problem, result));
    return successIf(result.satisfied);
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  } catch (const std::runtime_error& e) {
    return inputError(std::string("bus: ") + e.what());
  }
}

ExitCode loadFailure(const maps::LoadError& error) {
  std::cerr << error.diagnostic().str() << "\n";
  return ExitCode::BadInput;
}

bool openTrace(const std::string& path, std::ofstream& file,
               core::coord::DecentralizedOptions& options) {
  errno = 0;
  file.open(path, std::ios::binary | std::ios::trunc);
  if (!file) return false;
  options.trace = [&file](const std::string& line) { file << line << '\n'; };
  return true;
}

}  // namespace lockstep::apps
