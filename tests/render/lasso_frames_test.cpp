// Frames of full-LTL runs: keep-out regions hatched (GL frames and SVG figures from the same
// scene), the lap under way in the legend, the statuses of robots whose specs are not co-safe.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "maps/scenario_loader.hpp"
#include "render/keep_out_regions.hpp"
#include "render/run_notes.hpp"
#include "render/svg.hpp"
#include "tests/render/render_probe.hpp"

namespace lockstep::render {
namespace {

using probe::Rgb;

core::Problem fullLtl(const std::string& yaml) {
  return maps::loadScenarioFromString(yaml, "lasso.yaml", ".", {.fullLtl = true});
}

// r1 delivers o1 from p1 to p3 and never carries it through p2; r2 must stay in the top row.
constexpr const char* kKeepOut = R"yaml(
map: {grid: "...\n..."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p3) & G (carry(o1) -> !at(p2))"}
  - {name: r2, start: p3, spec: "G (at(p1) | at(p2) | at(p3)) & G F at(p1)"}
  - {name: r3, start: p6, spec: "F at(p5)"}
objects:
  - {name: o1, start: p1}
)yaml";

std::vector<std::size_t> keptOut(const core::Problem& p,
                                 const std::vector<std::vector<std::size_t>>& k, const char* r) {
  return k[p.workspace.findRegion(r)->index()];
}

TEST(KeepOutRegions, AreTheRegionsAnInvariantForbidsEntering) {
  const core::Problem p = fullLtl(kKeepOut);
  const auto k = keepOutRegions(p);
  using V = std::vector<std::size_t>;
  EXPECT_EQ(keptOut(p, k, "p2"), V{0}) << "r1, while it carries o1";
  EXPECT_EQ(keptOut(p, k, "p1"), V{}) << "r2 may be in the top row";
  EXPECT_EQ(keptOut(p, k, "p3"), V{});
  for (const char* bottom : {"p4", "p5", "p6"})
    EXPECT_EQ(keptOut(p, k, bottom), V{1}) << bottom << ": outside r2's invariant";
  // r3's co-safe spec has no invariant; neither has an eventuality (F at(p5) names p5).
}

TEST(KeepOutRegions, NoneForCoSafeSpecs) {
  const core::Problem p = fullLtl(probe::kDelivery);
  for (const auto& who : keepOutRegions(p)) EXPECT_TRUE(who.empty());
}

// How many pixels of the cell of `region` are close to `c`, inside the goal marks' frames (16
// pixels in from the cell's edges).
int pixelsNear(const Image& img, const Scene& scene, const core::Problem& p, const char* region,
               Rgba c) {
  const Eigen::Vector2d centre = p.workspace.centre(*p.workspace.findRegion(region));
  const double half = p.workspace.cellSize() / 2;
  const auto [x0, y0] = scene.pixelOf(centre.x() - half, centre.y() + half);
  const auto [x1, y1] = scene.pixelOf(centre.x() + half, centre.y() - half);
  int n = 0;
  for (int y = y0 + 16; y < y1 - 16; ++y)
    for (int x = x0 + 16; x < x1 - 16; ++x) {
      const Rgb q = probe::pixel(img, x, y);
      if (std::abs(q.r - c.r) + std::abs(q.g - c.g) + std::abs(q.b - c.b) < 60) ++n;
    }
  return n;
}

TEST(KeepOutHatching, KeepOutCellsAreStripedInTheRobotsColourOthersAreNot) {
  const core::Problem p = fullLtl(kKeepOut);
  const Scene scene(p, 1280, 720);
  SceneState s = scene.initialState();
  s.robotPresent.assign(p.robots.size(), 0);  // the floor alone
  const Image img = probe::draw(p, s, 1280, 720);
  const Rgba r1 = Scene::robotColour(0), r2 = Scene::robotColour(1);
  const int stripes = pixelsNear(img, scene, p, "p2", r1);
  EXPECT_GT(stripes, 200) << "p2 striped in r1's colour";
  EXPECT_GT(pixelsNear(img, scene, p, "p4", r2), 200) << "p4 striped in r2's colour";
  EXPECT_EQ(pixelsNear(img, scene, p, "p4", r1), 0);
  EXPECT_EQ(pixelsNear(img, scene, p, "p3", r2), 0) << "p3 is in r2's allowed row";
  // Hatched, not filled: most of the cell is not the stripes' colour.
  const Eigen::Vector2d c = p.workspace.centre(*p.workspace.findRegion("p2"));
  const double cellPx = p.workspace.cellSize() * scene.layout().scale;
  EXPECT_LT(stripes, static_cast<int>(0.6 * cellPx * cellPx)) << c.transpose();
}

TEST(KeepOutHatching, SvgFiguresHaveTheSameStripes) {
  const core::Problem p = fullLtl(kKeepOut);
  const Scene scene(p, 640, 360);
  const std::string svg = svgDocument(scene.background(), 640, 360);
  const Rgba r1 = Scene::robotColour(0);
  char colour[32];
  std::snprintf(colour, sizeof colour, "#%02x%02x%02x", r1.r, r1.g, r1.b);
  // Every stripe is a line in r1's colour (the same draw list as the GL frames).
  std::size_t lines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1))
    lines += svg.substr(at, svg.find('>', at) - at).find(colour) != std::string::npos;
  EXPECT_GE(lines, 5u) << svg.substr(0, 2000);
}

