#include "render/scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "render/font.hpp"
#include "render/frame_update.hpp"
#include "render/keep_out_regions.hpp"
#include "render/labels.hpp"
#include "render/legend.hpp"

namespace lockstep::render {
namespace {

constexpr Rgba kWall{60, 60, 60, 255};
constexpr Rgba kFloor{238, 238, 238, 255};
constexpr Rgba kGoalFloor{255, 243, 205, 255};
constexpr Rgba kGrid{200, 200, 200, 255};
constexpr Rgba kBody{150, 150, 150, 255};
constexpr Rgba kOnFloor{30, 70, 230, 255};
constexpr Rgba kCarried{220, 30, 30, 255};
constexpr Rgba kHalo{255, 255, 255, 235};

// Okabe and Ito's colour-blind-safe palette, blue and vermillion last (objects are blue/red).
constexpr Rgba kPalette[] = {{230, 159, 0, 255},   {86, 180, 233, 255}, {0, 158, 115, 255},
                             {204, 121, 167, 255}, {240, 228, 66, 255}, {0, 114, 178, 255},
                             {213, 94, 0, 255},    {0, 0, 0, 255}};
// The same hues dark enough for text on a light floor.
constexpr Rgba kPaletteInk[] = {{170, 105, 0, 255},  {20, 120, 180, 255}, {0, 120, 85, 255},
                                {165, 70, 125, 255}, {135, 120, 0, 255},  {0, 90, 150, 255},
                                {180, 70, 0, 255},   {0, 0, 0, 255}};

// The pixels of a disc of radius `r` at `c`, as the labels avoid them.
PixelRect bodyBox(const Eigen::Vector2d& c, double r) {
  return {static_cast<int>(c.x() - r), static_cast<int>(c.y() - r), static_cast<int>(c.x() + r) + 1,
          static_cast<int>(c.y() + r) + 1};
}

Rgba withAlpha(Rgba c, int a) {
  c.a = static_cast<std::uint8_t>(a);
  return c;
}

}  // namespace

Rgba Scene::robotColour(std::size_t r) {
  return kPalette[r % std::size(kPalette)];
}

Scene::Scene(const core::Problem& problem, int width, int height, const SceneDef& def)
    : problem_(&problem), width_(width), height_(height), def_(def) {
  layout_ = layoutFrame(problem, width, height, def);
  goals_.assign(problem.workspace.regionCount(), {});
  const core::ltl::FormulaStore& store = problem.formulas;
  for (std::size_t r = 0; r < problem.robots.size(); ++r)
    for (core::ltl::AtomId a : store.atomsOf(problem.robots[r].spec)) {
      const core::ltl::Atom& atom = store.atomInfo(a);
      if (!atom.region.valid()) continue;
      auto& g = goals_[atom.region.index()];
      if (std::find(g.begin(), g.end(), r) == g.end()) g.push_back(r);
    }
  // A region a robot must keep out of is hatched, not marked as its goal.
  keepOut_ = keepOutRegions(problem);
  for (std::size_t i = 0; i < keepOut_.size(); ++i)
    for (std::size_t r : keepOut_[i]) std::erase(goals_[i], r);
  buildBackground();
}

Eigen::Vector2d Scene::px(const Eigen::Vector2d& w) const {
  return {layout_.offsetX + (w.x() - layout_.view.minX) * layout_.scale,
          layout_.offsetY + (layout_.view.maxY - w.y()) * layout_.scale};
}

std::pair<int, int> Scene::pixelOf(double x, double y) const {
  const Eigen::Vector2d p = px({x, y});
  return {static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y()))};
}

SceneState Scene::initialState() const {
  SceneState s;
  for (const auto& r : problem_->robots) {
    s.robotAt.push_back(problem_->workspace.centre(r.start));
    s.robotPresent.push_back(r.initiallyPresent ? 1 : 0);
    s.robotSatisfied.push_back(0);
  }
  for (const auto& o : problem_->objects) {
    s.objectAt.push_back(problem_->workspace.centre(o.start));
    s.holder.push_back(-1);
  }
  return s;
}

