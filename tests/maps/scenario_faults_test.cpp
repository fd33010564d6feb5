#include <gtest/gtest.h>

#include <string>

#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::maps {
namespace {

const std::string kTeam = R"yaml(name: faults
map: {grid: ".....\n"}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
  - {name: r2, start: p5, spec: "F at(p1)"}
disturbances:
)yaml";

std::string errorOf(const std::string& entries) {
  try {
    loadScenarioFromString(kTeam + entries, "s.yaml", testing::libraryFile(""));
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

TEST(ScenarioFaults, TimedEntriesBecomeFaultsSortedByTime) {
  const core::Problem p = loadScenarioFromString(kTeam + R"yaml(
  - {time: 12.5, stall: r2}
  - {time: 8, push: r1, impulse: [1.5, -2]}
  - {after: 1, leave: r2}
  - {time: 8, slip: r2}
)yaml",
                                                 "s.yaml", testing::libraryFile(""));
  ASSERT_EQ(p.faults.size(), 3u);
  EXPECT_EQ(p.faults[0].kind, core::Fault::Kind::Push);
  EXPECT_EQ(p.faults[0].robot.index(), 0u);
  EXPECT_DOUBLE_EQ(p.faults[0].impulse.x(), 1.5);
  EXPECT_DOUBLE_EQ(p.faults[0].impulse.y(), -2.0);
  EXPECT_EQ(p.faults[1].kind, core::Fault::Kind::Slip) << "file order among equal times";
  EXPECT_EQ(p.faults[2].kind, core::Fault::Kind::Stall);
  EXPECT_DOUBLE_EQ(p.faults[2].timeSeconds, 12.5);
  ASSERT_EQ(p.disturbances.size(), 1u) << "event-count entries stay disturbances";
}

TEST(ScenarioFaults, BadEntriesAreReportedWhereTheyAre) {
  EXPECT_EQ(errorOf("  - {time: -1, stall: r1}\n"),
            "s.yaml:7:12: error: 'time' must be a finite number of seconds, 0 or more");
  EXPECT_EQ(errorOf("  - {time: .inf, stall: r1}\n"),
            "s.yaml:7:12: error: a time in seconds must be a finite number");
  EXPECT_EQ(errorOf("  - {time: 3, stall: r9}\n"),
            "s.yaml:7:22: error: unknown robot 'r9' to stall");
  EXPECT_EQ(errorOf("  - {time: 3, stall: r1, slip: r2}\n"),
            "s.yaml:7:5: error: a physical fault needs exactly one of 'stall', 'slip', 'push'");
  EXPECT_EQ(errorOf("  - {time: 3, push: r1}\n"),
            "s.yaml:7:5: error: a 'push' needs 'impulse: [X, Y]' (N s)");
  EXPECT_EQ(errorOf("  - {time: 3, push: r1, impulse: [1]}\n"),
            "s.yaml:7:34: error: 'impulse' must be a list of two numbers [X, Y] (N s)");
  EXPECT_EQ(errorOf("  - {time: 3, push: r1, impulse: [1000, 0]}\n"),
            "s.yaml:7:34: error: 'impulse' must be finite and at most 100 N s long");
  EXPECT_EQ(errorOf("  - {time: 3, slip: r1, impulse: [1, 0]}\n"),
            "s.yaml:7:34: error: 'impulse' belongs to a 'push'");
  EXPECT_EQ(errorOf("  - {time: 3, stall: r1, speed: 2}\n").substr(0, 40),
            "s.yaml:7:26: error: unknown key 'speed' ");
  EXPECT_EQ(errorOf("  - {leave: r1}\n"),
            "s.yaml:7:5: error: a disturbance needs 'after' (a number of events) or 'time' "
            "(seconds)");
}

}  // namespace
}  // namespace lockstep::maps
