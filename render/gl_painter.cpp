#include "render/gl_painter.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "render/font.hpp"

namespace lockstep::render {
namespace {

void colour(Rgba c, double alpha) {
  glColor4ub(c.r, c.g, c.b, static_cast<GLubyte>(std::lround(c.a * std::clamp(alpha, 0.0, 1.0))));
}

// A band between two concentric circles: radius r0 with opacity a0 to r1 with opacity a1.
void band(double cx, double cy, double r0, double a0, double r1, double a1, Rgba c, int n) {
  glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k <= n; ++k) {
    const double t = 2.0 * M_PI * k / n, cs = std::cos(t), sn = std::sin(t);
    colour(c, a0);
    glVertex2d(cx + r0 * cs, cy + r0 * sn);
    colour(c, a1);
    glVertex2d(cx + r1 * cs, cy + r1 * sn);
  }
  glEnd();
}

int segments(double r) {
  return std::clamp(static_cast<int>(std::ceil(r * 1.5)) + 8, 12, 128);
}

void disc(const DrawOp& op) {
  const double r = op.x1, cx = op.x0, cy = op.y0;
  const int n = segments(r);
  const double inner = std::max(0.0, r - 0.5), peak = std::min(1.0, r * 2.0);
  if (inner > 0) {
    colour(op.colour, peak);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2d(cx, cy);
    for (int k = 0; k <= n; ++k) {
      const double t = 2.0 * M_PI * k / n;
      glVertex2d(cx + inner * std::cos(t), cy + inner * std::sin(t));
    }
    glEnd();
  }
  band(cx, cy, inner, peak, r + 0.5, 0.0, op.colour, n);
}

void ring(const DrawOp& op) {
  const double r = op.x1, w = std::min(op.width, r), cx = op.x0, cy = op.y0;
  const int n = segments(r);
  if (w >= 1.0) {
    band(cx, cy, r - w - 0.5, 0.0, r - w + 0.5, 1.0, op.colour, n);
    band(cx, cy, r - w + 0.5, 1.0, r - 0.5, 1.0, op.colour, n);
    band(cx, cy, r - 0.5, 1.0, r + 0.5, 0.0, op.colour, n);
  } else {
    band(cx, cy, r - w - 0.5, 0.0, r - w / 2, w, op.colour, n);
    band(cx, cy, r - w / 2, w, r + 0.5, 0.0, op.colour, n);
  }
}

void rect(const DrawOp& op) {
  if (!op.smooth) {
    colour(op.colour, 1.0);
    const double x0 = std::round(op.x0), y0 = std::round(op.y0);
    const double x1 = std::round(op.x1), y1 = std::round(op.y1);
    glBegin(GL_QUADS);
    glVertex2d(x0, y0);
    glVertex2d(x1, y0);
    glVertex2d(x1, y1);
    glVertex2d(x0, y1);
    glEnd();
    return;
  }
  // Inner box fully opaque, a one-pixel ramp around it.
  const double cxm = (op.x0 + op.x1) / 2, cym = (op.y0 + op.y1) / 2;
  const double ix0 = std::min(op.x0 + 0.5, cxm), ix1 = std::max(op.x1 - 0.5, cxm);
  const double iy0 = std::min(op.y0 + 0.5, cym), iy1 = std::max(op.y1 - 0.5, cym);
  const double peak = std::min({1.0, op.x1 - op.x0, op.y1 - op.y0});
  const double ox0 = op.x0 - 0.5, ox1 = op.x1 + 0.5, oy0 = op.y0 - 0.5, oy1 = op.y1 + 0.5;
  const double in[4][2] = {{ix0, iy0}, {ix1, iy0}, {ix1, iy1}, {ix0, iy1}};
  const double out[4][2] = {{ox0, oy0}, {ox1, oy0}, {ox1, oy1}, {ox0, oy1}};
  colour(op.colour, peak);
  glBegin(GL_QUADS);
  for (const auto& v : in) glVertex2d(v[0], v[1]);
  glEnd();
  glBegin(GL_TRIANGLE_STRIP);
  for (int k = 0; k <= 4; ++k) {
    colour(op.colour, peak);
    glVertex2d(in[k % 4][0], in[k % 4][1]);
    colour(op.colour, 0.0);
    glVertex2d(out[k % 4][0], out[k % 4][1]);
  }
  glEnd();
}

// Each segment as a strip across the line: ramp, full opacity, ramp.
void polyline(const DrawOp& op) {
  const double hw = op.width / 2, peak = std::min(1.0, op.width);
  const double core = std::max(0.0, hw - 0.5);
  const std::vector<float>& p = op.points;
  for (std::size_t i = 0; i + 3 < p.size(); i += 2) {
    const double ax = p[i], ay = p[i + 1], bx = p[i + 2], by = p[i + 3];
    const double len = std::hypot(bx - ax, by - ay);
    if (len < 1e-6) continue;
    const double nx = -(by - ay) / len, ny = (bx - ax) / len;
    const double offs[4] = {-(core + 1.0), -core, core, core + 1.0};
    const double alphas[4] = {0.0, peak, peak, 0.0};
    glBegin(GL_TRIANGLE_STRIP);
    for (int k = 0; k < 4; ++k) {
      colour(op.colour, alphas[k]);
      glVertex2d(ax + nx * offs[k], ay + ny * offs[k]);
      glVertex2d(bx + nx * offs[k], by + ny * offs[k]);
    }
    glEnd();
  }
}

unsigned upload(const std::vector<std::uint8_t>& alpha, int w, int h) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA, w, h, 0, GL_ALPHA, GL_UNSIGNED_BYTE, alpha.data());
  return id;
}

}  // namespace