void Scene::buildBackground() {
  DrawList& bg = background_;
  const core::Workspace& ws = problem_->workspace;
  const core::Box v = layout_.view;
  const double cell = ws.cellSize() * layout_.scale;
  bg.rect(0, 0, width_, height_, {255, 255, 255, 255});
  const Eigen::Vector2d tl = px({v.minX, v.maxY}), br = px({v.maxX, v.minY});
  bg.rect(tl.x(), tl.y(), br.x(), br.y(), kWall);
  const double line = cell >= 6 ? 1.0 : 0.0;  // grid lines where cells are big enough
  const double s = ws.cellSize();
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    // Corners from the cell's row and column, so neighbours share their rounded edges.
    const core::Cell c = ws.cellOf(core::RegionId::fromIndex(i));
    const Eigen::Vector2d a = px({c.col * s, (ws.rows() - c.row) * s});
    const Eigen::Vector2d b = px({(c.col + 1) * s, (ws.rows() - 1 - c.row) * s});
    const double x0 = std::round(a.x()), y0 = std::round(a.y());
    const double x1 = std::round(b.x()), y1 = std::round(b.y());
    if (line > 0) bg.rect(x0, y0, x1, y1, kGrid);
    bg.rect(x0 + line, y0 + line, x1, y1, goals_[i].empty() ? kFloor : kGoalFloor);
  }
  hatchKeepOut(bg);
  // Goal marks: a frame per robot naming the region, nested, in the robot's colour.
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    if (goals_[i].empty()) continue;
    const Eigen::Vector2d c = px(ws.centre(core::RegionId::fromIndex(i)));
    const double x0 = c.x() - cell / 2 + line, y0 = c.y() - cell / 2 + line;
    const double x1 = c.x() + cell / 2, y1 = c.y() + cell / 2;
    if (cell < 10) {
      const double h = std::max(1.0, cell * 0.3);
      bg.rect(c.x() - h, c.y() - h, c.x() + h, c.y() + h, robotColour(goals_[i][0]));
      continue;
    }
    const double lw = std::clamp(std::round(cell / 16), 1.0, 3.0);
    for (std::size_t k = 0; k < goals_[i].size() && k < 3; ++k) {
      const double in = 1 + static_cast<double>(k) * (lw + 1);
      const Rgba col = robotColour(goals_[i][k]);
      bg.rect(x0 + in, y0 + in, x1 - in, y0 + in + lw, col);
      bg.rect(x0 + in, y1 - in - lw, x1 - in, y1 - in, col);
      bg.rect(x0 + in, y0 + in, x0 + in + lw, y1 - in, col);
      bg.rect(x1 - in - lw, y0 + in, x1 - in, y1 - in, col);
    }
  }
  if (def_.labels)
    regionLabels(
        ws, layout_, [this](const Eigen::Vector2d& w) { return px(w); }, bg, staticLabels_,
        plainLabels_,
        [this](std::size_t i) {
          return goals_[i].empty() ? kFloor : Rgba{0, 0, 0, 0};
        });
  if (def_.header) legendBackground(*problem_, layout_, bg);
}

// Keep-out regions: diagonal stripes (lower left to upper right) in the colours of the robots
// kept out, over a light tint, clipped to the cell.
void Scene::hatchKeepOut(DrawList& bg) const {
  const core::Workspace& ws = problem_->workspace;
  const double cell = ws.cellSize() * layout_.scale;
  const double step = std::max(4.0, std::round(cell / 6));
  const double lw = std::clamp(cell / 18, 1.0, 3.0);
  for (std::size_t i = 0; i < keepOut_.size(); ++i) {
    const std::vector<std::size_t>& who = keepOut_[i];
    if (who.empty()) continue;
    const Eigen::Vector2d c = px(ws.centre(core::RegionId::fromIndex(i)));
    const double x0 = std::round(c.x() - cell / 2) + 1, y0 = std::round(c.y() - cell / 2) + 1;
    const double x1 = std::round(c.x() + cell / 2), y1 = std::round(c.y() + cell / 2);
    bg.rect(x0, y0, x1, y1, withAlpha(robotColour(who[0]), 40));
    std::size_t n = 0;
    for (double k = x0 + y0 + step / 2; k < x1 + y1; k += step, ++n) {
      // The line x + y = k inside the cell, inset by half the line width.
      const double ax = std::max(x0 + lw / 2, k - (y1 - lw / 2)),
                   bx = std::min(x1 - lw / 2, k - (y0 + lw / 2));
      if (bx <= ax) continue;
      const Rgba col = withAlpha(robotColour(who[n % who.size()]), 220);
      bg.polyline({static_cast<float>(ax), static_cast<float>(k - ax), static_cast<float>(bx),
                   static_cast<float>(k - bx)},
                  lw, col);
    }
  }
}

DrawList Scene::bodies(const SceneState& s) const {
  DrawList out = mapBodies(s);
  if (def_.header) legendBodies(*problem_, layout_, s, out);
  return out;
}

