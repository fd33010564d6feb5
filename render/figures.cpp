#include "render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "render/font.hpp"
#include "render/image_ops.hpp"
#include "render/svg.hpp"

namespace lockstep::render {
namespace {

constexpr int kGap = 8;  // pixels between thumbnails

std::filesystem::path stepFile(const std::filesystem::path& dir, std::size_t k, const char* ext) {
  char name[32];
  std::snprintf(name, sizeof name, "step-%03zu.%s", k, ext);
  return dir / name;
}

bool writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

std::string caption(const core::Problem& p, const Motion& m, std::size_t k, double t) {
  char head[48];
  std::snprintf(head, sizeof head, "step %zu  t %.1f s", k, t);
  if (k == 0) return std::string(head) + "  start";
  return std::string(head) + "  " + core::describe(p, m.events()[k - 1]);
}

}  // namespace

int writeFigures(const core::Problem& problem, const Motion& motion, const RunNotes& notes,
                 Scene& scene, GlContext& ctx, const RenderDef& def, std::string* why) {
  const std::filesystem::path dir = def.outDir / "figures";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const bool svg = def.figureFormat == FigureFormat::Svg;
  const int w = scene.width(), h = scene.height();
  const std::size_t steps = motion.eventCount() + 1;
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(steps))));
  const int rows = static_cast<int>((steps + static_cast<std::size_t>(cols) - 1) / cols);
  const int thumbW = std::clamp(2400 / cols, std::min(160, w), std::max(w / 2, 1));
  const int thumbH = std::max(1, thumbW * h / w);
  const Font* font = Font::system();
  const int capPx = 13;
  const int capH = font ? font->face(capPx).lineHeight + 4 : 0;
  const int cellW = thumbW + kGap, cellH = thumbH + capH + kGap;
  Image sheet;
  sheet.width = cols * cellW + kGap;
  sheet.height = rows * cellH + kGap;
  sheet.rgb.assign(static_cast<std::size_t>(sheet.width) * sheet.height * 3, 255);
  std::string sheetSvg;
  Image frame;
  for (std::size_t k = 0; k < steps; ++k) {
    SceneState s = motion.afterEvents(k);
    notes.annotateAfter(s, k);
    const int x = kGap + static_cast<int>(k % cols) * cellW;
    const int y = kGap + static_cast<int>(k / cols) * cellH;
    const std::string cap = font ? shorten(font->face(capPx), caption(problem, motion, k, s.time), thumbW) : "";
    if (svg) {
      DrawList all = scene.background();
      all.append(scene.bodies(s));
      if (!writeText(stepFile(dir, k, "svg"), svgDocument(all, w, h))) break;
      sheetSvg += "<svg x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\" width=\"" +
                  std::to_string(thumbW) + "\" height=\"" + std::to_string(thumbH) +
                  "\" viewBox=\"0 0 " + std::to_string(w) + " " + std::to_string(h) + "\">\n" +
                  svgElements(all) + "</svg>\n";
      DrawList text;
      text.text(x, y + thumbH + 2, capPx, cap, {40, 40, 40, 255});
      sheetSvg += svgElements(text);
    } else {
      scene.drawFrame(ctx, s);
      ctx.read(frame);
      if (!writePng(stepFile(dir, k, "png"), frame, true)) break;
      paste(downscaleArea(frame, thumbW, thumbH), sheet, x, y);
      if (font) drawText(sheet, x, y + thumbH + 2, font->face(capPx), cap, {40, 40, 40, 255});
    }
    if (k + 1 == steps) {
      bool ok = false;
      if (svg) {
        DrawList paper;
        paper.rect(0, 0, sheet.width, sheet.height, {255, 255, 255, 255});
        std::string doc = svgDocument(paper, sheet.width, sheet.height);
        doc.insert(doc.rfind("</svg>"), sheetSvg);
        ok = writeText(dir / "contact-sheet.svg", doc);
      } else {
        ok = writePng(dir / "contact-sheet.png", sheet);
      }
      if (!ok) {
        if (why) *why = "cannot write the contact sheet in " + dir.string();
        return -1;
      }
      return static_cast<int>(steps);
    }
  }
  if (why) *why = "cannot write the figures in " + dir.string();
  return -1;
}

}  // namespace lockstep::render
