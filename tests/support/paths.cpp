#include "tests/support/paths.hpp"

#include <cstdlib>

#include "maps/scenario_loader.hpp"

namespace lockstep::testing {

std::filesystem::path sourceDir() {
  return LOCKSTEP_SOURCE_DIR;
}

std::filesystem::path sharedDir() {
  if (const char* env = std::getenv("LOCKSTEP_SHARED_DIR")) return env;
  return LOCKSTEP_SHARED_DIR;
}

core::Problem scenarioFromText(const std::string& yaml) {
  return maps::loadScenarioFromString(yaml, "test.yaml", sourceDir());
}

std::filesystem::path libraryFile(const std::string& name) {
  return sourceDir() / "maps" / "library" / name;
}

}  // namespace lockstep::testing
