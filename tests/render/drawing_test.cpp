// What the frames show: text, anti-aliasing, bodies true to the physics, objects apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "maps/scenario_loader.hpp"
#include "render/font.hpp"
#include "render/gl_context.hpp"
#include "render/gl_painter.hpp"
#include "render/run_notes.hpp"
#include "render/sampled_motion.hpp"
#include "render/scene.hpp"
#include "render/timeline.hpp"
#include "tests/render/render_probe.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::render {
namespace {

using core::RobotId;
using probe::draw;
using probe::pixel;
using probe::Rgb;

// A named region (dock), two robots, two objects lying in one cell (p7).
constexpr const char* kScenario = R"yaml(
map:
  grid: "......\n..#...\n......"
  names: {dock: [0, 0]}
robots:
  - {name: r1, start: p3, spec: "F in(o1, dock)"}
  - {name: r2, start: p12, spec: "F at(p18)"}
objects:
  - {name: o1, start: p7}
  - {name: o2, start: p7}
)yaml";

int ink(Rgb c) {
  return 765 - (c.r + c.g + c.b);
}

PixelRect textBox(const DrawOp& op) {
  const FontFace& f = Font::system()->face(op.fontPx);
  const int x = static_cast<int>(std::lround(op.x0)), y = static_cast<int>(std::lround(op.y0));
  return {x, y, x + f.width(op.text), y + f.lineHeight};
}

bool meet(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

TEST(Text, LabelsAreRasterizedWhereTheyArePlacedAndNeverOnEachOther) {
  ASSERT_TRUE(Font::system()) << "DejaVu Sans (fonts-dejavu-core) is a test dependency";
  const auto p = testing::scenarioFromText(kScenario);
  const Scene scene(p, 640, 360);
  const SceneState s = scene.initialState();
  const Image withText = draw(p, s, 640, 360);
  SceneDef bare;
  bare.labels = false;
  bare.header = false;
  std::vector<PixelRect> boxes;
  std::vector<std::string> texts;
  DrawList all = scene.background();
  all.append(scene.bodies(s));
  for (const DrawOp& op : all.ops())
    if (op.kind == DrawOp::Kind::Text && !op.text.empty()) {
      boxes.push_back(textBox(op));
      texts.push_back(op.text);
    }
  ASSERT_NE(std::find(texts.begin(), texts.end(), "dock"), texts.end()) << "the named region";
  ASSERT_NE(std::find(texts.begin(), texts.end(), "r1"), texts.end());
  ASSERT_NE(std::find(texts.begin(), texts.end(), "o2"), texts.end());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    // Ink: some pixel of the box is much darker than the lightest one around it.
    int darkest = 0;
    for (int y = boxes[i].y0; y < boxes[i].y1; ++y)
      for (int x = boxes[i].x0; x < boxes[i].x1; ++x)
        darkest = std::max(darkest, ink(pixel(withText, x, y)));
    EXPECT_GT(darkest, 250) << "no ink for '" << texts[i] << "'";
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(meet(boxes[i], boxes[j])) << "'" << texts[i] << "' on '" << texts[j] << "'";
  }
}

// maps/library/mixed.yaml after r2 dropped o1 in p2: o1 lies just below r2, where r2's name
// would go first. Objects on the floor are drawn after the robots' names, so a name placed
// there was hidden under the object's disc.
TEST(Text, NoRobotsNameIsHiddenUnderAnObjectLyingNextToIt) {
  ASSERT_TRUE(Font::system()) << "DejaVu Sans (fonts-dejavu-core) is a test dependency";
  const core::Problem p = maps::loadScenario(testing::libraryFile("mixed.yaml"), {.fullLtl = true});
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{640, 360}}) {
    const Scene scene(p, w, h);
    SceneState s = scene.initialState();
    const Eigen::Vector2d p2 = p.workspace.centre(*p.workspace.findRegion("p2"));
    s.robotAt[1] = p2;
    s.objectAt[0] = p2 + Eigen::Vector2d(0.09, -0.28) * p.workspace.cellSize();
    const Image img = draw(p, s, w, h);
    const DrawList bodies = scene.bodies(s);
    int names = 0;
    for (const DrawOp& op : bodies.ops()) {
      if (op.kind != DrawOp::Kind::Text || (op.text != "r1" && op.text != "r2")) continue;
      ++names;
      const PixelRect box = textBox(op);
      int darkest = 0, disc = 0;
      for (int y = std::max(box.y0, 0); y < std::min(box.y1, h); ++y)
        for (int x = std::max(box.x0, 0); x < std::min(box.x1, w); ++x) {
          const Rgb c = pixel(img, x, y);
          darkest = std::max(darkest, ink(c));
          // The fill of an object on the floor (30, 70, 230).
          disc += std::abs(c.r - 30) <= 8 && std::abs(c.g - 70) <= 8 && std::abs(c.b - 230) <= 8;
        }
      EXPECT_GT(darkest, 250) << w << "x" << h << ": no ink for '" << op.text << "'";
      EXPECT_EQ(disc, 0) << w << "x" << h << ": '" << op.text << "' under o1's disc";
    }
    EXPECT_EQ(names, 2) << w << "x" << h << ": both robots are named";
  }
}

