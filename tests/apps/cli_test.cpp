// The command line as users and scripts see it: output, exit status, error lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tests/apps/cli_run.hpp"

namespace {

using lockstep::testing::CliRun;
using lockstep::testing::lib;
using lockstep::testing::run;

TEST(Cli, PlanPrintsTheContractJsonAndExitsZero) {
  const CliRun r = run("plan " + lib("example-1.yaml") + " --planner centralized --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"scenario\": \"example-1\""), std::string::npos);
  EXPECT_NE(r.out.find("\"planner\": \"centralized\""), std::string::npos);
  EXPECT_NE(r.out.find("\"satisfied\": true"), std::string::npos);
  EXPECT_NE(r.out.find("\"cost\": 6,"), std::string::npos);
  EXPECT_NE(r.out.find(
                "{\"robot\": \"r1\", \"action\": \"pick\", \"object\": \"o1\", \"region\": \"p5\""),
            std::string::npos)
      << r.out;
  EXPECT_NE(
      r.out.find("{\"robot\": \"r1\", \"action\": \"move\", \"from\": \"p5\", \"to\": \"p4\""),
      std::string::npos);
}

TEST(Cli, PlanWithoutJsonPrintsATable) {
  const CliRun r = run("plan " + lib("example-2.yaml") + " --planner selfish");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("team cost 13"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("events (13):"), std::string::npos) << r.out;
}

TEST(Cli, InfeasibleScenarioExitsOneWithAReason) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-infeasible.yaml";
  std::ofstream(f) << "map: {grid: '..#..'}\nrobots: [{name: r1, start: p1, spec: 'F at(p5)'}]\n";
  const CliRun r = run("plan " + f.string() + " --json");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("\"satisfied\": false"), std::string::npos);
  EXPECT_NE(
      r.out.find(
          "\"reason\": \"the spec of r1 cannot be satisfied: r1 cannot reach region p5 from p1\""),
      std::string::npos)
      << r.out;
}

TEST(Cli, BadInputExitsTwoWithOneLine) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-bad.yaml";
  std::ofstream(f) << "map: {grid: '...'}\nrobots: [{name: r1, start: p1, spec: 'F X at(p2)'}]\n";
  const CliRun r = run("plan " + f.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, f.string() +
                       ":2:41: error: in the spec of r1, column 3: 'X' (next) is not allowed: the "
                       "team's run serializes robots, so 'next' has no meaning that survives "
                       "stuttering (specifications are LTL without next)\n");
}

TEST(Cli, EveryPlannerPlansASpecThatIsNotCoSafe) {
  // The default planner (decentralized) and selfish plan full LTL too; an unsatisfiable spec
  // exits 1 with the reason.
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-always.yaml";
  std::ofstream(f) << "map: {grid: '...'}\nrobots: [{name: r1, start: p1, spec: 'G at(p2)'}]\n";
  const CliRun r = run("plan " + f.string() + " --json");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("\"reason\": \"the spec of r1 (\\\"G at(p2)\\\") cannot be satisfied by "
                       "any lasso of the robot\""),
            std::string::npos)
      << r.out;
  for (const char* planner : {"decentralized", "selfish"}) {
    const CliRun ok = run("plan " + lib("patrol.yaml") + " --json --planner " + planner);
    EXPECT_EQ(ok.status, 0) << ok.out;
    EXPECT_NE(ok.out.find("\"cost\": 4,\n  \"cycle_cost\": 8,"), std::string::npos) << ok.out;
  }
}

TEST(Cli, StrictThesisKeepsRejectingSpecsThatAreNotCoSafe) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-bad-strict.yaml";
  std::ofstream(f) << "map: {grid: '...'}\nrobots: [{name: r1, start: p1, spec: 'G at(p2)'}]\n";
  for (const char* planner : {"decentralized", "centralized"}) {
    const CliRun r = run("plan " + f.string() + " --strict-thesis --planner " + planner);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, f.string() +
                         ":2:39: error: in the spec of r1, column 1: 'G' (always) is not allowed: "
                         "specifications must be co-safe\n");
  }
}

