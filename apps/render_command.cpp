// `lockstep render SCENARIO --out DIR [--video FILE.mp4] [--figures] ...`
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "apps/commands.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/follower.hpp"
#include "render/render_run.hpp"
#include "render/sampled_motion.hpp"

namespace lockstep::apps {

const char* const kRenderHelp = R"(usage: lockstep render SCENARIO --out DIR [options]

Runs the scenario with Box2D bodies (as `simulate` does: the decentralized agents in closed
loop with the physics, other planners' plans carried out by dependencies) and renders the
physical run like the thesis' figures, headless (Mesa software rendering): PNG frames in
DIR/frames/, poses interpolated to the frame rate. With --discrete, the discrete run is drawn
on a timeline instead (robots gliding from cell centre to cell centre).

options:
  --out DIR          where frames (and figures) go (required)
  --video FILE.mp4   also encode an H.264 MP4 (needs ffmpeg)
  --figures          one PNG per discrete step in DIR/figures/, plus contact-sheet.png
  --no-frames        do not write the PNG frames (with --video or --figures)
  --size WxH         frame size in pixels (default 1280x720)
  --fps N            frames per second of run time (default 30)
  --planner NAME     decentralized (default), centralized or selfish
  --strict-thesis    decentralized planner as in the thesis
  --discrete         draw the discrete run, without physics
  --open-loop        decentralized: plan first, then carry the plan out by dependencies
                     (default: the agents run in closed loop with the physics)
  --gl NAME          auto (default), osmesa or egl
  -h, --help         show this help

Exit status: 0 rendered and every spec satisfied, 1 the plan did not satisfy every spec or the
physical run stopped (what happened is rendered anyway), 2 bad input or a rendering error.
)";

int runRender(const std::vector<std::string>& args) {
  std::string scenario, planner = "decentralized";
  render::RenderDef def;
  bool haveOut = false, strict = false, discrete = false, openLoop = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::optional<std::string> {
      if (i + 1 >= args.size()) return std::nullopt;
      return args[++i];
    };
    if (a == "-h" || a == "--help") {
      std::cout << kRenderHelp;
      return 0;
    } else if (a == "--figures") {
      def.figures = true;
    } else if (a == "--no-frames") {
      def.frames = false;
    } else if (a == "--strict-thesis") {
      strict = true;
    } else if (a == "--open-loop") {
      openLoop = true;
    } else if (a == "--discrete") {
      discrete = true;
    } else if (a == "--out" || a == "--video" || a == "--size" || a == "--fps" ||
               a == "--planner" || a == "--gl") {
      const auto v = value();
      if (!v || v->empty()) return usageError(a + " needs a value", kRenderHelp);
      if (a == "--out") {
        def.outDir = *v;
        haveOut = true;
      } else if (a == "--video") {
        def.video = std::filesystem::path(*v);
      } else if (a == "--size") {
        const auto x = v->find('x');
        const auto w = x == std::string::npos ? std::nullopt : parseInt(v->substr(0, x));
        const auto h = x == std::string::npos ? std::nullopt : parseInt(v->substr(x + 1));
        if (!w || !h || *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
          return usageError("--size needs WxH between 16 and 8192 pixels, not '" + *v + "'",
                            kRenderHelp);
        def.width = static_cast<int>(*w);
        def.height = static_cast<int>(*h);
      } else if (a == "--fps") {
        const auto n = parseInt(*v);
        if (!n || *n < 1 || *n > 240)
          return usageError("--fps needs 1 to 240, not '" + *v + "'", kRenderHelp);
        def.fps = static_cast<int>(*n);
      } else if (a == "--planner") {
        planner = *v;
        if (!isPlanner(planner))
          return usageError("unknown planner '" + planner + "'", kRenderHelp);
      } else {
        if (*v == "auto")
          def.backend = render::GlBackend::Auto;
        else if (*v == "osmesa")
          def.backend = render::GlBackend::OSMesa;
        else if (*v == "egl")
          def.backend = render::GlBackend::Egl;
        else
          return usageError("--gl is auto, osmesa or egl, not '" + *v + "'", kRenderHelp);
      }
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option '" + a + "'", kRenderHelp);
    } else if (scenario.empty()) {
      scenario = a;
    } else {
      return usageError("more than one scenario given", kRenderHelp);
    }
  }
  if (scenario.empty()) return usageError("render needs a SCENARIO file", kRenderHelp);
  if (!haveOut) return usageError("render needs --out DIR", kRenderHelp);
  if (!def.frames && !def.video && !def.figures)
    return usageError("--no-frames leaves nothing to write (add --video or --figures)",
                      kRenderHelp);
  try {
    const core::Problem problem = maps::loadScenario(scenario);
    if (const std::string why = plannerRefusal(problem, planner); !why.empty())
      return usageError(why, kRenderHelp);
    core::coord::DecentralizedOptions dopt;
    dopt.strictThesis = strict;
    const bool bar = ::isatty(2) != 0;
    if (bar)
      def.progress = [](double f) {
        const int done = static_cast<int>(f * 40);
        std::fprintf(stderr, "\r[%-40.*s] %3d%%", done, "########################################",
                     static_cast<int>(f * 100));
        if (f >= 1.0) std::fprintf(stderr, "\n");
      };
    std::string physicalFailure;
    render::RenderReport rep;
    core::PlanResult plan;
    if (discrete) {
      plan = runPlanner(problem, planner, core::search::defaultSearchOptions(), dopt);
      rep = render::renderRun(problem, plan.events, def);
    } else {
      const PhysicalRun run =
          runPhysical(problem, planner, dopt, physics::defaultSimulationDef(), openLoop);
      plan = run.plan;
      const physics::SimulationResult& sim = run.simulation;
      if (!sim.finished && plan.satisfied) physicalFailure = sim.reason;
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
      const render::SampledMotion motion(problem, std::move(keys), sim.events, sim.eventTimes);
      rep = render::renderRun(problem, motion, def);
    }
    if (!rep.ok) {
      std::cerr << "lockstep: error: " << rep.error << "\n";
      return 2;
    }
    std::cout << "rendered " << rep.frames << " frames (" << def.width << "x" << def.height << ", "
              << def.fps << " fps, " << rep.backend << ") in " << rep.seconds << " s";
    if (def.frames) std::cout << " to " << (def.outDir / "frames").string();
    if (def.video) std::cout << "; video " << def.video->string();
    if (def.figures)
      std::cout << "; " << rep.figures << " figures in " << (def.outDir / "figures").string();
    std::cout << "\nplan: " << planner << ", team cost " << plan.cost
              << (plan.satisfied ? "" : ", NOT satisfied: " + plan.reason)
              << (physicalFailure.empty() ? "" : "; physical run stopped: " + physicalFailure)
              << "\n";
    return plan.satisfied && physicalFailure.empty() ? 0 : 1;
  } catch (const maps::LoadError& e) {
    std::cerr << e.diagnostic().str() << "\n";
    return 2;
  }
}

}  // namespace lockstep::apps
