#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::maps {
namespace {

std::string errorOf(const std::string& yaml) {
  try {
    loadScenarioFromString(yaml, "s.yaml", testing::libraryFile(""));
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

const char* kGood = R"yaml(name: ok
map:
  grid: |
    .....
robots:
  - name: r1
    start: p5
    spec: "F at(p3)"
objects:
  - name: o1
    start: p5
)yaml";

TEST(ScenarioLoader, LoadsAnInlineMapScenario) {
  const core::Problem p = loadScenarioFromString(kGood, "s.yaml", ".");
  EXPECT_EQ(p.name, "ok");
  EXPECT_EQ(p.workspace.regionCount(), 5u);
  ASSERT_EQ(p.robots.size(), 1u);
  EXPECT_EQ(p.workspace.regionName(p.robots[0].start), "p5");
  EXPECT_EQ(p.robots[0].costs.move, 1.0);
  EXPECT_EQ(p.physics.robotRadius, 0.2);
  EXPECT_EQ(p.formulaText(p.formulas, p.robots[0].spec), "F at(p3)");
}

TEST(ScenarioLoader, ResolvesMapPathsRelativeToTheScenarioFile) {
  const core::Problem p = loadScenario(testing::libraryFile("example-1.yaml"));
  EXPECT_EQ(p.workspace.name(), "corridor");
  EXPECT_EQ(p.robots[1].specText, "F in(o1, p1)");
}

TEST(ScenarioLoader, DefaultsTheSpecToTrueAndTheNameToTheFileStem) {
  const core::Problem p = loadScenarioFromString(
      "map: {grid: '..'}\nrobots: [{name: r, start: p1}]\n", "dir/my-run.yaml", ".");
  EXPECT_EQ(p.name, "my-run");
  EXPECT_EQ(p.robots[0].spec, p.formulas.trueF());
}

TEST(ScenarioLoader, ReadsCostsAndPhysics) {
  const core::Problem p = loadScenarioFromString(
      "map: {grid: '..', cell_size: 0.5}\nrobots: [{name: r, start: p1, costs: {move: 2.5, drop: "
      "3}}]\n"
      "physics: {robot_radius: 0.1, max_speed: 0.5}\n",
      "s.yaml", ".");
  EXPECT_EQ(p.robots[0].costs.move, 2.5);
  EXPECT_EQ(p.robots[0].costs.pick, 1.0);
  EXPECT_EQ(p.robots[0].costs.drop, 3.0);
  EXPECT_EQ(p.physics.robotRadius, 0.1);
  EXPECT_EQ(p.physics.maxSpeed, 0.5);
  EXPECT_EQ(p.workspace.cellSize(), 0.5);
}

TEST(ScenarioLoader, RejectsAnEmptyFile) {
  EXPECT_EQ(errorOf(""), "s.yaml:1:1: error: empty scenario file");
  EXPECT_EQ(errorOf("# only a comment\n"), "s.yaml:1:1: error: empty scenario file");
}

TEST(ScenarioLoader, RejectsAFileThatIsNotAMapping) {
  EXPECT_EQ(errorOf("- a\n- b\n"), "s.yaml:1:1: error: the scenario file must be a YAML mapping");
  EXPECT_EQ(errorOf("just text\n"), "s.yaml:1:1: error: the scenario file must be a YAML mapping");
}

TEST(ScenarioLoader, ReportsYamlSyntaxErrorsWithTheirPosition) {
  EXPECT_EQ(errorOf("name: [unclosed\n"),
            "s.yaml:2:1: error: invalid YAML: end of sequence flow not found");
}

TEST(ScenarioLoader, RejectsUnknownKeysAtTheKey) {
  EXPECT_EQ(errorOf(std::string(kGood) + "colour: red\n"),
            "s.yaml:12:1: error: unknown key 'colour' in the scenario (expected name, map, robots, "
            "objects, physics, disturbances, expect)");
  EXPECT_EQ(
      errorOf("map: {grid: '..'}\nrobots:\n  - {name: r1, start: p1, speed: 2}\n"),
      "s.yaml:3:27: error: unknown key 'speed' in a robot (expected name, start, spec, costs)");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1, costs: {mov: 2}}]\n"),
            "s.yaml:2:40: error: unknown key 'mov' in costs; did you mean 'move'?");
  EXPECT_EQ(
      errorOf("map: {grid: '..', size: 3}\nrobots: [{name: r1, start: p1}]\n"),
      "s.yaml:1:19: error: unknown key 'size' in the map (expected name, cell_size, grid, names)");
  EXPECT_EQ(
      errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1}]\nphysics: {gravity: 9.8}\n"),
      "s.yaml:3:11: error: unknown key 'gravity' in physics (expected robot_radius, object_radius, "
      "max_speed, max_accel, robot_mass, object_mass, robot_friction, object_friction, "
      "time_step)");
}

