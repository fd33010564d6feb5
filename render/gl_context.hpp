#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/map_image.hpp"

namespace lockstep::render {

/// A new RGBA8 texture of `w` x `h` texels in the current context, one level with nearest
/// filtering (complete, as image copies require), bound to GL_TEXTURE_2D; its id.
unsigned newRgbaTexture(int w, int h);

/// Which offscreen OpenGL implementation to use.
enum class GlBackend {
  Auto,    ///< OSMesa when it is available, else EGL surfaceless
  OSMesa,  ///< Mesa's off-screen library (Debian 12; removed from Mesa 25.1)
  Egl,     ///< EGL on Mesa's surfaceless platform with a pbuffer
};

/// A rectangle of pixels: columns [x0, x1), rows [y0, y1) from the top.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// An offscreen OpenGL context of a fixed size, current on the calling thread from creation
/// until destruction; creating another context makes that one current instead. The scene
/// code only sees this interface.
class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// "osmesa" or "egl".
  [[nodiscard]] virtual const char* name() const = 0;
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// Finishes drawing and returns the frame: width * height RGBA pixels, rows from the top,
  /// valid until the next call.
  const std::uint8_t* finish();
  /// finish() converted into `out` (RGB, rows from the top).
  void read(Image& out);
  /// Waits for the frame and copies it into `rgba` (width * height * 4 bytes, RGBA, rows from
  /// the top): finish() without the copy into the context's own buffer.
  void readInto(std::uint8_t* rgba);
  /// Keeps a copy of the frame (e.g. a static background drawn once).
  void saveFrame();
  /// Puts back only these parts of the copy (clipped to the frame), pixel for pixel.
  void restoreRects(const std::vector<PixelRect>& rects);

 protected:
  GlContext(int width, int height) : width_(width), height_(height) {}
  /// Once the back-end's context is current: makes a texture of the frame's size the
  /// framebuffer every drawing goes to. False (and `why`) when the driver cannot.
  bool makeTarget(std::string* why);

 private:
  int width_;
  int height_;
  unsigned target_ = 0;               // the texture frames are drawn into
  unsigned savedTexture_ = 0;         // the copy kept by saveFrame
  std::vector<std::uint8_t> pixels_;  // the last frame read back
};

/// Creates a context of `width` x `height` pixels (each at least 1). Returns null and sets
/// `why` when no backend can provide one.
std::unique_ptr<GlContext> createGlContext(int width, int height, GlBackend backend,
                                           std::string* why = nullptr);

}  // namespace lockstep::render
