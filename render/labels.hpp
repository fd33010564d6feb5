#pragma once

#include <functional>
#include <initializer_list>
#include <optional>
#include <vector>

#include "core/model/workspace.hpp"
#include "render/draw_list.hpp"
#include "render/layout.hpp"

namespace lockstep::render {

/// Where a `w` x `h` label (pixels) goes next to a mark at `centre` with radius `clearance`:
/// below, above, right, left, then the corners; the first spot inside `area` that meets none of
/// the rectangles in `avoid` or `taken`; the spot is added to `taken`.
std::optional<PixelRect> placeLabel(const Eigen::Vector2d& centre, double clearance, int w, int h,
                                    const PixelRect& area,
                                    std::initializer_list<const std::vector<PixelRect>*> avoid,
                                    std::vector<PixelRect>& taken);

/// Where the default region names were drawn, and the floor colour under each.
struct PlainLabels {
  std::vector<PixelRect> rects;
  std::vector<Rgba> under;
};

/// Region names: named regions (aliases) first, each centred at the top of its cell or above
/// or below it (rectangles added to `named`); the default `p123` names only inside cells large
/// enough (added to `plain` with `floorUnder(region index)`, or to `named` when that colour is
/// transparent: a cell with more than floor under its name). No two overlap.
void regionLabels(const core::Workspace& ws, const Layout& layout,
                  const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& toPixel,
                  DrawList& out, std::vector<PixelRect>& named, PlainLabels& plain,
                  const std::function<Rgba(std::size_t)>& floorUnder);

}  // namespace lockstep::render
