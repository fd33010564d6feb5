// Rendering figures: frames per second at 1280x720 with 50 robots and every region labelled,
// and the wall time to render and encode 60 s of video at 30 fps.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "core/coord/decentralized.hpp"
#include "maps/generator.hpp"
#include "maps/scenario_loader.hpp"
#include "render/gl_context.hpp"
#include "render/scene.hpp"
#include "render/timeline.hpp"
#include "render/video.hpp"

namespace {

using namespace lockstep;

// A 21 x 11 free grid (cells of about 60 pixels at 1280x720, so every name fits) with 50
// robots and 50 objects.
struct Fixture {
  core::Problem problem;
  std::vector<core::Event> events;
  Fixture() : problem(make()) { events = core::coord::planDecentralized(problem).events; }
  static core::Problem make() {
    std::string grid;
    for (int r = 0; r < 11; ++r) grid += std::string(21, '.') + "\\n";
    const std::string map = "map: {grid: \"" + grid + "\"}\nrobots: [{name: x, start: p1}]\n";
    const core::Problem probe = maps::loadScenarioFromString(map, "probe.yaml", ".");
    maps::GenerateOptions g;
    g.robots = 50;
    g.objects = 50;
    g.seed = 7;
    std::string text = maps::generateScenario(probe.workspace, "inline", g);
    text.replace(text.find("map: inline"), 11, "map: {grid: \"" + grid + "\"}");
    return maps::loadScenarioFromString(text, "render-bench.yaml", ".");
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_RenderFrame1280x720(benchmark::State& state) {
  const Fixture& f = fixture();
  auto ctx = render::createGlContext(1280, 720, render::GlBackend::Auto);
  if (!ctx) {
    state.SkipWithError("no GL context");
    return;
  }
  const render::Timeline timeline(f.problem, f.events);
  render::Scene scene(f.problem, 1280, 720);
  double t = 0.0;
  for (auto _ : state) {
    scene.drawFrame(*ctx, timeline.at(t));
    // The frame as the encoder takes it (RGBA, bottom row first).
    const std::uint8_t* pixels = ctx->finish();
    benchmark::DoNotOptimize(pixels);
    t += 1.0 / 30.0;
    if (t > timeline.duration()) t = 0.0;
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["robots"] = static_cast<double>(f.problem.robots.size());
  state.SetLabel(ctx->name());
}
BENCHMARK(BM_RenderFrame1280x720)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

void BM_RenderAndEncode60Seconds(benchmark::State& state) {
  const Fixture& f = fixture();
  if (render::findOnPath("ffmpeg").empty()) {
    state.SkipWithError("no ffmpeg");
    return;
  }
  for (auto _ : state) {
    auto ctx = render::createGlContext(1280, 720, render::GlBackend::Auto);
    const render::Timeline timeline(f.problem, f.events);
    render::Scene scene(f.problem, 1280, 720);
    std::string why;
    auto video = render::VideoWriter::open("/tmp/lockstep-bench-60s.mp4", 1280, 720, 30, &why);
    for (int i = 0; i < 60 * 30; ++i) {
      scene.drawFrame(*ctx, timeline.at(std::fmod(i / 30.0, timeline.duration())));
      video->write(ctx->finish());
    }
    video->close(&why);
  }
}
BENCHMARK(BM_RenderAndEncode60Seconds)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
