#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/coord/decentralized.hpp"
#include "render/gl_context.hpp"
#include "render/render_run.hpp"
#include "render/run_notes.hpp"
#include "render/sampled_motion.hpp"
#include "render/scene.hpp"
#include "render/timeline.hpp"
#include "render/video.hpp"
#include "tests/render/render_probe.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::render {
namespace {

using core::ActionKind;
using core::Event;
using core::ObjectId;
using core::RegionId;
using core::RobotId;

// r1 at p1 takes o1 from p2 to p3; r2 stands in p5; p4 is a wall.
constexpr const char* kScenario = probe::kDelivery;

std::vector<core::Event> run(const core::Problem& p) {
  return probe::deliveryRun(p);
}

using probe::draw;
using probe::pixel;
using probe::Rgb;
using probe::scratch;

std::pair<int, int> centreOf(const core::Problem& p, const Scene& scene, const char* region) {
  const Eigen::Vector2d c = p.workspace.centre(*p.workspace.findRegion(region));
  return scene.pixelOf(c.x(), c.y());
}

TEST(Scene, PixelProbesShowRobotsObjectsAndWalls) {
  const auto p = testing::scenarioFromText(kScenario);
  const Timeline timeline(p, run(p));
  const Scene scene(p, 640, 360);
  const Image start = draw(p, timeline.afterEvents(0), 640, 360);
  ASSERT_EQ(start.width, 640);
  const Rgb robot = pixel(start, centreOf(p, scene, "p5"));
  EXPECT_EQ(robot.r, robot.g) << "robots are gray";
  EXPECT_GT(robot.r, 100);
  EXPECT_LT(robot.r, 200);
  const Rgb floor = pixel(start, centreOf(p, scene, "p2"));
  EXPECT_GT(floor.b, 150) << "an object on the floor is blue";
  EXPECT_LT(floor.r, 100);
  const Rgb wall = pixel(start, scene.pixelOf(3.5, 1.5));  // centre of the wall at row 0, col 3
  EXPECT_LT(wall.r + wall.g + wall.b, 3 * 100) << "walls are dark";
  const Image carried = draw(p, timeline.afterEvents(2), 640, 360);
  const Rgb held = pixel(carried, centreOf(p, scene, "p2"));
  EXPECT_GT(held.r, 150) << "a carried object is red";
  EXPECT_LT(held.b, 100);
}

TEST(Scene, TheSameStateDrawsTheSamePixelsOnEveryBackend) {
  const auto p = testing::scenarioFromText(kScenario);
  const Timeline timeline(p, run(p));
  const Image a = draw(p, timeline.at(1.3), 320, 200);
  const Image b = draw(p, timeline.at(1.3), 320, 200);
  EXPECT_EQ(a.rgb, b.rgb);
  std::string why;
  if (!createGlContext(8, 8, GlBackend::Egl, &why))
    GTEST_SKIP() << "no EGL display here (" << why
                 << "); to run it, install Mesa's EGL (apt-get install libegl-mesa0)";
  const Image egl = draw(p, timeline.at(1.3), 320, 200, defaultSceneDef(), GlBackend::Egl);
  EXPECT_EQ(egl.rgb, a.rgb) << "both are Mesa's rasterizer, anti-aliasing included: no tolerance";
}

TEST(Scene, RestoringOnlyWhatBodiesCoveredGivesTheSameFrames) {
  const auto p = testing::scenarioFromText(kScenario);
  const Timeline timeline(p, run(p));
  const std::vector<double> times{0.0, 0.4, 1.0, 1.3, 2.2, 2.9, 6.0};
  std::vector<Image> fresh;  // each drawn anew, in its own context
  for (double t : times) fresh.push_back(draw(p, timeline.at(t), 400, 240));
  auto ctx = createGlContext(400, 240, GlBackend::Auto);  // one context is current at a time
  ASSERT_TRUE(ctx);
  Scene scene(p, 400, 240);
  for (std::size_t k = 0; k < times.size(); ++k) {
    scene.drawFrame(*ctx, timeline.at(times[k]));
    Image incremental;
    ctx->read(incremental);
    EXPECT_EQ(incremental.rgb, fresh[k].rgb) << "t = " << times[k];
  }
}

// Four robots crossing a small grid with their paths, 10 s trails (nudged off the cell
// centres, so some segments are at an angle) and the legend: each frame drawn over the last
// one is the frame drawn anew.
TEST(Scene, FrameByFrameWithPathsAndTrailsIsTheSameAsDrawingAnew) {
  const auto p = testing::scenarioFromText(R"yaml(
map: {grid: "......\n.#..#.\n......\n......"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p24)"}
  - {name: r2, start: p24, spec: "F in(o2, p1)"}
  - {name: r3, start: p6, spec: "F at(p19)"}
  - {name: r4, start: p19, spec: "F at(p6)"}
objects:
  - {name: o1, start: p3}
  - {name: o2, start: p22}
)yaml");
  const Timeline timeline(p, core::coord::planDecentralized(p).events);
  const RunNotes notes(p, timeline.events(), timeline.eventTimes());
  Trails trails(p.robots.size(), 10.0, 0.4);
  SceneDef def;
  def.trailSeconds = 10.0;
  std::vector<SceneState> states;
  for (double t = 0.0; t <= timeline.duration() + 0.5; t += 0.3) {
    SceneState s = timeline.at(t);
    for (std::size_t r = 0; r < s.robotAt.size(); ++r)
      s.robotAt[r] += Eigen::Vector2d(0.03 * std::sin(3 * t + r), 0.02 * std::cos(2 * t));
    notes.annotate(s, states.empty() ? nullptr : &states.back());
    trails.add(s);
    trails.fill(s);
    states.push_back(s);
  }
  ASSERT_GT(states.size(), 20u);
  std::vector<Image> fresh;  // each drawn anew, in its own context
  for (const SceneState& s : states) fresh.push_back(draw(p, s, 480, 270, def));
  auto ctx = createGlContext(480, 270, GlBackend::Auto);
  ASSERT_TRUE(ctx);
  Scene scene(p, 480, 270, def);
  for (std::size_t k = 0; k < states.size(); ++k) {
    scene.drawFrame(*ctx, states[k]);
    Image incremental;
    ctx->read(incremental);
    ASSERT_EQ(incremental.rgb, fresh[k].rgb) << "t = " << states[k].time;
  }
}

TEST(Scene, FrameByFrameDrawingIsTheSameOnOSMesaAndEgl) {
  const auto p = testing::scenarioFromText(kScenario);
  const Timeline timeline(p, run(p));
  std::string why;
  if (!createGlContext(8, 8, GlBackend::Egl, &why))
    GTEST_SKIP() << "no EGL display here (" << why
                 << "); to run it, install Mesa's EGL (apt-get install libegl-mesa0)";
  auto frames = [&](GlBackend b) {
    auto ctx = createGlContext(400, 240, b);
    EXPECT_TRUE(ctx);
    std::vector<std::vector<std::uint8_t>> out;
    if (!ctx) return out;
    Scene scene(p, 400, 240);
    for (double t = 0.0; t < 4.0; t += 0.25) {
      scene.drawFrame(*ctx, timeline.at(t));
      Image img;
      ctx->read(img);
      out.push_back(img.rgb);
    }
    return out;
  };
  const auto osmesa = frames(GlBackend::OSMesa);
  const auto egl = frames(GlBackend::Egl);
  ASSERT_EQ(osmesa.size(), egl.size());
  for (std::size_t k = 0; k < osmesa.size(); ++k)
    EXPECT_EQ(osmesa[k], egl[k]) << "frame " << k << ": no tolerance, the same rasterizer";
}

TEST(Timeline, RobotsGlideAndPicksKeepTheirOrder) {
  const auto p = testing::scenarioFromText(kScenario);
  TimelineDef def;
  def.moveSeconds = 1.0;
  def.handleSeconds = 0.5;
  const Timeline t(p, run(p), def);
  EXPECT_DOUBLE_EQ(t.duration(), 3.0);  // move 1 + pick 0.5 + move 1 + drop 0.5
  const SceneState mid = t.at(0.5);
  EXPECT_DOUBLE_EQ(mid.robotAt[0].x(), 1.0) << "halfway from p1 (x 0.5) to p2 (x 1.5)";
  EXPECT_EQ(mid.holder[0], -1);
  const SceneState holding = t.at(2.0);
  EXPECT_EQ(holding.holder[0], 0);
  EXPECT_DOUBLE_EQ(holding.objectAt[0].x(), holding.robotAt[0].x()) << "carried along";
  const SceneState end = t.at(10.0);
  EXPECT_EQ(end.holder[0], -1);
  EXPECT_EQ(end.robotSatisfied[0], 1);
  EXPECT_EQ(end.cost, 4.0);
}

TEST(SampledMotion, InterpolatesRecordedPosesAndFollowsTheEventsTimes) {
  const auto p = testing::scenarioFromText(kScenario);
  const auto events = run(p);
  Scene scene(p, 64, 64);
  SceneState a = scene.initialState(), b = a, c = a;
  a.time = 0.0;
  b.time = 1.0;
  b.robotAt[0] = {1.5, 1.5};  // r1 reached p2
  c.time = 2.0;
  c.robotAt[0] = {1.5, 1.5};
  c.holder[0] = 0;  // and holds o1
  c.objectAt[0] = {1.5, 1.5};
  const SampledMotion m(p, {a, b, c}, events, {1.0, 2.0, 3.0, 3.5});
  EXPECT_DOUBLE_EQ(m.at(0.5).robotAt[0].x(), 1.0) << "halfway between the two keyframes";
  EXPECT_EQ(m.at(1.5).holder[0], -1) << "holders change at keyframes, not in between";
  EXPECT_EQ(m.at(2.0).holder[0], 0);
  EXPECT_EQ(m.at(2.5).cost, 2.0) << "a move and a pick done";
  EXPECT_EQ(m.at(3.4).robotSatisfied[0], 0);
  EXPECT_EQ(m.at(3.5).robotSatisfied[0], 1) << "r1's delivery takes effect at 3.5 s";
  EXPECT_DOUBLE_EQ(m.duration(), 3.5);
}

TEST(RenderRun, OddSizesAndFiguresWork) {
  const auto p = testing::scenarioFromText(kScenario);
  RenderDef def;
  def.width = 333;
  def.height = 201;
  def.fps = 4;
  def.figures = true;
  def.outDir = scratch("lockstep-render-odd");
  const RenderReport rep = renderRun(p, run(p), def);
  ASSERT_TRUE(rep.ok) << rep.error;
  EXPECT_EQ(rep.frames, 17u);  // (3 s + 1 s) * 4 fps, both ends included
  EXPECT_EQ(rep.figures, 5u);  // the start and after each of the 4 events
  EXPECT_TRUE(std::filesystem::exists(def.outDir / "frames" / "frame-00016.png"));
  EXPECT_TRUE(std::filesystem::exists(def.outDir / "figures" / "contact-sheet.png"));
  if (findOnPath("ffmpeg").empty())
    GTEST_SKIP() << "no ffmpeg on PATH; to run it, install ffmpeg (apt-get install ffmpeg)";
  def.video = def.outDir / "odd.mp4";
  def.figures = false;
  const RenderReport v = renderRun(p, run(p), def);
  ASSERT_TRUE(v.ok) << v.error;
  EXPECT_GT(std::filesystem::file_size(*def.video), 0u) << "padded to even size for yuv420p";
}

TEST(RenderRun, TheSameScenarioRendersIdenticalFramesTwice) {
  const auto p = testing::scenarioFromText(kScenario);
  RenderDef def;
  def.width = 160;
  def.height = 96;
  def.fps = 5;
  def.outDir = scratch("lockstep-render-twice-a");
  ASSERT_TRUE(renderRun(p, run(p), def).ok);
  const auto first = def.outDir;
  def.outDir = scratch("lockstep-render-twice-b");
  ASSERT_TRUE(renderRun(p, run(p), def).ok);
  std::size_t compared = 0;
  for (const auto& e : std::filesystem::directory_iterator(first / "frames")) {
    std::ifstream a(e.path(), std::ios::binary),
        b(def.outDir / "frames" / e.path().filename(), std::ios::binary);
    const std::string ba((std::istreambuf_iterator<char>(a)), {});
    const std::string bb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_EQ(ba, bb) << e.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 21u);  // (3 s + 1 s) * 5 fps, both ends included
}

TEST(RenderRun, AMissingFfmpegIsAClearErrorAndPngsStillWork) {
  const auto p = testing::scenarioFromText(kScenario);
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", "/nonexistent", 1);
  RenderDef def;
  def.width = 64;
  def.height = 48;
  def.fps = 2;
  def.outDir = scratch("lockstep-render-noffmpeg");
  def.video = def.outDir / "x.mp4";
  const RenderReport bad = renderRun(p, run(p), def);
  def.video.reset();
  const RenderReport good = renderRun(p, run(p), def);
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_FALSE(bad.ok);
  EXPECT_NE(bad.error.find("ffmpeg is not installed"), std::string::npos) << bad.error;
  ASSERT_TRUE(good.ok) << good.error;
  EXPECT_TRUE(std::filesystem::exists(def.outDir / "frames" / "frame-00000.png"));
}

}  // namespace
}  // namespace lockstep::render