TEST(Drawing, DiscEdgesAreAntiAliased) {
  const auto p = testing::scenarioFromText(kScenario);
  SceneDef def;
  def.labels = false;
  def.header = false;
  const Scene scene(p, 640, 360, def);
  const Image img = draw(p, scene.initialState(), 640, 360, def);
  // Along the row through r1's centre, from the centre outwards: body, ring, edge, floor.
  const Eigen::Vector2d c = p.workspace.centre(*p.workspace.findRegion("p3"));
  const auto [cx, cy] = scene.pixelOf(c.x(), c.y());
  const double rb = p.physics.robotRadius * scene.layout().scale;
  const Rgb ring = pixel(img, cx + static_cast<int>(rb) - 2, cy);
  const Rgb floor = pixel(img, cx + static_cast<int>(rb) + 3, cy);
  ASSERT_FALSE(ring == floor);
  int between = 0;
  for (int dy = -static_cast<int>(rb) - 2; dy <= static_cast<int>(rb) + 2; ++dy)
    for (int dx = -static_cast<int>(rb) - 2; dx <= static_cast<int>(rb) + 2; ++dx) {
      const Rgb v = pixel(img, cx + dx, cy + dy);
      auto inside = [](int a, int lo, int hi) {
        return a > std::min(lo, hi) && a < std::max(lo, hi);
      };
      between += inside(v.r, ring.r, floor.r) && inside(v.b, ring.b, floor.b) && !(v == ring);
    }
  EXPECT_GT(between, 8) << "blended colours along the disc's edge";
}

// Frames of more different texts than the painter's atlas of text images holds (it is emptied
// while a frame is painted), painted by one painter, are the same as each painted anew.
TEST(Text, TextsBeyondWhatTheAtlasHoldsDrawTheSameAsInAFreshPainter) {
  const int w = 2560, h = 1440;
  auto ctx = createGlContext(w, h, GlBackend::Auto);
  ASSERT_TRUE(ctx);
  auto frame = [&](GlPainter& painter, int k) {
    DrawList list;
    list.rect(0, 0, w, h, {255, 255, 255, 255});
    for (int y = 0; y + 30 <= h; y += 30)
      for (int x = 0; x + 64 <= w; x += 64)
        list.text(x + 2, y + 2, 20, "t" + std::to_string(k * 10000 + x / 64 * 100 + y / 30),
                  {20, 50, 170, 255}, {255, 255, 255, 235});
    GlPainter::begin(w, h);
    painter.paint(list);
    Image img;
    ctx->read(img);
    return img;
  };
  GlPainter kept;
  for (int k = 0; k < 3; ++k) {  // 1,920 texts a frame, about 1,600 fit in the atlas
    const Image a = frame(kept, k);
    GlPainter fresh;
    const Image b = frame(fresh, k);
    ASSERT_EQ(a.rgb, b.rgb) << "frame " << k;
  }
}

// A line of text wider than the atlas is drawn to its end.
TEST(Text, ALineWiderThanTheAtlasIsDrawnWhole) {
  const int w = 3000, h = 60;
  auto ctx = createGlContext(w, h, GlBackend::Auto);
  ASSERT_TRUE(ctx);
  DrawList list;
  list.rect(0, 0, w, h, {255, 255, 255, 255});
  list.text(4, 4, 40, std::string(70, 'W'), {0, 0, 0, 255}, {255, 255, 255, 235});
  const int textW = Font::system()->face(40).width(std::string(70, 'W'));
  ASSERT_GT(textW, 2100);
  ASSERT_LT(textW, w - 8);
  GlPainter painter;
  GlPainter::begin(w, h);
  painter.paint(list);
  Image img;
  ctx->read(img);
  // Every stretch of 40 columns along the line has ink (each holds part of a W).
  for (int x0 = 4; x0 + 40 <= 4 + textW; x0 += 40) {
    int darkest = 0;
    for (int x = x0; x < x0 + 40; ++x)
      for (int y = 0; y < h; ++y) darkest = std::max(darkest, ink(pixel(img, x, y)));
    EXPECT_GT(darkest, 600) << "no ink at columns " << x0 << "..";
  }
}

