#pragma once

#include <map>
#include <memory>
#include <utility>

#include "render/draw_list.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

class GlBatch;
struct FontFace;

/// Box (pixels) that contains every pixel `op` touches, anti-aliasing and halo included.
PixelRect boundsOf(const DrawOp& op);

/// Paints draw lists with OpenGL 1.x into the current context. Edges are anti-aliased by
/// coverage: each shape's outline is drawn as a one-pixel ramp of opacity (a box filter of the
/// shape), which both Mesa back-ends rasterize identically. Text comes from the font atlas.
class GlPainter {
 public:
  GlPainter();
  ~GlPainter();
  GlPainter(const GlPainter&) = delete;
  GlPainter& operator=(const GlPainter&) = delete;

  /// Sets a pixel projection (y down) of `width` x `height` with blending on.
  static void begin(int width, int height);
  /// Paints every shape of `list` in order; with `only`, the shapes i where only[i] != 0.
  void paint(const DrawList& list, const std::vector<std::uint8_t>* only = nullptr);
  /// Forgets the font textures (call when the current context is new).
  void reset();

 private:
  struct FaceTexture {
    unsigned id;
    double w, h;  // texels
    int glowRow;  // first row of the halo glyphs
  };
  const FaceTexture& texture(const FontFace& face);
  void paintText(const DrawOp& op, GlBatch& batch);
  std::map<int, FaceTexture> textures_;  // font px -> its atlas
  std::unique_ptr<GlBatch> batch_;       // its vertex buffer, kept from frame to frame
};

}  // namespace lockstep::render