PixelRect boundsOf(const DrawOp& op) {
  auto box = [](double x0, double y0, double x1, double y1) {
    return PixelRect{static_cast<int>(std::floor(x0)) - 1, static_cast<int>(std::floor(y0)) - 1,
                     static_cast<int>(std::ceil(x1)) + 1, static_cast<int>(std::ceil(y1)) + 1};
  };
  switch (op.kind) {
    case DrawOp::Kind::Rect:
      return box(op.x0, op.y0, op.x1, op.y1);
    case DrawOp::Kind::Disc:
    case DrawOp::Kind::Ring:
      return box(op.x0 - op.x1, op.y0 - op.x1, op.x0 + op.x1, op.y0 + op.x1);
    case DrawOp::Kind::Polyline: {
      double x0 = op.points[0], x1 = x0, y0 = op.points[1], y1 = y0;
      for (std::size_t i = 0; i + 1 < op.points.size(); i += 2) {
        x0 = std::min<double>(x0, op.points[i]);
        x1 = std::max<double>(x1, op.points[i]);
        y0 = std::min<double>(y0, op.points[i + 1]);
        y1 = std::max<double>(y1, op.points[i + 1]);
      }
      const double m = op.width / 2 + 1;
      return box(x0 - m, y0 - m, x1 + m, y1 + m);
    }
    case DrawOp::Kind::Text: {
      const Font* font = Font::system();
      if (!font) return {};
      const FontFace& f = font->face(op.fontPx);
      const double m = f.halo + 2;
      return box(std::round(op.x0) - m, std::round(op.y0) - m,
                 std::round(op.x0) + f.width(op.text) + m, std::round(op.y0) + f.lineHeight + m);
    }
  }
  return {};
}

GlPainter::~GlPainter() = default;  // textures go with their context

void GlPainter::reset() {
  textures_.clear();
}

void GlPainter::begin(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, width, height, 0, -1, 1);  // pixels, y down
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void GlPainter::paint(const DrawList& list) {
  for (const DrawOp& op : list.ops()) {
    switch (op.kind) {
      case DrawOp::Kind::Rect:
        rect(op);
        break;
      case DrawOp::Kind::Disc:
        disc(op);
        break;
      case DrawOp::Kind::Ring:
        ring(op);
        break;
      case DrawOp::Kind::Polyline:
        polyline(op);
        break;
      case DrawOp::Kind::Text:
        paintText(op);
        break;
    }
  }
}

void GlPainter::paintText(const DrawOp& op) {
  const Font* font = Font::system();
  if (!font || op.text.empty()) return;
  const FontFace& f = font->face(op.fontPx);
  auto it = textures_.find(f.px);
  if (it == textures_.end())
    it = textures_
             .emplace(f.px, std::make_pair(upload(f.ink, f.atlasW, f.atlasH),
                                           upload(f.glow, f.atlasW, f.atlasH)))
             .first;
  const std::u32string codes = decodeUtf8(op.text);
  const std::vector<int> xs = f.layout(codes);
  const double left = std::round(op.x0), base = std::round(op.y0) + f.ascent;
  glEnable(GL_TEXTURE_2D);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  for (int pass = op.halo.a > 0 ? 0 : 1; pass < 2; ++pass) {
    glBindTexture(GL_TEXTURE_2D, pass == 0 ? it->second.second : it->second.first);
    colour(pass == 0 ? op.halo : op.colour, 1.0);
    glBegin(GL_QUADS);
    for (std::size_t i = 0; i < codes.size(); ++i) {
      const Glyph& g = f.glyph(codes[i]);
      if (g.w <= 0 || codes[i] == U' ') continue;
      const double x0 = left + xs[i] + g.dx, y0 = base + g.dy;
      const double u0 = static_cast<double>(g.ax) / f.atlasW, v0 = static_cast<double>(g.ay) / f.atlasH;
      const double u1 = static_cast<double>(g.ax + g.w) / f.atlasW;
      const double v1 = static_cast<double>(g.ay + g.h) / f.atlasH;
      glTexCoord2d(u0, v0);
      glVertex2d(x0, y0);
      glTexCoord2d(u1, v0);
      glVertex2d(x0 + g.w, y0);
      glTexCoord2d(u1, v1);
      glVertex2d(x0 + g.w, y0 + g.h);
      glTexCoord2d(u0, v1);
      glVertex2d(x0, y0 + g.h);
    }
    glEnd();
  }
  glDisable(GL_TEXTURE_2D);
}

}  // namespace lockstep::render
