// `lockstep simulate SCENARIO --out DIR [--planner ...]`
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "apps/bus_team.hpp"
#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "apps/plan_output.hpp"
#include "apps/planning.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/follower.hpp"
#include "physics/record.hpp"

namespace lockstep::apps {

const char* const kSimulateHelp = R"(usage: lockstep simulate SCENARIO --out DIR [options]

Runs the scenario with Box2D bodies: robots are discs driven by force-limited controllers
(max_speed, max_accel), objects are welded to the robot that picks them. With the
decentralized planner (the default) the agents' executor runs in closed loop with the
physical world: an action starts a controller, and the team hears of it (a synchronized
transition) when the robot's centre enters the next cell or the object is attached or
released. Robots slow down for robots in their way and slide around them; idle robots make
room in their cell; in a standoff the robot in the way steps aside (a real move: an event of
the run, counted in the cost), or the one of lower priority gives its action up and goes
around or backs off. Should the closed loop end blocked or deadlocked, the planned run is
carried out by dependencies instead (and the summary says so). Other planners plan first;
their plan is then carried out by dependencies (each robot in its own order, picks and drops
in the plan's order). Writes DIR/events.json (the contract's JSON, each event with its time
"t" in seconds, in the order the events took effect physically) and DIR/trajectory.csv
(t,kind,name,x,y,holder every 0.1 s and at the final state), and prints a summary. Robots
whose specs cannot hold are left out (see lockstep help plan).

Full LTL (a spec that is not co-safe, --planner centralized): the lasso plan's prefix, then
--cycles laps of its cycle are carried out in closed loop with the physics (each robot's
events in the plan's order, standoffs resolved as above; a move made to get out of the way
never enters a region where some spec forbids the robot, e.g. G !at(p2)), or by dependencies
with --open-loop. In events.json each event then has "cycle" (0 in the prefix, k in the k-th
lap), "cycles" is the number of laps, "cost" the cost of every event carried out and
"cycle_cost" that of one lap of the planned cycle (listed under "cycle").

options:
  --out DIR          where events.json and trajectory.csv go (required)
  --planner NAME     decentralized (default), centralized or selfish
  --strict-thesis    decentralized planner as in the thesis
  --open-loop        decentralized: plan first, then carry the plan out by dependencies
                     (a lasso plan: by dependencies instead of in closed loop)
  --cycles K         laps of a lasso plan's cycle to carry out after its prefix, 1 to 1000
                     (default 2; a plan without a cycle has none)
  --traffic-log FILE closed loop: write one line per standoff and how it was resolved
  --trace FILE       decentralized: write every message between agents to FILE (JSON lines)
  --threads N        decentralized: threads the agents' plan searches run on (default: one
                     per hardware thread; the run is the same for any N)
  --max-time S       stop after S simulated seconds (default: 30 s + 3 s per planned event;
                     in closed loop 30 s + 3 s per region and 30 s per robot)
  --record FILE      store the run (events and poses) in FILE
  --compare FILE     run again and compare with a stored run: exit 0 when they match, 1 with
                     the first difference named
  --tolerance M      pose tolerance of --compare in metres (default 0.001)
  -h, --help         show this help

--out is optional with --record or --compare.

Exit status: 0 the physical run satisfies every spec (and matches, with --compare), 1 it does
not (blocked robot, time limit, an unsatisfied plan, or a difference), 2 bad input.
)";

namespace {

struct SimulateArgs {
  std::string scenario;
  const Planner* planner = &defaultPlanner();
  std::filesystem::path out, record, compare, trafficLog;
  std::string tracePath;
  double tolerance = 0.001;  // metres
  bool strict = false, openLoop = false;
  std::size_t cycles = physics::kDefaultCycles;
  std::size_t threads = 0;  // 0: one per hardware thread
  physics::SimulationDef def;
  BusArgs bus;
};

}  // namespace

const std::string& simulateHelp() {
  static const std::string help =
      std::string(kSimulateHelp) + "\nbus options (docs/bus.md):\n" + kBusOptionsHelp;
  return help;
}

