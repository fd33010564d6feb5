#include "render/map_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <stb_image_write.h>

#include "render/easy_font.hpp"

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

// Text from stb_easy_font quads at integer scale `s`, top-left at (x, y).
void text(Image& img, int x, int y, int s, const std::string& t, std::uint8_t v) {
  std::vector<char> buf(t.size() * 64 * 16 + 64);  // at most 16 quads of 64 bytes per glyph
  std::string copy = t;
  const int quads =
      stb_easy_font_print(0, 0, copy.data(), nullptr, buf.data(), static_cast<int>(buf.size()));
  struct Vertex {
    float x, y, z;
    unsigned char c[4];
  };
  const auto* vs = reinterpret_cast<const Vertex*>(buf.data());
  for (int q = 0; q < quads; ++q) {
    const Vertex* a = vs + 4 * q;
    float minX = a[0].x, maxX = a[0].x, minY = a[0].y, maxY = a[0].y;
    for (int k = 1; k < 4; ++k) {
      minX = std::min(minX, a[k].x);
      maxX = std::max(maxX, a[k].x);
      minY = std::min(minY, a[k].y);
      maxY = std::max(maxY, a[k].y);
    }
    auto px = [&](float f) { return static_cast<int>(std::lround(f * static_cast<float>(s))); };
    fill(img, x + px(minX), y + px(minY), x + px(maxX), y + px(maxY), v);
  }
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
  if (def.labels) {
    // One text size for the whole map, chosen so that the longest default name takes at most
    // 70% of a cell, and at most twice the font's size; longer aliases fall back to size 1.
    std::string widest = "p" + std::to_string(static_cast<long long>(ws.rows()) * ws.cols());
    const int scale = std::clamp(
        std::min(px * 7 / 10 / std::max(stb_easy_font_width(widest.data()), 1), (px - 4) / 8), 1,
        2);
    for (std::size_t i = 0; i < ws.regionCount(); ++i) {
      const core::RegionId r = core::RegionId::fromIndex(i);
      std::string name = ws.regionName(r);
      const int w = stb_easy_font_width(name.data());
      int s = scale;
      if (w * s > px - 3) s = 1;
      if (w * s > px - 3 || 7 * s > px - 3) continue;  // does not fit: leave the cell plain
      const core::Cell c = ws.cellOf(r);
      text(img, c.col * px + (px - w * s) / 2, c.row * px + (px - 7 * s) / 2, s, name, 70);
    }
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
