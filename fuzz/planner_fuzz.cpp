// Fuzzes the planners: the input bytes are the random scenario generator's choices. Every
// scenario must load, and checkScenario's invariants must hold (the exact planner's cost
// equals the reference search's, every planner's run replays validly); abort otherwise.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "maps/diagnostic.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lockstep;
  if (size == 0) return 0;
  static const auto dir = testing::campaignLibraryDir();
  testing::ByteChoices choices({data + 1, size - 1});
  testing::ScenarioShape shape = data[0] % 2 == 0 ? testing::tinyShape() : testing::smallShape();
  shape.disturbances = data[0] % 4 == 3;
  const testing::RandomScenario s = testing::randomScenario(choices, shape, dir);
  testing::CheckOptions o;
  o.everyPlanner = data[0] % 2 == 1;
  o.referenceStates = 20'000;
  o.exactStates = 100'000;
  const std::string yaml = s.yaml();
  try {
    const core::Problem p = testing::loadRandomScenario(yaml, dir);
    const testing::CheckReport r = testing::checkScenario(p, o);
    if (r.findings.empty()) return 0;
    for (const auto& f : r.findings) std::fprintf(stderr, "planner_fuzz: %s\n", f.c_str());
  } catch (const maps::LoadError& e) {
    std::fprintf(stderr, "planner_fuzz: the loader rejects a valid scenario: %s\n", e.what());
  }
  std::fprintf(stderr, "%s", yaml.c_str());
  std::abort();
}
