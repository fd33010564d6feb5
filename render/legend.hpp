#pragma once

#include <string>

#include "core/model/problem.hpp"
#include "render/draw_list.hpp"
#include "render/layout.hpp"

namespace lockstep::render {

struct SceneState;

/// Widths (pixels) of the legend's columns at `fontPx`.
struct LegendMetrics {
  int pad = 4;     ///< space between columns
  int row = 12;    ///< row height
  int name = 0;    ///< colour swatch and the longest robot name
  int status = 0;  ///< the longest status ("carrying" the longest object name, ...)
  int spec = 0;    ///< the longest spec
  /// A row with every column whole.
  [[nodiscard]] int natural() const { return pad * 5 + name + status + spec; }
};
LegendMetrics legendMetrics(const core::Problem& problem, int fontPx);

/// The legend's fixed parts: its panel and, when every robot fits, each robot's colour, name
/// and spec (shortened to fit).
void legendBackground(const core::Problem& problem, const Layout& layout, DrawList& out);

/// The legend's changing parts: time, team cost, how many specs hold, each robot's status;
/// when not every robot fits, a summary and the robots not done yet.
void legendBodies(const core::Problem& problem, const Layout& layout, const SceneState& state,
                  DrawList& out);

/// What robot `r` is doing in `state`: its status when the state has one, else "done",
/// "carrying O" or "".
std::string statusOf(const core::Problem& problem, const SceneState& state, std::size_t r);

}  // namespace lockstep::render
