#include "tests/support/paths.hpp"

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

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

std::vector<std::pair<std::string, double>> testVectorOptima() {
  std::ifstream in(dataDir() / "testvectors" / "optimal.json");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string json = ss.str();
  const std::regex entry("\"(vector-[0-9]+\\.yaml)\"\\s*:\\s*([0-9.]+)");
  std::vector<std::pair<std::string, double>> out;
  for (auto it = std::sregex_iterator(json.begin(), json.end(), entry);
       it != std::sregex_iterator(); ++it)
    out.emplace_back((*it)[1], std::stod((*it)[2]));
  return out;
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