namespace {

OptionParser simulateParser(SimulateArgs& a) {
  std::vector<Option> options{
      flagOption("--strict-thesis", a.strict),
      flagOption("--open-loop", a.openLoop),
      textOption("--out", a.out),
      plannerOption(a.planner),
      integerOption("--max-time", 1, std::numeric_limits<long long>::max(), "whole seconds",
                    QuoteValue::Yes,
                    [&a](long long n) { a.def.maxTimeSeconds = static_cast<double>(n); }),
      integerOption("--cycles", 1, 1000, "a number of laps from 1 to 1000", QuoteValue::Yes,
                    [&a](long long n) { a.cycles = static_cast<std::size_t>(n); }),
      textOption("--record", a.record),
      textOption("--compare", a.compare),
      numberOption("--tolerance", 0.0, "metres", [&a](double m) { a.tolerance = m; }),
      textOption("--traffic-log", a.trafficLog),
      textOption("--trace", a.tracePath),
      integerOption("--threads", 1, 4096, "a whole number from 1 to 4096", QuoteValue::Yes,
                    [&a](long long n) { a.threads = static_cast<std::size_t>(n); }),
  };
  for (Option& o : busOptions(a.bus, true)) options.push_back(std::move(o));
  return OptionParser(simulateHelp(), std::move(options),
                      [&a](const std::string& arg) -> std::string {
                        if (!a.scenario.empty()) return "more than one scenario given";
                        a.scenario = arg;
                        return {};
                      });
}

// --compare: nothing when the run matches the recorded one (or there is nothing to compare),
// else the exit code to stop with.
std::optional<ExitCode> compareWithRecord(const SimulateArgs& a, const core::Problem& problem,
                                          const physics::SimulationResult& sim) {
  if (a.compare.empty()) return std::nullopt;
  std::error_code ec;
  if (std::filesystem::is_directory(a.compare, ec)) {
    std::cerr << a.compare.string() << ":1:1: error: is a directory, not a recorded run\n";
    return ExitCode::BadInput;
  }
  errno = 0;
  std::ifstream in(a.compare, std::ios::binary);
  if (!in) {
    std::cerr << a.compare.string() << ":1:1: error: cannot read the recorded run" << systemReason()
              << "\n";
    return ExitCode::BadInput;
  }
  const std::string recorded((std::istreambuf_iterator<char>(in)), {});
  if (auto diff = physics::compareRuns(recorded, physics::recordRun(problem, sim), a.tolerance)) {
    std::printf("the run differs from %s: %s\n", a.compare.c_str(), diff->c_str());
    return ExitCode::Failure;
  }
  std::printf("the run matches %s (poses within %g m)\n", a.compare.c_str(), a.tolerance);
  return std::nullopt;
}

// Appends `v` with `decimals` digits after the point, as printf's "%.Nf" writes it.
void appendFixed(std::string& out, double v, int decimals) {
  char buf[400];  // the longest double in fixed notation has 309 digits before the point
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  assert(r.ec == std::errc());
  out.append(buf, r.ptr);
}

// The rows print times with 4 decimals: samples closer than that share a row.
bool sameTime(double a, double b) {
  std::string x, y;
  appendFixed(x, a, 4);
  appendFixed(y, b, 4);
  return x == y;
}

// t,kind,name,x,y,holder: one row per present robot and per object and time, at every
// `gridSeconds` and at the final state. The samples taken at events in between (key frames of
// the renderer) are left out; of several samples at one time (before and after a pick at t = 0,
// the final state on a grid time) the last is written: the state at the end of that instant.
void writeTrajectory(std::ostream& tr, const core::Problem& problem,
                     const physics::SimulationResult& sim, double gridSeconds) {
  tr << "t,kind,name,x,y,holder\n";
  std::string line;
  for (std::size_t k = 0; k < sim.samples.size(); ++k) {
    const physics::Sample& smp = sim.samples[k];
    const bool last = k + 1 == sim.samples.size();
    const double ticks = smp.t / gridSeconds;
    if (!last &&
        (sameTime(smp.t, sim.samples[k + 1].t) || std::fabs(ticks - std::round(ticks)) > 1e-6))
      continue;
    // One row: "t,kind,name,x,y,holder" with t to 4 decimals and x, y to 5.
    auto row = [&](const char* kind, const std::string& name, const physics::Vec& at,
                   const std::string& holder) {
      line.clear();
      appendFixed(line, smp.t, 4);
      line += ',';
      line += kind;
      line += ',';
      line += name;
      line += ',';
      appendFixed(line, at.x(), 5);
      line += ',';
      appendFixed(line, at.y(), 5);
      line += ',';
      line += holder;
      line += '\n';
      tr << line;
    };
    static const std::string kNobody;
    for (std::size_t r = 0; r < smp.robots.size(); ++r)
      if (smp.present[r]) row("robot", problem.robots[r].name, smp.robots[r], kNobody);
    for (std::size_t o = 0; o < smp.objects.size(); ++o) {
      const int h = smp.holder[o];
      row("object", problem.objects[o].name, smp.objects[o],
          h >= 0 ? problem.robots[static_cast<std::size_t>(h)].name : kNobody);
    }
  }
}

// DIR/events.json (for the whole team) and DIR/trajectory.csv (the robots planned), then the
// summary.
ExitCode writeRun(const std::filesystem::path& out, const core::Problem& whole,
                  const core::Problem& planned, const core::PlanResult& physical,
                  const PhysicalRun& run, double gridSeconds) {
  const physics::SimulationResult& sim = run.simulation;
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  errno = 0;
  std::ofstream ev(out / "events.json");
  ev << (physical.lasso ? planJson(whole, physical, &sim.eventTimes, &run.laps, run.schedule.cycles)
                        : planJson(whole, physical, &sim.eventTimes));
  std::ofstream tr(out / "trajectory.csv");
  writeTrajectory(tr, planned, sim, gridSeconds);
  if (!ev || !tr) return inputError("cannot write to " + out.string() + systemReason());
  for (const auto& [t, what] : sim.faultLog) std::printf("%7.2f s  %s\n", t, what.c_str());
  const double rtf = sim.wallSeconds > 0 ? sim.simulatedSeconds / sim.wallSeconds : 0.0;
  std::string laps;
  if (physical.lasso && run.plan.satisfied)
    laps = run.schedule.cycles == 0
               ? " (no cycle: the team stays)"
               : " (prefix and " + std::to_string(run.schedule.cycles) + " laps of the cycle, " +
                     std::to_string(physical.cycle.size()) + " events a lap)";
  std::printf(
      "simulated %.1f s in %.3f s wall time (%.0fx real time); %zu events%s, team cost %g%s\n",
      sim.simulatedSeconds, sim.wallSeconds, rtf, sim.events.size(), laps.c_str(), physical.cost,
      physical.satisfied ? "" : ("; NOT satisfied: " + physical.reason).c_str());
  std::printf("wrote %s and %s\n", (out / "events.json").c_str(), (out / "trajectory.csv").c_str());
  return successIf(physical.satisfied);
}

ExitCode simulateScenario(const SimulateArgs& a) {
  const core::Problem problem = loadForPlanner(a.scenario, *a.planner, a.strict);
  if (const std::string why = plannerRefusal(problem, *a.planner); !why.empty())
    return usageError(why, simulateHelp());
  core::coord::DecentralizedOptions dopt;
  dopt.strictThesis = a.strict;
  net::BusSettings bus;
  if (const std::string why = busSettings(a.bus, bus); !why.empty())
    return usageError(why, simulateHelp());
  if (!a.bus.url.empty() && (a.planner->name != "decentralized" || a.openLoop))
    return usageError("--bus needs the decentralized planner in closed loop", simulateHelp());
  if (!a.bus.url.empty()) dopt.team = busTeamFactory(a.bus, bus, a.scenario);
  dopt.threads = a.threads;
  std::ofstream traceFile;
  if (!a.tracePath.empty() && !openTrace(a.tracePath, traceFile, dopt))
    return inputError("cannot write " + a.tracePath + systemReason());
  physics::TrafficDef traffic;
  std::ofstream trafficOut;
  if (!a.trafficLog.empty()) {
    errno = 0;
    trafficOut.open(a.trafficLog);
    if (!trafficOut) return inputError("cannot write " + a.trafficLog.string() + systemReason());
    traffic.log = [&trafficOut](const std::string& line) { trafficOut << line << "\n"; };
  }
  // Robots whose specs cannot hold are left out; the others run as usual.
  const core::TeamSplit split = splitForPlanning(problem);
  const core::Problem& planned = split.planned(problem);
  PhysicalRun run;
  if (!split.keptIds.empty())
    run = runPhysical(planned, *a.planner, dopt, a.def, a.openLoop, traffic, a.cycles);
  if (!run.fallbackFrom.empty())
    std::printf("closed loop stopped (%s); carried out the planned run instead\n",
                run.fallbackFrom.c_str());
  const core::PlanResult physical =
      split.keptIds.empty() ? planTeam(problem, split, *a.planner, {})
                            : core::widenResult(problem, split, scorePhysical(planned, run));
  if (const auto stop = compareWithRecord(a, planned, run.simulation)) return *stop;
  if (!a.record.empty()) {
    errno = 0;
    std::ofstream rec(a.record, std::ios::binary);
    rec << physics::recordRun(planned, run.simulation);
    if (!rec) return inputError("cannot write " + a.record.string() + systemReason());
    std::printf("recorded the run in %s\n", a.record.c_str());
  }
  if (a.out.empty()) return successIf(physical.satisfied);
  return writeRun(a.out, problem, planned, physical, run, a.def.sampleSeconds);
}

}  // namespace

ExitCode runSimulate(const std::vector<std::string>& args) {
  SimulateArgs a;
  if (const auto stop = simulateParser(a).parse(args)) return *stop;
  if (a.scenario.empty()) return usageError("simulate needs a SCENARIO file", simulateHelp());
  if (a.out.empty() && a.record.empty() && a.compare.empty())
    return usageError("simulate needs --out DIR (or --record / --compare FILE)", simulateHelp());
  try {
    return simulateScenario(a);
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  } catch (const std::runtime_error& e) {
    return inputError(std::string("bus: ") + e.what());
  }
}

}  // namespace lockstep::apps
