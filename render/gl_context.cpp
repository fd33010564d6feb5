#include "render/gl_context.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace lockstep::render {
namespace {

// Copies a top-down RGBA buffer into an RGB image.
void toImage(const std::uint8_t* rgba, int w, int h, Image& out) {
  out.width = w;
  out.height = h;
  out.rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(y) * w * 4;
    std::uint8_t* dst = out.rgb.data() + static_cast<std::size_t>(y) * w * 3;
    for (int x = 0; x < w; ++x) {
      dst[3 * x] = src[4 * x];
      dst[3 * x + 1] = src[4 * x + 1];
      dst[3 * x + 2] = src[4 * x + 2];
    }
  }
}

// Mesa's off-screen library. Frames are drawn into the context's own texture (see
// GlContext::makeTarget), so the library's window buffer is a single pixel.
class OsmesaGl final : public GlContext {
 public:
  OsmesaGl(int w, int h) : GlContext(w, h), buffer_(4, 0) {}
  ~OsmesaGl() override {
    if (ctx_) OSMesaDestroyContext(ctx_);
  }
  bool init(std::string* why) {
    ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (!ctx_) return fail(why, "OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
      return fail(why, "OSMesaMakeCurrent failed");
    return makeTarget(why);
  }
  const char* name() const override { return "osmesa"; }

 private:
  static bool fail(std::string* why, const char* what) {
    if (why) *why = what;
    return false;
  }
  ::OSMesaContext ctx_ = nullptr;
  std::vector<std::uint8_t> buffer_;
};

// EGL on Mesa's surfaceless platform, drawing into a pbuffer.
class EglGl final : public GlContext {
 public:
  EglGl(int w, int h) : GlContext(w, h) {}
  ~EglGl() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }
  bool init(std::string* why) {
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) return fail(why, "EGL has no eglGetPlatformDisplayEXT");
    display_ = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY) return fail(why, "no EGL surfaceless display");
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor)) {
      display_ = EGL_NO_DISPLAY;
      return fail(why, "eglInitialize failed");
    }
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_ALPHA_SIZE,
                              8,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT,
                              EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, attribs, &config, 1, &count) || count < 1)
      return fail(why, "no EGL config with an OpenGL pbuffer");
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(why, "eglBindAPI(OpenGL) failed");
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) return fail(why, "eglCreateContext failed");
    const EGLint pbuffer[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};  // frames go to a texture
    surface_ = eglCreatePbufferSurface(display_, config, pbuffer);
    if (surface_ == EGL_NO_SURFACE) return fail(why, "eglCreatePbufferSurface failed");
    if (!eglMakeCurrent(display_, surface_, surface_, context_))
      return fail(why, "eglMakeCurrent failed");
    return makeTarget(why);
  }
  const char* name() const override { return "egl"; }

 private:
  static bool fail(std::string* why, const char* what) {
    if (why) *why = what;
    return false;
  }
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;
};

template <class Backend>
std::unique_ptr<GlContext> make(int w, int h, std::string* why) {
  auto c = std::make_unique<Backend>(w, h);
  if (!c->init(why)) return nullptr;
  return c;
}

}  // namespace

unsigned newRgbaTexture(int w, int h) {
  GLuint tex = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  // One level and nearest filtering: the texture is complete, as image copies require.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  return tex;
}

// Both back-ends draw into a texture of the frame's size bound as the framebuffer: copies
// between it and the saved background are plain memory copies in Mesa (glCopyImageSubData),
// where a textured quad would shade every pixel, and reading it back is the same on both.
// GlPainter::begin's projection puts the frame's top row in the texture's row 0, so the
// texture holds the frame top-down, as a window's framebuffer is held (the rasterizer sees the
// same coordinates as it did drawing into a window, so the pixels are the same).
bool GlContext::makeTarget(std::string* why) {
  target_ = newRgbaTexture(width_, height_);
  GLuint fbo = 0;
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target_, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    if (why) *why = "cannot draw into a texture (framebuffer incomplete)";
    return false;
  }
  glViewport(0, 0, width_, height_);
  pixels_.assign(static_cast<std::size_t>(width_) * height_ * 4, 0);
  return true;
}

const std::uint8_t* GlContext::finish() {
  readInto(pixels_.data());
  return pixels_.data();
}

void GlContext::readInto(std::uint8_t* rgba) {
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
}

void GlContext::read(Image& out) {
  toImage(finish(), width_, height_, out);
}

void GlContext::saveFrame() {
  if (savedTexture_ == 0) savedTexture_ = newRgbaTexture(width_, height_);
  glBindTexture(GL_TEXTURE_2D, 0);
  glCopyImageSubData(target_, GL_TEXTURE_2D, 0, 0, 0, 0, savedTexture_, GL_TEXTURE_2D, 0, 0, 0, 0,
                     width_, height_, 1);
}

void GlContext::restoreRects(const std::vector<PixelRect>& rects) {
  if (savedTexture_ == 0) return;
  for (const PixelRect& r : rects) {
    const int x0 = std::max(r.x0, 0), x1 = std::min(r.x1, width_);
    const int y0 = std::max(r.y0, 0), y1 = std::min(r.y1, height_);
    if (x0 >= x1 || y0 >= y1) continue;
    glCopyImageSubData(savedTexture_, GL_TEXTURE_2D, 0, x0, y0, 0, target_, GL_TEXTURE_2D, 0, x0,
                       y0, 0, x1 - x0, y1 - y0, 1);
  }
}

std::unique_ptr<GlContext> createGlContext(int width, int height, GlBackend backend,
                                           std::string* why) {
  if (width < 1 || height < 1) {
    if (why) *why = "the image needs at least one pixel";
    return nullptr;
  }
  if (backend == GlBackend::OSMesa) return make<OsmesaGl>(width, height, why);
  if (backend == GlBackend::Egl) return make<EglGl>(width, height, why);
  std::string first;
  if (auto c = make<OsmesaGl>(width, height, &first)) return c;
  std::string second;
  if (auto c = make<EglGl>(width, height, &second)) return c;
  if (why) *why = "no offscreen OpenGL: OSMesa: " + first + "; EGL: " + second;
  return nullptr;
}

}  // namespace lockstep::render
