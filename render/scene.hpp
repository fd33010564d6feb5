#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"
#include "render/gl_context.hpp"

namespace lockstep::render {

/// What one frame shows, in world coordinates (metres, x right, y up).
struct SceneState {
  double time = 0.0;                         ///< seconds, for the header
  double cost = 0.0;                         ///< team cost so far
  std::vector<Eigen::Vector2d> robotAt;      ///< per robot of the problem
  std::vector<std::uint8_t> robotPresent;    ///< per robot: drawn when non-zero
  std::vector<std::uint8_t> robotSatisfied;  ///< per robot: its spec holds
  std::vector<Eigen::Vector2d> objectAt;     ///< per object
  std::vector<int> holder;                   ///< per object: robot index, or -1
};

/// How a scene is laid out.
struct SceneDef {
  bool labels = true;  ///< region names, where they fit inside their cell
  bool header = true;  ///< the header line (time, cost, spec status)
};

/// Default layout: labels and header on.
inline SceneDef defaultSceneDef() {
  return {};
}

/// The thesis' figures as a GL scene: the grid of regions with their names, walls and shelves
/// dark, the regions each spec mentions marked, robots as gray squares with their names,
/// objects as circles (blue on the floor, red while carried), and a header line. Draws with
/// OpenGL 1.x into the current context of the given size; the problem must outlive the scene.
class Scene {
 public:
  Scene(const core::Problem& problem, int width, int height,
        const SceneDef& def = defaultSceneDef());

  /// Draws the static layer (map, names, targets) into the current context.
  void drawBackground() const;
  /// Draws robots, objects and the header over the background; `covered`, when given,
  /// receives rectangles that contain every pixel drawn.
  void drawBodies(const SceneState& state, std::vector<PixelRect>* covered = nullptr) const;
  /// One frame in `ctx`: the first call draws the background and keeps it in the context;
  /// later calls put back only what the previous frame's bodies covered, then draw the bodies.
  /// Same pixels as drawing everything anew.
  void drawFrame(GlContext& ctx, const SceneState& state);

  /// The pixel (column, row from the top) showing world point (x, y).
  [[nodiscard]] std::pair<int, int> pixelOf(double x, double y) const;
  /// The state of the problem's initial team: robots and objects at their start regions.
  [[nodiscard]] SceneState initialState() const;

 private:
  const core::Problem* problem_;
  int width_, height_;
  SceneDef def_;
  int headerPx_ = 0;
  double scale_ = 1.0;  // pixels per metre
  double offsetX_ = 0.0, offsetY_ = 0.0;
  std::vector<std::uint8_t> target_;  // per region: some spec mentions it
  bool haveBackground_ = false;
  std::vector<PixelRect> covered_;  // by the bodies of the last frame drawn with drawFrame
};

}  // namespace lockstep::render