TEST(LassoNotes, TheLegendCountsTheLapsAndPatrollingRobotsHoldAtTheEnd) {
  const core::Problem p = fullLtl(R"yaml(
map: {grid: "..."}
robots:
  - {name: r1, start: p1, spec: "G F at(p1) & G F at(p3)"}
  - {name: r2, start: p3, spec: "F at(p2)"}
)yaml");
  auto R = [&](const char* n) { return *p.workspace.findRegion(n); };
  const core::RobotId r1 = core::RobotId::fromIndex(0), r2 = core::RobotId::fromIndex(1);
  // Prefix: r2 to p2. Two laps of r1's cycle p1 -> p2 -> p3 -> p2 -> p1.
  std::vector<core::Event> ev{{r2, core::ActionKind::Move, R("p3"), R("p2"), {}}};
  std::vector<std::uint32_t> laps{0};
  for (std::uint32_t lap = 1; lap <= 2; ++lap)
    for (auto [a, b] : {std::pair{"p1", "p2"}, {"p2", "p3"}, {"p3", "p2"}, {"p2", "p1"}}) {
      ev.push_back({r1, core::ActionKind::Move, R(a), R(b), {}});
      laps.push_back(lap);
    }
  std::vector<double> times;
  for (std::size_t k = 0; k < ev.size(); ++k) times.push_back(1.0 + static_cast<double>(k));
  const RunNotes notes(p, ev, times, laps, 2);
  auto at = [&](double t) {
    SceneState s;
    s.time = t;
    s.robotAt = {p.workspace.centre(R("p1")), p.workspace.centre(R("p2"))};
    s.robotPresent = {1, 1};
    s.robotSatisfied = {0, 1};
    SceneState before = s;
    before.robotAt[0] += Eigen::Vector2d(0.1, 0);  // r1 is moving
    notes.annotate(s, &before);
    return s;
  };
  const SceneState prefix = at(0.5), lap1 = at(2.5), lap2 = at(6.5), end = at(20.0);
  EXPECT_EQ(prefix.cycles, 2u);
  EXPECT_EQ(prefix.cycle, 0u) << "the prefix";
  EXPECT_EQ(lap1.cycle, 1u);
  EXPECT_EQ(lap2.cycle, 2u);
  EXPECT_EQ(end.cycle, 2u);
  EXPECT_EQ(lap1.robotStatus[0], "patrolling");
  EXPECT_EQ(lap1.robotSatisfied[0], 0) << "its laps are not over";
  EXPECT_EQ(end.robotStatus[0], "holds");
  EXPECT_EQ(end.robotSatisfied[0], 1);
  EXPECT_EQ(end.robotStatus[1], "done") << "a co-safe spec keeps its status";
  // A run that is not a lasso has no laps to show.
  const RunNotes plain(p, ev, times);
  SceneState s;
  s.time = 2.5;
  s.robotAt = {p.workspace.centre(R("p1")), p.workspace.centre(R("p2"))};
  s.robotPresent = {1, 1};
  s.robotSatisfied = {0, 1};
  plain.annotate(s, nullptr);
  EXPECT_EQ(s.cycles, 0u);
}

}  // namespace
}  // namespace lockstep::render
