#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lockstep::render {

/// A colour with opacity, 8 bits per channel.
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Rgba&) const = default;
};

/// One shape of a frame, in pixels (x right, y down from the top-left corner). The same list
/// is painted by OpenGL (frames, PNG figures) and written as SVG (vector figures).
struct DrawOp {
  enum class Kind {
    Rect,      ///< filled box x0..x1, y0..y1; `smooth`: anti-aliased edges (else pixel-aligned)
    Disc,      ///< filled circle at (x0, y0) of radius x1
    Ring,      ///< circle outline at (x0, y0), outer radius x1, `width` thick (inside)
    Polyline,  ///< open line through `points` (x, y pairs), `width` thick
    Text,      ///< `text` in Font::system() at `fontPx`, top-left (x0, y0), `halo` behind
  };
  Kind kind = Kind::Rect;
  Rgba colour;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width = 1.0;
  bool smooth = false;
  std::vector<float> points;
  std::string text;
  int fontPx = 0;
  Rgba halo{255, 255, 255, 0};  ///< alpha 0: no halo
  /// Every field the pixels depend on is the same.
  bool operator==(const DrawOp&) const = default;
};

/// Shapes painted in order, later ones on top.
class DrawList {
 public:
  void rect(double x0, double y0, double x1, double y1, Rgba c, bool smooth = false) {
    DrawOp op;
    op.kind = DrawOp::Kind::Rect;
    op.colour = c;
    op.x0 = x0, op.y0 = y0, op.x1 = x1, op.y1 = y1;
    op.smooth = smooth;
    ops_.push_back(std::move(op));
  }
  void disc(double cx, double cy, double r, Rgba c) {
    DrawOp op;
    op.kind = DrawOp::Kind::Disc;
    op.colour = c;
    op.x0 = cx, op.y0 = cy, op.x1 = r;
    ops_.push_back(std::move(op));
  }
  void ring(double cx, double cy, double r, double width, Rgba c) {
    DrawOp op;
    op.kind = DrawOp::Kind::Ring;
    op.colour = c;
    op.x0 = cx, op.y0 = cy, op.x1 = r;
    op.width = width;
    ops_.push_back(std::move(op));
  }
  void polyline(std::vector<float> points, double width, Rgba c) {
    if (points.size() < 4) return;
    DrawOp op;
    op.kind = DrawOp::Kind::Polyline;
    op.colour = c;
    op.points = std::move(points);
    op.width = width;
    ops_.push_back(std::move(op));
  }
  void text(double x, double y, int px, std::string t, Rgba c, Rgba halo = {255, 255, 255, 0}) {
    DrawOp op;
    op.kind = DrawOp::Kind::Text;
    op.colour = c;
    op.x0 = x, op.y0 = y;
    op.fontPx = px;
    op.text = std::move(t);
    op.halo = halo;
    ops_.push_back(std::move(op));
  }
  void append1(const DrawOp& op) { ops_.push_back(op); }
  void append(const DrawList& other) {
    ops_.insert(ops_.end(), other.ops_.begin(), other.ops_.end());
  }
  void clear() { ops_.clear(); }
  [[nodiscard]] const std::vector<DrawOp>& ops() const { return ops_; }

 private:
  std::vector<DrawOp> ops_;
};

}  // namespace lockstep::render
