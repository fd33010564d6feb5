#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/baseline/centralized.hpp"
#include "maps/kiva.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::maps {
namespace {

std::string errorOf(const std::string& text) {
  try {
    loadMapFromString(text, "k.map");
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

TEST(Kiva, NamesEndpointsAndParkingCellsInRowMajorOrder) {
  const core::Workspace ws = loadMapFromString("2 4\n3\n1\n100\n.e@e\nre..\n", "k.map");
  EXPECT_EQ(ws.regionCount(), 7u);
  EXPECT_EQ(ws.findRegion("e0"), ws.regionAt({0, 1}));
  EXPECT_EQ(ws.findRegion("e1"), ws.regionAt({0, 3}));
  EXPECT_EQ(ws.findRegion("e2"), ws.regionAt({1, 1}));
  EXPECT_EQ(ws.findRegion("park0"), ws.regionAt({1, 0}));
  EXPECT_FALSE(ws.isFree({0, 2}));
}

TEST(Kiva, ReportsBadMaps) {
  EXPECT_EQ(errorOf("2 4\n3\n1\n100\n.e@e\nre.\n"),
            "k.map:6:4: error: row has 3 cells, header says 4");
  EXPECT_EQ(errorOf("2 4\n3\n1\n100\n.e@e\n"), "k.map:6:1: error: map has 1 rows, header says 2");
  EXPECT_EQ(errorOf("2 4\n3\n1\n100\n.e@e\nre.x\n"),
            "k.map:6:4: error: invalid MAPD map character 'x'");
  EXPECT_EQ(errorOf("2 4\n4\n1\n100\n.e@e\nre..\n"),
            "k.map:2:1: error: header says 4 endpoints, the grid has 3");
  EXPECT_EQ(errorOf("2 4\nmany\n1\n100\n.e@e\nre..\n"),
            "k.map:2:1: error: expected the number of endpoints, a non-negative integer");
}

TEST(Kiva, LoadsTheBenchmarkWarehouseAndItsTasks) {
  const auto dir = testing::dataDir() / "mapd";
  ASSERT_TRUE(std::filesystem::exists(dir)) << "missing " << dir << " (data/ of the repository)";
  const core::Workspace ws = loadMap(dir / "kiva-10-500-5.map");
  EXPECT_EQ(ws.rows(), 21);
  EXPECT_EQ(ws.cols(), 35);
  EXPECT_TRUE(ws.findRegion("e301").has_value());
  EXPECT_FALSE(ws.findRegion("e302").has_value());
  EXPECT_TRUE(ws.findRegion("park9").has_value());
  const auto tasks = loadKivaTasks(dir / "kiva-1.task", 302);
  ASSERT_EQ(tasks.size(), 500u);
  EXPECT_EQ(tasks[0].pickup, 231);
  EXPECT_EQ(tasks[0].delivery, 240);
  EXPECT_EQ(tasks[499].release, 499);
}

TEST(Kiva, TurnsTheFirstTasksIntoAPlannableScenario) {
  const auto dir = testing::dataDir() / "mapd";
  ASSERT_TRUE(std::filesystem::exists(dir)) << "missing " << dir << " (data/ of the repository)";
  const auto out = std::filesystem::temp_directory_path() / "lockstep-kiva-test.yaml";
  std::ofstream(out) << kivaScenario(dir / "kiva-10-500-5.map", dir / "kiva-1.task", 4,
                                     (dir / "kiva-10-500-5.map").string());
  const core::Problem p = loadScenario(out);
  EXPECT_EQ(p.robots.size(), 10u);
  ASSERT_EQ(p.objects.size(), 4u);
  EXPECT_EQ(p.workspace.regionName(p.objects[0].start), "e231");
  EXPECT_EQ(p.robots[0].specText, "F in(t0, e240)");
  const auto r = core::baseline::planSelfish(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, r.events)).allSatisfied());
}

}  // namespace
}  // namespace lockstep::maps
