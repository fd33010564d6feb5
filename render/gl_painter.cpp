#include "render/gl_painter.hpp"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>

#include "render/font.hpp"

namespace lockstep::render {
namespace {
// x, y, u, v and a colour.
struct Vertex {
  float x, y, u, v;
  std::uint8_t c[4];
};
}  // namespace

// Triangles drawn with one call: shapes untextured, text from one font atlas. A switch between
// the two (or between atlases) is a new call.
class GlBatch {
 public:
  /// Triangles that follow sample the atlas `texture`.
  void use(unsigned texture) {
    if (texture != texture_) flush();
    texture_ = texture;
  }
  /// Triangles that follow are shapes (their vertices' colours only).
  void solid() { use(0); }
  void tri(const Vertex& a, const Vertex& b, const Vertex& c) { vs_.insert(vs_.end(), {a, b, c}); }
  // Two triangles: a b c, a c d.
  void quad(const Vertex& a, const Vertex& b, const Vertex& c, const Vertex& d) {
    vs_.insert(vs_.end(), {a, b, c, a, c, d});
  }
  void flush() {
    if (vs_.empty()) return;
    if (texture_ != 0) {
      glEnable(GL_TEXTURE_2D);
      glBindTexture(GL_TEXTURE_2D, texture_);
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
      glEnableClientState(GL_TEXTURE_COORD_ARRAY);
      glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), &vs_[0].u);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, sizeof(Vertex), &vs_[0].x);
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), vs_[0].c);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vs_.size()));
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    if (texture_ != 0) {
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
      glDisable(GL_TEXTURE_2D);
    }
    vs_.clear();
  }
  void forget() {
    vs_.clear();
    texture_ = 0;
  }
  /// A vertex of a shape.
  [[nodiscard]] static Vertex v(double x, double y, Rgba c, double alpha) {
    return vt(x, y, c, alpha, 0, 0);
  }
  /// A vertex sampling the texture at (u, v).
  [[nodiscard]] static Vertex vt(double x, double y, Rgba c, double alpha, double u, double w) {
    const auto a = static_cast<std::uint8_t>(std::lround(c.a * std::clamp(alpha, 0.0, 1.0)));
    return {static_cast<float>(x),
            static_cast<float>(y),
            static_cast<float>(u),
            static_cast<float>(w),
            {c.r, c.g, c.b, a}};
  }

 private:
  unsigned texture_ = 0;  // 0: shapes
  std::vector<Vertex> vs_;
};