TEST(Cli, CentralizedPlansAPatrolAsALassoWithCycleAndCycleCost) {
  const CliRun json = run("plan " + lib("patrol.yaml") + " --planner centralized --json");
  EXPECT_EQ(json.status, 0) << json.out;
  EXPECT_NE(json.out.find("\"cost\": 4,\n  \"cycle_cost\": 8,"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("{\"name\": \"r1\", \"cost\": 0, \"cycle_cost\": 8,"), std::string::npos)
      << json.out;
  EXPECT_NE(json.out.find("\"cycle\": [\n    {\"robot\": \"r1\", \"action\": \"move\""),
            std::string::npos)
      << json.out;
  const CliRun text = run("plan " + lib("patrol.yaml") + " --planner centralized");
  EXPECT_EQ(text.status, 0) << text.out;
  EXPECT_NE(text.out.find("team cost 4  cycle cost 8"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("cycle (8 events, repeated forever):"), std::string::npos) << text.out;
  // A co-safe scenario's output has no cycle at all.
  const CliRun plain = run("plan " + lib("example-1.yaml") + " --planner centralized --json");
  EXPECT_EQ(plain.out.find("cycle"), std::string::npos) << plain.out;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("plan").status, 2);
  EXPECT_EQ(run("plan x.yaml --planner fastest").status, 2);
  EXPECT_EQ(run("plan x.yaml --max-states -3").status, 2);
  EXPECT_EQ(run("frobnicate").status, 2);
  EXPECT_EQ(run("plan /nonexistent.yaml").status, 2);
}

TEST(Cli, SimulateWritesTimedEventsAndATrajectory) {
  const auto dir = std::filesystem::temp_directory_path() / "lockstep-cli-simulate";
  std::filesystem::remove_all(dir);
  const CliRun r = run("simulate " + lib("example-1.yaml") + " --out " + dir.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("real time"), std::string::npos) << r.out;
  std::ifstream events(dir / "events.json");
  const std::string json((std::istreambuf_iterator<char>(events)), {});
  EXPECT_NE(json.find("\"satisfied\": true"), std::string::npos) << json;
  EXPECT_NE(json.find("\"t\": "), std::string::npos) << "each event has its time";
  std::ifstream csv(dir / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t,kind,name,x,y,holder");
  EXPECT_EQ(run("simulate " + lib("example-1.yaml")).status, 2) << "--out is required";
  const auto rec = dir / "run.txt";
  EXPECT_EQ(run("simulate " + lib("example-1.yaml") + " --record " + rec.string()).status, 0);
  const CliRun same = run("simulate " + lib("example-1.yaml") + " --compare " + rec.string());
  EXPECT_EQ(same.status, 0) << same.out;
  const CliRun other = run("simulate " + lib("example-2.yaml") + " --compare " + rec.string());
  EXPECT_EQ(other.status, 1) << other.out;
  EXPECT_NE(other.out.find("differs"), std::string::npos) << other.out;
}

TEST(Cli, SimulateInClosedLoopLogsStandoffsAndMessages) {
  // Robots too wide to pass in the corridor: r1 steps into the pocket below p3.
  const auto dir = std::filesystem::temp_directory_path() / "lockstep-cli-closed-loop";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto scenario = dir / "pocket.yaml";
  std::ofstream(scenario) << "map: {grid: \".....\\n##.##\"}\n"
                             "physics: {robot_radius: 0.4}\n"
                             "robots:\n"
                             "  - {name: r1, start: p1, spec: \"F at(p5)\"}\n"
                             "  - {name: r2, start: p5, spec: \"F at(p1)\"}\n";
  const auto log = dir / "traffic.txt", trace = dir / "trace.jsonl";
  const CliRun r = run("simulate " + scenario.string() + " --out " + (dir / "out").string() +
                       " --traffic-log " + log.string() + " --trace " + trace.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("team cost 10"), std::string::npos) << "8 planned moves, 2 aside: " << r.out;
  std::ifstream in(log);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("standoff"), std::string::npos) << text;
  EXPECT_NE(text.find("steps aside into p8"), std::string::npos) << text;
  std::ifstream tr(trace);
  const std::string messages((std::istreambuf_iterator<char>(tr)), {});
  EXPECT_NE(messages.find("\"type\":\"transition\""), std::string::npos);
  const CliRun open =
      run("simulate " + scenario.string() + " --out " + (dir / "open").string() + " --open-loop");
  EXPECT_EQ(open.status, 1) << "the planned run alone cannot get past: " << open.out;
  EXPECT_NE(open.out.find("blocked"), std::string::npos) << open.out;
}

TEST(Cli, EveryCommandHasHelp) {
  EXPECT_EQ(run("--help").status, 0);
  const CliRun r = run("plan --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--planner"), std::string::npos);
  for (const char* cmd : {"simulate", "render", "map", "generate", "import-kiva"}) {
    const CliRun h = run(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_NE(h.out.find("usage: lockstep"), std::string::npos) << cmd << ": " << h.out;
  }
  EXPECT_NE(run("help simulate").out.find("--record"), std::string::npos);
  EXPECT_NE(run("help render").out.find("--video"), std::string::npos);
}

}  // namespace

