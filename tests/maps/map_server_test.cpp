#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <stb_image_write.h>

#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::maps {
namespace {

namespace fs = std::filesystem;

class MapServer : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("lockstep-map-server-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A binary PGM (P5) of `w` x `h` pixels, rows from the top.
  void pgm(const std::string& name, int w, int h, const std::vector<unsigned char>& px) {
    std::ofstream f(dir_ / name, std::ios::binary);
    f << "P5\n" << w << " " << h << "\n255\n";
    f.write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size()));
  }
  fs::path yaml(const std::string& text) {
    std::ofstream(dir_ / "map.yaml") << text;
    return dir_ / "map.yaml";
  }
  std::string errorOf(const std::string& text) {
    try {
      loadMap(yaml(text));
    } catch (const LoadError& e) {
      return e.diagnostic().str().substr((dir_ / "map.yaml").string().size());
    }
    return "no error";
  }
  fs::path dir_;
};

constexpr unsigned char W = 254, B = 0, G = 180;  // free, occupied, unknown (with defaults)

TEST_F(MapServer, CellIsFreeOnlyWhenAllItsPixelsAreFree) {
  // 4x4 pixels of 0.5 m, cells of 1 m: 2x2 cells. One dark pixel blocks the top-left cell,
  // one unknown pixel the bottom-right one.
  pgm("m.pgm", 4, 4,
      {W, W, W, W,  //
       W, B, W, W,  //
       W, W, W, W,  //
       W, W, W, G});
  const core::Workspace ws =
      loadMap(yaml("image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\ncell_size: 1.0\n"));
  EXPECT_EQ(ws.rows(), 2);
  EXPECT_EQ(ws.cols(), 2);
  EXPECT_FALSE(ws.isFree({0, 0}));
  EXPECT_TRUE(ws.isFree({0, 1}));
  EXPECT_TRUE(ws.isFree({1, 0}));
  EXPECT_FALSE(ws.isFree({1, 1}));
  EXPECT_EQ(ws.name(), "map");
}

TEST_F(MapServer, NegateInvertsTheImage) {
  pgm("m.pgm", 2, 1, {B, W});
  const core::Workspace ws = loadMap(yaml("image: m.pgm\nresolution: 1\nnegate: 1\n"));
  EXPECT_TRUE(ws.isFree({0, 0}));
  EXPECT_FALSE(ws.isFree({0, 1}));
}

TEST_F(MapServer, OriginPlacesTheLowerLeftCornerInTheWorld) {
  pgm("m.pgm", 4, 2, {W, W, W, W, W, W, W, W});
  const core::Workspace ws =
      loadMap(yaml("image: m.pgm\nresolution: 0.25\norigin: [-2.0, 3.5, 0.0]\ncell_size: 0.5\n"));
  EXPECT_EQ(ws.cols(), 2);
  EXPECT_EQ(ws.rows(), 1);
  EXPECT_DOUBLE_EQ(ws.bounds().minX, -2.0);
  EXPECT_DOUBLE_EQ(ws.bounds().minY, 3.5);
  const Eigen::Vector2d c = ws.centre(*ws.regionAt({0, 1}));
  EXPECT_DOUBLE_EQ(c.x(), -1.25);
  EXPECT_DOUBLE_EQ(c.y(), 3.75);
}

TEST_F(MapServer, CutsCellsFromTheLowerLeftCorner) {
  // 3x3 pixels, cells of 2 pixels: one cell from the bottom-left 2x2 block; the top row and the
  // right column are left out. The dark pixel in the top row therefore does not matter.
  pgm("m.pgm", 3, 3,
      {B, B, B,  //
       W, W, B,  //
       W, W, B});
  const core::Workspace ws = loadMap(yaml("image: m.pgm\nresolution: 0.5\n"));
  EXPECT_EQ(ws.rows(), 1);
  EXPECT_EQ(ws.cols(), 1);
  EXPECT_TRUE(ws.isFree({0, 0}));
}

TEST_F(MapServer, ReadsPngImages) {
  const unsigned char px[] = {W, B, W, W};
  ASSERT_TRUE(stbi_write_png((dir_ / "m.png").string().c_str(), 4, 1, 1, px, 4));
  const core::Workspace ws = loadMap(yaml("image: m.png\nresolution: 1.0\n"));
  EXPECT_EQ(ws.regionCount(), 3u);
  EXPECT_FALSE(ws.isFree({0, 1}));
}

TEST_F(MapServer, LoadsThroughAScenarioMapPath) {
  pgm("m.pgm", 3, 1, {W, W, W});
  yaml("image: m.pgm\nresolution: 1\n");
  std::ofstream(dir_ / "s.yaml")
      << "map: map.yaml\nrobots: [{name: r1, start: p1, spec: 'F at(p3)'}]\n";
  const core::Problem p = loadScenario(dir_ / "s.yaml");
  EXPECT_EQ(p.workspace.regionCount(), 3u);
}

