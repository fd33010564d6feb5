#include "render/svg.hpp"

#include <cmath>
#include <cstdio>

#include "render/font.hpp"

namespace lockstep::render {
namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string hex(Rgba c) {
  char b[8];
  std::snprintf(b, sizeof b, "#%02x%02x%02x", c.r, c.g, c.b);
  return b;
}

// ` fill="#rrggbb"` and an opacity when not opaque.
std::string paint(const char* attr, Rgba c) {
  std::string s = std::string(" ") + attr + "=\"" + hex(c) + "\"";
  if (c.a != 255) s += std::string(" ") + attr + "-opacity=\"" + num(c.a / 255.0) + "\"";
  return s;
}

std::string escape(const std::string& t) {
  std::string out;
  for (char c : t) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string svgElements(const DrawList& list) {
  std::string out;
  const Font* font = Font::system();
  for (const DrawOp& op : list.ops()) {
    switch (op.kind) {
      case DrawOp::Kind::Rect: {
        double x0 = op.x0, y0 = op.y0, x1 = op.x1, y1 = op.y1;
        if (!op.smooth) x0 = std::round(x0), y0 = std::round(y0), x1 = std::round(x1), y1 = std::round(y1);
        if (x1 <= x0 || y1 <= y0) break;
        out += "<rect x=\"" + num(x0) + "\" y=\"" + num(y0) + "\" width=\"" + num(x1 - x0) +
               "\" height=\"" + num(y1 - y0) + "\"" + paint("fill", op.colour) +
               (op.smooth ? "" : " shape-rendering=\"crispEdges\"") + "/>\n";
        break;
      }
      case DrawOp::Kind::Disc:
        out += "<circle cx=\"" + num(op.x0) + "\" cy=\"" + num(op.y0) + "\" r=\"" + num(op.x1) +
               "\"" + paint("fill", op.colour) + "/>\n";
        break;
      case DrawOp::Kind::Ring:
        out += "<circle cx=\"" + num(op.x0) + "\" cy=\"" + num(op.y0) + "\" r=\"" +
               num(op.x1 - op.width / 2) + "\" fill=\"none\"" + paint("stroke", op.colour) +
               " stroke-width=\"" + num(op.width) + "\"/>\n";
        break;
      case DrawOp::Kind::Polyline: {
        out += "<polyline fill=\"none\"" + paint("stroke", op.colour) + " stroke-width=\"" +
               num(op.width) + "\" points=\"";
        for (std::size_t i = 0; i + 1 < op.points.size(); i += 2)
          out += (i ? " " : "") + num(op.points[i]) + "," + num(op.points[i + 1]);
        out += "\"/>\n";
        break;
      }
      case DrawOp::Kind::Text: {
        if (!font || op.text.empty()) break;
        const FontFace& f = font->face(op.fontPx);
        out += "<text x=\"" + num(std::round(op.x0)) + "\" y=\"" +
               num(std::round(op.y0) + f.ascent) + "\" font-family=\"" + Font::family() +
               "\" font-size=\"" + std::to_string(f.px) + "\" xml:space=\"preserve\"" +
               paint("fill", op.colour);
        if (op.halo.a > 0)
          out += paint("stroke", op.halo) + " stroke-width=\"" + std::to_string(2 * f.halo) +
                 "\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
        out += ">" + escape(op.text) + "</text>\n";
        break;
      }
    }
  }
  return out;
}

std::string svgDocument(const DrawList& list, int width, int height) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
         "width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) +
         "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) + "\">\n" +
         svgElements(list) + "</svg>\n";
}

}  // namespace lockstep::render
