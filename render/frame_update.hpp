#pragma once

#include <cstdint>
#include <vector>

#include "render/draw_list.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

/// How to turn the last frame into the next one when both are the same background with shapes
/// painted over it: which pixels to put back (from the background) and which shapes to paint
/// again. Shapes in both frames, in the same order, that touch no changed pixel are left as
/// they are; every shape painted again lies inside what is put back, so no shape is painted
/// twice over itself. The result is the same pixels as painting the next frame anew.
struct FrameUpdate {
  std::vector<PixelRect> restore;    ///< runs of 16-pixel tiles, not overlapping
  std::vector<std::uint8_t> redraw;  ///< per shape of the next frame: paint it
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
