#pragma once

#include <string>

#include "render/draw_list.hpp"
#include "render/font.hpp"
#include "render/map_image.hpp"

namespace lockstep::render {

/// `src` resized to `w` x `h` by area averaging: each output pixel is the mean of the source
/// area it covers (partial pixels weighted), so thin lines fade instead of vanishing.
Image downscaleArea(const Image& src, int w, int h);

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped.
void paste(const Image& src, Image& dst, int x, int y);

/// Text in `face` blended into `img` with its line's top-left corner at (x, y), over a halo of
/// colour `halo` (none when its alpha is 0), as GlPainter draws it.
void drawText(Image& img, int x, int y, const FontFace& face, const std::string& text, Rgba c,
              Rgba halo = {255, 255, 255, 0});

}  // namespace lockstep::render
