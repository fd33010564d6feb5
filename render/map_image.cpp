#include "render/map_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <stb_image_write.h>

#include "render/font.hpp"
#include "render/image_ops.hpp"
#include "render/labels.hpp"
#include "render/layout.hpp"

namespace lockstep::render {
namespace {

void fill(Image& img, int x0, int y0, int x1, int y1, std::uint8_t v) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width);
  y1 = std::min(y1, img.height);
  for (int y = y0; y < y1; ++y)
    std::memset(img.rgb.data() + (static_cast<std::size_t>(y) * img.width + x0) * 3, v,
                static_cast<std::size_t>(std::max(0, x1 - x0)) * 3);
}

}  // namespace

Image drawMap(const core::Workspace& ws, const MapImageDef& def) {
  int px = def.cellPixels;
  if (px <= 0) px = std::clamp(1600 / std::max({ws.rows(), ws.cols(), 1}), 8, 48);
  Image img;
  img.width = ws.cols() * px;
  img.height = ws.rows() * px;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 60);  // walls
  const bool lines = px >= 6;
  for (std::size_t i = 0; i < ws.regionCount(); ++i) {
    const core::Cell c = ws.cellOf(core::RegionId::fromIndex(i));
    const int x0 = c.col * px, y0 = c.row * px;
    fill(img, x0, y0, x0 + px, y0 + px, lines ? 205 : 245);
    if (lines) fill(img, x0 + 1, y0 + 1, x0 + px, y0 + px, 245);
  }
  if (def.labels && Font::system()) {
    // The frames' labelling rules (render/labels.hpp) on a layout of the whole image.
    Layout L;
    L.map = {0, 0, img.width, img.height};
    L.scale = px / ws.cellSize();
    L.view = {0, 0, ws.cols() * ws.cellSize(), ws.rows() * ws.cellSize()};
    L.fontPx = textPxFor(img.width, img.height);
    const double top = L.view.maxY;
    DrawList labels;
    std::vector<PixelRect> named;
    PlainLabels plain;
    regionLabels(
        ws, L,
        [&](const Eigen::Vector2d& w) {
          return Eigen::Vector2d(w.x() * L.scale, (top - w.y()) * L.scale);
        },
        labels, named, plain,
        [](std::size_t) {
          return Rgba{245, 245, 245, 255};
        });
    for (const DrawOp& op : labels.ops())
      if (op.kind == DrawOp::Kind::Text)
        drawText(img, static_cast<int>(std::lround(op.x0)), static_cast<int>(std::lround(op.y0)),
                 Font::system()->face(op.fontPx), op.text, op.colour, op.halo);
  }
  return img;
}

bool writePng(const std::filesystem::path& file, const Image& image, bool fast) {
  stbi_write_png_compression_level = fast ? 1 : 6;
  stbi_write_force_png_filter = fast ? 0 : -1;
  return stbi_write_png(file.string().c_str(), image.width, image.height, 3, image.rgb.data(),
                        image.width * 3) != 0;
}

}  // namespace lockstep::render
