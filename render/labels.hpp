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

/// Region names: named regions (aliases) first, each centred at the top of its cell or above
/// or below it; the default `p123` names only inside cells large enough. No two overlap; the
/// rectangles taken are added to `taken`.
void regionLabels(const core::Workspace& ws, const Layout& layout,
                  const std::function<Eigen::Vector2d(const Eigen::Vector2d&)>& toPixel,
                  DrawList& out, std::vector<PixelRect>& taken);

}  // namespace lockstep::render
