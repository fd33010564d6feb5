// Frame by frame: only what changed, and what meets it, is painted again.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/frame_update.hpp"
#include "render/gl_painter.hpp"

namespace lockstep::render {
namespace {

std::vector<PixelRect> boxesOf(const DrawList& list) {
  std::vector<PixelRect> out;
  for (const DrawOp& op : list.ops()) out.push_back(boundsOf(op));
  return out;
}

bool inside(const PixelRect& a, const std::vector<PixelRect>& rects) {
  // Every pixel of `a` (clipped to a 640 x 360 frame) is in one of `rects`.
  for (int y = std::max(a.y0, 0); y < std::min(a.y1, 360); ++y)
    for (int x = std::max(a.x0, 0); x < std::min(a.x1, 640); ++x) {
      bool in = false;
      for (const PixelRect& r : rects) in = in || (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1);
      if (!in) return false;
    }
  return true;
}

TEST(FrameUpdate, AShapeFarFromTheOneThatMovedIsLeftAsItIs) {
  DrawList before, now;
  before.disc(40, 40, 10, {200, 0, 0, 255});
  before.disc(400, 200, 10, {0, 0, 200, 255});
  before.polyline({400, 200, 500, 300}, 2.0, {0, 0, 200, 120});
  now.disc(40, 44, 10, {200, 0, 0, 255});  // moved
  now.disc(400, 200, 10, {0, 0, 200, 255});
  now.polyline({400, 200, 500, 300}, 2.0, {0, 0, 200, 120});
  const FrameUpdate up =
      planFrameUpdate(before.ops(), boxesOf(before), now.ops(), boxesOf(now), 640, 360);
  EXPECT_EQ(up.redraw, (std::vector<std::uint8_t>{1, 0, 0}));
  EXPECT_TRUE(inside(boundsOf(before.ops()[0]), up.restore)) << "where it was is put back";
  EXPECT_TRUE(inside(boundsOf(now.ops()[0]), up.restore));
  EXPECT_FALSE(inside(boundsOf(now.ops()[1]), up.restore));
}

TEST(FrameUpdate, AShapeThatMeetsAChangeIsPaintedAgainAndSoIsWhatMeetsIt) {
  DrawList before, now;
  // A chain: the disc meets the first line, which meets the second; the second disc is alone.
  // The lines are at an angle: the painter cannot cut them exactly to what is put back.
  for (DrawList* l : {&before, &now}) {
    l->polyline({100, 100, 200, 140}, 2.0, {0, 0, 0, 255});
    l->polyline({200, 140, 300, 180}, 2.0, {0, 0, 0, 255});
    l->disc(600, 300, 8, {0, 0, 200, 255});
  }
  before.disc(90, 100, 12, {200, 0, 0, 255});
  now.disc(92, 100, 12, {200, 0, 0, 255});
  const FrameUpdate up =
      planFrameUpdate(before.ops(), boxesOf(before), now.ops(), boxesOf(now), 640, 360);
  EXPECT_EQ(up.redraw, (std::vector<std::uint8_t>{1, 1, 0, 1}));
  const std::vector<PixelRect> nowBoxes = boxesOf(now);
  for (std::size_t j = 0; j < nowBoxes.size(); ++j)
    if (up.redraw[j]) {
      EXPECT_TRUE(inside(nowBoxes[j], up.restore)) << "shape " << j;
    }
}

TEST(FrameUpdate, AnAxisAlignedShapeThatMeetsAChangeIsPaintedAgainOnlyWhereItIsPutBack) {
  DrawList before, now;
  // The same chain with level lines: the first is painted again inside what is put back, so
  // nothing of it outside is put back, and the second line stays as it is.
  for (DrawList* l : {&before, &now}) {
    l->polyline({100, 100, 200, 100}, 2.0, {0, 0, 0, 255});
    l->polyline({200, 100, 300, 100}, 2.0, {0, 0, 0, 255});
    l->disc(600, 300, 8, {0, 0, 200, 255});
  }
  before.disc(90, 100, 12, {200, 0, 0, 255});
  now.disc(92, 100, 12, {200, 0, 0, 255});
  const FrameUpdate up =
      planFrameUpdate(before.ops(), boxesOf(before), now.ops(), boxesOf(now), 640, 360);
  EXPECT_EQ(up.redraw, (std::vector<std::uint8_t>{2, 0, 0, 1}));
  EXPECT_TRUE(inside(boundsOf(now.ops()[3]), up.restore));
  EXPECT_FALSE(inside(boundsOf(now.ops()[0]), up.restore));
}

TEST(FrameUpdate, ShapesInAnotherOrderArePaintedAgain) {
  DrawList before, now;
  before.disc(100, 100, 10, {200, 0, 0, 255});
  before.disc(105, 100, 10, {0, 0, 200, 255});
  now.disc(105, 100, 10, {0, 0, 200, 255});
  now.disc(100, 100, 10, {200, 0, 0, 255});
  const FrameUpdate up =
      planFrameUpdate(before.ops(), boxesOf(before), now.ops(), boxesOf(now), 640, 360);
  // The blue one is kept in the match and painted again where the red one's pixels are put
  // back.
  EXPECT_EQ(up.redraw, (std::vector<std::uint8_t>{2, 1}));
}

TEST(FrameUpdate, SplitLinesKeepsEverySegmentInOrder) {
  DrawList l;
  l.polyline({0, 0, 10, 0, 10, 10, 20, 10}, 1.5, {1, 2, 3, 4});
  const DrawList s = splitLines(l);
  ASSERT_EQ(s.ops().size(), 3u);
  EXPECT_EQ(s.ops()[1].points, (std::vector<float>{10, 0, 10, 10}));
  EXPECT_EQ(s.ops()[2].width, 1.5);
}

}  // namespace
}  // namespace lockstep::render