namespace {

TEST(Cli, MapInfoDescribesAMap) {
  const CliRun r = run("map info " + lib("warehouse-small.map.yaml"));
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("7 rows x 11 columns"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("components  1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bounds      x [0, 11] m, y [0, 7] m"), std::string::npos) << r.out;
}

TEST(Cli, MapShowWritesAPng) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-map.png";
  std::filesystem::remove(f);
  const CliRun r = run("map show " + lib("corridor.yaml") + " --out " + f.string());
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(f));
  EXPECT_EQ(run("map show " + lib("corridor.yaml")).status, 2) << "needs --out";
}

TEST(Cli, BadMapExitsTwo) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-bad.map";
  std::ofstream(f) << "type octile\nheight 1\nwidth 2\nmap\n.\n";
  const CliRun r = run("map info " + f.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, f.string() + ":5:2: error: row has 1 cells, header says width 2\n");
}

TEST(Cli, PlanReportsACertifiedLowerBoundAndTheGap) {
  const CliRun j = run("plan " + lib("example-2.yaml") + " --json");
  EXPECT_EQ(j.status, 0) << j.out;
  EXPECT_NE(j.out.find("\"lower_bound\": 6,"), std::string::npos) << j.out;
  const CliRun t = run("plan " + lib("example-1.yaml") + " --planner centralized");
  EXPECT_NE(t.out.find("\nlower bound 6  gap 1.000 (cost / lower bound), optimal\n"),
            std::string::npos)
      << t.out;
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-bound-infeasible.yaml";
  std::ofstream(f) << "map: {grid: '..#..'}\nrobots: [{name: r1, start: p1, spec: 'F at(p5)'}]\n";
  EXPECT_NE(run("plan " + f.string() + " --json").out.find("\"lower_bound\": null,"),
            std::string::npos);
  EXPECT_NE(run("plan " + f.string()).out.find("\nlower bound infinite"), std::string::npos);
}

TEST(Cli, PlanSaysWhenDeliveriesWereOrderedByAHeuristic) {
  const auto dir = lockstep::testing::dataDir() / "mapd";
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-kiva-140.yaml";
  const CliRun g = run("import-kiva " + (dir / "kiva-10-500-5.map").string() + " " +
                       (dir / "kiva-1.task").string() + " --tasks 140 --out " + f.string());
  ASSERT_EQ(g.status, 0) << g.out;
  const CliRun t = run("plan " + f.string());
  EXPECT_EQ(t.status, 0) << t.out;
  EXPECT_NE(t.out.find("note: too many deliveries to search the plans of r0, r1,"),
            std::string::npos)
      << t.out.substr(0, 2000);
  const CliRun j = run("plan " + f.string() + " --json");
  EXPECT_NE(j.out.find("{\"name\": \"r0\", \"cost\": "), std::string::npos);
  EXPECT_NE(j.out.find("\"satisfied\": true, \"start\": \"park0\""), std::string::npos);
  EXPECT_NE(j.out.find(", \"plan_order\": \"heuristic\"}"), std::string::npos)
      << j.out.substr(0, 2000);
}

TEST(Cli, GenerateWritesAScenarioThatPlans) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-generated.yaml";
  const CliRun g = run("generate --map " + lib("warehouse-small.map.yaml") +
                       " --robots 2 --objects 1 --seed 3 --out " + f.string());
  EXPECT_EQ(g.status, 0) << g.out;
  const CliRun p = run("plan " + f.string() + " --json");
  EXPECT_EQ(p.status, 0) << p.out;
  EXPECT_EQ(run("generate --map " + lib("corridor.yaml") + " --robots 2").status, 2)
      << "--objects missing";
}

TEST(Cli, DecentralizedIsTheDefaultPlanner) {
  const CliRun d = run("plan " + lib("example-2.yaml") + " --json");
  EXPECT_EQ(d.status, 0) << d.out;
  EXPECT_NE(d.out.find("\"planner\": \"decentralized\""), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("\"cost\": 8"), std::string::npos) << d.out;
  const CliRun s = run("plan " + lib("example-2.yaml") + " --strict-thesis --json");
  EXPECT_NE(s.out.find("\"cost\": 9"), std::string::npos) << s.out;
}

