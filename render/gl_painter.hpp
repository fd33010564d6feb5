#pragma once

#include <memory>
#include <utility>

#include "render/draw_list.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

class GlBatch;

/// Box (pixels) that contains every pixel `op` touches, anti-aliasing and halo included.
PixelRect boundsOf(const DrawOp& op);

/// Painting `op` only inside some rectangles of whole pixels gives exactly its pixels there
/// (its quads are axis-aligned: every shape but lines at an angle).
bool clipsExactly(const DrawOp& op);

/// Paints draw lists with OpenGL into the current context. Edges are anti-aliased by coverage:
/// each shape is one quad whose fragment shader computes how much of the pixel the shape
/// covers (a box filter one pixel wide), which both Mesa back-ends rasterize identically. Each
/// text is one quad of its own image (halo and glyphs composed once from the font atlas and
/// kept while it is used).
class GlPainter {
 public:
  GlPainter();
  ~GlPainter();
  GlPainter(const GlPainter&) = delete;
  GlPainter& operator=(const GlPainter&) = delete;

  /// Sets a viewport of `width` x `height` pixels (y down in the painter's coordinates) with
  /// blending on.
  static void begin(int width, int height);
  /// Paints every shape of `list` in order; with `only`, the shapes i where only[i] != 0,
  /// those where only[i] == 2 only inside the rectangles `clip` (they must clip exactly).
  void paint(const DrawList& list, const std::vector<std::uint8_t>* only = nullptr,
             const std::vector<PixelRect>* clip = nullptr);
  /// Forgets the shaders, buffers and text images (call when the current context is new).
  void reset();

 private:
  struct Sprites;
  void prepare();  // makes the shaders, the vertex buffer and the sprite atlas once
  void paintText(const DrawOp& op);
  std::unique_ptr<GlBatch> batch_;     // the quads of a paint call, kept from frame to frame
  std::unique_ptr<Sprites> sprites_;   // the texts' images
  unsigned program_ = 0, buffer_ = 0;  // 0: not made in the current context
};

}  // namespace lockstep::render
