// The commands on full-LTL scenarios: simulate and render carry out the prefix and --cycles laps
// of the cycle, check compares cycle costs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/apps/cli_run.hpp"

namespace lockstep::testing {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const char* name) {
  const fs::path d = fs::temp_directory_path() / (std::string("lockstep-lasso-") + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string readText(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(LassoCli, SimulateCarriesOutThePrefixThenTwoLapsAndMarksEachEventsLap) {
  const fs::path d = scratch("simulate");
  const CliRun r =
      run("simulate " + lib("patrol.yaml") + " --planner centralized --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("20 events (prefix and 2 laps of the cycle, 8 events a lap)"),
            std::string::npos)
      << r.out;
  const std::string json = readText(d / "events.json");
  EXPECT_NE(json.find("\"cycles\": 2"), std::string::npos);
  EXPECT_NE(json.find("\"cycle_cost\": 8"), std::string::npos);
  // The prefix (r2's delivery: 4 events), then r1's 8 moves twice.
  EXPECT_EQ(count(json, "\"cycle\": 0}"), 4u);
  EXPECT_EQ(count(json, "\"cycle\": 1}"), 8u);
  EXPECT_EQ(count(json, "\"cycle\": 2}"), 8u);
  EXPECT_EQ(count(json, "\"t\": "), 20u) << "every event carried out has its time";
  EXPECT_NE(json.find("\"cost\": 20"), std::string::npos) << "what was carried out: 4 + 2 x 8";
}

TEST(LassoCli, CyclesSetsTheNumberOfLapsOpenLoopToo) {
  const fs::path d = scratch("cycles");
  const CliRun r = run("simulate " + lib("shuttle.yaml") +
                       " --planner centralized --open-loop --cycles 3 --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string json = readText(d / "events.json");
  EXPECT_NE(json.find("\"cycles\": 3"), std::string::npos);
  EXPECT_EQ(count(json, "\"cycle\": 0}"), 2u) << "move to p2, pick o1";
  for (const char* lap : {"\"cycle\": 1}", "\"cycle\": 2}", "\"cycle\": 3}"})
    EXPECT_EQ(count(json, lap), 12u) << lap;
  EXPECT_EQ(count(json, "\"cycle\": 4}"), 0u);
}

TEST(LassoCli, CyclesIsValidated) {
  for (const char* bad : {"0", "1001", "two"}) {
    const CliRun r = run("simulate " + lib("patrol.yaml") + " --planner centralized --cycles " +
                         bad + " --out " + scratch("bad").string());
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.out.find("--cycles"), std::string::npos) << r.out;
  }
  EXPECT_NE(run("help simulate").out.find("--cycles K"), std::string::npos);
  EXPECT_NE(run("help render").out.find("--cycles K"), std::string::npos);
}

TEST(LassoCli, APlanWithoutACycleHasNoLapsToCarryOut) {
  const fs::path d = scratch("nocycle");
  const CliRun r =
      run("simulate " + lib("keepout.yaml") + " --planner centralized --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("6 events (no cycle: the team stays)"), std::string::npos) << r.out;
  const std::string json = readText(d / "events.json");
  EXPECT_NE(json.find("\"cycles\": 0"), std::string::npos);
  EXPECT_EQ(count(json, "\"cycle\": 0}"), 6u);
}

TEST(LassoCli, CoSafeRunsHaveNoLapFields) {
  const fs::path d = scratch("cosafe");
  ASSERT_EQ(run("simulate " + lib("example-1.yaml") + " --out " + d.string()).status, 0);
  const std::string json = readText(d / "events.json");
  EXPECT_EQ(json.find("\"cycle"), std::string::npos) << "the contract's JSON, unchanged";
}

TEST(LassoCli, TheDefaultPlannerCarriesOutFullLtlAndStrictThesisRefusesIt) {
  const fs::path d = scratch("dec");
  const CliRun r = run("simulate " + lib("patrol.yaml") + " --out " + d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(readText(d / "events.json").find("\"cycles\": 2"), std::string::npos);
  const CliRun strict = run("simulate " + lib("patrol.yaml") + " --strict-thesis --out " +
                            scratch("strict").string());
  EXPECT_EQ(strict.status, 2);
  EXPECT_NE(strict.out.find("specifications must be co-safe"), std::string::npos) << strict.out;
}

TEST(LassoCli, RenderShowsTwoLapsInItsFrames) {
  const fs::path d = scratch("render");
  const CliRun r = run("render " + lib("patrol.yaml") +
                       " --planner centralized --discrete --figures --no-frames --size 320x180 "
                       "--out " +
                       d.string());
  ASSERT_EQ(r.status, 0) << r.out;
  // One figure per step: the initial state, 4 prefix events, 2 x 8 cycle events.
  std::size_t figures = 0;
  for (const auto& e : fs::directory_iterator(d / "figures"))
    figures += e.path().filename().string().rfind("step-", 0) == 0;
  EXPECT_EQ(figures, 21u);
}

TEST(LassoCli, CheckComparesTheCycleCostOfTheTeamAndOfEachRobot) {
  const fs::path d = scratch("check");
  const std::string patrol = readText(lib("patrol.yaml"));
  const std::string scenario =
      patrol.substr(0, patrol.find("\nexpect:") + 1) +
      "expect:\n  planner: centralized\n  cycle_cost: 6\n  robots:\n    r1: {cycle_cost: "
      "{max: 7}}\n    r2: {cycle_cost: 0}\n";
  std::string text = scenario;
  const auto map = text.find("map: corridor.yaml");
  ASSERT_NE(map, std::string::npos);
  text.replace(map, std::string("map: corridor.yaml").size(), "map: " + lib("corridor.yaml"));
  std::ofstream(d / "patrol.yaml") << text;
  const CliRun r = run("check " + (d / "patrol.yaml").string());
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("cycle_cost: expected 6, got 8; robots: r1 cycle_cost: expected at most "
                       "7, got 8\n"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(run("check " + lib("patrol.yaml")).status, 0) << "the library's own expectations";
}

}  // namespace
}  // namespace lockstep::testing
