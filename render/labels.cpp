#include "render/labels.hpp"

#include <algorithm>
#include <cmath>

#include "render/font.hpp"

namespace lockstep::render {
namespace {

bool meets(const PixelRect& a, const PixelRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

bool inside(const PixelRect& a, const PixelRect& area) {
  return a.x0 >= area.x0 && a.y0 >= area.y0 && a.x1 <= area.x1 && a.y1 <= area.y1;
}

bool isFree(const PixelRect& r, std::initializer_list<const std::vector<PixelRect>*> avoid) {
  for (const std::vector<PixelRect>* list : avoid)
    for (const PixelRect& o : *list)
      if (meets(r, o)) return false;
  return true;
}

}  // namespace

std::optional<PixelRect> placeLabel(const Eigen::Vector2d& c, double clearance, int w, int h,
                                    const PixelRect& area,
                                    std::initializer_list<const std::vector<PixelRect>*> avoid,
                                    std::vector<PixelRect>& taken) {
  const double cl = clearance;
  const double spots[8][2] = {{c.x() - w / 2.0, c.y() + cl},
                              {c.x() - w / 2.0, c.y() - cl - h},
                              {c.x() + cl, c.y() - h / 2.0},
                              {c.x() - cl - w, c.y() - h / 2.0},
                              {c.x() + cl * 0.7, c.y() + cl * 0.7},
                              {c.x() - cl * 0.7 - w, c.y() + cl * 0.7},
                              {c.x() + cl * 0.7, c.y() - cl * 0.7 - h},
                              {c.x() - cl * 0.7 - w, c.y() - cl * 0.7 - h}};
  PixelRect rects[8];
  PixelRect near{0, 0, 0, 0};  // every spot's pixels
  for (int k = 0; k < 8; ++k) {
    const int x = static_cast<int>(std::lround(spots[k][0]));
    const int y = static_cast<int>(std::lround(spots[k][1]));
    rects[k] = {x, y, x + w, y + h};
    near = k == 0 ? rects[k]
                  : PixelRect{std::min(near.x0, x), std::min(near.y0, y), std::max(near.x1, x + w),
                              std::max(near.y1, y + h)};
  }
  // Only the rectangles near the mark can meet a spot.
  thread_local std::vector<PixelRect> close;
  close.clear();
  for (const std::vector<PixelRect>* list : avoid)
    for (const PixelRect& o : *list)
      if (meets(near, o)) close.push_back(o);
  for (const PixelRect& o : taken)
    if (meets(near, o)) close.push_back(o);
  for (const PixelRect& r : rects) {
    if (!inside(r, area) || !isFree(r, {&close})) continue;
    taken.push_back(r);
    return r;
  }
  return std::nullopt;
}

void regionLabels(const core::Workspace& ws, const Layout& L,
                  const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& toPixel,
                  DrawList& out, std::vector<PixelRect>& taken, PlainLabels& plainOut,
                  const std::function<Rgba(std::size_t)>& floorUnder) {
  const Font* font = Font::system();
  if (!font) return;
  const double cell = ws.cellSize() * L.scale;
  const int namedPx =
      std::clamp(static_cast<int>(std::min(L.fontPx * 0.85, cell * 0.34)), 9, L.fontPx);
  const int plainPx = static_cast<int>(std::min(std::max(9.0, L.fontPx * 0.85), cell * 0.3));
  const FontFace& named = font->face(namedPx);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < ws.regionCount(); ++i) order.push_back(i);
  auto isNamed = [&](std::size_t i) {
    const core::RegionId r = core::RegionId::fromIndex(i);
    return ws.regionName(r) != ws.defaultName(ws.cellOf(r));
  };
  std::stable_partition(order.begin(), order.end(), isNamed);
  for (std::size_t i : order) {
    const core::RegionId r = core::RegionId::fromIndex(i);
    const std::string name = ws.regionName(r);
    const Eigen::Vector2d c = toPixel(ws.centre(r));
    const double top = c.y() - cell / 2;
    if (isNamed(i)) {
      const int w = named.width(name), h = named.lineHeight;
      const bool inCell = h <= cell * 0.45 && w <= cell * 2.2;
      const double ys[3] = {inCell ? top + 1 : top - h, top - h, c.y() + cell / 2};
      for (double y : ys) {
        const int x0 = static_cast<int>(std::lround(c.x() - w / 2.0));
        const PixelRect rect{x0, static_cast<int>(std::lround(y)), x0 + w,
                             static_cast<int>(std::lround(y)) + h};
        if (rect.x0 < L.map.x0 || rect.x1 > L.map.x1 || rect.y0 < L.map.y0 || rect.y1 > L.map.y1)
          continue;
        if (!isFree(rect, {&taken})) continue;
        out.text(rect.x0, rect.y0, namedPx, name, {50, 50, 50, 255}, {255, 255, 255, 220});
        taken.push_back(rect);
        break;
      }
      continue;
    }
    if (plainPx < 9) continue;
    const FontFace& plain = font->face(plainPx);
    const int w = plain.width(name), h = plain.lineHeight;
    if (w > cell - 4 || h > cell * 0.4) continue;
    // In the cell's top-left corner, clear of a body at the centre.
    const int x0 = static_cast<int>(std::lround(c.x() - cell / 2 + std::max(3.0, cell * 0.06)));
    const PixelRect rect{x0, static_cast<int>(std::lround(top + 1)), x0 + w,
                         static_cast<int>(std::lround(top + 1)) + h};
    if (!isFree(rect, {&taken, &plainOut.rects})) continue;
    out.text(rect.x0, rect.y0, plainPx, name, {125, 125, 125, 255});
    const Rgba under = floorUnder(i);
    if (under.a == 0) {
      taken.push_back(rect);
    } else {
      plainOut.rects.push_back(rect);
      plainOut.under.push_back(under);
    }
  }
}

}  // namespace lockstep::render
