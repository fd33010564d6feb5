#include "render/legend.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "render/font.hpp"
#include "render/scene.hpp"

namespace lockstep::render {
namespace {

constexpr Rgba kInk{40, 40, 40, 255};
constexpr Rgba kMuted{100, 100, 100, 255};
constexpr Rgba kDone{0, 110, 60, 255};

// A robot with nothing left to do: "done" (a co-safe spec held), "holds" (a spec that is not
// co-safe holds on the run from here on: the last lap is over, the team stays).
bool finished(const std::string& status) {
  return status == "done" || status == "holds";
}

// Geometry shared by both halves of the legend.
struct Grid {
  const FontFace* face = nullptr;
  int pad = 4, row = 12, nameW = 0, statusW = 0, colW = 0, top = 0;
  bool everyone = true;  // every robot has its own row
  [[nodiscard]] int x(const Layout& L, int col) const { return L.legend.x0 + pad + col * colW; }
  [[nodiscard]] int y(int row_) const { return top + row_ * row; }
};

Grid gridOf(const core::Problem& p, const Layout& L) {
  Grid g;
  const Font* font = Font::system();
  if (!font) return g;
  g.face = &font->face(L.fontPx);
  const LegendMetrics m = legendMetrics(p, L.fontPx);
  g.pad = m.pad;
  g.row = m.row;
  g.nameW = m.name;
  g.colW = (L.legend.x1 - L.legend.x0 - g.pad) / std::max(1, L.legendColumns);
  g.statusW = std::min(m.status, g.colW * 2 / 5);
  g.top = L.legend.y0 + g.pad + 2 * g.row;
  g.everyone = p.robots.size() <=
               static_cast<std::size_t>(L.legendRows) * static_cast<std::size_t>(L.legendColumns);
  return g;
}

// Colour swatch and name of robot `r` in the row at (x, y).
void nameCell(const core::Problem& p, const Grid& g, std::size_t r, int x, int y, DrawList& out) {
  const int s = g.face->ascent - 2;
  out.rect(x, y + 2, x + s, y + 2 + s, Scene::robotColour(r));
  out.text(x + s + g.pad / 2.0, y, g.face->px, p.robots[r].name, kInk);
}

}  // namespace

LegendMetrics legendMetrics(const core::Problem& p, int fontPx) {
  LegendMetrics m;
  m.pad = std::max(4, fontPx / 2);
  const Font* font = Font::system();
  if (!font) return m;
  const FontFace& f = font->face(fontPx);
  m.row = f.lineHeight + 3;
  std::string robot, object = "o00";
  for (const auto& r : p.robots) {
    m.name = std::max(m.name, fontPx + m.pad + f.width(r.name));
    m.spec = std::max(m.spec, f.width(r.specText));
    if (f.width(r.name) > f.width(robot)) robot = r.name;
  }
  for (const auto& o : p.objects)
    if (f.width(o.name) > f.width(object)) object = o.name;
  m.status =
      std::max({f.width("carrying " + object), f.width("helping " + robot), f.width("patrolling")});
  return m;
}

std::string statusOf(const core::Problem& p, const SceneState& s, std::size_t r) {
  if (r < s.robotStatus.size() && !s.robotStatus[r].empty()) return s.robotStatus[r];
  for (std::size_t o = 0; o < s.holder.size(); ++o)
    if (s.holder[o] == static_cast<int>(r)) return "carrying " + p.objects[o].name;
  if (r < s.robotSatisfied.size() && s.robotSatisfied[r]) return "done";
  return "";
}

void legendBackground(const core::Problem& p, const Layout& L, DrawList& out) {
  if (L.legend.x1 <= L.legend.x0) return;
  out.rect(L.legend.x0, L.legend.y0, L.legend.x1, L.legend.y1, {255, 255, 255, 255});
  if (L.legendBeside)
    out.rect(L.legend.x0, L.legend.y0, L.legend.x0 + 1, L.legend.y1, {200, 200, 200, 255});
  else
    out.rect(L.legend.x0, L.legend.y0, L.legend.x1, L.legend.y0 + 1, {200, 200, 200, 255});
  const Grid g = gridOf(p, L);
  if (!g.face || !g.everyone) return;
  for (std::size_t r = 0; r < p.robots.size(); ++r) {
    const int col = static_cast<int>(r) / std::max(1, L.legendRows);
    const int x = g.x(L, col), y = g.y(static_cast<int>(r) % std::max(1, L.legendRows));
    nameCell(p, g, r, x, y, out);
    const int specX = x + g.nameW + g.statusW + 2 * g.pad;
    const int room = x + g.colW - g.pad - specX;
    const std::string spec = shorten(*g.face, p.robots[r].specText, room);
    if (!spec.empty()) out.text(specX, y, g.face->px, spec, kMuted);
  }
}

void legendBodies(const core::Problem& p, const Layout& L, const SceneState& s, DrawList& out) {
  if (L.legend.x1 <= L.legend.x0) return;
  const Grid g = gridOf(p, L);
  if (!g.face) return;
  const std::size_t n = p.robots.size();
  std::size_t done = 0;
  for (std::size_t r = 0; r < n && r < s.robotSatisfied.size(); ++r) done += s.robotSatisfied[r];
  char line[128];
  std::snprintf(line, sizeof line, "t %.1f s    team cost %g", s.time, s.cost);
  if (s.cycles > 0) {
    // A lasso run: the prefix, then the laps of the cycle.
    const std::size_t len = std::strlen(line);
    if (s.cycle == 0)
      std::snprintf(line + len, sizeof line - len, "    prefix");
    else
      std::snprintf(line + len, sizeof line - len, "    cycle %zu/%zu", s.cycle, s.cycles);
  }
  const int x0 = L.legend.x0 + g.pad, width = L.legend.x1 - L.legend.x0 - 2 * g.pad;
  out.text(x0, L.legend.y0 + g.pad, g.face->px, shorten(*g.face, line, width), kInk);
  std::snprintf(line, sizeof line, "specs satisfied %zu/%zu", done, n);
  out.text(x0, L.legend.y0 + g.pad + g.row, g.face->px, shorten(*g.face, line, width),
           done == n ? kDone : kInk);
  const int rows = std::max(1, L.legendRows);
  if (g.everyone) {
    for (std::size_t r = 0; r < n; ++r) {
      const int col = static_cast<int>(r) / rows;
      const int x = g.x(L, col) + g.nameW + g.pad, y = g.y(static_cast<int>(r) % rows);
      const std::string st = statusOf(p, s, r);
      if (!st.empty())
        out.text(x, y, g.face->px, shorten(*g.face, st, g.statusW), finished(st) ? kDone : kInk);
    }
    return;
  }
  // Not every robot fits: the ones still at work, then how many are left out.
  std::vector<std::size_t> active;
  for (std::size_t r = 0; r < n; ++r)
    if (r < s.robotPresent.size() && s.robotPresent[r] && !finished(statusOf(p, s, r)))
      active.push_back(r);
  const std::size_t slots = static_cast<std::size_t>(rows) * L.legendColumns;
  const std::size_t shown = active.size() <= slots ? active.size() : slots - 1;
  for (std::size_t k = 0; k < shown; ++k) {
    const std::size_t r = active[k];
    const int col = static_cast<int>(k) / rows;
    const int x = g.x(L, col), y = g.y(static_cast<int>(k) % rows);
    nameCell(p, g, r, x, y, out);
    const int room = g.colW - g.nameW - 2 * g.pad;
    out.text(x + g.nameW + g.pad, y, g.face->px, shorten(*g.face, statusOf(p, s, r), room), kInk);
  }
  if (shown < active.size()) {
    std::snprintf(line, sizeof line, "+%zu more at work", active.size() - shown);
    const int col = static_cast<int>(shown) / rows;
    out.text(g.x(L, col), g.y(static_cast<int>(shown) % rows), g.face->px, line, kMuted);
  }
}

}  // namespace lockstep::render