namespace {

// A band between two concentric circles: radius r0 with opacity a0 to r1 with opacity a1.
void band(GlBatch& b, double cx, double cy, double r0, double a0, double r1, double a1, Rgba c,
          int n) {
  for (int k = 0; k < n; ++k) {
    const double t0 = 2.0 * M_PI * k / n, t1 = 2.0 * M_PI * (k + 1) / n;
    const double c0 = std::cos(t0), s0 = std::sin(t0), c1 = std::cos(t1), s1 = std::sin(t1);
    b.quad(b.v(cx + r0 * c0, cy + r0 * s0, c, a0), b.v(cx + r1 * c0, cy + r1 * s0, c, a1),
           b.v(cx + r1 * c1, cy + r1 * s1, c, a1), b.v(cx + r0 * c1, cy + r0 * s1, c, a0));
  }
}

int segments(double r) {
  return std::clamp(static_cast<int>(std::ceil(r * 0.6)) + 6, 8, 48);
}

void disc(GlBatch& b, const DrawOp& op) {
  const double r = op.x1, cx = op.x0, cy = op.y0;
  const int n = segments(r);
  const double inner = std::max(0.0, r - 0.5), peak = std::min(1.0, r * 2.0);
  if (inner > 0) {
    const Vertex centre = b.v(cx, cy, op.colour, peak);
    for (int k = 0; k < n; ++k) {
      const double t0 = 2.0 * M_PI * k / n, t1 = 2.0 * M_PI * (k + 1) / n;
      const Vertex p0 = b.v(cx + inner * std::cos(t0), cy + inner * std::sin(t0), op.colour, peak);
      const Vertex p1 = b.v(cx + inner * std::cos(t1), cy + inner * std::sin(t1), op.colour, peak);
      b.tri(centre, p0, p1);
    }
  }
  band(b, cx, cy, inner, peak, r + 0.5, 0.0, op.colour, n);
}

void ring(GlBatch& b, const DrawOp& op) {
  const double r = op.x1, w = std::min(op.width, r), cx = op.x0, cy = op.y0;
  const int n = segments(r);
  if (w >= 1.0) {
    band(b, cx, cy, r - w - 0.5, 0.0, r - w + 0.5, 1.0, op.colour, n);
    band(b, cx, cy, r - w + 0.5, 1.0, r - 0.5, 1.0, op.colour, n);
    band(b, cx, cy, r - 0.5, 1.0, r + 0.5, 0.0, op.colour, n);
  } else {
    band(b, cx, cy, r - w - 0.5, 0.0, r - w / 2, w, op.colour, n);
    band(b, cx, cy, r - w / 2, w, r + 0.5, 0.0, op.colour, n);
  }
}

void rect(GlBatch& b, const DrawOp& op) {
  const Rgba c = op.colour;
  if (!op.smooth) {
    const double x0 = std::round(op.x0), y0 = std::round(op.y0);
    const double x1 = std::round(op.x1), y1 = std::round(op.y1);
    b.quad(b.v(x0, y0, c, 1), b.v(x1, y0, c, 1), b.v(x1, y1, c, 1), b.v(x0, y1, c, 1));
    return;
  }
  // Inner box fully opaque, a one-pixel ramp around it.
  const double cxm = (op.x0 + op.x1) / 2, cym = (op.y0 + op.y1) / 2;
  const double ix0 = std::min(op.x0 + 0.5, cxm), ix1 = std::max(op.x1 - 0.5, cxm);
  const double iy0 = std::min(op.y0 + 0.5, cym), iy1 = std::max(op.y1 - 0.5, cym);
  const double peak = std::min({1.0, op.x1 - op.x0, op.y1 - op.y0});
  const double ox0 = op.x0 - 0.5, ox1 = op.x1 + 0.5, oy0 = op.y0 - 0.5, oy1 = op.y1 + 0.5;
  const Vertex in[4] = {b.v(ix0, iy0, c, peak), b.v(ix1, iy0, c, peak), b.v(ix1, iy1, c, peak),
                        b.v(ix0, iy1, c, peak)};
  const Vertex out[4] = {b.v(ox0, oy0, c, 0), b.v(ox1, oy0, c, 0), b.v(ox1, oy1, c, 0),
                         b.v(ox0, oy1, c, 0)};
  b.quad(in[0], in[1], in[2], in[3]);
  for (int k = 0; k < 4; ++k) b.quad(in[k], out[k], out[(k + 1) % 4], in[(k + 1) % 4]);
}

// Each segment as a strip across the line: opacity rising from the edge to the centre line and
// falling again (a tent, the coverage of a thin line), or ramp, full opacity, ramp when wide.
void polyline(GlBatch& b, const DrawOp& op) {
  const double hw = op.width / 2, peak = std::min(1.0, op.width);
  const bool wide = op.width > 2.0;
  const double core = wide ? hw - 0.5 : 0.0;
  const std::vector<float>& p = op.points;
  const double offs[4] = {-(core + (wide ? 1.0 : hw + 0.5)), -core, core,
                          core + (wide ? 1.0 : hw + 0.5)};
  const double alphas[4] = {0.0, peak, peak, 0.0};
  for (std::size_t i = 0; i + 3 < p.size(); i += 2) {
    const double ax = p[i], ay = p[i + 1], bx = p[i + 2], by = p[i + 3];
    const double len = std::hypot(bx - ax, by - ay);
    if (len < 1e-6) continue;
    const double nx = -(by - ay) / len, ny = (bx - ax) / len;
    for (int k = 0; k < 3; ++k) {
      if (k == 1 && !wide) continue;  // no flat core
      b.quad(b.v(ax + nx * offs[k], ay + ny * offs[k], op.colour, alphas[k]),
             b.v(bx + nx * offs[k], by + ny * offs[k], op.colour, alphas[k]),
             b.v(bx + nx * offs[k + 1], by + ny * offs[k + 1], op.colour, alphas[k + 1]),
             b.v(ax + nx * offs[k + 1], ay + ny * offs[k + 1], op.colour, alphas[k + 1]));
    }
  }
}

// Calls `visit(glyph, x, y)` for each glyph of text `op` that has a quad, (x, y) its top-left
// corner in pixels (whole pixels: the pen and the glyph offsets are rounded).
template <class Visit>
void eachGlyph(const FontFace& f, const DrawOp& op, Visit&& visit) {
  const std::u32string codes = decodeUtf8(op.text);
  const std::vector<int> xs = f.layout(codes);
  const double left = std::round(op.x0), base = std::round(op.y0) + f.ascent;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    const Glyph& g = f.glyph(codes[i]);
    if (g.w <= 0 || codes[i] == U' ') continue;
    visit(g, left + xs[i] + g.dx, base + g.dy);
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
      // The glyphs' quads (halo padding included), whole pixels: consecutive lines of the
      // legend do not meet.
      double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
      bool any = false;
      eachGlyph(font->face(op.fontPx), op, [&](const Glyph& g, double gx, double gy) {
        x0 = any ? std::min(x0, gx) : gx;
        y0 = any ? std::min(y0, gy) : gy;
        x1 = any ? std::max(x1, gx + g.w) : gx + g.w;
        y1 = any ? std::max(y1, gy + g.h) : gy + g.h;
        any = true;
      });
      return any ? box(x0, y0, x1, y1) : PixelRect{};
    }
  }
  return {};
}

