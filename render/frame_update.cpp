#include "render/frame_update.hpp"

#include "render/gl_painter.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <string_view>

namespace lockstep::render {
namespace {

constexpr int kTile = 16;

// Tiles of kTile pixels, marked where pixels are put back.
class TileMask {
 public:
  TileMask(int width, int height)
      : w_(width),
        h_(height),
        tw_((width + kTile - 1) / kTile),
        th_((height + kTile - 1) / kTile),
        set_(static_cast<std::size_t>(tw_) * th_, 0) {}
  // Tiles of `r` clipped to the frame (x0, y0, x1, y1 inclusive); false when outside.
  bool span(const PixelRect& r, int& x0, int& y0, int& x1, int& y1) const {
    if (r.x1 <= 0 || r.y1 <= 0 || r.x0 >= w_ || r.y0 >= h_ || r.x1 <= r.x0 || r.y1 <= r.y0)
      return false;
    x0 = std::max(0, r.x0) / kTile, x1 = (std::min(w_, r.x1) - 1) / kTile;
    y0 = std::max(0, r.y0) / kTile, y1 = (std::min(h_, r.y1) - 1) / kTile;
    return true;
  }
  void mark(const PixelRect& r) {
    int x0, y0, x1, y1;
    if (!span(r, x0, y0, x1, y1)) return;
    for (int y = y0; y <= y1; ++y)
      std::memset(&set_[static_cast<std::size_t>(y) * tw_ + x0], 1, x1 - x0 + 1);
  }
  [[nodiscard]] bool meets(const PixelRect& r) const {
    int x0, y0, x1, y1;
    if (!span(r, x0, y0, x1, y1)) return false;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (set_[static_cast<std::size_t>(y) * tw_ + x]) return true;
    return false;
  }
  // The marked tiles as runs along rows, a run joined with the one just above it when both
  // span the same columns.
  [[nodiscard]] std::vector<PixelRect> runs() const {
    std::vector<PixelRect> out;
    std::vector<std::size_t> above, here;  // runs of the row above and of this row
    for (int y = 0; y < th_; ++y) {
      here.clear();
      for (int x = 0; x < tw_;) {
        if (!set_[static_cast<std::size_t>(y) * tw_ + x]) {
          ++x;
          continue;
        }
        int e = x;
        while (e < tw_ && set_[static_cast<std::size_t>(y) * tw_ + e]) ++e;
        const PixelRect r{x * kTile, y * kTile, std::min(w_, e * kTile),
                          std::min(h_, (y + 1) * kTile)};
        auto same = std::find_if(above.begin(), above.end(), [&](std::size_t k) {
          return out[k].x0 == r.x0 && out[k].x1 == r.x1;
        });
        if (same != above.end()) {
          out[*same].y1 = r.y1;
          here.push_back(*same);
        } else {
          here.push_back(out.size());
          out.push_back(r);
        }
        x = e;
      }
      std::swap(above, here);
    }
    return out;
  }

 private:
  int w_, h_, tw_, th_;
  std::vector<std::uint8_t> set_;
};

std::size_t hashOf(const DrawOp& op) {
  std::size_t h = static_cast<std::size_t>(op.kind);
  auto mix = [&h](std::size_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  for (double v : {op.x0, op.y0, op.x1, op.y1}) mix(std::hash<double>{}(v));
  mix(std::hash<std::string_view>{}(op.text));
  for (float p : op.points) mix(std::hash<float>{}(p));
  mix((static_cast<std::size_t>(op.colour.r) << 24) | (op.colour.g << 16) | (op.colour.b << 8) |
      op.colour.a);
  return h;
}

}  // namespace

FrameUpdate planFrameUpdate(const std::vector<DrawOp>& before,
                            const std::vector<PixelRect>& beforeBoxes,
                            const std::vector<DrawOp>& now, const std::vector<PixelRect>& nowBoxes,
                            int width, int height) {
  // Shapes of both frames in the same order (a common subsequence, matched greedily): the
  // shapes of `before` sorted by hash, each group of one hash in order, with a cursor per
  // group past the shapes no longer to be matched.
  std::vector<std::pair<std::size_t, std::size_t>> byHash;  // (hash, index in before)
  byHash.reserve(before.size());
  for (std::size_t i = 0; i < before.size(); ++i) byHash.emplace_back(hashOf(before[i]), i);
  std::sort(byHash.begin(), byHash.end());
  std::vector<std::size_t> cursor(byHash.size());  // per group's first entry
  for (std::size_t k = 0; k < byHash.size(); ++k) cursor[k] = k;
  std::vector<std::uint8_t> keptBefore(before.size(), 0);
  FrameUpdate up;
  up.redraw.assign(now.size(), 1);
  std::size_t next = 0;  // matches come from before[next...]
  for (std::size_t j = 0; j < now.size(); ++j) {
    const std::size_t h = hashOf(now[j]);
    const auto first =
        std::lower_bound(byHash.begin(), byHash.end(), std::make_pair(h, std::size_t{0}));
    if (first == byHash.end() || first->first != h) continue;
    std::size_t& c = cursor[static_cast<std::size_t>(first - byHash.begin())];
    while (c < byHash.size() && byHash[c].first == h &&
           (byHash[c].second < next || before[byHash[c].second] != now[j]))
      ++c;
    if (c == byHash.size() || byHash[c].first != h) continue;
    keptBefore[byHash[c].second] = 1;
    up.redraw[j] = 0;
    next = byHash[c].second + 1;
    ++c;
  }
  // Pixels of the shapes gone or new are put back.
  TileMask mask(width, height);
  for (std::size_t i = 0; i < before.size(); ++i)
    if (!keptBefore[i]) mask.mark(beforeBoxes[i]);
  for (std::size_t j = 0; j < now.size(); ++j)
    if (up.redraw[j]) mask.mark(nowBoxes[j]);
  // A kept shape that meets them is painted again only there (clipped) when the painter cuts
  // it exactly; otherwise it is painted whole, so its pixels are put back too, until no kept
  // shape meets what is put back.
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t j = 0; j < now.size(); ++j)
      if (!up.redraw[j] && mask.meets(nowBoxes[j])) {
        if (clipsExactly(now[j])) {
          up.redraw[j] = 2;
          continue;
        }
        up.redraw[j] = 1;
        mask.mark(nowBoxes[j]);
        grew = true;
      }
  }
  up.restore = mask.runs();
  return up;
}

DrawList splitLines(const DrawList& list) {
  DrawList out;
  for (const DrawOp& op : list.ops()) {
    if (op.kind != DrawOp::Kind::Polyline || op.points.size() <= 4) {
      out.append1(op);
      continue;
    }
    for (std::size_t i = 0; i + 3 < op.points.size(); i += 2)
      out.polyline({op.points[i], op.points[i + 1], op.points[i + 2], op.points[i + 3]}, op.width,
                   op.colour);
  }
  return out;
}

}  // namespace lockstep::render