TEST(ScenarioLoader, RejectsDuplicateKeys) {
  EXPECT_EQ(errorOf("map: {grid: '..'}\nname: a\nname: b\nrobots: [{name: r1, start: p1}]\n"),
            "s.yaml:3:1: error: duplicate key 'name' in the scenario");
}

TEST(ScenarioLoader, RejectsDuplicateNames) {
  EXPECT_EQ(
      errorOf("map: {grid: '..'}\nrobots:\n  - {name: r1, start: p1}\n  - {name: r1, start: p2}\n"),
      "s.yaml:4:12: error: duplicate robot name 'r1'");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1}]\nobjects:\n  - {name: o, "
                    "start: p1}\n  - {name: o, start: p2}\n"),
            "s.yaml:5:12: error: duplicate object name 'o'");
}

TEST(ScenarioLoader, RejectsBadIdentifiers) {
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: 2fast, start: p1}]\n"),
            "s.yaml:2:17: error: '2fast' is not a valid robot name (letters, digits, '_', '.', "
            "'-', not starting with a digit)");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1}]\nobjects: [{name: 'o 1', "
                    "start: p1}]\n"),
            "s.yaml:3:18: error: 'o 1' is not a valid object name (letters, digits, '_', '.', '-', "
            "not starting with a digit)");
}

TEST(ScenarioLoader, RejectsUnknownRegionsAndWallStarts) {
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: dock}]\n"),
            "s.yaml:2:28: error: unknown region 'dock' for robot 'r1'");
  EXPECT_EQ(errorOf("map: {grid: '.#.'}\nrobots: [{name: r1, start: p2}]\n"),
            "s.yaml:2:28: error: robot 'r1' starts in 'p2', a wall cell (row 0, column 1)");
  EXPECT_EQ(errorOf("map: {grid: '..', names: {dock: [0, 1]}}\nrobots: [{name: r1, start: p2}]\n"),
            "s.yaml:2:28: error: unknown region 'p2' for robot 'r1' (that cell is named 'dock')");
  EXPECT_EQ(
      errorOf(
          "map: {grid: '..'}\nrobots: [{name: r1, start: p1}]\nobjects: [{name: o1, start: p7}]\n"),
      "s.yaml:3:29: error: unknown region 'p7' for object 'o1' (the map's cells are p1 to p2)");
}

TEST(ScenarioLoader, RejectsNonPositiveCosts) {
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1, costs: {move: 0}}]\n"),
            "s.yaml:2:46: error: the move cost must be positive, not 0");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1, costs: {pick: -1}}]\n"),
            "s.yaml:2:46: error: the pick cost must be positive, not -1");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1, start: p1, costs: {drop: cheap}}]\n"),
            "s.yaml:2:46: error: expected the drop cost, a number, not 'cheap'");
}

