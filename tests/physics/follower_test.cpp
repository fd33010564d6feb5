#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/baseline/centralized.hpp"
#include "core/coord/decentralized.hpp"
#include "maps/scenario_loader.hpp"
#include "physics/follower.hpp"
#include "physics/record.hpp"
#include "physics/world.hpp"
#include "tests/physics/physical_checks.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::physics {
namespace {

TEST(Physics, TheSameScenarioTwiceGivesTheSameTrajectory) {
  const auto p = maps::loadScenario(testing::libraryFile("warehouse-small.yaml"));
  const auto plan = core::coord::planDecentralized(p);
  const auto a = simulatePlan(p, plan.events);
  const auto b = simulatePlan(p, plan.events);
  EXPECT_EQ(hashOf(a), hashOf(b));
  EXPECT_EQ(a.events, b.events);
}

TEST(Physics, ThesisExamplesAndTheSmallWarehouseRunPhysically) {
  for (const char* f :
       {"example-1.yaml", "example-2.yaml", "example-3.yaml", "warehouse-small.yaml"}) {
    const auto p = maps::loadScenario(testing::libraryFile(f));
    const auto plan = core::coord::planDecentralized(p);
    const auto r = simulatePlan(p, plan.events);
    SCOPED_TRACE(f);
    expectValidPhysicalRun(p, r);
    EXPECT_EQ(r.events.size(), plan.events.size());
    // A move takes about a cell at max_speed: the run takes at least as long as the longest
    // robot's moves.
    EXPECT_GT(r.simulatedSeconds, 2.0);
  }
}

TEST(Physics, GeneratedScenariosRunPhysicallyAndSatisfyEverySpec) {
  // Small crowded grids with mixed specs: the physical run of each decentralized plan replays
  // legally, satisfies every spec, keeps robots apart and out of walls.
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto p = testing::generatedScenario(".....\n.#.#.\n.....\n.#...\n.....", 2 + seed % 2,
                                              1 + seed % 3, seed);
    const auto plan = core::coord::planDecentralized(p);
    ASSERT_TRUE(plan.satisfied) << "seed " << seed << ": " << plan.reason;
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectValidPhysicalRun(p, simulatePlan(p, plan.events));
  }
}

TEST(Physics, ACarriedObjectsMassCounts) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  World w(p);
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  const double before = w.robotMass(r1);
  w.attach(r1, core::ObjectId::fromIndex(0));
  EXPECT_NEAR(w.robotMass(r1) - before, p.physics.objectMassKg, 1e-3);
  w.release(r1);
  EXPECT_NEAR(w.robotMass(r1), before, 1e-6);
}

TEST(Physics, ARobotDrivenIntoAWallStopsAtIt) {
  // Regression: walls hung on the body the floor's friction joints use, and bodies joined by
  // a joint do not collide, so robots drove through walls.
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  World w(p);
  const core::RobotId r1 = core::RobotId::fromIndex(0);
  for (int i = 0; i < 180; ++i) {
    w.drive(r1, {0.0, 1.0});
    w.step();
  }
  const double top = w.robotPosition(r1).y() + p.physics.robotRadius;
  EXPECT_LT(top, p.workspace.bounds().maxY + 0.01) << "the disc stays inside the map";
  EXPECT_GT(top, p.workspace.bounds().maxY - 0.01) << "it got there";
}

constexpr const char* kCorridor = R"yaml(
map: {grid: "......."}
robots:
  - {name: r1, start: p1, spec: "F at(p7)"}
  - {name: r2, start: p7, spec: "F at(p1)"}
)yaml";

TEST(Physics, TwoRobotsPassEachOtherInAOneCellCorridor) {
  const auto p = testing::scenarioFromText(kCorridor);
  const auto plan = core::baseline::planCentralized(p);
  ASSERT_TRUE(plan.satisfied);
  expectValidPhysicalRun(p, simulatePlan(p, plan.events));
}

TEST(Physics, FourRobotsCrossAtAnIntersection) {
  const auto p = testing::scenarioFromText(R"yaml(
map:
  grid: |
    ##.##
    ##.##
    .....
    ##.##
    ##.##
robots:
  - {name: n, start: p3, spec: "F at(p23)"}
  - {name: s, start: p23, spec: "F at(p3)"}
  - {name: w, start: p11, spec: "F at(p15)"}
  - {name: e, start: p15, spec: "F at(p11)"}
)yaml");
  const auto plan = core::coord::planDecentralized(p);
  ASSERT_TRUE(plan.satisfied) << plan.reason;
  expectValidPhysicalRun(p, simulatePlan(p, plan.events));
}

