// The rules of the scenario's `physics:` block (docs/scenario-format.md): every value finite and
// within its documented range, radii that fit a cell with the lane margin, each error at the
// offending value with the limit stated.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"

namespace lockstep::maps {
namespace {

// A one-robot scenario on a row of three cells of `cell` metres, with `physics` (a YAML
// mapping, block style) on its own lines from line 4 on: `physics:` is line 3.
std::string scenario(const std::string& physics, const std::string& cell = "1") {
  return "map: {grid: '...', cell_size: " + cell + "}\nrobots: [{name: r1, start: p1}]\n" +
         (physics.empty() ? "" : "physics:\n" + physics);
}

std::string errorOf(const std::string& yaml) {
  try {
    loadScenarioFromString(yaml, "s.yaml", ".");
  } catch (const LoadError& e) {
    return e.diagnostic().str();
  }
  return "no error";
}

core::PhysicsParams physicsOf(const std::string& yaml) {
  return loadScenarioFromString(yaml, "s.yaml", ".").physics;
}

TEST(PhysicsValidation, RejectsARobotWiderThanItsCellAtTheValue) {
  EXPECT_EQ(errorOf("map: {grid: '...'}\nrobots: [{name: r1, start: p1}]\n"
                    "physics: {robot_radius: 0.9}\n"),
            "s.yaml:3:25: error: robot_radius 0.9 m does not fit a 1 m cell: at most 0.48 m "
            "(cell_size/2 - lane margin 0.02 m)");
  EXPECT_EQ(errorOf(scenario("  max_speed: 1.5\n  robot_radius: 0.49\n")),
            "s.yaml:5:17: error: robot_radius 0.49 m does not fit a 1 m cell: at most 0.48 m "
            "(cell_size/2 - lane margin 0.02 m)");
}

TEST(PhysicsValidation, TheCellBoundScalesWithTheCellSize) {
  EXPECT_EQ(physicsOf(scenario("  robot_radius: 0.9\n", "2")).robotRadius, 0.9);
  EXPECT_EQ(errorOf(scenario("  object_radius: 0.25\n", "0.5")),
            "s.yaml:4:18: error: object_radius 0.25 m does not fit a 0.5 m cell: at most 0.24 m "
            "(cell_size/2 - lane margin 0.01 m)");
}

TEST(PhysicsValidation, RejectsADefaultRadiusThatDoesNotFitTheMapsCellsAtTheMap) {
  EXPECT_EQ(errorOf(scenario("", "0.3")),
            "s.yaml:1:6: error: the default robot_radius 0.2 m does not fit a 0.3 m cell of this "
            "map: at most 0.144 m (cell_size/2 - lane margin 0.006 m); set a smaller physics: "
            "robot_radius");
  EXPECT_EQ(errorOf(scenario("  robot_radius: 0.05\n", "0.2")),
            "s.yaml:1:6: error: the default object_radius 0.12 m does not fit a 0.2 m cell of "
            "this map: at most 0.096 m (cell_size/2 - lane margin 0.004 m); set a smaller "
            "physics: object_radius");
  const core::PhysicsParams small =
      physicsOf(scenario("  robot_radius: 0.05\n  object_radius: 0.04\n", "0.2"));
  EXPECT_EQ(small.robotRadius, 0.05);
  EXPECT_EQ(small.objectRadius, 0.04);
}

struct Range {
  const char* key;
  const char* unit;
  const char* below;  // a value under the lower limit
  const char* min;
  const char* max;
  const char* above;  // a value over the upper limit
};

// Radii are checked on 5 m cells, where a disc of up to 2.4 m fits: the range decides.
const std::vector<Range> kRanges = {
    {"robot_radius", "m", "0.009", "0.01", "2", "2.01"},
    {"object_radius", "m", "0", "0.01", "2", "3"},
    {"max_speed", "m/s", "-1", "0.01", "10", "10.5"},
    {"max_accel", "m/s^2", "0.005", "0.01", "20", "100"},
};

std::string one(const Range& r, const std::string& value) {
  return scenario("  " + std::string(r.key) + ": " + value + "\n", "5");
}

// Column of the value in `one`: after "  KEY: ".
std::string at(const Range& r) {
  return "s.yaml:4:" + std::to_string(std::string(r.key).size() + 5) + ": error: ";
}

std::string allowed(const Range& r) {
  return "allowed " + std::string(r.min) + " to " + r.max + " " + r.unit;
}

// The error for `value`, under the lower limit (`low`) or over the upper one.
std::string outOfRange(const Range& r, const std::string& value, bool low) {
  return at(r) + r.key + " " + value + " " + r.unit + " is " +
         (low ? "below the lower limit: at least " : "above the upper limit: at most ") +
         (low ? r.min : r.max) + " " + r.unit + " (" + allowed(r) + ")";
}

TEST(PhysicsValidation, RejectsEachValueBelowItsLowerLimit) {
  for (const Range& r : kRanges) {
    SCOPED_TRACE(r.key);
    EXPECT_EQ(errorOf(one(r, r.below)), outOfRange(r, r.below, true));
    EXPECT_EQ(errorOf(one(r, "0")), outOfRange(r, "0", true));
    EXPECT_EQ(errorOf(one(r, "-1")), outOfRange(r, "-1", true));
  }
}

TEST(PhysicsValidation, RejectsEachValueAboveItsUpperLimit) {
  for (const Range& r : kRanges) {
    SCOPED_TRACE(r.key);
    EXPECT_EQ(errorOf(one(r, r.above)), outOfRange(r, r.above, false));
  }
}

TEST(PhysicsValidation, RejectsNanAndInfinityAtTheValue) {
  for (const Range& r : kRanges) {
    for (const char* v : {".nan", ".NaN", ".inf", "-.inf", ".Inf"}) {
      SCOPED_TRACE(std::string(r.key) + ": " + v);
      EXPECT_EQ(errorOf(one(r, v)),
                at(r) + r.key + " " + v + " is not a finite number: " + allowed(r));
    }
  }
}

TEST(PhysicsValidation, RejectsValuesThatAreNotNumbers) {
  for (const Range& r : kRanges) {
    SCOPED_TRACE(r.key);
    EXPECT_EQ(errorOf(one(r, "fast")), at(r) + "expected " + r.key + ", a number, not 'fast'");
    EXPECT_EQ(errorOf(one(r, "[1]")), at(r) + "expected " + r.key + ", a number");
  }
}

TEST(PhysicsValidation, AcceptsTheLimitsThemselves) {
  for (const Range& r : kRanges) {
    for (const char* v : {r.min, r.max}) {
      SCOPED_TRACE(std::string(r.key) + ": " + v);
      EXPECT_EQ(errorOf(one(r, v)), "no error");
    }
  }
  const core::PhysicsParams lo = physicsOf(scenario(
      "  robot_radius: 0.01\n  object_radius: 0.01\n  max_speed: 0.01\n  max_accel: 0.01\n"));
  EXPECT_EQ(lo.robotRadius, 0.01);
  EXPECT_EQ(lo.objectRadius, 0.01);
  EXPECT_EQ(lo.maxSpeed, 0.01);
  EXPECT_EQ(lo.maxAccel, 0.01);
  // The largest discs a 1 m and a 0.5 m cell take.
  EXPECT_EQ(physicsOf(scenario("  robot_radius: 0.48\n  object_radius: 0.48\n")).robotRadius, 0.48);
  EXPECT_EQ(
      physicsOf(scenario("  robot_radius: 0.24\n  object_radius: 0.24\n", "0.5")).objectRadius,
      0.24);
}

TEST(PhysicsValidation, TheDefaultsPassWrittenOutOrLeftOut) {
  const core::PhysicsParams defaults;
  const core::PhysicsParams omitted = physicsOf(scenario(""));
  const core::PhysicsParams written = physicsOf(
      scenario("  robot_radius: 0.2\n  object_radius: 0.12\n  max_speed: 1.0\n  max_accel: 2.0\n"));
  for (const core::PhysicsParams& p : {omitted, written}) {
    EXPECT_EQ(p.robotRadius, defaults.robotRadius);
    EXPECT_EQ(p.objectRadius, defaults.objectRadius);
    EXPECT_EQ(p.maxSpeed, defaults.maxSpeed);
    EXPECT_EQ(p.maxAccel, defaults.maxAccel);
  }
}

bool isScenario(const std::filesystem::path& f) {  // the library also holds map files
  std::ifstream in(f);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  return f.extension() == ".yaml" && text.find("robots:") != std::string::npos;
}

TEST(PhysicsValidation, EveryLibraryScenarioAndTestVectorStillLoads) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(testing::libraryFile("")))
    if (isScenario(e.path())) files.push_back(e.path());
  EXPECT_GE(files.size(), 4u);
  const auto vectors = testing::dataDir() / "testvectors";
  if (std::filesystem::exists(vectors)) {
    const std::size_t library = files.size();
    for (const auto& e : std::filesystem::directory_iterator(vectors))
      if (isScenario(e.path())) files.push_back(e.path());
    EXPECT_EQ(files.size() - library, 14u);
  }
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    // Library scenarios may use full LTL (patrol.yaml, keepout.yaml: lasso plans).
    EXPECT_NO_THROW(loadScenario(f, {.fullLtl = true}));
  }
}

