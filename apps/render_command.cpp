// `lockstep render SCENARIO [--out DIR] [--video FILE.mp4] [--figures] ...`
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "apps/planning.hpp"
#include "core/io/json_writer.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/follower.hpp"
#include "render/render_run.hpp"
#include "render/sampled_motion.hpp"

namespace lockstep::apps {

const char* const kRenderHelp =
    R"(usage: lockstep render SCENARIO [--out DIR] [--video FILE.mp4] [options]

Runs the scenario with Box2D bodies (as `simulate` does: the decentralized agents in closed
loop with the physics, other planners' plans carried out by dependencies) and renders the
physical run like the thesis' figures, headless (Mesa software rendering), poses interpolated
to the frame rate: PNG frames in DIR/frames/ with --out (unless --no-frames), an MP4 with
--video. A legend lists each robot's colour, spec and status, with the time, the team cost and
how many specs hold; each robot's goal regions and remaining path are drawn in its colour.
With --discrete, the discrete run is drawn on a timeline instead (robots gliding from cell
centre to cell centre).

Full LTL (a spec that is not co-safe, --planner centralized): the lasso plan's prefix and
--cycles laps of its cycle are carried out as `simulate` does; the legend shows "prefix" or
"cycle k/K", a robot whose spec is not co-safe is "patrolling" while it moves in a lap and
"holds" when its part is over, and keep-out regions (a spec's invariant G ... that entering
them breaks, e.g. G !at(p2)) are hatched in the robot's colour.

options:
  --out DIR          where frames and figures go (needed by --frames and --figures)
  --video FILE.mp4   encode an H.264 MP4 (needs ffmpeg); works without --out
  --figures          one figure per discrete step in DIR/figures/ (step-000: the initial
                     state), plus a contact sheet
  --format FMT       figures as png (default) or svg (vector, text as text)
  --frames           write the PNG frames (the default with --out)
  --no-frames        do not write the PNG frames
  --size WxH|auto    frame size in pixels (default auto: 16:9 or shaped like the map)
  --fps N            frames per second of video (default 30)
  --speed X          simulated seconds per second of video (default 1; 10 is a time-lapse)
  --trails S         draw the last S seconds of each robot's path (default 0: none)
  --planner NAME     decentralized (default), centralized or selfish
  --strict-thesis    decentralized planner as in the thesis
  --discrete         draw the discrete run, without physics
  --open-loop        decentralized: plan first, then carry the plan out by dependencies
                     (default: the agents run in closed loop with the physics; a lasso
                     plan: by dependencies instead of in closed loop)
  --cycles K         laps of a lasso plan's cycle after its prefix, 1 to 1000 (default 2)
  --gl NAME          auto (default), osmesa or egl
  -h, --help         show this help

Exit status: 0 rendered and every spec satisfied, 1 the plan did not satisfy every spec or the
physical run stopped (what happened is rendered anyway), 2 bad input or a rendering error.
)";

namespace {

struct RenderArgs {
  std::string scenario;
  const Planner* planner = &defaultPlanner();
  render::RenderDef def;
  bool haveOut = false, strict = false, discrete = false, openLoop = false;
  bool noFrames = false, framesAsked = false;
  std::size_t cycles = physics::kDefaultCycles;
};

std::string parseSize(const std::string& v, render::RenderDef& def) {
  if (v == "auto") {
    def.width = def.height = 0;
    return {};
  }
  const auto x = v.find('x');
  const auto w = x == std::string::npos ? std::nullopt : parseInt(v.substr(0, x));
  const auto h = x == std::string::npos ? std::nullopt : parseInt(v.substr(x + 1));
  if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
    return "--size needs auto or WxH between 16 and 8192 pixels, not '" + v + "'";
  def.width = static_cast<int>(*w);
  def.height = static_cast<int>(*h);
  return {};
}

std::string parseBackend(const std::string& v, render::RenderDef& def) {
  if (v == "auto")
    def.backend = render::GlBackend::Auto;
  else if (v == "osmesa")
    def.backend = render::GlBackend::OSMesa;
  else if (v == "egl")
    def.backend = render::GlBackend::Egl;
  else
    return "--gl is auto, osmesa or egl, not '" + v + "'";
  return {};
}

OptionParser renderParser(RenderArgs& a) {
  return OptionParser(
      kRenderHelp,
      {
          flagOption("--figures", a.def.figures),
          flagOption("--no-frames", a.noFrames),
          flagOption("--frames", a.framesAsked),
          valueOption("--format",
                      [&a](const std::string& v) {
                        if (v == "png")
                          a.def.figureFormat = render::FigureFormat::Png;
                        else if (v == "svg")
                          a.def.figureFormat = render::FigureFormat::Svg;
                        else
                          return "--format is png or svg, not '" + v + "'";
                        return std::string();
                      }),
          numberOption("--speed", 0.01, "a number of simulated seconds per video second",
                       [&a](double x) { a.def.speed = x; }),
          numberOption("--trails", 0.0, "a number of seconds",
                       [&a](double x) { a.def.scene.trailSeconds = x; }),
          flagOption("--strict-thesis", a.strict),
          flagOption("--open-loop", a.openLoop),
          flagOption("--discrete", a.discrete),
          integerOption("--cycles", 1, 1000, "a number of laps from 1 to 1000", QuoteValue::Yes,
                        [&a](long long n) { a.cycles = static_cast<std::size_t>(n); }),
          valueOption("--out",
                      [&a](const std::string& v) {
                        a.def.outDir = v;
                        a.haveOut = true;
                        return std::string();
                      }),
          textOption("--video", a.def.video),
          valueOption("--size", [&a](const std::string& v) { return parseSize(v, a.def); }),
          integerOption("--fps", 1, 240, "1 to 240", QuoteValue::Yes,
                        [&a](long long n) { a.def.fps = static_cast<int>(n); }),
          plannerOption(a.planner),
          valueOption("--gl", [&a](const std::string& v) { return parseBackend(v, a.def); }),
      },
      [&a](const std::string& arg) -> std::string {
        if (!a.scenario.empty()) return "more than one scenario given";
        a.scenario = arg;
        return {};
      });
}

// A progress bar with the time left, estimated from the pace so far.
void showProgress(double f) {
  static const auto start = std::chrono::steady_clock::now();
  const double spent =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int done = static_cast<int>(f * 40);
  std::fprintf(stderr, "\r[%-40.*s] %3d%%", done, "########################################",
               static_cast<int>(f * 100));
  if (f > 0.02 && f < 1.0) std::fprintf(stderr, "  %4.0f s left ", spent * (1.0 - f) / f);
  if (f >= 1.0) std::fprintf(stderr, "  %4.0f s      \n", spent);
}

// The physical run's samples as the renderer's key frames.
render::SampledMotion sampledMotion(const core::Problem& problem,
                                    const physics::SimulationResult& sim) {
  std::vector<render::SceneState> keys;
  for (const physics::Sample& smp : sim.samples) {
    render::SceneState k;
    k.time = smp.t;
    k.robotAt = smp.robots;
    k.robotPresent = smp.present;
    k.objectAt = smp.objects;
    k.holder = smp.holder;
    keys.push_back(std::move(k));
  }
  return render::SampledMotion(problem, std::move(keys), sim.events, sim.eventTimes);
}

void printSummary(const RenderArgs& a, const render::RenderReport& rep,
                  const core::PlanResult& plan, const std::string& physicalFailure) {
  const render::RenderDef& def = a.def;
  if (rep.frames > 0)
    std::cout << "rendered " << rep.frames << " frames (" << rep.width << "x" << rep.height << ", "
              << def.fps << " fps, " << rep.backend << ") in " << rep.seconds << " s";
  else
    std::cout << "rendered " << rep.figures << " figures (" << rep.width << "x" << rep.height
              << ", " << rep.backend << ") in " << rep.seconds << " s";
  if (def.frames) std::cout << " to " << (def.outDir / "frames").string();
  if (def.video) std::cout << "; video " << def.video->string();
  if (def.figures && rep.frames > 0)
    std::cout << "; " << rep.figures << " figures in " << (def.outDir / "figures").string();
  else if (def.figures)
    std::cout << " to " << (def.outDir / "figures").string();
  std::string lasso;
  if (plan.lasso && plan.satisfied)
    lasso = ", cycle cost " + core::JsonWriter::number(plan.cycleCost) + " (" +
            std::to_string(def.cycles) + (def.cycles == 1 ? " lap" : " laps") + " shown)";
  std::cout << "\nplan: " << a.planner->name << ", team cost " << plan.cost << lasso
            << (plan.satisfied ? "" : ", NOT satisfied: " + plan.reason)
            << (physicalFailure.empty() ? "" : "; physical run stopped: " + physicalFailure)
            << "\n";
}

ExitCode renderScenario(RenderArgs& a) {
  const core::Problem problem = loadForPlanner(a.scenario, *a.planner, a.strict);
  if (const std::string why = plannerRefusal(problem, *a.planner); !why.empty())
    return usageError(why, kRenderHelp);
  PlannerOptions options;
  options.decentralized.strictThesis = a.strict;
  if (::isatty(2) != 0) a.def.progress = showProgress;
  std::string physicalFailure;
  render::RenderReport rep;
  core::PlanResult plan;
  // Robots whose specs cannot hold are left out (not drawn); the others run as usual.
  const core::TeamSplit split = splitForPlanning(problem);
  const core::Problem& planned = split.planned(problem);
  if (split.keptIds.empty()) {
    std::cout << "nothing to render: " << planTeam(problem, split, *a.planner, options).reason
              << "\n";
    return ExitCode::Failure;
  }
  if (a.discrete) {
    plan = a.planner->run(planned, options);
    const physics::LassoSchedule schedule = physics::unrollLasso(plan, a.cycles);
    a.def.eventLaps = schedule.lap;
    a.def.cycles = schedule.cycles;
    rep = render::renderRun(planned, schedule.events, a.def);
  } else {
    const PhysicalRun run =
        runPhysical(planned, *a.planner, options.decentralized, physics::defaultSimulationDef(),
                    a.openLoop, physics::defaultTrafficDef(), a.cycles);
    plan = run.plan;
    a.def.eventLaps = run.laps;
    a.def.cycles = run.schedule.cycles;
    if (!run.simulation.finished && plan.satisfied) physicalFailure = run.simulation.reason;
    // What the run noticed by itself (a stalled robot, a load that slipped off) is part of it.
    const core::Problem seen = core::withNoticed(
        planned, run.closedLoop ? run.plan.noticed : std::vector<core::Disturbance>{});
    rep = render::renderRun(seen, sampledMotion(seen, run.simulation), a.def);
  }
  plan = core::widenResult(problem, split, std::move(plan));
  if (!rep.ok) return inputError(rep.error);
  printSummary(a, rep, plan, physicalFailure);
  return successIf(plan.satisfied && physicalFailure.empty());
}

}  // namespace

ExitCode runRender(const std::vector<std::string>& args) {
  RenderArgs a;
  if (const auto stop = renderParser(a).parse(args)) return *stop;
  if (a.scenario.empty()) return usageError("render needs a SCENARIO file", kRenderHelp);
  if (a.noFrames && a.framesAsked)
    return usageError("--frames and --no-frames contradict each other", kRenderHelp);
  if (!a.haveOut && (a.def.figures || a.framesAsked))
    return usageError(std::string(a.def.figures ? "--figures" : "--frames") + " needs --out DIR",
                      kRenderHelp);
  a.def.frames = a.haveOut && !a.noFrames;
  if (!a.def.frames && !a.def.video && !a.def.figures)
    return usageError(a.haveOut ? "--no-frames leaves nothing to write (add --video or --figures)"
                                : "render needs --out DIR or --video FILE.mp4",
                      kRenderHelp);
  try {
    return renderScenario(a);
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  } catch (const std::runtime_error& e) {  // e.g. a GL driver without the painter's shaders
    return inputError(std::string("render: ") + e.what());
  }
}

}  // namespace lockstep::apps
