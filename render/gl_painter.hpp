#pragma once

#include <map>
#include <utility>

#include "render/draw_list.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

/// Box (pixels) that contains every pixel `op` touches, anti-aliasing and halo included.
PixelRect boundsOf(const DrawOp& op);

/// Paints draw lists with OpenGL 1.x into the current context. Edges are anti-aliased by
/// coverage: each shape's outline is drawn as a one-pixel ramp of opacity (a box filter of the
/// shape), which both Mesa back-ends rasterize identically. Text comes from the font atlas.
class GlPainter {
 public:
  GlPainter() = default;
  ~GlPainter();
  GlPainter(const GlPainter&) = delete;
  GlPainter& operator=(const GlPainter&) = delete;

  /// Sets a pixel projection (y down) of `width` x `height` with blending on.
  static void begin(int width, int height);
  /// Paints every shape of `list` in order.
  void paint(const DrawList& list);
  /// Forgets the font textures (call when the current context is new).
  void reset();

 private:
  void paintText(const DrawOp& op);
  std::map<int, std::pair<unsigned, unsigned>> textures_;  // font px -> (ink, halo) textures
};

}  // namespace lockstep::render