DrawList Scene::mapBodies(const SceneState& s) const {
  DrawList out;
  const double cell = problem_->workspace.cellSize() * layout_.scale;
  const double lw = std::clamp(cell / 14, 1.0, 2.5);
  auto line = [&](const Eigen::Vector2d* head, const std::vector<Eigen::Vector2d>& pts, Rgba c) {
    std::vector<float> xy;
    if (head) {
      const Eigen::Vector2d h = px(*head);
      xy = {static_cast<float>(h.x()), static_cast<float>(h.y())};
    }
    for (const Eigen::Vector2d& w : pts) {
      const Eigen::Vector2d p = px(w);
      const std::size_t n = xy.size();
      // A point in line with the two before it only lengthens the last segment.
      if (n >= 4) {
        const double ax = xy[n - 4], ay = xy[n - 3], bx = xy[n - 2], by = xy[n - 1];
        if (std::abs((bx - ax) * (p.y() - by) - (by - ay) * (p.x() - bx)) < 1e-3 &&
            (bx - ax) * (p.x() - bx) + (by - ay) * (p.y() - by) >= 0) {
          xy[n - 2] = static_cast<float>(p.x());
          xy[n - 1] = static_cast<float>(p.y());
          continue;
        }
      }
      xy.push_back(static_cast<float>(p.x()));
      xy.push_back(static_cast<float>(p.y()));
    }
    out.polyline(std::move(xy), lw, c);
  };
  for (std::size_t r = 0; r < s.robotTrail.size() && r < s.robotAt.size(); ++r)
    if (s.robotPresent[r]) line(&s.robotAt[r], s.robotTrail[r], withAlpha(robotColour(r), 90));
  for (std::size_t r = 0; r < s.robotPath.size() && r < s.robotAt.size(); ++r)
    if (s.robotPresent[r]) line(&s.robotAt[r], s.robotPath[r], withAlpha(robotColour(r), 170));
  std::vector<PixelRect> taken;  // labels placed this frame, and the robots' bodies
  const std::vector<Eigen::Vector2d> objectsAt = objectPixels(s);
  drawRobots(s, objectsAt, out, taken);
  drawObjects(s, objectsAt, out, taken);
  return out;
}

// Objects lying in one cell side by side, centred on the cell; carried ones where they are.
std::vector<Eigen::Vector2d> Scene::objectPixels(const SceneState& s) const {
  const core::Workspace& ws = problem_->workspace;
  const double cell = ws.cellSize() * layout_.scale;
  const double objR = problem_->physics.objectRadius * layout_.scale;
  std::map<std::pair<long, long>, std::vector<std::size_t>> byCell;
  for (std::size_t o = 0; o < s.objectAt.size(); ++o)
    if (s.holder[o] < 0)
      byCell[{std::lround(std::floor(s.objectAt[o].x() / ws.cellSize())),
              std::lround(std::floor(s.objectAt[o].y() / ws.cellSize()))}]
          .push_back(o);
  std::vector<Eigen::Vector2d> at(s.objectAt.size());
  for (const auto& [key, objs] : byCell) {
    if (objs.size() == 1) {
      at[objs[0]] = px(s.objectAt[objs[0]]);
      continue;
    }
    const Eigen::Vector2d c =
        px({(key.first + 0.5) * ws.cellSize(), (key.second + 0.5) * ws.cellSize()});
    const double k = static_cast<double>(objs.size());
    const double d = std::min(2 * objR + 2, cell * 0.9 / k);
    for (std::size_t i = 0; i < objs.size(); ++i)
      at[objs[i]] = {c.x() + (static_cast<double>(i) - (k - 1) / 2) * d, c.y()};
  }
  for (std::size_t o = 0; o < s.objectAt.size(); ++o)
    if (s.holder[o] >= 0) at[o] = px(s.objectAt[o]);
  return at;
}