// Poses every half second, one line per body: "t name x y". Golden files live next to this
// test; LOCKSTEP_UPDATE_GOLDEN=1 rewrites them (then review the diff).
std::string goldenText(const core::Problem& p, const SimulationResult& r) {
  std::ostringstream os;
  char line[128];
  double next = 0.0;
  for (const Sample& smp : r.samples) {
    if (smp.t + 1e-9 < next) continue;
    next = smp.t + 0.5;
    for (std::size_t i = 0; i < smp.robots.size(); ++i) {
      std::snprintf(line, sizeof line, "%.3f %s %.4f %.4f\n", smp.t, p.robots[i].name.c_str(),
                    smp.robots[i].x(), smp.robots[i].y());
      os << line;
    }
    for (std::size_t o = 0; o < smp.objects.size(); ++o) {
      std::snprintf(line, sizeof line, "%.3f %s %.4f %.4f\n", smp.t, p.objects[o].name.c_str(),
                    smp.objects[o].x(), smp.objects[o].y());
      os << line;
    }
  }
  return os.str();
}

void expectGolden(const char* scenario, const char* golden) {
  const auto p = maps::loadScenario(testing::libraryFile(scenario));
  const auto r = simulatePlan(p, core::coord::planDecentralized(p).events);
  const auto file = testing::sourceDir() / "tests" / "physics" / "golden" / golden;
  const std::string now = goldenText(p, r);
  if (std::getenv("LOCKSTEP_UPDATE_GOLDEN")) {
    std::ofstream(file) << now;
    GTEST_SKIP() << "rewrote " << file << "; to run it, unset LOCKSTEP_UPDATE_GOLDEN";
  }
  std::ifstream in(file);
  ASSERT_TRUE(in) << "missing golden file " << file;
  std::istringstream got(now);
  double t0, x0, y0, t1, x1, y1;
  std::string n0, n1;
  std::size_t rows = 0;
  while (in >> t0 >> n0 >> x0 >> y0) {
    ASSERT_TRUE(got >> t1 >> n1 >> x1 >> y1) << "the run ended early, at row " << rows;
    ++rows;
    ASSERT_EQ(n0, n1);
    EXPECT_NEAR(t0, t1, 1e-6);
    EXPECT_NEAR(x0, x1, 1e-3) << n0 << " at t " << t0;
    EXPECT_NEAR(y0, y1, 1e-3) << n0 << " at t " << t0;
  }
  EXPECT_FALSE(got >> t1) << "the run goes on longer than the golden one";
  EXPECT_GT(rows, 10u);
}

TEST(Physics, Example1MatchesItsGoldenTrajectory) {
  expectGolden("example-1.yaml", "example-1.txt");
}

TEST(Physics, Example2MatchesItsGoldenTrajectory) {
  expectGolden("example-2.yaml", "example-2.txt");
}

TEST(Record, ARunMatchesItsRecordingAndAMovedPoseIsNamed) {
  const auto p = maps::loadScenario(testing::libraryFile("example-1.yaml"));
  const auto plan = core::coord::planDecentralized(p);
  const std::string recorded = recordRun(p, simulatePlan(p, plan.events));
  const std::string again = recordRun(p, simulatePlan(p, plan.events));
  EXPECT_FALSE(compareRuns(recorded, again, 1e-3));
  std::string moved = again;
  const auto at = moved.find("pose 1.000000 robot r1 ");
  ASSERT_NE(at, std::string::npos);
  moved.replace(at + 23, 1, moved[at + 23] == '9' ? "8" : "9");  // first digit of x
  const auto diff = compareRuns(recorded, moved, 1e-3);
  ASSERT_TRUE(diff);
  EXPECT_NE(diff->find("robot r1"), std::string::npos) << *diff;
  EXPECT_TRUE(compareRuns(recorded, moved, 20.0) == std::nullopt) << "within a large tolerance";
  EXPECT_TRUE(compareRuns(recorded, recorded.substr(0, recorded.size() / 2), 1e-3));
}

TEST(Physics, ABlockedRobotIsReportedNotLeftSpinning) {
  // Without lane discipline the two robots meet head on.
  const auto p = testing::scenarioFromText(kCorridor);
  const auto plan = core::baseline::planCentralized(p);
  SimulationDef def;
  def.laneOffset = 0.0;
  def.stuckSeconds = 2.0;
  const auto r = simulatePlan(p, plan.events, def);
  EXPECT_FALSE(r.finished);
  EXPECT_NE(r.reason.find("blocked"), std::string::npos) << r.reason;
  EXPECT_LT(r.simulatedSeconds, 30.0) << "found early, not at the time limit";
}

}  // namespace
}  // namespace lockstep::physics
