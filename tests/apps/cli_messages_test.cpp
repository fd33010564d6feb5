// The command line's messages: one line and a hint for usage errors, the closest name for a
// mistyped one, the system's reason for unreadable files; partial results for a team in which
// some robots' specs cannot hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/apps/cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using lockstep::testing::CliRun;
using lockstep::testing::lib;
using lockstep::testing::run;

std::string secondLine(const CliRun& r) {
  const std::size_t a = r.out.find('\n');
  return a == std::string::npos ? "" : r.out.substr(a + 1, r.out.find('\n', a + 1) - a - 1);
}

fs::path tempFile(const std::string& name, const std::string& text) {
  const fs::path f = fs::temp_directory_path() / ("lockstep-cli-messages-" + name);
  std::ofstream(f) << text;
  return f;
}

std::string readFile(const fs::path& f) {
  std::ifstream in(f);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(CliMessages, HelpForEveryCommandAndForHelpItself) {
  for (const char* cmd : {"plan", "map", "generate", "import-kiva", "simulate", "render"}) {
    const CliRun h = run(std::string("help ") + cmd);
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_EQ(h.firstLine().rfind(std::string("usage: lockstep ") + cmd, 0), 0u) << h.out;
  }
  EXPECT_EQ(run("help").out, run("--help").out);
  EXPECT_EQ(run("help help").out, run("--help").out);
}

TEST(CliMessages, UnknownCommandIsOneLineAndAHint) {
  for (const char* args : {"help bogus", "bogus"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.firstLine(), "lockstep: error: unknown command 'bogus'") << args;
    EXPECT_EQ(secondLine(r), "see 'lockstep --help' for the commands");
    EXPECT_EQ(r.out.size(), r.firstLine().size() + secondLine(r).size() + 2) << r.out;
  }
  EXPECT_EQ(run("plna").firstLine(), "lockstep: error: unknown command 'plna'; did you mean plan?");
  EXPECT_EQ(run("help simulte").firstLine(),
            "lockstep: error: unknown command 'simulte'; did you mean simulate?");
  EXPECT_EQ(run("--hlep").firstLine(),
            "lockstep: error: unknown command '--hlep'; did you mean --help?");
  EXPECT_EQ(run("map ifno x").firstLine(),
            "lockstep: error: unknown map subcommand 'ifno'; did you mean info?");
}

TEST(CliMessages, AMistypedOptionNamesTheClosestOption) {
  const std::string scenario = lib("example-1.yaml");
  struct Case {
    std::string args, first, command;
  };
  for (const Case& c : std::vector<Case>{
           {"plan " + scenario + " --planer centralized", "--planer'; did you mean --planner?",
            "plan"},
           {"plan " + scenario + " --jsn", "--jsn'; did you mean --json?", "plan"},
           {"simulate " + scenario + " --recrod x", "--recrod'; did you mean --record?",
            "simulate"},
           {"render " + scenario + " --figure", "--figure'; did you mean --figures?", "render"},
           {"map show " + lib("corridor.yaml") + " --no-label",
            "--no-label'; did you mean --no-labels?", "map"},
           {"generate --robot 2", "--robot'; did you mean --robots?", "generate"},
           {"import-kiva a b --task 3", "--task'; did you mean --tasks?", "import-kiva"},
           {"plan " + scenario + " --hlep", "--hlep'; did you mean --help?", "plan"},
       }) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.firstLine(), "lockstep: error: unknown option '" + c.first) << c.args;
    EXPECT_EQ(secondLine(r), "see 'lockstep help " + c.command + "' for its usage and options");
    EXPECT_EQ(r.out.find("usage:"), std::string::npos) << "no help text: " << r.out;
  }
}

