#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep::maps {
namespace {

const char* kMap = "grid: |\n  ....\n  .#..\n  ....\n  #..#\n";

core::Problem generated(const GenerateOptions& opt) {
  const core::Workspace ws = loadMapFromString(kMap, "m.yaml");
  const std::string yaml = generateScenario(ws, "m.yaml", opt);
  // Inline the map so the scenario loads without files.
  std::string inlined = yaml;
  inlined.replace(inlined.find("map: m.yaml"), 11, "map: {grid: \"....\\n.#..\\n....\\n#..#\"}");
  return loadScenarioFromString(inlined, "gen.yaml", ".");
}

TEST(Generator, SameSeedSameScenario) {
  const core::Workspace ws = loadMapFromString(kMap, "m.yaml");
  GenerateOptions opt;
  opt.robots = 3;
  opt.objects = 4;
  opt.mix = true;
  opt.seed = 42;
  EXPECT_EQ(generateScenario(ws, "m.yaml", opt), generateScenario(ws, "m.yaml", opt));
  GenerateOptions other = opt;
  other.seed = 43;
  EXPECT_NE(generateScenario(ws, "m.yaml", opt), generateScenario(ws, "m.yaml", other));
}

TEST(Generator, WritesScenariosThatLoadAndCanBeSatisfied) {
  for (std::uint64_t seed = 0; seed < 12; ++seed) {
    SCOPED_TRACE(seed);
    GenerateOptions opt;
    opt.robots = 2;
    opt.objects = 2;
    opt.mix = seed % 2 == 1;
    opt.seed = seed;
    const core::Problem p = generated(opt);
    EXPECT_EQ(p.robots.size(), 2u);
    EXPECT_EQ(p.objects.size(), 2u);
    const auto r = core::baseline::planCentralized(p);
    ASSERT_TRUE(r.satisfied) << r.reason;
    EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, r.events)).allSatisfied());
  }
}

TEST(Generator, RobotsWithoutObjectsVisitARegion) {
  GenerateOptions opt;
  opt.robots = 3;
  opt.objects = 1;
  const core::Problem p = generated(opt);
  EXPECT_EQ(p.robots[1].specText.rfind("F at(", 0), 0u);
  EXPECT_EQ(p.robots[0].specText.rfind("F in(o1, ", 0), 0u);
}

TEST(Generator, UsesTheLargestComponentOfARealMap) {
  const auto file = testing::dataDir() / "movingai" / "room-32-32-4.map";
  ASSERT_TRUE(std::filesystem::exists(file)) << "missing " << file << " (data/ of the repository)";
  const core::Workspace ws = loadMap(file);
  GenerateOptions opt;
  opt.robots = 20;
  opt.objects = 20;
  opt.mix = true;
  const std::string yaml = generateScenario(ws, file.string(), opt);
  const core::Problem p = loadScenarioFromString(yaml, "gen.yaml", ".");
  const auto comp = p.workspace.components();
  for (const auto& r : p.robots) EXPECT_EQ(comp[r.start.index()], comp[p.robots[0].start.index()]);
  for (const auto& o : p.objects) EXPECT_EQ(comp[o.start.index()], comp[p.robots[0].start.index()]);
}

}  // namespace
}  // namespace lockstep::maps