void Scene::drawRobots(const SceneState& s, const std::vector<Eigen::Vector2d>& objectsAt,
                       DrawList& out, std::vector<PixelRect>& taken) const {
  const double cell = problem_->workspace.cellSize() * layout_.scale;
  const double rb = problem_->physics.robotRadius * layout_.scale;  // never more than the body
  const double rw = std::clamp(rb * 0.25, 1.0, 4.0);
  const Font* font = Font::system();
  // Names as large as the legend's text where cells leave room, smaller on dense maps.
  const double wanted = cell >= 20 ? layout_.fontPx * 0.85 : 0.0;
  const int labelPx = std::clamp(static_cast<int>(std::max({rb * 0.6, cell * 0.15, wanted})), 9,
                                 layout_.fontPx + 2);
  const bool names = def_.labels && font && cell >= 6;
  std::vector<Eigen::Vector2d> at(s.robotAt.size());
  // Every body is an obstacle for every label.
  for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
    if (!s.robotPresent[r]) continue;
    at[r] = px(s.robotAt[r]);
    taken.push_back(bodyBox(at[r], rb));
  }
  // Labels first: a robot's name may hide default region names (painted over with the floor
  // before the bodies), never a named region or another label. The objects on the floor are
  // drawn after the robots' names, so no name goes where one of them lies.
  DrawList labels;
  if (names) {
    const FontFace& f = font->face(labelPx);
    const double objR = problem_->physics.objectRadius * layout_.scale;
    std::vector<PixelRect> lying;
    for (std::size_t o = 0; o < objectsAt.size(); ++o)
      if (s.holder[o] < 0) lying.push_back(bodyBox(objectsAt[o], objR));
    for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
      if (!s.robotPresent[r]) continue;
      const std::string& n = problem_->robots[r].name;
      auto spot = placeLabel(at[r], rb + 1, f.width(n), f.lineHeight, layout_.map,
                             {&staticLabels_, &plainLabels_.rects, &lying}, taken);
      if (!spot) {
        spot = placeLabel(at[r], rb + 1, f.width(n), f.lineHeight, layout_.map,
                          {&staticLabels_, &lying}, taken);
        if (spot)
          for (std::size_t k = 0; k < plainLabels_.rects.size(); ++k) {
            const PixelRect& q = plainLabels_.rects[k];
            if (q.x0 < spot->x1 && spot->x0 < q.x1 && q.y0 < spot->y1 && spot->y0 < q.y1)
              out.rect(q.x0, q.y0, q.x1, q.y1, plainLabels_.under[k]);
          }
      }
      if (spot)
        labels.text(spot->x0, spot->y0, labelPx, n, kPaletteInk[r % std::size(kPaletteInk)], kHalo);
    }
  }
  for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
    if (!s.robotPresent[r]) continue;
    const double cx = at[r].x(), cy = at[r].y();
    out.disc(cx, cy, rb, robotColour(r));
    if (rb >= 4) {
      const double h = (rb - rw) * M_SQRT1_2;
      out.rect(cx - h, cy - h, cx + h, cy + h, kBody, true);
    }
  }
  out.append(labels);
}

void Scene::drawObjects(const SceneState& s, const std::vector<Eigen::Vector2d>& at, DrawList& out,
                        std::vector<PixelRect>& taken) const {
  const double cell = problem_->workspace.cellSize() * layout_.scale;
  const double objR = problem_->physics.objectRadius * layout_.scale;
  for (std::size_t o = 0; o < s.objectAt.size(); ++o)
    out.disc(at[o].x(), at[o].y(), objR, s.holder[o] >= 0 ? kCarried : kOnFloor);
  const Font* font = Font::system();
  if (!def_.labels || !font || cell < 24) return;
  const int labelPx =
      std::clamp(static_cast<int>(std::max(objR * 0.8, cell * 0.13)), 9, layout_.fontPx);
  const FontFace& f = font->face(labelPx);
  for (std::size_t o = 0; o < s.objectAt.size(); ++o) {
    const std::string& n = problem_->objects[o].name;
    const auto spot = placeLabel(at[o], objR + 1, f.width(n), f.lineHeight, layout_.map,
                                 {&staticLabels_, &plainLabels_.rects}, taken);
    if (spot)
      out.text(spot->x0, spot->y0, labelPx, n,
               s.holder[o] >= 0 ? Rgba{170, 20, 20, 255} : Rgba{20, 50, 170, 255}, kHalo);
  }
}

void Scene::drawBackground() const {
  painter_.reset();
  GlPainter::begin(width_, height_);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  painter_.paint(background_);
}

void Scene::drawBodies(const SceneState& state) const {
  GlPainter::begin(width_, height_);
  painter_.paint(bodies(state));
}

// Map and legend as one list of shapes, lines cut into segments; only the shapes that changed,
// and those that meet them, are painted again over their pixels put back (planFrameUpdate).
void Scene::drawFrame(GlContext& ctx, const SceneState& state) {
  DrawList now = splitLines(mapBodies(state));
  if (def_.header) legendBodies(*problem_, layout_, state, now);
  std::vector<PixelRect> boxes;
  boxes.reserve(now.ops().size());
  for (const DrawOp& op : now.ops()) boxes.push_back(boundsOf(op));
  if (!haveBackground_) {
    drawBackground();
    ctx.saveFrame();
    haveBackground_ = true;
    painter_.paint(now);
  } else {
    const FrameUpdate up =
        planFrameUpdate(last_.ops(), lastBoxes_, now.ops(), boxes, width_, height_);
    ctx.restoreRects(up.restore);
    GlPainter::begin(width_, height_);
    painter_.paint(now, &up.redraw, &up.restore);
  }
  last_ = std::move(now);
  lastBoxes_ = std::move(boxes);
}

}  // namespace lockstep::render
