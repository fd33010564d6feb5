// The `expect:` block of scenario files: what is read, and where a bad value is reported.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <string_view>

#include "maps/scenario_expect.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::maps {
namespace {

constexpr std::array<std::string_view, 2> kPlanners{"decentralized", "centralized"};

const char* const kScenario = R"yaml(name: e
map: {grid: '.....'}
robots:
  - {name: r1, start: p1, spec: 'F at(p3)'}
)yaml";

std::optional<ScenarioExpect> expectOf(const std::string& block) {
  return loadExpectFromString(std::string(kScenario) + block, "s.yaml", "/lib", kPlanners);
}

std::string errorOf(const std::string& block) {
  try {
    expectOf(block);
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

TEST(ScenarioExpect, AFileWithoutExpectHasNone) {
  EXPECT_FALSE(expectOf(""));
}

TEST(ScenarioExpect, ReadsEveryKeyAndResolvesTheRecordNextToTheFile) {
  const auto e = expectOf(
      "expect:\n  planner: centralized\n  satisfied: false\n  cost: 8\n  physics:\n"
      "    max_time: 30\n    min_separation: 0.35\n    record: runs/e.run\n    tolerance: 0.01\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->planner, "centralized");
  EXPECT_EQ(e->satisfied, false);
  EXPECT_EQ(e->cost, 8.0);
  EXPECT_FALSE(e->costMax);
  ASSERT_TRUE(e->physics);
  EXPECT_EQ(e->physics->maxTimeSeconds, 30.0);
  EXPECT_EQ(e->physics->minSeparationM, 0.35);
  EXPECT_EQ(e->physics->record, std::filesystem::path("/lib/runs/e.run"));
  EXPECT_EQ(e->physics->toleranceM, 0.01);
}

TEST(ScenarioExpect, LeftOutKeysAreNotChecked) {
  const auto e = expectOf("expect: {cost: {max: 10}, physics: {}}\n");
  ASSERT_TRUE(e);
  EXPECT_FALSE(e->planner);
  EXPECT_FALSE(e->satisfied);
  EXPECT_FALSE(e->cost);
  EXPECT_EQ(e->costMax, 10.0);
  ASSERT_TRUE(e->physics);
  EXPECT_FALSE(e->physics->maxTimeSeconds);
  EXPECT_FALSE(e->physics->minSeparationM);
  EXPECT_TRUE(e->physics->record.empty());
  EXPECT_EQ(e->physics->toleranceM, 0.001);
}

TEST(ScenarioExpect, BadValuesAreReportedAtTheValue) {
  EXPECT_EQ(errorOf("expect:\n  colour: red\n"),
            "s.yaml:6:3: error: unknown key 'colour' in expect (expected planner, satisfied, cost, "
            "cycle_cost, robots, physics)");
  EXPECT_EQ(errorOf("expect:\n  planner: fastest\n"),
            "s.yaml:6:12: error: unknown planner 'fastest' in expect (expected decentralized or "
            "centralized)");
  EXPECT_EQ(errorOf("expect:\n  satisfied: maybe\n"),
            "s.yaml:6:14: error: expect: satisfied must be true or false");
  EXPECT_EQ(errorOf("expect:\n  cost: -1\n"),
            "s.yaml:6:9: error: expect: cost -1 is out of range: at least 0");
  EXPECT_EQ(errorOf("expect:\n  cost: cheap\n"),
            "s.yaml:6:9: error: expect: cost must be a number, not 'cheap'");
  EXPECT_EQ(errorOf("expect:\n  cost: {min: 3}\n"),
            "s.yaml:6:10: error: unknown key 'min' in expect: cost (expected max)");
  EXPECT_EQ(errorOf("expect:\n  cost: [8]\n"),
            "s.yaml:6:9: error: expect: cost must be a number or {max: N}");
  EXPECT_EQ(errorOf("expect:\n  physics:\n    max_time: 0\n"),
            "s.yaml:7:15: error: expect: physics max_time 0 is out of range: above 0 s");
  EXPECT_EQ(errorOf("expect:\n  physics:\n    min_separation: [1]\n"),
            "s.yaml:7:21: error: expect: physics min_separation must be a number");
  EXPECT_EQ(errorOf("expect:\n  physics:\n    tolerance: -0.1\n"),
            "s.yaml:7:16: error: expect: physics tolerance -0.1 is out of range: at least 0 m");
  EXPECT_EQ(errorOf("expect:\n  physics:\n    record: ''\n"),
            "s.yaml:7:13: error: expect: physics record must name a file");
  EXPECT_EQ(errorOf("expect:\n  physics:\n    speed: 2\n"),
            "s.yaml:7:5: error: unknown key 'speed' in expect: physics (expected max_time, "
            "min_separation, record, tolerance)");
}

TEST(ScenarioExpect, ReadsTheCycleCostAndEachRobotsCosts) {
  const auto e =
      expectOf("expect:\n  cycle_cost: 8\n  robots:\n    r1: {cost: {max: 3}, cycle_cost: 8}\n");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->cycleCost, 8.0);
  EXPECT_FALSE(e->cycleCostMax);
  ASSERT_EQ(e->robots.size(), 1u);
  EXPECT_EQ(e->robots[0].robot, "r1");
  EXPECT_FALSE(e->robots[0].cost);
  EXPECT_EQ(e->robots[0].costMax, 3.0);
  EXPECT_EQ(e->robots[0].cycleCost, 8.0);
  EXPECT_EQ(expectOf("expect: {cycle_cost: {max: 12}}\n")->cycleCostMax, 12.0);
}

TEST(ScenarioExpect, BadCycleCostsAndRobotsAreReportedWhereTheyAre) {
  EXPECT_EQ(errorOf("expect:\n  cycle_cost: -2\n"),
            "s.yaml:6:15: error: expect: cycle_cost -2 is out of range: at least 0");
  EXPECT_EQ(errorOf("expect:\n  cycle_cost: {least: 2}\n"),
            "s.yaml:6:16: error: unknown key 'least' in expect: cycle_cost (expected max)");
  EXPECT_EQ(errorOf("expect:\n  robots:\n    r7: {cost: 1}\n"),
            "s.yaml:7:5: error: unknown robot 'r7' in expect: robots (expected r1)");
  EXPECT_EQ(errorOf("expect:\n  robots:\n    r1: {cycle: 1}\n"),
            "s.yaml:7:10: error: unknown key 'cycle' in expect: robots: r1 (expected cost, "
            "cycle_cost)");
  EXPECT_EQ(errorOf("expect:\n  robots:\n    r1: {cycle_cost: lots}\n"),
            "s.yaml:7:22: error: expect: robots: r1 cycle_cost must be a number, not 'lots'");
  EXPECT_EQ(errorOf("expect:\n  robots: [r1]\n"),
            "s.yaml:6:11: error: expect: robots must map robot names to {cost, cycle_cost}");
}

TEST(ScenarioExpect, TheScenarioLoaderIgnoresTheBlock) {
  const core::Problem plain = loadScenarioFromString(kScenario, "s.yaml", ".");
  const core::Problem with = loadScenarioFromString(
      std::string(kScenario) + "expect: {cost: 2, physics: {record: e.run}}\n", "s.yaml", ".");
  EXPECT_EQ(with.name, plain.name);
  EXPECT_EQ(with.robots.size(), plain.robots.size());
  EXPECT_EQ(with.robots[0].specText, plain.robots[0].specText);
  EXPECT_EQ(with.workspace.regionCount(), plain.workspace.regionCount());
}

}  // namespace
}  // namespace lockstep::maps
