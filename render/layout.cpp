#include "render/layout.hpp"

#include <algorithm>
#include <cmath>

#include "render/legend.hpp"

namespace lockstep::render {
namespace {

constexpr int kMargin = 4;  // pixels around the map

int even(double v) {
  return 2 * static_cast<int>(std::ceil(v / 2.0));
}

double fitScale(const core::Box& v, int w, int h) {
  return std::max(1e-9, std::min((w - 2.0 * kMargin) / (v.maxX - v.minX),
                                 (h - 2.0 * kMargin) / (v.maxY - v.minY)));
}

}  // namespace

core::Box viewOf(const core::Workspace& ws, bool crop) {
  const core::Box all = ws.bounds();
  if (!crop || ws.regionCount() == 0) return all;
  core::Box b{all.maxX, all.maxY, all.minX, all.minY};
  const double h = ws.cellSize() / 2;
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    const Eigen::Vector2d c = ws.centre(core::RegionId::fromIndex(i));
    b.minX = std::min(b.minX, c.x() - h);
    b.maxX = std::max(b.maxX, c.x() + h);
    b.minY = std::min(b.minY, c.y() - h);
    b.maxY = std::max(b.maxY, c.y() + h);
  }
  return b;
}

int textPxFor(int w, int h) {
  return std::clamp(static_cast<int>(std::lround(std::max(w, h * 16 / 9) / 85.0)), 10, 24);
}

Layout layoutFrame(const core::Problem& problem, int width, int height, const SceneDef& def) {
  Layout L;
  L.view = viewOf(problem.workspace, def.crop);
  L.fontPx = textPxFor(width, height);
  L.map = {0, 0, width, height};
  if (def.header) {
    const LegendMetrics c = legendMetrics(problem, L.fontPx);
    const int n = static_cast<int>(problem.robots.size());
    const int headerH = 2 * c.row + c.pad;
    // Beside: one column as wide as needed, between 22% and 36% of the frame.
    const int besideW = std::clamp(c.natural(), width * 22 / 100, width * 36 / 100);
    const double sBeside = fitScale(L.view, width - besideW, height);
    // Below: as many columns as fit, rows up to 35% of the frame.
    const int colW = std::min(width - 2 * c.pad, std::max(c.natural(), 18 * L.fontPx));
    const int cols = std::max(1, (width - c.pad) / std::max(1, colW));
    const int rowsNeeded = (n + cols - 1) / cols;
    const int belowH =
        std::min(height * 35 / 100, headerH + std::max(1, rowsNeeded) * c.row + c.pad);
    const double sBelow = fitScale(L.view, width, height - belowH);
    L.legendBeside = sBeside >= sBelow;
    if (L.legendBeside) {
      L.map = {0, 0, width - besideW, height};
      L.legend = {width - besideW, 0, width, height};
      L.legendColumns = 1;
      L.legendRows = std::max(0, (height - headerH - c.pad) / std::max(1, c.row));
    } else {
      L.map = {0, 0, width, height - belowH};
      L.legend = {0, height - belowH, width, height};
      L.legendColumns = cols;
      L.legendRows = std::max(0, (belowH - headerH - c.pad) / std::max(1, c.row));
    }
  }
  const double vw = L.view.maxX - L.view.minX, vh = L.view.maxY - L.view.minY;
  L.scale = fitScale(L.view, L.map.x1 - L.map.x0, L.map.y1 - L.map.y0);
  L.offsetX = L.map.x0 + ((L.map.x1 - L.map.x0) - L.scale * vw) / 2.0;
  L.offsetY = L.map.y0 + ((L.map.y1 - L.map.y0) - L.scale * vh) / 2.0;
  return L;
}

std::pair<int, int> autoFrameSize(const core::Problem& problem, const SceneDef& def) {
  int w = 1280, h = 720;
  Layout L = layoutFrame(problem, w, h, def);
  if (L.scale * problem.workspace.cellSize() < 10.0) {
    w = 1920;
    h = 1080;
    L = layoutFrame(problem, w, h, def);
  }
  // Trim what the map leaves empty, keeping room for the legend.
  const double vw = L.view.maxX - L.view.minX, vh = L.view.maxY - L.view.minY;
  const int mapW = static_cast<int>(std::ceil(L.scale * vw)) + 2 * kMargin;
  const int mapH = static_cast<int>(std::ceil(L.scale * vh)) + 2 * kMargin;
  if (!def.header) return {std::max(even(mapW), 64), std::max(even(mapH), 64)};
  const LegendMetrics c = legendMetrics(problem, L.fontPx);
  const int n = static_cast<int>(problem.robots.size());
  if (L.legendBeside) {
    const int legendH = (n + 2) * c.row + 2 * c.pad;
    w = even(std::max(mapW + (L.legend.x1 - L.legend.x0), w / 2));
    h = even(std::clamp(std::max(mapH, legendH), h / 3, h));
  } else {
    h = even(std::max(mapH + (L.legend.y1 - L.legend.y0), h / 3));
  }
  return {w, h};
}

}  // namespace lockstep::render