TEST(Cli, TraceWritesOneJsonObjectPerMessage) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-trace.jsonl";
  std::filesystem::remove(f);
  const CliRun r = run("plan " + lib("example-1.yaml") + " --trace " + f.string());
  EXPECT_EQ(r.status, 0) << r.out;
  std::ifstream in(f);
  std::string line;
  std::size_t lines = 0;
  bool help = false;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(line.front(), '{');
    EXPECT_EQ(line.back(), '}');
    help |= line.find("\"type\":\"help_offer\"") != std::string::npos;
  }
  EXPECT_GT(lines, 3u);
  EXPECT_TRUE(help) << "in Example 1, r1 offers to bring the object";
}

TEST(Cli, DisturbancesNeedTheDecentralizedPlanner) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-disturbed.yaml";
  std::ofstream(f) << "map: {grid: '....'}\nrobots: [{name: r1, start: p1, spec: 'F at(p4)'}]\n"
                      "disturbances: [{after: 1, leave: r1}]\n";
  EXPECT_EQ(run("plan " + f.string() + " --planner centralized").status, 2);
  const CliRun d = run("plan " + f.string() + " --json");
  EXPECT_EQ(d.status, 0) << "only robots still in the team must be satisfied: " << d.out;
  EXPECT_NE(d.out.find("\"present\": false"), std::string::npos) << d.out;
}

TEST(Cli, RenderWritesFiguresAndNeedsAnOutputFolder) {
  const auto dir = std::filesystem::temp_directory_path() / "lockstep-cli-render";
  std::filesystem::remove_all(dir);
  const CliRun r = run("render " + lib("example-1.yaml") + " --out " + dir.string() +
                       " --no-frames --figures --size 320x180");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "step-006.png")) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "contact-sheet.png"));
  EXPECT_EQ(run("render " + lib("example-1.yaml")).status, 2) << "--out is required";
  EXPECT_EQ(run("render " + lib("example-1.yaml") + " --out x --size 9x9").status, 2);
}

TEST(Cli, RenderVideoAloneNeedsNoOutputFolderAndWritesNoFrames) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
  const auto dir = std::filesystem::temp_directory_path() / "lockstep-cli-video-alone";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto video = dir / "e1.mp4";
  const CliRun r = run("render " + lib("example-1.yaml") + " --video " + video.string() +
                       " --size 320x180 --speed 4");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_GT(std::filesystem::file_size(video), 0u);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "only the video";
  EXPECT_EQ(run("render " + lib("example-1.yaml") + " --figures").status, 2)
      << "figures need --out";
  EXPECT_EQ(run("render " + lib("example-1.yaml") + " --out x --frames --no-frames").status, 2);
  EXPECT_EQ(run("render " + lib("example-1.yaml") + " --out x --format gif").status, 2);
}

// Physical validation at load: a robot wider than its cell is bad input, reported at the value
// as the first line of the output; simulate refuses it the same way.
TEST(Cli, PlanRejectsARobotThatDoesNotFitItsCellWithExitTwo) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-wide-robot.yaml";
  std::ofstream(f) << "map: {grid: '.....'}\n"
                      "robots: [{name: r1, start: p1, spec: \"F at(p5)\"}]\n"
                      "physics:\n"
                      "  robot_radius: 0.9\n";
  const CliRun r = run("plan " + f.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            f.string() +
                ":4:17: error: robot_radius 0.9 m does not fit a 1 m cell: at most 0.48 m "
                "(cell_size/2 - lane margin 0.02 m)");
  const CliRun sim =
      run("simulate " + f.string() + " --out " +
          (std::filesystem::temp_directory_path() / "lockstep-cli-wide-robot").string());
  EXPECT_EQ(sim.status, 2) << sim.out;
  EXPECT_EQ(sim.out.rfind(f.string() + ":4:17: error: ", 0), 0u) << sim.out;
}

}  // namespace

