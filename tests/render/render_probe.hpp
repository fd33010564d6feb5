#pragma once

// Drawing a scene into an image and reading its pixels, for the render tests.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/model/run.hpp"
#include "render/gl_context.hpp"
#include "render/scene.hpp"

namespace lockstep::render::probe {

struct Rgb {
  int r, g, b;
  bool operator==(const Rgb&) const = default;
};

inline Rgb pixel(const Image& img, int x, int y) {
  const std::uint8_t* p = img.rgb.data() + (static_cast<std::size_t>(y) * img.width + x) * 3;
  return {p[0], p[1], p[2]};
}

inline Rgb pixel(const Image& img, std::pair<int, int> at) {
  return pixel(img, at.first, at.second);
}

/// r1 at p1 takes o1 from p2 to p3; r2 stands in p5; p4 is a wall.
constexpr const char* kDelivery = R"yaml(
map: {grid: "...#.\n....."}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p3)"}
  - {name: r2, start: p5, spec: "true"}
objects:
  - {name: o1, start: p2}
)yaml";

/// The run of kDelivery: r1 moves to p2, picks o1, moves to p3, drops it.
inline std::vector<core::Event> deliveryRun(const core::Problem& p) {
  auto R = [&](const char* n) { return *p.workspace.findRegion(n); };
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  const core::ObjectId o1 = core::ObjectId::fromIndex(0);
  return {{r1, core::ActionKind::Move, R("p1"), R("p2"), {}},
          {r1, core::ActionKind::Pick, R("p2"), R("p2"), o1},
          {r1, core::ActionKind::Move, R("p2"), R("p3"), {}},
          {r1, core::ActionKind::Drop, R("p3"), R("p3"), o1}};
}

/// `s` drawn anew (background and bodies) in a fresh context of `w` x `h`.
inline Image draw(const core::Problem& p, const SceneState& s, int w, int h,
                  const SceneDef& def = defaultSceneDef(), GlBackend b = GlBackend::Auto) {
  std::string why;
  auto ctx = createGlContext(w, h, b, &why);
  EXPECT_TRUE(ctx) << why;
  if (!ctx) return {};
  const Scene scene(p, w, h, def);
  scene.drawBackground();
  scene.drawBodies(s);
  Image img;
  ctx->read(img);
  return img;
}

/// A fresh folder of this test process (runs of the suite may overlap).
inline std::filesystem::path scratch(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string(name) + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace lockstep::render::probe
