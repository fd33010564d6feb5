#pragma once

#include <string>

#include "render/draw_list.hpp"

namespace lockstep::render {

/// The shapes of `list` as SVG elements (text as <text>, in Font::family()), no document.
std::string svgElements(const DrawList& list);

/// A standalone SVG document of `width` x `height` pixels showing `list`.
std::string svgDocument(const DrawList& list, int width, int height);

}  // namespace lockstep::render
