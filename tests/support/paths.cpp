#include "tests/support/paths.hpp"

#include <cstdlib>

#include "maps/generator.hpp"
#include "maps/scenario_loader.hpp"

namespace lockstep::testing {

std::filesystem::path sourceDir() {
  return LOCKSTEP_SOURCE_DIR;
}

std::filesystem::path dataDir() {
  if (const char* env = std::getenv("LOCKSTEP_DATA_DIR"); env && *env) return env;
  return LOCKSTEP_DATA_DIR;
}

core::Problem scenarioFromText(const std::string& yaml) {
  return maps::loadScenarioFromString(yaml, "test.yaml", sourceDir());
}

core::Problem generatedScenario(const std::string& grid, std::size_t robots, std::size_t objects,
                                std::uint64_t seed) {
  std::string escaped;
  for (char c : grid) escaped += c == '\n' ? std::string("\\n") : std::string(1, c);
  const std::string map = "map: {grid: \"" + escaped + "\"}";
  const core::Problem probe = scenarioFromText(map + "\nrobots: [{name: x, start: p1}]\n");
  maps::GenerateOptions g;
  g.robots = robots;
  g.objects = objects;
  g.mix = true;
  g.seed = seed;
  std::string text = maps::generateScenario(probe.workspace, "inline", g);
  text.replace(text.find("map: inline"), 11, map);
  return scenarioFromText(text);
}

std::filesystem::path libraryFile(const std::string& name) {
  return sourceDir() / "maps" / "library" / name;
}

}  // namespace lockstep::testing
