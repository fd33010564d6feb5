#include "render/font.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <mutex>

#include <stb_truetype.h>

namespace lockstep::render {
namespace {

constexpr int kAtlasWidth = 512;  // pixels

// Where Debian and a few other systems keep DejaVu Sans.
const char* const kFontFiles[] = {
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
};

// Coverage dilated by a disc of `r` pixels.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& src, int w, int h, int r) {
  std::vector<std::uint8_t> out(src.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int best = 0;
      for (int dy = -r; dy <= r && best < 255; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int sx = x + dx, sy = y + dy;
          if (sx < 0 || sy < 0 || sx >= w || sy >= h || dx * dx + dy * dy > r * r + r) continue;
          best = std::max<int>(best, src[static_cast<std::size_t>(sy) * w + sx]);
        }
      out[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint8_t>(best);
    }
  return out;
}

}  // namespace

struct Font::Impl {
  std::vector<unsigned char> ttf;
  stbtt_fontinfo info{};
  mutable std::mutex mutex;
  mutable std::map<int, std::unique_ptr<FontFace>> faces;
};

Font::~Font() = default;

const Font* Font::system(std::string* why) {
  static const std::unique_ptr<Font> font = []() -> std::unique_ptr<Font> {
    std::vector<std::string> files;
    if (const char* env = std::getenv("LOCKSTEP_FONT")) files.emplace_back(env);
    files.insert(files.end(), std::begin(kFontFiles), std::end(kFontFiles));
    for (const std::string& f : files) {
      std::ifstream in(f, std::ios::binary);
      if (!in) continue;
      auto impl = std::make_unique<Impl>();
      impl->ttf.assign(std::istreambuf_iterator<char>(in), {});
      if (!stbtt_InitFont(&impl->info, impl->ttf.data(),
                          stbtt_GetFontOffsetForIndex(impl->ttf.data(), 0)))
        continue;
      std::unique_ptr<Font> out(new Font());  // the constructor is private
      out->impl_ = std::move(impl);
      return out;
    }
    return nullptr;
  }();
  if (!font && why)
    *why = "no font: install fonts-dejavu-core (DejaVu Sans) or set LOCKSTEP_FONT to a .ttf file";
  return font.get();
}

const FontFace& Font::face(int px) const {
  px = std::max(px, 4);
  std::lock_guard lock(impl_->mutex);
  auto& slot = impl_->faces[px];
  if (slot) return *slot;
  auto f = std::make_unique<FontFace>();
  const stbtt_fontinfo* info = &impl_->info;
  f->px = px;
  f->halo = std::max(1, static_cast<int>(std::lround(px / 8.0)));
  f->info = info;
  f->scale = stbtt_ScaleForMappingEmToPixels(info, static_cast<float>(px));
  int asc = 0, desc = 0, gap = 0;
  stbtt_GetFontVMetrics(info, &asc, &desc, &gap);
  f->ascent = static_cast<int>(std::ceil(asc * f->scale));
  f->lineHeight = f->ascent + static_cast<int>(std::ceil(-desc * f->scale));
  std::vector<char32_t> codes;
  for (char32_t c = 32; c < 127; ++c) codes.push_back(c);
  codes.push_back(U'\u2026');  // ellipsis
  const int pad = f->halo + 1;
  // Shelf packing, one glyph after the other.
  int x = 0, y = 0, shelf = 0;
  struct Bitmap {
    char32_t c;
    int x0, y0, w, h;
  };
  std::vector<Bitmap> boxes;
  for (char32_t c : codes) {
    if (stbtt_FindGlyphIndex(info, static_cast<int>(c)) == 0 && c != U' ') continue;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    stbtt_GetCodepointBitmapBox(info, static_cast<int>(c), static_cast<float>(f->scale),
                                static_cast<float>(f->scale), &x0, &y0, &x1, &y1);
    const int w = x1 - x0 + 2 * pad, h = y1 - y0 + 2 * pad;
    if (x + w > kAtlasWidth) {
      x = 0;
      y += shelf;
      shelf = 0;
    }
    int adv = 0, lsb = 0;
    stbtt_GetCodepointHMetrics(info, static_cast<int>(c), &adv, &lsb);
    f->glyphs[c] = {x, y, w, h, x0 - pad, y0 - pad, adv * f->scale};
    boxes.push_back({c, x0, y0, w, h});
    x += w;
    shelf = std::max(shelf, h);
  }
  f->atlasW = kAtlasWidth;
  f->atlasH = y + shelf;
  f->ink.assign(static_cast<std::size_t>(f->atlasW) * f->atlasH, 0);
  for (const Bitmap& b : boxes) {
    const Glyph& g = f->glyphs[b.c];
    if (b.w <= 2 * pad || b.h <= 2 * pad) continue;
    stbtt_MakeCodepointBitmap(
        info, f->ink.data() + static_cast<std::size_t>(g.ay + pad) * f->atlasW + g.ax + pad,
        b.w - 2 * pad, b.h - 2 * pad, f->atlasW, static_cast<float>(f->scale),
        static_cast<float>(f->scale), static_cast<int>(b.c));
  }
  f->glow = dilate(f->ink, f->atlasW, f->atlasH, f->halo);
  std::vector<Glyph> ascii;
  for (char32_t a = 32; a < 127; ++a) {
    ascii.push_back(f->glyph(a));  // from the map: `ascii` is still empty

    for (char32_t b = 32; b < 127; ++b)
      f->asciiKern.push_back(static_cast<float>(
          f->scale * stbtt_GetCodepointKernAdvance(info, static_cast<int>(a), static_cast<int>(b))));
  }
  f->ascii = std::move(ascii);
  slot = std::move(f);
  return *slot;
}

const Glyph& FontFace::glyph(char32_t c) const {
  if (c >= 32 && c < 127 && !ascii.empty()) return ascii[c - 32];
  auto it = glyphs.find(c);
  if (it == glyphs.end()) it = glyphs.find(U'?');
  assert(it != glyphs.end());
  return it->second;
}

std::vector<int> FontFace::layout(const std::u32string& text) const {
  std::vector<int> xs;
  xs.reserve(text.size() + 1);
  double pen = 0.0;
  const auto* fi = static_cast<const stbtt_fontinfo*>(info);
  for (std::size_t i = 0; i < text.size(); ++i) {
    xs.push_back(static_cast<int>(std::lround(pen)));
    pen += glyph(text[i]).advance;
    if (i + 1 >= text.size()) continue;
    const char32_t a = text[i], b = text[i + 1];
    if (a >= 32 && a < 127 && b >= 32 && b < 127 && !asciiKern.empty())
      pen += asciiKern[(a - 32) * 95 + (b - 32)];
    else
      pen += scale * stbtt_GetCodepointKernAdvance(fi, static_cast<int>(a), static_cast<int>(b));
  }
  xs.push_back(static_cast<int>(std::lround(pen)));
  return xs;
}

int FontFace::width(const std::string& text) const {
  return layout(decodeUtf8(text)).back();
}

std::u32string decodeUtf8(const std::string& text) {
  std::u32string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    int n = b < 0x80 ? 0 : (b >> 5) == 6 ? 1 : (b >> 4) == 14 ? 2 : (b >> 3) == 30 ? 3 : -1;
    if (n < 0 || i + static_cast<std::size_t>(n) >= text.size() + (n == 0 ? 1 : 0)) {
      out.push_back(U'?');
      ++i;
      continue;
    }
    char32_t c = n == 0 ? b : (b & (0x3F >> n));
    for (int k = 1; k <= n; ++k) c = (c << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
    out.push_back(c);
    i += static_cast<std::size_t>(n) + 1;
  }
  return out;
}

std::string shorten(const FontFace& face, const std::string& text, int maxWidth) {
  if (face.width(text) <= maxWidth) return text;
  const std::string dots = "\u2026";
  std::string cut = text;
  while (!cut.empty()) {
    cut.pop_back();
    while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0) == 0x80) cut.pop_back();
    if (face.width(cut + dots) <= maxWidth) return cut + dots;
  }
  return face.width(dots) <= maxWidth ? dots : std::string();
}

}  // namespace lockstep::render
