#include <gtest/gtest.h>

#include "maps/map_loader.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::maps {
namespace {

std::string errorOf(const std::string& text) {
  try {
    loadMapFromString(text, "m.map");
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

TEST(MapLoader, LoadsGridAliasesAndCellSize) {
  const core::Workspace w = loadMapFromString(
      "name: hall\ncell_size: 0.5\ngrid: |\n  ..#\n  ...\nnames:\n  dock: [1, 2]\n", "m.yaml");
  EXPECT_EQ(w.name(), "hall");
  EXPECT_EQ(w.cellSize(), 0.5);
  EXPECT_EQ(w.regionCount(), 5u);
  EXPECT_EQ(w.regionName(*w.regionAt({1, 2})), "dock");
}

TEST(MapLoader, RejectsBadAliases) {
  EXPECT_EQ(errorOf("grid: '..#'\nnames: {dock: [0, 2]}\n"),
            "m.map:2:15: error: cell [0, 2] of region 'dock' is a wall");
  EXPECT_EQ(errorOf("grid: '..#'\nnames: {dock: [4, 0]}\n"),
            "m.map:2:15: error: cell [4, 0] of region 'dock' is outside the 1x3 grid");
  EXPECT_EQ(errorOf("grid: '...'\nnames: {p2: [0, 0]}\n"),
            "m.map:2:9: error: region name 'p2' is the default name of another cell");
  EXPECT_EQ(errorOf("grid: '...'\nnames: {a: [0, 0], b: [0, 0]}\n"),
            "m.map:2:23: error: cell [0, 0] already has a name");
  EXPECT_EQ(errorOf("grid: '...'\nnames: {a: 3}\n"),
            "m.map:2:12: error: region 'a' needs a cell [row, col]");
}

TEST(MapLoader, RejectsAGridWithoutFreeCells) {
  EXPECT_EQ(errorOf("grid: '###'\n"), "m.map:1:7: error: the grid has no free cell");
}

TEST(MapLoader, RejectsNonPositiveCellSize) {
  EXPECT_EQ(errorOf("cell_size: 0\ngrid: '.'\n"),
            "m.map:1:12: error: cell_size must be positive, not 0");
}

TEST(MovingAi, LoadsTheOctileFormat) {
  const core::Workspace w =
      loadMapFromString("type octile\nheight 2\nwidth 3\nmap\n.G@\nT..\n", "tiny.map");
  EXPECT_EQ(w.name(), "tiny");
  EXPECT_EQ(w.regionCount(), 4u);
  EXPECT_FALSE(w.isFree({0, 2}));
  EXPECT_TRUE(w.isFree({0, 1}));
}

TEST(MovingAi, ReportsBadHeadersAndSizes) {
  EXPECT_EQ(errorOf("type hex\nheight 1\nwidth 1\nmap\n.\n"),
            "m.map:1:6: error: unsupported MovingAI map type 'hex' (expected octile)");
  EXPECT_EQ(errorOf("type octile\nheigth 1\nwidth 1\nmap\n.\n"),
            "m.map:2:1: error: expected 'height' in MovingAI header, found 'heigth'");
  EXPECT_EQ(errorOf("type octile\nheight 0\nwidth 1\nmap\n.\n"),
            "m.map:2:8: error: 'height' must be a positive integer");
  EXPECT_EQ(errorOf("type octile\nheight 2\nwidth 2\nmap\n..\n.\n"),
            "m.map:6:2: error: row has 1 cells, header says width 2");
  EXPECT_EQ(errorOf("type octile\nheight 3\nwidth 2\nmap\n..\n..\n"),
            "m.map:7:1: error: map has 2 rows, header says height 3");
  EXPECT_EQ(errorOf("type octile\nheight 1\nwidth 2\nmap\n.x\n"),
            "m.map:5:2: error: invalid MovingAI map character 'x'");
  EXPECT_EQ(errorOf("type octile\nheight 1\nwidth 2\nmap\n@@\n"),
            "m.map:1:1: error: map has no free cell");
}

TEST(MovingAi, LoadsTheRealBenchmarkMaps) {
  const auto dir = testing::dataDir() / "movingai";
  ASSERT_TRUE(std::filesystem::exists(dir)) << "missing " << dir << " (data/ of the repository)";
  const struct {
    const char* file;
    std::size_t free;
    int rows, cols;
  } maps[] = {{"warehouse-10-20-10-2-1.map", 5699, 63, 161},
              {"random-32-32-10.map", 922, 32, 32},
              {"den312d.map", 2445, 0, 0}};
  for (const auto& m : maps) {
    SCOPED_TRACE(m.file);
    const core::Workspace w = loadMap(dir / m.file);
    EXPECT_EQ(w.regionCount(), m.free);
    if (m.rows > 0) {
      EXPECT_EQ(w.rows(), m.rows);
      EXPECT_EQ(w.cols(), m.cols);
    }
  }
}

TEST(MapLoader, ReportsAMissingFile) {
  try {
    loadMap("/nonexistent/x.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostic().str(),
              "/nonexistent/x.yaml:1:1: error: cannot read map file: No such file or directory");
  }
}

}  // namespace
}  // namespace lockstep::maps