TEST(Drawing, NoRobotIsDrawnLargerThanItsBody) {
  const auto p = testing::scenarioFromText(kScenario);
  SceneDef def;
  def.labels = false;
  def.header = false;
  for (const auto& [w, h] : {std::pair{640, 360}, std::pair{1280, 720}, std::pair{160, 90}}) {
    const Scene scene(p, w, h, def);
    SceneState s = scene.initialState();
    std::fill(s.robotPresent.begin(), s.robotPresent.end(), 0);
    const Image empty = draw(p, s, w, h, def);
    s.robotPresent[0] = 1;
    const Image one = draw(p, s, w, h, def);
    const auto [cx, cy] = scene.pixelOf(s.robotAt[0].x(), s.robotAt[0].y());
    const double rb = p.physics.robotRadius * scene.layout().scale;
    int changed = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (pixel(empty, x, y) == pixel(one, x, y)) continue;
        ++changed;
        // Pixel centres within the body's disc, plus the half pixel of the edge's ramp.
        EXPECT_LE(std::hypot(x + 0.5 - (cx + 0.5), y + 0.5 - (cy + 0.5)), rb + 1.5)
            << w << "x" << h << " at " << x << "," << y;
      }
    EXPECT_GT(changed, 0) << "the robot is drawn at " << w << "x" << h;
  }
}

TEST(Drawing, TwoObjectsInOneCellAreDrawnApart) {
  const auto p = testing::scenarioFromText(kScenario);
  SceneDef def;
  def.labels = false;
  const Scene scene(p, 640, 360, def);
  const SceneState s = scene.initialState();
  std::vector<std::pair<double, double>> discs;
  const DrawList bodies = scene.bodies(s);
  for (const DrawOp& op : bodies.ops())
    if (op.kind == DrawOp::Kind::Disc && op.colour.r == 30 && op.colour.g == 70 &&
        op.colour.b == 230)
      discs.push_back({op.x0, op.y0});
  ASSERT_EQ(discs.size(), 2u);
  const double objR = p.physics.objectRadius * scene.layout().scale;
  EXPECT_GE(std::hypot(discs[0].first - discs[1].first, discs[0].second - discs[1].second),
            2 * objR)
      << "side by side, not on top of each other";
  const Image img = draw(p, s, 640, 360, def);
  for (const auto& [x, y] : discs) {
    const Rgb c = pixel(img, static_cast<int>(x), static_cast<int>(y));
    EXPECT_GT(c.b, 150);
    EXPECT_LT(c.r, 100);
  }
}

TEST(Drawing, LegendPathsAndTrailsDrawTheSameOnEveryBackend) {
  const auto p = testing::scenarioFromText(kScenario);
  const RobotId r1 = RobotId::fromIndex(0);
  auto R = [&](const char* n) { return *p.workspace.findRegion(n); };
  const std::vector<core::Event> events{{r1, core::ActionKind::Move, R("p3"), R("p4"), {}},
                                        {r1, core::ActionKind::Move, R("p4"), R("p10"), {}},
                                        {r1, core::ActionKind::Move, R("p10"), R("p16"), {}}};
  const Timeline timeline(p, events);
  const RunNotes notes(p, timeline.events(), timeline.eventTimes());
  SceneState s = timeline.at(1.5);
  notes.annotate(s, nullptr);
  s.robotTrail = {{p.workspace.centre(R("p3"))}, {}};
  EXPECT_EQ(s.robotStatus[0], "moving");
  EXPECT_EQ(s.robotPath[0].size(), 2u) << "p10 and p16 are still ahead";
  const Image a = draw(p, s, 480, 270);
  std::string why;
  if (!createGlContext(8, 8, GlBackend::Egl, &why))
    GTEST_SKIP() << "no EGL display here (" << why
                 << "); to run it, install Mesa's EGL (apt-get install libegl-mesa0)";
  const Image egl = draw(p, s, 480, 270, defaultSceneDef(), GlBackend::Egl);
  const Image osmesa = draw(p, s, 480, 270, defaultSceneDef(), GlBackend::OSMesa);
  EXPECT_EQ(egl.rgb, osmesa.rgb) << "the same rasterizer: identical, no tolerance";
  EXPECT_EQ(a.rgb, osmesa.rgb);
}

TEST(Figures, StepZeroIsTheInitialStateEvenWhenAnEventTakesEffectAtZero) {
  const auto p = testing::scenarioFromText(kScenario);
  const Scene scene(p, 64, 64);
  SceneState k0 = scene.initialState();
  k0.robotAt[0] = p.workspace.centre(*p.workspace.findRegion("p4"));  // sample 0 shows it done
  // An event that takes effect at t = 0: r1's first move.
  const std::vector<core::Event> moves{{RobotId::fromIndex(0),
                                        core::ActionKind::Move,
                                        p.robots[0].start,
                                        *p.workspace.findRegion("p4"),
                                        {}}};
  SceneState k1 = k0;
  k1.time = 1.0;
  const SampledMotion m(p, {k0, k1}, moves, {0.0});
  const SceneState first = m.afterEvents(0);
  const SceneState initial = scene.initialState();
  EXPECT_EQ(first.robotAt, initial.robotAt);
  EXPECT_EQ(first.objectAt, initial.objectAt);
  EXPECT_EQ(first.cost, 0.0) << "the move at t = 0 is not done yet in step 0";
  EXPECT_EQ(m.afterEvents(1).cost, 1.0);
}

}  // namespace
}  // namespace lockstep::render
