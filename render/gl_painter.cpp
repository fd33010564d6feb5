#include "render/gl_painter.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "render/font.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {
namespace {

// Every shape is one quad (two triangles) whose fragments compute their own coverage from the
// pixel's centre: the coverage of a box filter one pixel wide, which is what the
// anti-aliasing strips drawn before approximated with several triangles each. A text is one
// quad sampling its own image (halo and ink composed once, premultiplied) in the sprite atlas.
// What a fragment computes depends only on its pixel and the shape, never on the triangles,
// so an axis-aligned quad cut into smaller ones gives exactly the same pixels.
enum Kind : int { kBox = 0, kRound = 1, kSprite = 2, kLine = 3 };

// Position (pixels); `origin`: the shape's centre (box, round), a point of a line and its unit
// normal, or the atlas texel shown at pixel (0, 0) for a sprite; `shape`: box: half width and
// height; round: outer and inner radius, peak opacity; line: half width; then the kind.
struct Vertex {
  float x, y;
  float origin[4];
  float shape[4];
  std::uint8_t c[4];
};

constexpr float kFar = 1e6f;  // a half extent no pixel reaches

const char* const kVertexShader = R"(#version 330
uniform vec2 frame;
in vec2 position;
in vec4 originIn;
in vec4 shapeIn;
in vec4 colourIn;
flat out vec4 origin;
flat out vec4 shape;
flat out vec4 colour;
void main() {
  gl_Position = vec4(position * 2.0 / frame - 1.0, 0.0, 1.0);
  origin = originIn;
  shape = shapeIn;
  colour = colourIn;
}
)";

// gl_FragCoord is the pixel's centre in the painter's coordinates (row 0 of the framebuffer
// is the frame's top row). Box: coverage of the pixel's square by the box, per axis. Round:
// the pixel's centre distance from the circle's, ramped over one pixel at each radius. Line:
// a box across the line, unbounded along it (the quad cuts its ends).
const char* const kFragmentShader = R"(#version 330
uniform sampler2D sprites;
flat in vec4 origin;
flat in vec4 shape;  // w: the kind
flat in vec4 colour;
out vec4 frag;
float span(float s, float h) { return clamp(min(s + 0.5, h) - max(s - 0.5, -h), 0.0, 1.0); }
void main() {
  vec2 at = gl_FragCoord.xy - origin.xy;
  if (shape.w > 1.5 && shape.w < 2.5) {
    frag = texelFetch(sprites, ivec2(at), 0);
    return;
  }
  if (shape.w > 2.5) at = vec2(dot(at, origin.zw), 0.0);
  float cover;
  if (shape.w > 0.5 && shape.w < 1.5) {
    float d = length(at);
    cover = min(clamp(shape.x + 0.5 - d, 0.0, 1.0) - clamp(shape.y + 0.5 - d, 0.0, 1.0), shape.z);
  } else {
    cover = span(at.x, shape.x) * span(at.y, shape.y);
  }
  float a = colour.a * cover;
  frag = vec4(colour.rgb * a, a);
}
)";

constexpr int kAtlasW = 2048, kAtlasH = 1024;  // sprite atlas, texels

unsigned compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(
        std::string("the OpenGL driver did not compile the painter's shader: ") + log);
  }
  return s;
}

}  // namespace

