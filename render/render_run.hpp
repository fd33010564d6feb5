#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "render/gl_context.hpp"
#include "render/motion.hpp"
#include "render/scene.hpp"
#include "render/timeline.hpp"

namespace lockstep::render {

/// The file format of figures.
enum class FigureFormat {
  Png,  ///< drawn by OpenGL, like the frames
  Svg,  ///< vector: the same shapes as SVG elements, text as text
};

/// What renderRun writes.
struct RenderDef {
  int width = 0;       ///< pixels; 0 (with height 0): autoFrameSize
  int height = 0;      ///< pixels
  int fps = 30;        ///< frames per second of video
  double speed = 1.0;  ///< simulated seconds per second of video (10: a time-lapse)
  GlBackend backend = GlBackend::Auto;
  std::filesystem::path outDir;                ///< frames go to outDir/frames/frame-NNNNN.png
  bool frames = true;                          ///< write the PNG frames (needs outDir)
  std::optional<std::filesystem::path> video;  ///< also encode an MP4 here
  /// outDir/figures/step-NNN.png (or .svg) per discrete step, step-000 the initial state, and
  /// contact-sheet.png (.svg)
  bool figures = false;
  FigureFormat figureFormat = FigureFormat::Png;
  SceneDef scene = defaultSceneDef();
  TimelineDef timeline = defaultTimelineDef();
  /// A lasso run (prefix, then `cycles` laps of the cycle; 0: not one): the lap of each event
  /// of the motion (0 in the prefix), for the legend ("cycle 1/2") and the robots' statuses.
  std::vector<std::uint32_t> eventLaps;
  std::size_t cycles = 0;
  /// Called after each frame with the fraction done (0..1), when set.
  std::function<void(double)> progress;
};

/// Default: frame size from the map, 30 fps, real time, PNG frames, no video, no figures.
inline RenderDef defaultRenderDef() {
  return {};
}

/// What renderRun did.
struct RenderReport {
  bool ok = false;
  std::string error;          ///< when !ok
  std::string backend;        ///< "osmesa" or "egl"
  int width = 0, height = 0;  ///< frame size used (pixels)
  std::size_t frames = 0;     ///< frames rendered
  std::size_t figures = 0;    ///< figure PNGs written
  double seconds = 0.0;       ///< wall time
};

/// Renders a run of `problem` as the thesis' figures: frames at `fps` along `motion` (physical
/// poses or a discrete timeline), optionally an MP4 and one figure per step. Deterministic:
/// the same input gives the same pixels.
RenderReport renderRun(const core::Problem& problem, const Motion& motion,
                       const RenderDef& def = defaultRenderDef());

/// renderRun along the discrete Timeline of `events` (in effect order), timed by def.timeline.
RenderReport renderRun(const core::Problem& problem, const std::vector<core::Event>& events,
                       const RenderDef& def = defaultRenderDef());

}  // namespace lockstep::render
