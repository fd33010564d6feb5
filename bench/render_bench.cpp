// Rendering figures: frames per second at 1280x720 with 50 robots, anti-aliasing, the legend
// and trails, and the wall time to render and encode 60 s of video at 30 fps against the
// encoder alone on the same frames.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/coord/decentralized.hpp"
#include "maps/generator.hpp"
#include "maps/scenario_loader.hpp"
#include "render/gl_context.hpp"
#include "render/run_notes.hpp"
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

// Frames of the fixture's run as renderRun makes them: statuses, paths, 10 s trails.
class Frames {
 public:
  explicit Frames(const Fixture& f)
      : timeline_(f.problem, f.events),
        notes_(f.problem, timeline_.events(), timeline_.eventTimes()),
        trails_(f.problem.robots.size(), 10.0, 0.4) {}
  render::SceneState next() {
    render::SceneState s = timeline_.at(t_);
    notes_.annotate(s, have_ ? &before_ : nullptr);
    trails_.add(s);
    trails_.fill(s);
    before_ = s;
    have_ = true;
    t_ += 1.0 / 30.0;
    if (t_ > timeline_.duration()) t_ = 0.0;
    return s;
  }

 private:
  render::Timeline timeline_;
  render::RunNotes notes_;
  render::Trails trails_;
  render::SceneState before_;
  bool have_ = false;
  double t_ = 0.0;
};

void BM_RenderFrame1280x720(benchmark::State& state) {
  const Fixture& f = fixture();
  auto ctx = render::createGlContext(1280, 720, render::GlBackend::Auto);
  if (!ctx) {
    state.SkipWithError("no GL context");
    return;
  }
  render::SceneDef def;
  def.trailSeconds = 10.0;
  render::Scene scene(f.problem, 1280, 720, def);
  Frames frames(f);
  for (auto _ : state) {
    scene.drawFrame(*ctx, frames.next());
    // The frame as the encoder takes it (RGBA, top row first).
    const std::uint8_t* pixels = ctx->finish();
    benchmark::DoNotOptimize(pixels);
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["robots"] = static_cast<double>(f.problem.robots.size());
  state.SetLabel(ctx->name());
}
BENCHMARK(BM_RenderFrame1280x720)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

// Encoding 60 s of video: the frames rendered while ffmpeg encodes (arg 1), or rendered
// beforehand and only piped to ffmpeg (arg 0, the encoder alone).
void BM_Encode60Seconds(benchmark::State& state) {
  const Fixture& f = fixture();
  if (render::findOnPath("ffmpeg").empty()) {
    state.SkipWithError("no ffmpeg");
    return;
  }
  const bool render = state.range(0) != 0;
  auto ctx = render::createGlContext(1280, 720, render::GlBackend::Auto);
  render::SceneDef def;
  def.trailSeconds = 10.0;
  render::Scene scene(f.problem, 1280, 720, def);
  std::vector<std::vector<std::uint8_t>> stored;
  if (!render) {  // 2 s of distinct frames, looped
    Frames frames(f);
    for (int i = 0; i < 60; ++i) {
      scene.drawFrame(*ctx, frames.next());
      const std::uint8_t* p = ctx->finish();
      stored.emplace_back(p, p + 1280 * 720 * 4);
    }
  }
  for (auto _ : state) {
    Frames frames(f);
    std::string why;
    auto video = render::VideoWriter::open("/tmp/lockstep-bench-60s.mp4", 1280, 720, 30, &why);
    for (int i = 0; i < 60 * 30; ++i) {
      if (render) {
        scene.drawFrame(*ctx, frames.next());
        video->write([&](std::uint8_t* rgba) { ctx->readInto(rgba); });
      } else {
        video->write(stored[static_cast<std::size_t>(i) % stored.size()].data());
      }
    }
    video->close(&why);
  }
  state.SetLabel(render ? "render + encode" : "encoder alone");
}
BENCHMARK(BM_Encode60Seconds)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