namespace {

TEST(Cli, AnOptionWithoutItsValueSaysItNeedsOne) {
  const std::string scenario = lib("example-1.yaml");
  const std::string map = lib("corridor.yaml");
  struct Case {
    std::string args, option;
  };
  for (const Case& c : std::vector<Case>{
           {"map show " + map + " --out", "--out"},
           {"map show " + map + " --cell", "--cell"},
           {"plan " + scenario + " --trace", "--trace"},
           {"plan " + scenario + " --seed", "--seed"},
           {"generate --robots 2 --objects 1 --map", "--map"},
           {"import-kiva a b --out", "--out"},
           {"render " + scenario + " --out", "--out"},
           {"simulate " + scenario + " --out", "--out"},
           {"simulate " + scenario + " --planner=", "--planner"},
       }) {
    const CliRun r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.out.find("lockstep: error: option " + c.option + " needs a value\n"),
              std::string::npos)
        << c.args << ": " << r.out;
    EXPECT_EQ(r.out.find("unknown"), std::string::npos) << c.args << ": " << r.out;
  }
}

TEST(Cli, EveryCommandNamesAnUnknownOption) {
  const std::string scenario = lib("example-1.yaml");
  for (const std::string& args : std::vector<std::string>{
           "plan " + scenario + " --bogus", "map info " + lib("corridor.yaml") + " --bogus",
           "generate --bogus", "import-kiva a b --bogus", "render " + scenario + " --bogus",
           "simulate " + scenario + " --bogus"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.firstLine(), "lockstep: error: unknown option '--bogus'") << args;
    EXPECT_EQ(r.out.find("usage: lockstep"), std::string::npos) << "no help text: " << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << "a line and a hint: " << r.out;
  }
}

TEST(Cli, UnknownPlannerListsThePlanners) {
  const std::string scenario = lib("example-1.yaml");
  for (const char* command : {"plan", "simulate", "render"}) {
    const CliRun r = run(std::string(command) + " " + scenario + " --planner bogus --out unused");
    EXPECT_EQ(r.status, 2) << command;
    EXPECT_NE(r.out.find("lockstep: error: unknown planner 'bogus' (expected decentralized, "
                         "centralized or selfish)\n"),
              std::string::npos)
        << command << ": " << r.out;
  }
}

TEST(Cli, AnOptionTakesItsValueAfterAnEqualsSign) {
  const CliRun r = run("plan " + lib("example-1.yaml") + " --planner=centralized --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"planner\": \"centralized\""), std::string::npos) << r.out;
  const CliRun flag = run("plan " + lib("example-1.yaml") + " --json=yes");
  EXPECT_EQ(flag.status, 2) << flag.out;
  EXPECT_NE(flag.out.find("lockstep: error: option --json takes no value\n"), std::string::npos)
      << flag.out;
}

TEST(Cli, HelpNamesEveryCommand) {
  for (const char* cmd : {"plan", "map", "generate", "import-kiva", "simulate", "render"}) {
    const CliRun h = run(std::string("help ") + cmd);
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_EQ(h.out, run(std::string(cmd) + " --help").out) << cmd;
  }
}

// Three robots and one object on 24 cells: a plain Dijkstra search stores about three million
// joint states before it finds the optimum (29), far past a millisecond and a MiB.
void writeHardScenario(const std::filesystem::path& f) {
  std::ofstream(f) << R"yaml(map: {grid: "..#..\n.....\n.....\n.....\n....."}
robots:
  - {name: r1, start: p12, spec: "(F at(p11) | F at(p4)) & F (in(o1, p4) & F at(p18))", costs: {move: 3}}
  - {name: r2, start: p17, spec: "F (in(o1, p9) & F at(p23))", costs: {pick: 2}}
  - {name: r3, start: p25, spec: "F carry(o1) & !carry(o1) U carry(o1)", costs: {drop: 2}}
objects:
  - {name: o1, start: p22}
)yaml";
}

TEST(Cli, PlanStopsAtItsTimeLimitWithAReasonAndExitOne) {
  const auto f = std::filesystem::temp_directory_path() / "lockstep-cli-hard.yaml";
  writeHardScenario(f);
  const std::string common = "plan " + f.string() + " --planner centralized --no-heuristic " +
                             "--max-states 100000000 --json";
  const CliRun r = run(common + " --time-limit 0.001");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("\"satisfied\": false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the search stopped at the time limit after storing"), std::string::npos)
      << r.out;
  const CliRun m = run(common + " --memory-limit 1");
  EXPECT_EQ(m.status, 1) << m.out;
  EXPECT_NE(m.out.find("the search stopped at the memory limit: 1 MiB held by"), std::string::npos)
      << m.out;
  const CliRun zero = run(common + " --time-limit 0");
  EXPECT_EQ(zero.status, 2);
  EXPECT_NE(zero.out.find("lockstep: error: --time-limit needs seconds (at least 0.001), not '0'"),
            std::string::npos)
      << zero.out;
}

}  // namespace
