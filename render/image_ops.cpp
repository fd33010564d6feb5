#include "render/image_ops.hpp"

#include <algorithm>
#include <cmath>

namespace lockstep::render {
namespace {

// For each output index, the source indices it covers with their weights (summing to 1).
struct Span {
  int first = 0;
  std::vector<double> weights;
};

std::vector<Span> spans(int from, int to) {
  std::vector<Span> out(static_cast<std::size_t>(to));
  const double ratio = static_cast<double>(from) / to;
  for (int i = 0; i < to; ++i) {
    const double a = i * ratio, b = (i + 1) * ratio;
    Span& s = out[static_cast<std::size_t>(i)];
    s.first = static_cast<int>(std::floor(a));
    for (int k = s.first; k < from && k < b; ++k)
      s.weights.push_back((std::min<double>(k + 1, b) - std::max<double>(k, a)) / ratio);
  }
  return out;
}

}  // namespace

Image downscaleArea(const Image& src, int w, int h) {
  Image out;
  out.width = w;
  out.height = h;
  out.rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  const std::vector<Span> xs = spans(src.width, w), ys = spans(src.height, h);
  std::vector<double> row(static_cast<std::size_t>(w) * 3);
  for (int y = 0; y < h; ++y) {
    std::fill(row.begin(), row.end(), 0.0);
    const Span& sy = ys[static_cast<std::size_t>(y)];
    for (std::size_t j = 0; j < sy.weights.size(); ++j) {
      const std::uint8_t* line =
          src.rgb.data() + static_cast<std::size_t>(sy.first + static_cast<int>(j)) * src.width * 3;
      for (int x = 0; x < w; ++x) {
        const Span& sx = xs[static_cast<std::size_t>(x)];
        for (std::size_t i = 0; i < sx.weights.size(); ++i) {
          const std::uint8_t* p =
              line + static_cast<std::size_t>(sx.first + static_cast<int>(i)) * 3;
          const double wgt = sx.weights[i] * sy.weights[j];
          for (int c = 0; c < 3; ++c) row[static_cast<std::size_t>(x) * 3 + c] += wgt * p[c];
        }
      }
    }
    for (int k = 0; k < w * 3; ++k)
      out.rgb[static_cast<std::size_t>(y) * w * 3 + k] = static_cast<std::uint8_t>(
          std::clamp(std::lround(row[static_cast<std::size_t>(k)]), 0L, 255L));
  }
  return out;
}

void paste(const Image& src, Image& dst, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int dx = x0 + x;
      if (dx < 0 || dx >= dst.width) continue;
      std::copy_n(src.rgb.data() + (static_cast<std::size_t>(y) * src.width + x) * 3, 3,
                  dst.rgb.data() + (static_cast<std::size_t>(dy) * dst.width + dx) * 3);
    }
  }
}

void drawText(Image& img, int x, int y, const FontFace& face, const std::string& text, Rgba c,
              Rgba halo) {
  const std::u32string codes = decodeUtf8(text);
  const std::vector<int> xs = face.layout(codes);
  const int base = y + face.ascent;
  for (int pass = halo.a > 0 ? 0 : 1; pass < 2; ++pass) {
    const Rgba col = pass == 0 ? halo : c;
    const std::vector<std::uint8_t>& cover = pass == 0 ? face.glow : face.ink;
    const int src[3] = {col.r, col.g, col.b};
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const Glyph& g = face.glyph(codes[i]);
      if (codes[i] == U' ') continue;
      for (int gy = 0; gy < g.h; ++gy)
        for (int gx = 0; gx < g.w; ++gx) {
          const int px = x + xs[i] + g.dx + gx, py = base + g.dy + gy;
          if (px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
          const int a =
              cover[static_cast<std::size_t>(g.ay + gy) * face.atlasW + g.ax + gx] * col.a / 255;
          if (a == 0) continue;
          std::uint8_t* d = img.rgb.data() + (static_cast<std::size_t>(py) * img.width + px) * 3;
          for (int k = 0; k < 3; ++k)
            d[k] = static_cast<std::uint8_t>((src[k] * a + d[k] * (255 - a) + 127) / 255);
        }
    }
  }
}

}  // namespace lockstep::render
