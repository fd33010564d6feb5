#pragma once

#include <cstdint>
#include <vector>

#include "render/draw_list.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

/// How to turn the last frame into the next one when both are the same background with shapes
/// painted over it: which pixels to put back (from the background) and which shapes to paint
/// again. Shapes in both frames, in the same order, that touch no changed pixel are left as
/// they are; every shape painted again is painted only inside what is put back (whole when it
/// lies inside, else cut to it, which the painter does exactly for shapes that clipsExactly),
/// so no shape is painted twice over itself. The result is the same pixels as painting the
/// next frame anew.
struct FrameUpdate {
  std::vector<PixelRect> restore;  ///< rectangles of 16-pixel tiles, not overlapping
  /// Per shape of the next frame: 0 leave it, 1 paint it (it lies inside `restore`), 2 paint
  /// it only inside `restore` (GlPainter::paint's `clip`).
  std::vector<std::uint8_t> redraw;
};

/// The update from shapes `before` (boxes `beforeBoxes`, as boundsOf gives them) to `now`
/// (`nowBoxes`), in a frame of `width` x `height` pixels.
FrameUpdate planFrameUpdate(const std::vector<DrawOp>& before,
                            const std::vector<PixelRect>& beforeBoxes,
                            const std::vector<DrawOp>& now, const std::vector<PixelRect>& nowBoxes,
                            int width, int height);

/// `list` with each line cut into one line per segment: the same pixels (segments are painted
/// one by one), finer boxes.
DrawList splitLines(const DrawList& list);

}  // namespace lockstep::render