TEST(ScenarioLoader, RejectsBadGridCharactersAtTheCharacter) {
  EXPECT_EQ(
      errorOf("map:\n  grid: |\n    ....\n    ..x.\nrobots: [{name: r1, start: p1}]\n"),
      "s.yaml:4:7: error: invalid grid character 'x' (use '.' for a free cell, '#' for a wall)");
  EXPECT_EQ(
      errorOf("map: {grid: \"..\\n.o\"}\nrobots: [{name: r1, start: p1}]\n"),
      "s.yaml:1:19: error: invalid grid character 'o' (use '.' for a free cell, '#' for a wall)");
}

TEST(ScenarioLoader, RejectsAMissingMapFile) {
  const std::string e = errorOf("map: nowhere.yaml\nrobots: [{name: r1, start: p1}]\n");
  EXPECT_EQ(e.rfind("s.yaml:1:6: error: map file 'nowhere.yaml' not found", 0), 0u) << e;
}

TEST(ScenarioLoader, ReportsErrorsInsideAMapFileInThatFile) {
  const auto dir = std::filesystem::temp_directory_path() / "lockstep-loader-test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.map.yaml") << "grid: |\n  ..\n  .?\n";
  std::ofstream(dir / "s.yaml") << "map: bad.map.yaml\nrobots: [{name: r1, start: p1}]\n";
  try {
    loadScenario(dir / "s.yaml");
    FAIL() << "no error";
  } catch (const LoadError& e) {
    EXPECT_EQ(e.diagnostic().file, (dir / "bad.map.yaml").string());
    EXPECT_EQ(e.diagnostic().line, 3);
    EXPECT_EQ(e.diagnostic().column, 4);
  }
}

TEST(ScenarioLoader, PointsSpecErrorsAtTheTokenInsideTheSpec) {
  // Double-quoted: the spec text starts one column after the quote.
  EXPECT_EQ(errorOf("map: {grid: '...'}\nrobots:\n  - name: r1\n    start: p1\n    spec: \"F "
                    "at(p1) & G at(p2)\"\n"),
            "s.yaml:5:23: error: in the spec of r1, column 12: 'G' (always) is not allowed: "
            "specifications must be co-safe");
  // Plain scalar.
  EXPECT_EQ(
      errorOf("map: {grid: '...'}\nrobots:\n  - name: r1\n    start: p1\n    spec: F at(p9)\n"),
      "s.yaml:5:16: error: in the spec of r1, column 6: unknown region 'p9' (the map's cells are "
      "p1 to p3)");
  EXPECT_EQ(
      errorOf(
          "map: {grid: '...'}\nrobots:\n  - name: r1\n    start: p1\n    spec: 'F in(o2, p1)'\n"),
      "s.yaml:5:17: error: in the spec of r1, column 6: unknown object 'o2'");
  EXPECT_EQ(errorOf("map: {grid: '...'}\nrobots:\n  - name: r1\n    start: p1\n    spec: "
                    "\"!(at(p1) U at(p2))\"\n"),
            "s.yaml:5:21: error: in the spec of r1, column 10: negated 'U' is not co-safe (it "
            "becomes a release); specifications must be co-safe");
  EXPECT_EQ(
      errorOf("map: {grid: '...'}\nrobots:\n  - name: r1\n    start: p1\n    spec: \"X at(p1)\"\n"),
      "s.yaml:5:12: error: in the spec of r1, column 1: 'X' (next) is not allowed: specifications "
      "are LTL without next");
}

TEST(ScenarioLoader, RequiresRobotsWithNamesAndStarts) {
  EXPECT_EQ(errorOf("map: {grid: '..'}\n"), "s.yaml:1:1: error: the scenario has no 'robots'");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: []\n"),
            "s.yaml:2:9: error: the scenario needs at least one robot");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{start: p1}]\n"),
            "s.yaml:2:10: error: a robot needs a 'name'");
  EXPECT_EQ(errorOf("map: {grid: '..'}\nrobots: [{name: r1}]\n"),
            "s.yaml:2:10: error: robot 'r1' needs a 'start' region");
  EXPECT_EQ(errorOf("robots: [{name: r1, start: p1}]\n"),
            "s.yaml:1:1: error: the scenario has no 'map'");
}

}  // namespace
}  // namespace lockstep::maps