TEST(CliMessages, EveryUsageErrorIsOneLineAndAHint) {
  for (const auto& [args, first] : std::vector<std::pair<std::string, std::string>>{
           {"plan", "plan needs a SCENARIO file"},
           {"map", "map needs a subcommand: info or show"},
           {"map info", "map info needs a FILE"},
           {"generate --robots 2", "generate needs --map, --robots and --objects"},
           {"plan a.yaml b.yaml", "more than one scenario given ('a.yaml' and 'b.yaml')"},
           {"map info x --cell-size 0", "--cell-size needs metres (a positive number), not '0'"},
       }) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.firstLine(), "lockstep: error: " + first) << args;
    EXPECT_EQ(secondLine(r).rfind("see 'lockstep help ", 0), 0u) << r.out;
    EXPECT_EQ(r.out.size(), r.firstLine().size() + secondLine(r).size() + 2) << r.out;
  }
}

TEST(CliMessages, FileErrorsCarryTheSystemsReason) {
  EXPECT_EQ(run("plan /nonexistent/s.yaml").firstLine(),
            "/nonexistent/s.yaml:1:1: error: cannot read scenario file: No such file or "
            "directory");
  EXPECT_EQ(run("map info /nonexistent/m.yaml").firstLine(),
            "/nonexistent/m.yaml:1:1: error: cannot read map file: No such file or directory");
  const CliRun kiva = run("import-kiva " + lockstep::testing::dataDir().string() +
                          "/mapd/kiva-10-500-5.map /nonexistent/t.task");
  EXPECT_EQ(kiva.status, 2);
  EXPECT_EQ(kiva.firstLine(),
            "/nonexistent/t.task:1:1: error: cannot read task file: No such file or directory");
}

TEST(CliMessages, OutputsThatCannotBeWrittenCarryTheSystemsReason) {
  const std::string scenario = lib("example-1.yaml");
  EXPECT_EQ(run("plan " + scenario + " --trace /nonexistent/t.jsonl").firstLine(),
            "lockstep: error: cannot write the trace file '/nonexistent/t.jsonl': No such file or "
            "directory");
  EXPECT_EQ(run("generate --map " + lib("corridor.yaml") +
                " --robots 1 --objects 0 --out /nonexistent/g.yaml")
                .firstLine(),
            "lockstep: error: cannot write /nonexistent/g.yaml: No such file or directory");
  const CliRun compare = run("simulate " + scenario + " --compare /nonexistent/r.txt");
  EXPECT_EQ(compare.status, 2);
  EXPECT_EQ(compare.firstLine(),
            "/nonexistent/r.txt:1:1: error: cannot read the recorded run: No such file or "
            "directory");
}

TEST(CliMessages, ADirectoryIsNamedWhereAFileIsExpected) {
  const fs::path dir = fs::temp_directory_path() / "lockstep-cli-messages-dir";
  fs::create_directories(dir);
  const CliRun r = run("plan " + dir.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.firstLine(), dir.string() + ":1:1: error: is a directory, not a scenario file");
  EXPECT_EQ(run("map info " + dir.string()).firstLine(),
            dir.string() + ":1:1: error: is a directory, not a map file");
  EXPECT_EQ(run("simulate " + lib("example-1.yaml") + " --compare " + dir.string()).firstLine(),
            dir.string() + ":1:1: error: is a directory, not a recorded run");
}

TEST(CliMessages, ScenarioErrorsNameTheClosestKeyRegionObjectAndRobot) {
  const std::string map = "map: {grid: '.....', names: {dock: [0, 0]}}\n";
  struct Case {
    std::string name, text, message;
  };
  for (const Case& c : std::vector<Case>{
           {"key.yaml", map + "robts: []\n",
            ":2:1: error: unknown key 'robts' in the scenario; did you mean 'robots'?"},
           {"region.yaml", map + "robots: [{name: r1, start: dokc}]\n",
            ":2:28: error: unknown region 'dokc' for robot 'r1' (did you mean 'dock'?)"},
           {"object.yaml",
            map + "objects: [{name: box, start: p2}]\n"
                  "robots: [{name: r1, start: dock, spec: 'F carry(bx)'}]\n",
            ":3:49: error: in the spec of r1, column 9: unknown object 'bx' (did you mean "
            "'box'?)"},
           {"robot.yaml",
            map + "robots: [{name: alpha, start: dock}]\n"
                  "disturbances: [{after: 0, leave: alhpa}]\n",
            ":3:34: error: unknown robot 'alhpa' leaves (did you mean 'alpha'?)"},
       }) {
    const fs::path f = tempFile(c.name, c.text);
    const CliRun r = run("plan " + f.string());
    EXPECT_EQ(r.status, 2) << c.name;
    EXPECT_EQ(r.firstLine(), f.string() + c.message) << c.name;
  }
}

