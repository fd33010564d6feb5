#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace lockstep::render {

/// One glyph of a FontFace: where it sits in the atlas and how it is placed on a line.
struct Glyph {
  int ax = 0, ay = 0;      ///< top-left corner in the atlas (pixels)
  int w = 0, h = 0;        ///< size in the atlas, halo padding included (pixels)
  int dx = 0, dy = 0;      ///< offset of that corner from the pen on the baseline (pixels)
  double advance = 0.0;    ///< pen advance (pixels)
};

/// A font at one pixel size (the em size, as SVG's font-size): glyph coverage and a halo
/// (the coverage dilated by `halo` pixels) in one atlas, for the printable ASCII characters
/// and the ellipsis.
struct FontFace {
  int px = 0;            ///< em size in pixels
  int halo = 0;          ///< halo radius in pixels
  int ascent = 0;        ///< baseline below the top of a line (pixels)
  int lineHeight = 0;    ///< pixels from one line's top to the next
  int atlasW = 0, atlasH = 0;
  std::vector<std::uint8_t> ink;   ///< atlasW * atlasH coverage, rows from the top
  std::vector<std::uint8_t> glow;  ///< the same glyphs dilated by `halo` pixels
  std::map<char32_t, Glyph> glyphs;
  std::vector<Glyph> ascii;      ///< glyphs of the code points 32..126, for quick lookup
  std::vector<float> asciiKern;  ///< kerning (pixels) between two of them, 95 x 95
  const void* info = nullptr;  ///< the font's stbtt_fontinfo, for kerning
  double scale = 0.0;          ///< font units to pixels

  /// The glyph drawn for `c` ('?' when the font lacks it).
  [[nodiscard]] const Glyph& glyph(char32_t c) const;
  /// Pen positions: the x (pixels, from the text's left edge) of each code point of `text`,
  /// rounded to whole pixels, and the text's width as the last element.
  [[nodiscard]] std::vector<int> layout(const std::u32string& text) const;
  /// Width of `text` in pixels.
  [[nodiscard]] int width(const std::string& text) const;
};

/// UTF-8 to code points (invalid bytes become '?').
std::u32string decodeUtf8(const std::string& text);

/// DejaVu Sans from the system (fonts-dejavu-core), or the TrueType file named by
/// $LOCKSTEP_FONT. Loaded once; faces are made on first use and live as long as the program.
class Font {
 public:
  /// The font, or null (and `why`) when no font file is found.
  static const Font* system(std::string* why = nullptr);
  /// The face of `px` pixels (at least 4).
  [[nodiscard]] const FontFace& face(int px) const;
  /// The family name to write in SVG files.
  [[nodiscard]] static const char* family() { return "DejaVu Sans"; }
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

 private:
  Font() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// `text` cut to at most `maxWidth` pixels in `face`, ending with an ellipsis when cut
/// (empty when not even the ellipsis fits).
std::string shorten(const FontFace& face, const std::string& text, int maxWidth);

}  // namespace lockstep::render