GlPainter::GlPainter() : batch_(std::make_unique<GlBatch>()) {}

GlPainter::~GlPainter() = default;  // textures go with their context

void GlPainter::reset() {
  textures_.clear();
  batch_->forget();
}

// The face's atlas as one texture: glyph coverage in the top rows, the halo below it.
const GlPainter::FaceTexture& GlPainter::texture(const FontFace& f) {
  auto it = textures_.find(f.px);
  if (it != textures_.end()) return it->second;
  batch_->flush();  // uploading binds a texture
  std::vector<std::uint8_t> all = f.ink;
  all.insert(all.end(), f.glow.begin(), f.glow.end());
  const int h = 2 * f.atlasH;
  FaceTexture t{upload(all, f.atlasW, h), static_cast<double>(f.atlasW), static_cast<double>(h),
                f.atlasH};
  return textures_.emplace(f.px, t).first->second;
}

void GlPainter::begin(int width, int height) {
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // Pixels, y down: row 0 of the framebuffer (a texture, see GlContext) is the frame's top row.
  glOrtho(0, width, 0, height, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

void GlPainter::paint(const DrawList& list, const std::vector<std::uint8_t>* only) {
  GlBatch& batch = *batch_;
  const std::vector<DrawOp>& ops = list.ops();
  for (std::size_t i = 0; i < ops.size(); ++i) {
    if (only && !(*only)[i]) continue;
    const DrawOp& op = ops[i];
    if (op.kind != DrawOp::Kind::Text) batch.solid();
    switch (op.kind) {
      case DrawOp::Kind::Rect:
        rect(batch, op);
        break;
      case DrawOp::Kind::Disc:
        disc(batch, op);
        break;
      case DrawOp::Kind::Ring:
        ring(batch, op);
        break;
      case DrawOp::Kind::Polyline:
        polyline(batch, op);
        break;
      case DrawOp::Kind::Text:
        paintText(op, batch);
        break;
    }
  }
  batch.flush();
}

void GlPainter::paintText(const DrawOp& op, GlBatch& batch) {
  const Font* font = Font::system();
  if (!font || op.text.empty()) return;
  const FontFace& f = font->face(op.fontPx);
  const FaceTexture& t = texture(f);
  batch.use(t.id);
  for (int pass = op.halo.a > 0 ? 0 : 1; pass < 2; ++pass) {
    const Rgba c = pass == 0 ? op.halo : op.colour;
    const int row = pass == 0 ? t.glowRow : 0;
    eachGlyph(f, op, [&](const Glyph& g, double x0, double y0) {
      const double u0 = g.ax / t.w, u1 = (g.ax + g.w) / t.w;
      const double v0 = (row + g.ay) / t.h, v1 = (row + g.ay + g.h) / t.h;
      batch.quad(GlBatch::vt(x0, y0, c, 1, u0, v0), GlBatch::vt(x0 + g.w, y0, c, 1, u1, v0),
                 GlBatch::vt(x0 + g.w, y0 + g.h, c, 1, u1, v1),
                 GlBatch::vt(x0, y0 + g.h, c, 1, u0, v1));
    });
  }
}

}  // namespace lockstep::render