// A map_server map whose 1 m cells all touch a wall: 2 x 2 free blocks of 0.25 m pixels
// separated by walls one pixel wide.
fs::path writeNarrowMap() {
  const fs::path dir = fs::temp_directory_path() / "lockstep-cli-messages-ros";
  fs::create_directories(dir);
  constexpr int kSize = 12;
  std::ofstream img(dir / "narrow.pgm", std::ios::binary);
  img << "P5\n" << kSize << " " << kSize << "\n255\n";
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) img.put(static_cast<char>(x % 3 == 2 || y % 3 == 2 ? 0 : 254));
  img.close();
  std::ofstream(dir / "narrow.yaml") << "image: narrow.pgm\nresolution: 0.25\n";
  return dir / "narrow.yaml";
}

TEST(CliMessages, AMapServerMapWithoutFreeCellsNamesACellSizeThatHasSome) {
  const fs::path map = writeNarrowMap();
  const CliRun r = run("map info " + map.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.firstLine(), map.string() +
                               ":1:8: error: image 'narrow.pgm' has no free cell of 1 m; cells of "
                               "0.25 m have 64 free (cell_size: 0.25, or --cell-size 0.25 for "
                               "map info)");
  const CliRun ok = run("map info " + map.string() + " --cell-size 0.25");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("grid        12 rows x 12 columns, cell 0.25 m"), std::string::npos)
      << ok.out;
  EXPECT_NE(ok.out.find("regions     64 free cells"), std::string::npos) << ok.out;
  EXPECT_EQ(
      run("map info " + map.string() + " --cell-size 0.3").firstLine(),
      map.string() + ":2:13: error: the cell size 0.3 m is not a whole number of pixels of 0.25 m");
  const CliRun grid = run("map info " + lib("corridor.yaml") + " --cell-size 0.5");
  EXPECT_EQ(grid.status, 2);
  EXPECT_EQ(grid.firstLine(),
            lib("corridor.yaml") +
                ":2:1: error: a cell size can only be chosen for ROS map_server maps; this map's "
                "cells are its grid");
}

// r1's spec is trivial; r2's cannot hold: o1 cannot lie in two regions at once.
fs::path writePartialScenario() {
  return tempFile("partial.yaml",
                  "map: {grid: '.....'}\n"
                  "robots:\n"
                  "  - {name: r1, start: p5, spec: 'F at(p3)'}\n"
                  "  - {name: r2, start: p1, spec: 'F (in(o1, p1) & in(o1, p5))'}\n"
                  "objects: [{name: o1, start: p3}]\n");
}

