// Messages of the scenario loader for mistyped names and unreadable files: the closest name
// ("did you mean"), the system's reason, a directory named as such.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::maps {
namespace {

namespace fs = std::filesystem;

std::string errorOf(const std::string& yaml) {
  try {
    loadScenarioFromString(yaml, "s.yaml", fs::temp_directory_path());
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

// A map with two named regions and one object, for the cases below.
const std::string kMap = "map: {grid: '....', names: {dock: [0, 0], shelf_a: [0, 3]}}\n";
const std::string kObjects = "objects: [{name: crate, start: dock}]\n";

TEST(Suggestion, UnknownScenarioKeyNamesTheClosestKey) {
  EXPECT_EQ(errorOf(kMap + "robts: []\n"),
            "s.yaml:2:1: error: unknown key 'robts' in the scenario; did you mean 'robots'?");
  EXPECT_EQ(errorOf(kMap + "robots: [{name: r1, start: dock, spce: 'F at(dock)'}]\n"),
            "s.yaml:2:34: error: unknown key 'spce' in a robot; did you mean 'spec'?");
}

TEST(Suggestion, UnknownKeyFarFromEveryKeyListsTheKeys) {
  EXPECT_EQ(errorOf(kMap + "robots: [{name: r1, start: dock, colour: red}]\n"),
            "s.yaml:2:34: error: unknown key 'colour' in a robot (expected name, start, spec, "
            "costs)");
}

TEST(Suggestion, UnknownRegionNamesTheClosestRegion) {
  EXPECT_EQ(errorOf(kMap + "robots: [{name: r1, start: dokc}]\n"),
            "s.yaml:2:28: error: unknown region 'dokc' for robot 'r1' (did you mean 'dock'?)");
  EXPECT_EQ(errorOf(kMap + "robots: [{name: r1, start: dock, spec: 'F at(shelf_b)'}]\n"),
            "s.yaml:2:46: error: in the spec of r1, column 6: unknown region 'shelf_b' (did you "
            "mean 'shelf_a'?)");
}

TEST(Suggestion, UnknownRegionFarFromEveryRegionHasNoSuggestion) {
  EXPECT_EQ(errorOf(kMap + "robots: [{name: r1, start: charger}]\n"),
            "s.yaml:2:28: error: unknown region 'charger' for robot 'r1'");
}

TEST(Suggestion, UnknownObjectNamesTheClosestObject) {
  EXPECT_EQ(
      errorOf(kMap + kObjects + "robots: [{name: r1, start: dock, spec: 'F in(crat, shelf_a)'}]\n"),
      "s.yaml:3:46: error: in the spec of r1, column 6: unknown object 'crat' (did you mean "
      "'crate'?)");
  EXPECT_EQ(errorOf(kMap + kObjects + "robots: [{name: r1, start: dock}]\n" +
                    "disturbances: [{after: 1, displace: {object: crates, to: dock}}]\n"),
            "s.yaml:4:46: error: unknown object 'crates' to displace (did you mean 'crate'?)");
}

TEST(Suggestion, UnknownRobotNamesTheClosestRobot) {
  EXPECT_EQ(errorOf(kMap + "robots: [{name: alpha, start: dock}, {name: beta, start: p2}]\n" +
                    "disturbances: [{after: 1, leave: alpah}]\n"),
            "s.yaml:3:34: error: unknown robot 'alpah' leaves (did you mean 'alpha'?)");
}

TEST(Suggestion, AMissingFileGivesTheSystemsReason) {
  try {
    loadScenario("/nonexistent/s.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostic().str(),
              "/nonexistent/s.yaml:1:1: error: cannot read scenario file: No such file or "
              "directory");
  }
}

TEST(Suggestion, ADirectoryIsNamedAsADirectory) {
  const fs::path dir = fs::temp_directory_path() / "lockstep-suggestion-dir.yaml";
  fs::create_directories(dir);
  try {
    loadScenario(dir);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostic().str(),
              dir.string() + ":1:1: error: is a directory, not a scenario file");
  }
  try {
    loadMap(dir);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostic().str(), dir.string() + ":1:1: error: is a directory, not a map file");
  }
  EXPECT_EQ(errorOf("map: lockstep-suggestion-dir.yaml\nrobots: []\n"),
            "s.yaml:1:6: error: map file 'lockstep-suggestion-dir.yaml' is a directory (" +
                dir.string() + ")");
  fs::remove_all(dir);
}

TEST(Suggestion, ACellSizeCanOnlyBeChosenForMapServerMaps) {
  try {
    loadMapFromString("grid: '..'\n", "m.yaml", 0.5);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostic().str(),
              "m.yaml:1:1: error: a cell size can only be chosen for ROS map_server maps; this "
              "map's cells are its grid");
  }
}

}  // namespace
}  // namespace lockstep::maps