TEST_F(MapServer, ReportsBadInput) {
  pgm("m.pgm", 2, 2, {W, W, W, W});
  pgm("dark.pgm", 2, 2, {B, B, B, B});
  std::ofstream(dir_ / "junk.pgm") << "not an image";
  EXPECT_EQ(errorOf("image: none.pgm\nresolution: 1\n")
                .rfind(":1:8: error: image 'none.pgm' not found", 0),
            0u);
  EXPECT_EQ(errorOf("image: junk.pgm\nresolution: 1\n")
                .rfind(":1:8: error: cannot read image 'junk.pgm'", 0),
            0u);
  EXPECT_EQ(errorOf("image: m.pgm\n"), ":1:1: error: the map_server map has no 'resolution'");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 0\n"),
            ":2:13: error: resolution must be positive, not 0");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1\noccupied_thresh: 1.5\n"),
            ":3:18: error: occupied_thresh must lie in [0, 1], not 1.5");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1\nfree_thresh: 0.7\noccupied_thresh: 0.6\n"),
            ":3:14: error: free_thresh must be below occupied_thresh");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 0.3\ncell_size: 1.0\n"),
            ":3:12: error: cell_size (1.000000 m) must be a whole number of pixels of 0.300000 m");
  EXPECT_EQ(
      errorOf("image: dark.pgm\nresolution: 1\n"),
      ":1:8: error: image 'dark.pgm' has no free cell of 1 m at any cell size (no free pixel)");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1\norigin: [0, 0, 0.5]\n"),
            ":3:16: error: rotated map origins (yaw != 0) are not supported");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1\nmode: raw\n"),
            ":3:7: error: mode 'raw' is not supported (trinary or scale)");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1\nnegate: 2\n"),
            ":3:9: error: negate must be 0 or 1");
  EXPECT_EQ(errorOf("image: m.pgm\nresolution: 1\ncolor: red\n"),
            ":3:1: error: unknown key 'color' in the map_server map (expected image, resolution, "
            "origin, negate, "
            "occupied_thresh, free_thresh, mode, cell_size, name)");
}

// A TurtleBot3-world-like arena: 4 m x 4 m at 0.05 m per pixel, a wall 0.1 m thick around it
// and a 3 x 3 grid of round pillars (radius 0.15 m, 1.1 m apart). Every 1 m cell touches a wall
// or a pillar; smaller cells fit between them.
void writeArena(const fs::path& dir) {
  constexpr int kSize = 80;
  std::vector<unsigned char> px(kSize * kSize, W);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      bool occupied = x < 2 || y < 2 || x >= kSize - 2 || y >= kSize - 2;
      for (int cy : {18, 40, 62})
        for (int cx : {18, 40, 62}) occupied |= (x - cx) * (x - cx) + (y - cy) * (y - cy) <= 9;
      if (occupied) px[static_cast<std::size_t>(y * kSize + x)] = B;
    }
  }
  std::ofstream f(dir / "arena.pgm", std::ios::binary);
  f << "P5\n" << kSize << " " << kSize << "\n255\n";
  f.write(reinterpret_cast<const char*>(px.data()), static_cast<std::streamsize>(px.size()));
}

TEST_F(MapServer, NoFreeCellNamesACellSizeThatHasFreeCells) {
  writeArena(dir_);
  const std::string error = errorOf("image: arena.pgm\nresolution: 0.05\n");
  EXPECT_EQ(error,
            ":1:8: error: image 'arena.pgm' has no free cell of 1 m; cells of 0.55 m have 27 free "
            "(cell_size: 0.55, or --cell-size 0.55 for map info)");
  // The size it names works: the largest whose free cells cover half the free pixels (27 cells
  // of 11 x 11 pixels, 59 % of 5515; 0.75 m has one free cell, 0.6 m ten).
  EXPECT_EQ(loadMap(dir_ / "map.yaml", 0.55).regionCount(), 27u);
  EXPECT_EQ(loadMap(dir_ / "map.yaml", 0.75).regionCount(), 1u);
  const core::Workspace ws = loadMap(yaml("image: arena.pgm\nresolution: 0.05\ncell_size: 0.55\n"));
  EXPECT_EQ(ws.regionCount(), 27u) << "the file's cell_size and the override agree";
}

TEST_F(MapServer, ACellSizeOverrideReplacesTheFilesCellSize) {
  pgm("m.pgm", 4, 4, std::vector<unsigned char>(16, W));
  yaml("image: m.pgm\nresolution: 0.5\ncell_size: 2\n");
  EXPECT_EQ(loadMap(dir_ / "map.yaml").regionCount(), 1u);
  const core::Workspace ws = loadMap(dir_ / "map.yaml", 1.0);
  EXPECT_EQ(ws.regionCount(), 4u);
  EXPECT_DOUBLE_EQ(ws.cellSize(), 1.0);
}

}  // namespace
}  // namespace lockstep::maps