TEST(PhysicsValidation, MassesFrictionAndTheTimeStepAreScenarioKeysWithRanges) {
  const core::PhysicsParams ph = physicsOf(
      scenario("  robot_mass: 25\n  object_mass: 0.5\n  robot_friction: 0.1\n  object_friction: 0\n"
               "  time_step: 0.01\n"));
  EXPECT_EQ(ph.robotMassKg, 25.0);
  EXPECT_EQ(ph.objectMassKg, 0.5);
  EXPECT_EQ(ph.robotFriction, 0.1);
  EXPECT_EQ(ph.objectFriction, 0.0);
  EXPECT_EQ(ph.timeStepSeconds, 0.01);
  const core::PhysicsParams defaults = physicsOf(scenario(""));
  EXPECT_EQ(defaults.robotMassKg, 10.0);
  EXPECT_DOUBLE_EQ(defaults.timeStepSeconds, 1.0 / 60.0);
  EXPECT_EQ(errorOf(scenario("  robot_mass: 0\n")),
            "s.yaml:4:15: error: robot_mass 0 kg is below the lower limit: at least 0.1 kg "
            "(allowed 0.1 to 2000 kg)");
  EXPECT_EQ(errorOf(scenario("  object_friction: 3\n")),
            "s.yaml:4:20: error: object_friction 3 is above the upper limit: at most 2 "
            "(allowed 0 to 2)");
  EXPECT_EQ(errorOf(scenario("  time_step: 0.5\n")),
            "s.yaml:4:14: error: time_step 0.5 s is above the upper limit: at most 0.05 s "
            "(allowed 0.001 to 0.05 s)");
  EXPECT_EQ(errorOf(scenario("  time_step: .nan\n")),
            "s.yaml:4:14: error: time_step .nan is not a finite number: allowed 0.001 to 0.05 s");
}

}  // namespace
}  // namespace lockstep::maps