// The quads of one paint call, drawn with one call (or more when the sprite atlas fills up).
class GlBatch {
 public:
  using Params = float[4];
  /// Axis-aligned quads that follow are cut to `clip` (null: drawn whole).
  void clipTo(const std::vector<PixelRect>* clip) { clip_ = clip; }
  [[nodiscard]] bool clipping() const { return clip_ != nullptr; }
  /// A quad with corners a b c d, in order around it.
  void quad(const float (&xy)[4][2], const Params& origin, const Params& shape, Rgba c) {
    Vertex v[4];
    for (int i = 0; i < 4; ++i) {
      v[i] = {xy[i][0], xy[i][1], {}, {}, {c.r, c.g, c.b, c.a}};
      std::memcpy(v[i].origin, origin, sizeof origin);
      std::memcpy(v[i].shape, shape, sizeof shape);
    }
    vs_.insert(vs_.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
  }
  /// The axis-aligned quad x0..x1, y0..y1, or its parts inside the clip rectangles.
  void box(double x0, double y0, double x1, double y1, const Params& origin, const Params& shape,
           Rgba c) {
    const auto f = [](double v) { return static_cast<float>(v); };
    if (!clip_) {
      quad({{f(x0), f(y0)}, {f(x1), f(y0)}, {f(x1), f(y1)}, {f(x0), f(y1)}}, origin, shape, c);
      return;
    }
    for (const PixelRect& r : *clip_) {
      const double cx0 = std::max<double>(x0, r.x0), cx1 = std::min<double>(x1, r.x1);
      const double cy0 = std::max<double>(y0, r.y0), cy1 = std::min<double>(y1, r.y1);
      if (cx0 >= cx1 || cy0 >= cy1) continue;
      quad({{f(cx0), f(cy0)}, {f(cx1), f(cy0)}, {f(cx1), f(cy1)}, {f(cx0), f(cy1)}}, origin, shape,
           c);
    }
  }
  void flush(unsigned program, unsigned buffer, unsigned atlas) {
    if (vs_.empty()) return;
    GLint view[4];
    glGetIntegerv(GL_VIEWPORT, view);
    glUseProgram(program);
    glUniform2f(glGetUniformLocation(program, "frame"), static_cast<float>(view[2]),
                static_cast<float>(view[3]));
    glUniform1i(glGetUniformLocation(program, "sprites"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, atlas);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vs_.size() * sizeof(Vertex)), vs_.data(),
                 GL_STREAM_DRAW);
    const auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
    for (GLuint i = 0; i < 4; ++i) glEnableVertexAttribArray(i);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(Vertex), at(offsetof(Vertex, x)));
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), at(offsetof(Vertex, origin)));
    glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(Vertex), at(offsetof(Vertex, shape)));
    glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(Vertex), at(offsetof(Vertex, c)));
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vs_.size()));
    for (GLuint i = 0; i < 4; ++i) glDisableVertexAttribArray(i);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glUseProgram(0);
    vs_.clear();
  }
  void forget() { vs_.clear(); }

 private:
  std::vector<Vertex> vs_;
  const std::vector<PixelRect>* clip_ = nullptr;
};

// Text images in one texture, packed in shelves; when it is full it is emptied and filled
// again (what the next frames need is made anew).
struct GlPainter::Sprites {
  struct Piece {
    int ax, ay, w, h;  // in the atlas
    int dx, dy;        // top-left corner from the text's rounded top-left corner (pixels)
  };
  unsigned texture = 0;
  std::unordered_map<std::string, std::vector<Piece>> cache;
  int x = 0, y = 0, shelf = 0;  // the packing's next free spot
  void clear() {
    cache.clear();
    x = y = shelf = 0;
  }
  // A spot of w x h texels; false when the atlas is full.
  bool place(int w, int h, int& ax, int& ay) {
    if (x + w > kAtlasW) {
      x = 0;
      y += shelf;
      shelf = 0;
    }
    if (y + h > kAtlasH) return false;
    ax = x;
    ay = y;
    x += w;
    shelf = std::max(shelf, h);
    return true;
  }
};

