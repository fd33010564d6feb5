#include "render/scene.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/easy_font.hpp"

namespace lockstep::render {
namespace {

constexpr int kMargin = 4;    // pixels around the map
constexpr int kGlyphH = 7;    // stb_easy_font glyph height at scale 1 (pixels)
constexpr int kTextBox = 10;  // height that also holds descenders, at scale 1 (pixels)

void rgb(int r, int g, int b) {
  glColor3ub(static_cast<GLubyte>(r), static_cast<GLubyte>(g), static_cast<GLubyte>(b));
}

void rect(double x0, double y0, double x1, double y1) {
  glBegin(GL_QUADS);
  glVertex2d(x0, y0);
  glVertex2d(x1, y0);
  glVertex2d(x1, y1);
  glVertex2d(x0, y1);
  glEnd();
}

void disc(double cx, double cy, double r) {
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(cx, cy);
  constexpr int kSegments = 20;
  for (int k = 0; k <= kSegments; ++k) {
    const double a = 2.0 * M_PI * k / kSegments;
    glVertex2d(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  glEnd();
}

// Width in pixels of `text` at scale 1.
int textWidth(const std::string& text) {
  std::string copy = text;
  return stb_easy_font_width(copy.data());
}

// Text with its top-left corner at (x, y) pixels, glyphs `scale` times their size.
void drawText(double x, double y, double scale, const std::string& text) {
  static std::vector<char> buffer;
  buffer.resize(text.size() * 16 * 64 + 64);  // at most 16 quads of 64 bytes per glyph
  std::string copy = text;
  const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer.data(),
                                        static_cast<int>(buffer.size()));
  glPushMatrix();
  glTranslated(x, y, 0);
  glScaled(scale, scale, 1);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, buffer.data());
  glDrawArrays(GL_QUADS, 0, quads * 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
}

void pixelProjection(int w, int h) {
  glViewport(0, 0, w, h);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, w, h, 0, -1, 1);  // pixels, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
}

}  // namespace

Scene::Scene(const core::Problem& problem, int width, int height, const SceneDef& def)
    : problem_(&problem), width_(width), height_(height), def_(def) {
  headerPx_ = def.header ? std::min(height / 4, 2 * kGlyphH + 8) : 0;
  const core::Box b = problem.workspace.bounds();
  const double aw = std::max(1, width - 2 * kMargin);
  const double ah = std::max(1, height - headerPx_ - 2 * kMargin);
  scale_ = std::min(aw / (b.maxX - b.minX), ah / (b.maxY - b.minY));
  offsetX_ = kMargin + (aw - scale_ * (b.maxX - b.minX)) / 2.0;
  offsetY_ = headerPx_ + kMargin + (ah - scale_ * (b.maxY - b.minY)) / 2.0;
  target_.assign(problem.workspace.regionCount(), 0);
  const core::ltl::FormulaStore& store = problem.formulas;
  for (const auto& r : problem.robots)
    for (core::ltl::AtomId a : store.atomsOf(r.spec)) {
      const core::ltl::Atom& atom = store.atomInfo(a);
      if (atom.region.valid()) target_[atom.region.index()] = 1;
    }
}

std::pair<int, int> Scene::pixelOf(double x, double y) const {
  const core::Box b = problem_->workspace.bounds();
  return {static_cast<int>(std::floor(offsetX_ + (x - b.minX) * scale_)),
          static_cast<int>(std::floor(offsetY_ + (b.maxY - y) * scale_))};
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

void Scene::drawBackground() const {
  pixelProjection(width_, height_);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const core::Workspace& ws = problem_->workspace;
  const core::Box b = ws.bounds();
  const double cell = ws.cellSize() * scale_;
  auto px = [&](double x) { return offsetX_ + (x - b.minX) * scale_; };
  auto py = [&](double y) { return offsetY_ + (b.maxY - y) * scale_; };
  // Walls: the whole map dark, free cells drawn over it.
  rgb(60, 60, 60);
  rect(px(b.minX), py(b.maxY), px(b.maxX), py(b.minY));
  const double line = cell >= 6 ? 1.0 : 0.0;  // grid lines where cells are big enough
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    const Eigen::Vector2d centre = ws.centre(core::RegionId::fromIndex(i));
    const double cx = centre.x(), cy = centre.y();
    const double x0 = px(cx) - cell / 2, y0 = py(cy) - cell / 2;
    if (target_[i])
      rgb(255, 236, 170);
    else
      rgb(238, 238, 238);
    rect(x0 + line, y0 + line, x0 + cell, y0 + cell);
    if (line > 0) {
      rgb(190, 190, 190);
      rect(x0, y0, x0 + cell, y0 + line);
      rect(x0, y0, x0 + line, y0 + cell);
    }
  }
  if (def_.labels) {
    rgb(110, 110, 110);
    for (std::size_t i = 0; i < ws.regionCount(); ++i) {
      const core::RegionId r = core::RegionId::fromIndex(i);
      const std::string name = ws.regionName(r);
      const double scale = cell >= 48 ? 2.0 : 1.0;
      if (textWidth(name) * scale + 3 > cell || kGlyphH * scale + 3 > cell / 2) continue;
      const Eigen::Vector2d centre = ws.centre(r);
      const double cx = centre.x(), cy = centre.y();
      drawText(px(cx) - cell / 2 + 2, py(cy) - cell / 2 + 2, scale, name);
    }
  }
}

void Scene::drawFrame(GlContext& ctx, const SceneState& state) {
  if (!haveBackground_) {
    drawBackground();
    ctx.saveFrame();
    haveBackground_ = true;
  } else {
    ctx.restoreRects(covered_);
  }
  covered_.clear();
  drawBodies(state, &covered_);
}

void Scene::drawBodies(const SceneState& s, std::vector<PixelRect>* covered) const {
  // Every drawing below reports a box around what it draws (one pixel of slack).
  auto cover = [&](double x0, double y0, double x1, double y1) {
    if (covered)
      covered->push_back({static_cast<int>(std::floor(x0)) - 1,
                          static_cast<int>(std::floor(y0)) - 1, static_cast<int>(std::ceil(x1)) + 1,
                          static_cast<int>(std::ceil(y1)) + 1});
  };
  pixelProjection(width_, height_);
  const core::PhysicsParams& ph = problem_->physics;
  const double cell = problem_->workspace.cellSize() * scale_;
  const double side = std::max(5.0, 2.4 * ph.robotRadius * scale_);
  const double objR = std::max(2.5, ph.objectRadius * scale_);
  const bool names = cell >= 20;
  for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
    if (!s.robotPresent[r]) continue;
    const auto [x, y] = pixelOf(s.robotAt[r].x(), s.robotAt[r].y());
    const double cx = x + 0.5, cy = y + 0.5;
    cover(cx - side / 2 - 1, cy - side / 2 - 1, cx + side / 2 + 1, cy + side / 2 + 1);
    rgb(40, 40, 40);
    rect(cx - side / 2 - 1, cy - side / 2 - 1, cx + side / 2 + 1, cy + side / 2 + 1);
    rgb(150, 150, 150);
    rect(cx - side / 2, cy - side / 2, cx + side / 2, cy + side / 2);
    if (names) {
      const std::string& n = problem_->robots[r].name;
      const double ts = cell >= 80 ? 2.0 : 1.0;
      rgb(0, 0, 0);
      drawText(cx - textWidth(n) * ts / 2.0, cy + side / 2 + 3, ts, n);  // below the square
      cover(cx - textWidth(n) * ts / 2.0, cy + side / 2 + 3, cx + textWidth(n) * ts / 2.0,
            cy + side / 2 + 3 + kTextBox * ts);
    }
  }
  // Objects on the floor over the robots, so one waiting to be picked stays visible.
  rgb(30, 70, 230);
  for (std::size_t o = 0; o < s.objectAt.size(); ++o) {
    if (s.holder[o] >= 0) continue;
    const auto [x, y] = pixelOf(s.objectAt[o].x(), s.objectAt[o].y());
    disc(x + 0.5, y + 0.5, objR);
    cover(x + 0.5 - objR, y + 0.5 - objR, x + 0.5 + objR, y + 0.5 + objR);
  }
  rgb(220, 30, 30);
  for (std::size_t o = 0; o < s.objectAt.size(); ++o) {
    if (s.holder[o] < 0) continue;
    const auto [x, y] = pixelOf(s.objectAt[o].x(), s.objectAt[o].y());
    disc(x + 0.5, y + 0.5, objR);
    cover(x + 0.5 - objR, y + 0.5 - objR, x + 0.5 + objR, y + 0.5 + objR);
  }
  if (def_.header) {
    rgb(255, 255, 255);
    rect(0, 0, width_, headerPx_);
    cover(0, 0, width_, headerPx_);
    char head[64];
    std::snprintf(head, sizeof head, "t %.1f s   cost %g  ", s.time, s.cost);
    std::string text = head;
    for (std::size_t r = 0; r < s.robotAt.size(); ++r) {
      if (!s.robotPresent[r]) continue;
      text += "  " + problem_->robots[r].name + (s.robotSatisfied[r] ? " done" : " ...");
    }
    const double scale = textWidth(text) * 2 + 8 <= width_ ? 2.0 : 1.0;
    rgb(0, 0, 0);
    drawText(4, (headerPx_ - kGlyphH * scale) / 2, scale, text);
  }
}

}  // namespace lockstep::render
