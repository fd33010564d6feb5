#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <utility>
#include <vector>

#include "render/map_image.hpp"

namespace lockstep::render {
namespace {

std::uint8_t at(const Image& img, int x, int y) {
  return img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3];
}

const core::Workspace kMap("m", {{true, false, true}, {true, true, true}}, 1.0, {{"dock", {1, 2}}});

TEST(MapImage, WallsAreDarkAndRegionsLight) {
  const Image img = drawMap(kMap, {20, false});
  EXPECT_EQ(img.width, 60);
  EXPECT_EQ(img.height, 40);
  EXPECT_LT(at(img, 30, 10), 100) << "wall cell (row 0, column 1)";
  EXPECT_GT(at(img, 10, 10), 200) << "free cell centre";
  EXPECT_LT(at(img, 0, 25), at(img, 10, 30)) << "grid line at the cell border";
}

TEST(MapImage, LabelsAreDrawnInsideTheirCells) {
  const Image plain = drawMap(kMap, {40, false});
  const Image labelled = drawMap(kMap, {40, true});
  // Some pixels of the centre of cell (1, 2) ("dock") turn dark, none outside the free cells.
  int changed = 0;
  for (int y = 40; y < 80; ++y)
    for (int x = 80; x < 120; ++x) changed += at(plain, x, y) != at(labelled, x, y);
  EXPECT_GT(changed, 10);
  for (int y = 0; y < 40; ++y)
    for (int x = 40; x < 80; ++x) ASSERT_EQ(at(plain, x, y), at(labelled, x, y));
}

// Pixels that differ between `a` and `b`, as (x, y).
std::vector<std::pair<int, int>> changes(const Image& a, const Image& b) {
  std::vector<std::pair<int, int>> out;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (a.rgb[(static_cast<std::size_t>(y) * a.width + x) * 3] !=
          b.rgb[(static_cast<std::size_t>(y) * b.width + x) * 3])
        out.emplace_back(x, y);
  return out;
}

TEST(MapImage, DefaultNamesAreWrittenInTheTopLeftCornerOfTheirCellWhenTheyFit) {
  const std::vector<std::pair<int, int>> ink =
      changes(drawMap(kMap, {40, false}), drawMap(kMap, {40, true}));
  int inFirstCell = 0;  // "p1", cell (0, 0)
  for (auto [x, y] : ink) inFirstCell += x < 20 && y < 20;
  EXPECT_GT(inFirstCell, 5);
}

TEST(MapImage, NamedRegionsAreLabelledWhereDefaultNamesDoNotFit) {
  // 12-pixel cells: too small for "p13", so only "dock" is written, next to its cell (the
  // frames' rule), and nowhere else.
  const std::vector<std::vector<bool>> free(3, std::vector<bool>(8, true));
  const core::Workspace map("m", free, 1.0, {{"dock", {1, 4}}});
  const std::vector<std::pair<int, int>> ink =
      changes(drawMap(map, {12, false}), drawMap(map, {12, true}));
  ASSERT_GT(ink.size(), 10u);
  for (auto [x, y] : ink) {
    EXPECT_TRUE(std::abs(x - 54) <= 30 && (y < 12 || y >= 24)) << x << "," << y;
  }
}

TEST(MapImage, SameMapSameImage) {
  EXPECT_EQ(drawMap(kMap).rgb, drawMap(kMap).rgb);
}

TEST(MapImage, WritesAPng) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-map-image-test.png";
  ASSERT_TRUE(writePng(f, drawMap(kMap)));
  EXPECT_GT(std::filesystem::file_size(f), 100u);
  EXPECT_FALSE(writePng("/nonexistent/dir/x.png", drawMap(kMap)));
}

}  // namespace
}  // namespace lockstep::render
