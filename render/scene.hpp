#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/model/problem.hpp"
#include "render/draw_list.hpp"
#include "render/gl_context.hpp"
#include "render/gl_painter.hpp"
#include "render/labels.hpp"
#include "render/layout.hpp"

namespace lockstep::render {

/// What one frame shows, in world coordinates (metres, x right, y up).
struct SceneState {
  double time = 0.0;                         ///< seconds, for the legend
  double cost = 0.0;                         ///< team cost so far
  std::vector<Eigen::Vector2d> robotAt;      ///< per robot of the problem
  std::vector<std::uint8_t> robotPresent;    ///< per robot: drawn when non-zero
  std::vector<std::uint8_t> robotSatisfied;  ///< per robot: its spec holds
  std::vector<Eigen::Vector2d> objectAt;     ///< per object
  std::vector<int> holder;                   ///< per object: robot index, or -1
  /// Per robot, when set: what it is doing ("moving", "carrying o3", "helping r7", "waiting",
  /// "done"), for the legend.
  std::vector<std::string> robotStatus;
  /// Per robot, when set: the cell centres it will visit next, in order (drawn thin).
  std::vector<std::vector<Eigen::Vector2d>> robotPath;
  /// Per robot, when set: where it was lately, oldest first (the trail).
  std::vector<std::vector<Eigen::Vector2d>> robotTrail;
  /// A lasso run (prefix, then `cycles` laps of the cycle; 0: not one): the lap under way (0
  /// in the prefix), for the legend's "cycle 1/2".
  std::size_t cycle = 0;
  std::size_t cycles = 0;
};

/// The thesis' figures as a scene: the grid of regions (walls and shelves dark) with the named
/// ones labelled, each robot's goal regions marked in its colour, its keep-out regions
/// (keepOutRegions) hatched in its colour, robots as gray squares
/// inscribed in their physical discs (ringed in their colour), objects as circles (blue on the
/// floor, red while carried) with their names, and a legend panel (time, team cost, each
/// robot's spec and status). The scene is a DrawList in pixels: painted with OpenGL into the
/// current context of the given size, or written as SVG. The problem must outlive the scene.
class Scene {
 public:
  Scene(const core::Problem& problem, int width, int height,
        const SceneDef& def = defaultSceneDef());

  /// The static layer: map, region names, goal marks, the legend's fixed parts.
  [[nodiscard]] const DrawList& background() const { return background_; }
  /// What changes from frame to frame: paths, trails, robots, objects, their labels, the
  /// legend's time, cost and statuses.
  [[nodiscard]] DrawList bodies(const SceneState& state) const;

  /// Paints the background into the current context.
  void drawBackground() const;
  /// Paints the bodies over the background.
  void drawBodies(const SceneState& state) const;
  /// One frame in `ctx`: the first call draws the background and keeps it in the context;
  /// later calls paint again only the bodies that changed since the previous call and those
  /// that meet them, over their pixels put back from the background (planFrameUpdate). Same
  /// pixels as drawing everything anew.
  void drawFrame(GlContext& ctx, const SceneState& state);

  /// The pixel (column, row from the top) showing world point (x, y).
  [[nodiscard]] std::pair<int, int> pixelOf(double x, double y) const;
  /// The state of the problem's initial team: robots and objects at their start regions.
  [[nodiscard]] SceneState initialState() const;
  [[nodiscard]] const Layout& layout() const { return layout_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// Robot `r`'s colour (colour-blind-safe palette, repeating after 8).
  [[nodiscard]] static Rgba robotColour(std::size_t r);

 private:
  void buildBackground();
  void hatchKeepOut(DrawList& bg) const;
  [[nodiscard]] DrawList mapBodies(const SceneState& s) const;
  [[nodiscard]] std::vector<Eigen::Vector2d> objectPixels(const SceneState& s) const;
  void drawRobots(const SceneState& s, const std::vector<Eigen::Vector2d>& objectsAt, DrawList& out,
                  std::vector<PixelRect>& taken) const;
  void drawObjects(const SceneState& s, const std::vector<Eigen::Vector2d>& at, DrawList& out,
                   std::vector<PixelRect>& taken) const;
  [[nodiscard]] Eigen::Vector2d px(const Eigen::Vector2d& world) const;

  const core::Problem* problem_;
  int width_, height_;
  SceneDef def_;
  Layout layout_;
  std::vector<std::vector<std::size_t>> goals_;    // per region: robots whose spec names it
  std::vector<std::vector<std::size_t>> keepOut_;  // per region: robots kept out (hatched)
  DrawList background_;
  std::vector<PixelRect> staticLabels_;  // named regions' labels, which bodies' labels avoid
  PlainLabels plainLabels_;              // default region names, which robots' names may hide
  mutable GlPainter painter_;            // font textures of the current context
  bool haveBackground_ = false;
  DrawList last_;                     // the bodies of the last frame drawn with drawFrame
  std::vector<PixelRect> lastBoxes_;  // boundsOf each of them
};

}  // namespace lockstep::render