TEST(CliMessages, ARobotWhoseSpecCannotHoldIsLeftOutAndTheRestIsPlanned) {
  const fs::path f = writePartialScenario();
  for (const char* planner : {"decentralized", "centralized", "selfish"}) {
    const CliRun r = run("plan " + f.string() + " --json --planner " + planner);
    EXPECT_EQ(r.status, 1) << planner << ": " << r.out;
    EXPECT_NE(r.out.find("\"cost\": 2,"), std::string::npos) << planner << ": " << r.out;
    EXPECT_NE(r.out.find("\"reason\": \"r2 left out: its spec cannot hold (o1 cannot be in p1 "
                         "and p5 at once)\""),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("{\"name\": \"r1\", \"cost\": 2, \"satisfied\": true, \"start\": \"p5\", "
                         "\"spec\": \"F at(p3)\"}"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("{\"name\": \"r2\", \"cost\": 0, \"satisfied\": false, \"reason\": \"o1 "
                         "cannot be in p1 and p5 at once\", \"start\": \"p1\", \"spec\": \"F "
                         "(in(o1, p1) & in(o1, p5))\"}"),
              std::string::npos)
        << r.out;
    EXPECT_EQ(r.out.find("violated"), std::string::npos) << r.out;
  }
  const CliRun text = run("plan " + f.string());
  EXPECT_EQ(text.firstLine(),
            "scenario lockstep-cli-messages-partial  planner decentralized  NOT satisfied  team "
            "cost 2");
  EXPECT_EQ(secondLine(text),
            "reason: r2 left out: its spec cannot hold (o1 cannot be in p1 and p5 at once)");
}

TEST(CliMessages, APartialTeamIsSimulatedAndRendered) {
  const fs::path f = writePartialScenario();
  const fs::path dir = fs::temp_directory_path() / "lockstep-cli-messages-partial";
  fs::remove_all(dir);
  const CliRun sim = run("simulate " + f.string() + " --out " + (dir / "sim").string());
  EXPECT_EQ(sim.status, 1) << sim.out;
  EXPECT_EQ(sim.out.find("r2 left out"), sim.firstLine().find("r2 left out")) << sim.out;
  const std::string events = readFile(dir / "sim" / "events.json");
  EXPECT_NE(events.find("{\"name\": \"r1\", \"cost\": 2, \"satisfied\": true"), std::string::npos)
      << events;
  EXPECT_NE(events.find("\"reason\": \"o1 cannot be in p1 and p5 at once\""), std::string::npos);
  const std::string csv = readFile(dir / "sim" / "trajectory.csv");
  EXPECT_NE(csv.find(",robot,r1,"), std::string::npos);
  EXPECT_EQ(csv.find(",robot,r2,"), std::string::npos) << "r2 is left out";
  const CliRun ren = run("render " + f.string() + " --out " + (dir / "ren").string() +
                         " --no-frames --figures --size 320x180");
  EXPECT_EQ(ren.status, 1) << ren.out;
  EXPECT_TRUE(fs::exists(dir / "ren" / "figures" / "contact-sheet.png")) << ren.out;
  EXPECT_NE(ren.out.find("NOT satisfied: r2 left out: its spec cannot hold"), std::string::npos)
      << ren.out;
}

TEST(CliMessages, TrajectoryHasOneRowPerBodyAndTime) {
  const fs::path dir = fs::temp_directory_path() / "lockstep-cli-messages-trajectory";
  fs::remove_all(dir);
  ASSERT_EQ(run("simulate " + lib("example-1.yaml") + " --out " + dir.string()).status, 0);
  std::ifstream csv(dir / "trajectory.csv");
  std::string line;
  std::getline(csv, line);
  std::vector<std::string> keys, times;
  while (std::getline(csv, line)) {
    const std::string t = line.substr(0, line.find(','));
    keys.push_back(line.substr(0, line.find(',', line.find(',', t.size() + 1) + 1)));
    if (times.empty() || times.back() != t) times.push_back(t);
  }
  ASSERT_GT(times.size(), 3u);
  std::vector<std::string> sorted = keys;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a duplicate row";
  // Every time but the last is on the 0.1 s grid; the rows at t = 0 show o1 already picked.
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    const double t = std::stod(times[k]) * 10.0;
    EXPECT_NEAR(t, std::round(t), 1e-6) << times[k];
  }
  EXPECT_NE(readFile(dir / "trajectory.csv").find("0.0000,object,o1,4.50000,0.50000,r1\n"),
            std::string::npos);
}

}  // namespace
