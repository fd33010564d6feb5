// `lockstep simulate SCENARIO --out DIR [--planner ...]`
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>

#include "apps/commands.hpp"
#include "apps/plan_output.hpp"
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
(t,kind,name,x,y,holder every 0.1 s), and prints a summary.

options:
  --out DIR          where events.json and trajectory.csv go (required)
  --planner NAME     decentralized (default), centralized or selfish
  --strict-thesis    decentralized planner as in the thesis
  --open-loop        decentralized: plan first, then carry the plan out by dependencies
  --traffic-log FILE closed loop: write one line per standoff and how it was resolved
  --trace FILE       decentralized: write every message between agents to FILE (JSON lines)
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

int runSimulate(const std::vector<std::string>& args) {
  std::string scenario, planner = "decentralized";
  std::filesystem::path out, record, compare, trafficLog, tracePath;
  double tolerance = 0.001;
  bool strict = false, openLoop = false;
  physics::SimulationDef def;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-h" || a == "--help") {
      std::cout << kSimulateHelp;
      return 0;
    } else if (a == "--strict-thesis") {
      strict = true;
    } else if (a == "--open-loop") {
      openLoop = true;
    } else if (a == "--out" || a == "--planner" || a == "--max-time" || a == "--record" ||
               a == "--compare" || a == "--tolerance" || a == "--traffic-log" || a == "--trace") {
      if (i + 1 >= args.size() || args[i + 1].empty())
        return usageError(a + " needs a value", kSimulateHelp);
      const std::string v = args[++i];
      if (a == "--out") {
        out = v;
      } else if (a == "--traffic-log") {
        trafficLog = v;
      } else if (a == "--trace") {
        tracePath = v;
      } else if (a == "--record") {
        record = v;
      } else if (a == "--compare") {
        compare = v;
      } else if (a == "--tolerance") {
        char* end = nullptr;
        tolerance = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end != '\0' || !(tolerance >= 0))
          return usageError("--tolerance needs metres, not '" + v + "'", kSimulateHelp);
      } else if (a == "--planner") {
        planner = v;
        if (!isPlanner(planner))
          return usageError("unknown planner '" + planner + "'", kSimulateHelp);
      } else {
        const auto n = parseInt(v);
        if (!n || *n < 1)
          return usageError("--max-time needs whole seconds, not '" + v + "'", kSimulateHelp);
        def.maxTimeSeconds = static_cast<double>(*n);
      }
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'", kSimulateHelp);
    } else if (scenario.empty()) {
      scenario = a;
    } else {
      return usageError("more than one scenario given", kSimulateHelp);
    }
  }
  if (scenario.empty()) return usageError("simulate needs a SCENARIO file", kSimulateHelp);
  if (out.empty() && record.empty() && compare.empty())
    return usageError("simulate needs --out DIR (or --record / --compare FILE)", kSimulateHelp);
  try {
    const core::Problem problem = maps::loadScenario(scenario);
    if (const std::string why = plannerRefusal(problem, planner); !why.empty())
      return usageError(why, kSimulateHelp);
    core::coord::DecentralizedOptions dopt;
    dopt.strictThesis = strict;
    std::ofstream traceFile;
    if (!tracePath.empty()) {
      traceFile.open(tracePath, std::ios::binary | std::ios::trunc);
      if (!traceFile) {
        std::cerr << "lockstep: error: cannot write " << tracePath.string() << "\n";
        return 2;
      }
      dopt.trace = [&traceFile](const std::string& line) { traceFile << line << '\n'; };
    }
    physics::TrafficDef traffic;
    std::ofstream trafficOut;
    if (!trafficLog.empty()) {
      trafficOut.open(trafficLog);
      if (!trafficOut) {
        std::cerr << "lockstep: error: cannot write " << trafficLog.string() << "\n";
        return 2;
      }
      traffic.log = [&trafficOut](const std::string& line) { trafficOut << line << "\n"; };
    }
    apps::PhysicalRun run = runPhysical(problem, planner, dopt, def, openLoop, traffic);
    const bool closedLoop = run.closedLoop;
    if (!run.fallbackFrom.empty())
      std::printf("closed loop stopped (%s); carried out the planned run instead\n",
                  run.fallbackFrom.c_str());
    const core::PlanResult plan = std::move(run.plan);
    const physics::SimulationResult sim = std::move(run.simulation);
    core::PlanResult physical;
    physical.planner = plan.planner;
    physical.events = sim.events;
    core::scoreRun(problem, physical);
    physical.seconds = sim.wallSeconds;
    if (closedLoop) {
      if (!plan.satisfied || !plan.reason.empty()) {
        physical.satisfied = false;
        physical.reason =
            plan.reason.empty() ? "the run ended before every spec held" : plan.reason;
      }
    } else if (!plan.satisfied) {
      physical.satisfied = false;
      physical.reason = "the plan does not satisfy every spec: " + plan.reason;
    } else if (!sim.finished) {
      physical.satisfied = false;
      physical.reason = sim.reason;
    }
    if (!compare.empty()) {
      std::ifstream in(compare, std::ios::binary);
      if (!in) {
        std::cerr << compare.string() << ":1:1: error: cannot read the recorded run\n";
        return 2;
      }
      const std::string recorded((std::istreambuf_iterator<char>(in)), {});
      if (auto diff = physics::compareRuns(recorded, physics::recordRun(problem, sim), tolerance)) {
        std::printf("the run differs from %s: %s\n", compare.c_str(), diff->c_str());
        return 1;
      }
      std::printf("the run matches %s (poses within %g m)\n", compare.c_str(), tolerance);
    }
    if (!record.empty()) {
      std::ofstream rec(record, std::ios::binary);
      rec << physics::recordRun(problem, sim);
      if (!rec) {
        std::cerr << "lockstep: error: cannot write " << record.string() << "\n";
        return 2;
      }
      std::printf("recorded the run in %s\n", record.c_str());
    }
    if (out.empty()) return physical.satisfied ? 0 : 1;
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    std::ofstream ev(out / "events.json");
    ev << planJson(problem, physical, &sim.eventTimes);
    std::ofstream tr(out / "trajectory.csv");
    tr << "t,kind,name,x,y,holder\n";
    char line[256];
    for (const physics::Sample& smp : sim.samples) {
      for (std::size_t r = 0; r < smp.robots.size(); ++r) {
        if (!smp.present[r]) continue;
        std::snprintf(line, sizeof line, "%.4f,robot,%s,%.5f,%.5f,\n", smp.t,
                      problem.robots[r].name.c_str(), smp.robots[r].x(), smp.robots[r].y());
        tr << line;
      }
      for (std::size_t o = 0; o < smp.objects.size(); ++o) {
        const int h = smp.holder[o];
        std::snprintf(line, sizeof line, "%.4f,object,%s,%.5f,%.5f,%s\n", smp.t,
                      problem.objects[o].name.c_str(), smp.objects[o].x(), smp.objects[o].y(),
                      h >= 0 ? problem.robots[static_cast<std::size_t>(h)].name.c_str() : "");
        tr << line;
      }
    }
    if (!ev || !tr) {
      std::cerr << "lockstep: error: cannot write to " << out.string() << "\n";
      return 2;
    }
    const double rtf = sim.wallSeconds > 0 ? sim.simulatedSeconds / sim.wallSeconds : 0.0;
    std::printf(
        "simulated %.1f s in %.3f s wall time (%.0fx real time); %zu events, team cost %g%s\n",
        sim.simulatedSeconds, sim.wallSeconds, rtf, sim.events.size(), physical.cost,
        physical.satisfied ? "" : ("; NOT satisfied: " + physical.reason).c_str());
    std::printf("wrote %s and %s\n", (out / "events.json").c_str(),
                (out / "trajectory.csv").c_str());
    return physical.satisfied ? 0 : 1;
  } catch (const maps::LoadError& e) {
    std::cerr << e.diagnostic().str() << "\n";
    return 2;
  }
}

}  // namespace lockstep::apps
