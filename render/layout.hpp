#pragma once

#include <utility>

#include "core/model/problem.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

/// How a scene is laid out.
struct SceneDef {
  bool labels = true;         ///< region, robot and object names, where they fit
  bool header = true;         ///< the legend panel (time, cost, robots' specs and statuses)
  bool crop = true;           ///< show only the bounding box of the free cells
  double trailSeconds = 0.0;  ///< length of the trails drawn behind robots (0: none)
};

/// Default layout: labels and legend on, map cropped to its free cells, no trails.
inline SceneDef defaultSceneDef() {
  return {};
}

/// Where the parts of a frame go.
struct Layout {
  PixelRect map;                        ///< the area the map is fitted into
  PixelRect legend;                     ///< the legend panel (empty without one)
  bool legendBeside = false;            ///< the legend is right of the map (else below it)
  core::Box view;                       ///< the part of the world shown (metres)
  double scale = 1.0;                   ///< pixels per metre
  double offsetX = 0.0, offsetY = 0.0;  ///< pixel of the view's top-left corner
  int fontPx = 12;                      ///< legend text size
  int legendColumns = 1;                ///< robot columns in the legend
  int legendRows = 0;                   ///< robot rows per column that fit
};

/// The legend's text size (pixels) in a `width` x `height` image; other text sizes follow it.
int textPxFor(int width, int height);

/// The bounding box of the free cells of `ws` (the whole map when `crop` is false).
core::Box viewOf(const core::Workspace& ws, bool crop);

/// Lays out a frame of `width` x `height`: the legend beside or below the map, whichever
/// leaves the map larger.
Layout layoutFrame(const core::Problem& problem, int width, int height, const SceneDef& def);

/// A frame size for `problem` (pixels, both even): 16:9 unless a frame shaped like the map
/// and its legend wastes less; wider (up to 1920) when cells would be under 10 pixels.
std::pair<int, int> autoFrameSize(const core::Problem& problem, const SceneDef& def);

}  // namespace lockstep::render