namespace {

float f32(double v) {
  return static_cast<float>(v);
}

void disc(GlBatch& b, const DrawOp& op) {
  const double r = op.x1, e = r + 0.5;
  const float origin[4] = {f32(op.x0), f32(op.y0), 0, 0};
  const float shape[4] = {f32(r), -kFar, f32(std::min(1.0, 2 * r)), kRound};
  b.box(op.x0 - e, op.y0 - e, op.x0 + e, op.y0 + e, origin, shape, op.colour);
}

void ring(GlBatch& b, const DrawOp& op) {
  const double r = op.x1, w = std::min(op.width, r), e = r + 0.5;
  const float origin[4] = {f32(op.x0), f32(op.y0), 0, 0};
  const float shape[4] = {f32(r), f32(r - w), 1.0f, kRound};
  b.box(op.x0 - e, op.y0 - e, op.x0 + e, op.y0 + e, origin, shape, op.colour);
}

void rect(GlBatch& b, const DrawOp& op) {
  if (!op.smooth) {
    const float origin[4] = {0, 0, 0, 0};
    const float shape[4] = {kFar, kFar, 1.0f, kBox};
    b.box(std::round(op.x0), std::round(op.y0), std::round(op.x1), std::round(op.y1), origin, shape,
          op.colour);
    return;
  }
  // The box and the one-pixel ramp around it.
  const double hx = (op.x1 - op.x0) / 2, hy = (op.y1 - op.y0) / 2;
  const double ex = hx + 0.5, ey = hy + 0.5, cx = op.x0 + hx, cy = op.y0 + hy;
  const float origin[4] = {f32(cx), f32(cy), 0, 0};
  const float shape[4] = {f32(hx), f32(hy), 1.0f, kBox};
  b.box(cx - ex, cy - ey, cx + ex, cy + ey, origin, shape, op.colour);
}

bool axisAligned(double ax, double ay, double bx, double by) {
  return ax == bx || ay == by;
}

// Each segment as a quad across the line, one pixel of ramp beyond each side; the ends are
// cut square at the points.
void polyline(GlBatch& b, const DrawOp& op) {
  const double hw = op.width / 2, e = hw + 0.5;
  const float shape[4] = {f32(hw), kFar, 1.0f, kLine};
  const std::vector<float>& p = op.points;
  for (std::size_t i = 0; i + 3 < p.size(); i += 2) {
    const double ax = p[i], ay = p[i + 1], bx = p[i + 2], by = p[i + 3];
    const double len = std::hypot(bx - ax, by - ay);
    if (len < 1e-6) continue;
    const double ux = -(by - ay) / len, uy = (bx - ax) / len;  // the unit normal
    const float origin[4] = {f32(ax), f32(ay), f32(ux), f32(uy)};
    if (axisAligned(ax, ay, bx, by)) {
      b.box(std::min(ax, bx) - std::abs(ux) * e, std::min(ay, by) - std::abs(uy) * e,
            std::max(ax, bx) + std::abs(ux) * e, std::max(ay, by) + std::abs(uy) * e, origin, shape,
            op.colour);
      continue;
    }
    assert(!b.clipping() && "only axis-aligned quads are cut");
    const double nx = ux * e, ny = uy * e;
    b.quad({{f32(ax - nx), f32(ay - ny)},
            {f32(bx - nx), f32(by - ny)},
            {f32(bx + nx), f32(by + ny)},
            {f32(ax + nx), f32(ay + ny)}},
           origin, shape, op.colour);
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

bool clipsExactly(const DrawOp& op) {
  if (op.kind != DrawOp::Kind::Polyline) return true;
  for (std::size_t i = 0; i + 3 < op.points.size(); i += 2)
    if (!axisAligned(op.points[i], op.points[i + 1], op.points[i + 2], op.points[i + 3]))
      return false;
  return true;
}

GlPainter::GlPainter()
    : batch_(std::make_unique<GlBatch>()), sprites_(std::make_unique<Sprites>()) {}

GlPainter::~GlPainter() = default;  // GL objects go with their context

void GlPainter::reset() {
  program_ = buffer_ = 0;
  sprites_->texture = 0;
  sprites_->clear();
  batch_->forget();
}

void GlPainter::prepare() {
  if (program_ != 0) return;
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  const char* const names[] = {"position", "originIn", "shapeIn", "colourIn"};
  for (GLuint i = 0; i < 4; ++i) glBindAttribLocation(program, i, names[i]);
  glLinkProgram(program);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("the OpenGL driver did not link the painter's shaders: ") +
                             log);
  }
  glDeleteShader(vs);
  glDeleteShader(fs);
  program_ = program;
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  buffer_ = buffer;
  sprites_->texture = newRgbaTexture(kAtlasW, kAtlasH);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void GlPainter::begin(int width, int height) {
  glViewport(0, 0, width, height);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  // The painter's fragments are premultiplied by their opacity.
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void GlPainter::paint(const DrawList& list, const std::vector<std::uint8_t>* only,
                      const std::vector<PixelRect>* clip) {
  prepare();
  GlBatch& batch = *batch_;
  const std::vector<DrawOp>& ops = list.ops();
  for (std::size_t i = 0; i < ops.size(); ++i) {
    if (only && !(*only)[i]) continue;
    batch.clipTo(only && (*only)[i] == 2 ? clip : nullptr);
    const DrawOp& op = ops[i];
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
        paintText(op);
        break;
    }
  }
  batch.clipTo(nullptr);
  batch.flush(program_, buffer_, sprites_->texture);
}

// The text's image: the halo of every glyph, then every glyph's ink, each blended over what is
// there (as painting the glyphs one by one would), premultiplied by opacity.
void GlPainter::paintText(const DrawOp& op) {
  const Font* font = Font::system();
  if (!font || op.text.empty()) return;
  std::string key = op.text;
  key.push_back('\0');
  key += std::to_string(op.fontPx);
  for (Rgba c : {op.colour, op.halo})
    for (std::uint8_t v : {c.r, c.g, c.b, c.a}) key.push_back(static_cast<char>(v));
  Sprites& sp = *sprites_;
  auto it = sp.cache.find(key);
  if (it == sp.cache.end()) {
    const FontFace& f = font->face(op.fontPx);
    DrawOp at0 = op;  // the glyphs from the rounded top-left corner
    at0.x0 = at0.y0 = 0;
    struct Quad {
      const Glyph* g;
      int x, y;
    };
    std::vector<Quad> quads;
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    eachGlyph(f, at0, [&](const Glyph& g, double gx, double gy) {
      const Quad q{&g, static_cast<int>(gx), static_cast<int>(gy)};
      x0 = quads.empty() ? q.x : std::min(x0, q.x);
      y0 = quads.empty() ? q.y : std::min(y0, q.y);
      x1 = quads.empty() ? q.x + g.w : std::max(x1, q.x + g.w);
      y1 = quads.empty() ? q.y + g.h : std::max(y1, q.y + g.h);
      quads.push_back(q);
    });
    if (quads.empty()) return;
    const int w = x1 - x0, h = y1 - y0;
    std::vector<float> img(static_cast<std::size_t>(w) * h * 4, 0.0f);
    for (int pass = op.halo.a > 0 ? 0 : 1; pass < 2; ++pass) {
      const Rgba c = pass == 0 ? op.halo : op.colour;
      const std::vector<std::uint8_t>& cover = pass == 0 ? f.glow : f.ink;
      const float rgb[3] = {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f};
      for (const Quad& q : quads)
        for (int gy = 0; gy < q.g->h; ++gy)
          for (int gx = 0; gx < q.g->w; ++gx) {
            const std::uint8_t v =
                cover[static_cast<std::size_t>(q.g->ay + gy) * f.atlasW + q.g->ax + gx];
            if (v == 0) continue;
            const float a = (c.a / 255.0f) * (v / 255.0f);
            float* d = &img[(static_cast<std::size_t>(q.y - y0 + gy) * w + (q.x - x0 + gx)) * 4];
            for (int k = 0; k < 3; ++k) d[k] = rgb[k] * a + d[k] * (1 - a);
            d[3] = a + d[3] * (1 - a);
          }
    }
    std::vector<std::uint8_t> bytes(img.size());
    for (std::size_t k = 0; k < img.size(); ++k)
      bytes[k] = static_cast<std::uint8_t>(std::lround(std::clamp(img[k], 0.0f, 1.0f) * 255));
    // Only the texels with some opacity are drawn (the glyphs' quads have empty margins).
    int ix0 = w, iy0 = h, ix1 = 0, iy1 = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (bytes[(static_cast<std::size_t>(y) * w + x) * 4 + 3] != 0) {
          ix0 = std::min(ix0, x), iy0 = std::min(iy0, y);
          ix1 = std::max(ix1, x + 1), iy1 = std::max(iy1, y + 1);
        }
    if (ix1 <= ix0) {
      sp.cache.emplace(std::move(key), std::vector<Sprites::Piece>{});
      return;
    }
    // Pieces at most the atlas wide; a full atlas is emptied once what uses it is drawn.
    assert(h <= kAtlasH && "a line of text is lower than the sprite atlas");
    std::vector<Sprites::Piece> pieces;
    bool emptied = false;
    for (int from = ix0; from < ix1; from += kAtlasW) {
      const int pw = std::min(kAtlasW, ix1 - from);
      Sprites::Piece piece{0, 0, pw, iy1 - iy0, x0 + from, y0 + iy0};
      if (!sp.place(pw, iy1 - iy0, piece.ax, piece.ay)) {
        // A text that does not fit even the emptied atlas keeps the pieces that fit.
        if (emptied) break;
        emptied = true;
        batch_->flush(program_, buffer_, sp.texture);
        sp.clear();
        pieces.clear();
        from = ix0 - kAtlasW;  // start this text again in the emptied atlas
        continue;
      }
      pieces.push_back(piece);
    }
    glBindTexture(GL_TEXTURE_2D, sp.texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, w);
    for (const Sprites::Piece& piece : pieces) {
      glPixelStorei(GL_UNPACK_SKIP_PIXELS, piece.dx - x0);
      glPixelStorei(GL_UNPACK_SKIP_ROWS, piece.dy - y0);
      glTexSubImage2D(GL_TEXTURE_2D, 0, piece.ax, piece.ay, piece.w, piece.h, GL_RGBA,
                      GL_UNSIGNED_BYTE, bytes.data());
    }
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    it = sp.cache.emplace(std::move(key), std::move(pieces)).first;
  }
  const double left = std::round(op.x0), top = std::round(op.y0);
  const float shape[4] = {0, 0, 0, kSprite};
  for (const Sprites::Piece& piece : it->second) {
    const double x = left + piece.dx, y = top + piece.dy;
    const float origin[4] = {f32(x - piece.ax), f32(y - piece.ay), 0, 0};
    batch_->box(x, y, x + piece.w, y + piece.h, origin, shape, op.colour);
  }
}

}  // namespace lockstep::render
