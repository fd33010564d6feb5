// Fuzzes the scenario and map loaders and the expect: block reader: any text must load or raise
// maps::LoadError with a positive line and column, never crash or throw anything else.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "maps/map_loader.hpp"
#include "maps/scenario_expect.hpp"
#include "maps/scenario_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lockstep;
  if (size > 1 << 16) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const core::Problem p = maps::loadScenarioFromString(text, "fuzz.yaml", "/nonexistent");
    if (p.robots.empty()) std::abort();
  } catch (const maps::LoadError& e) {
    if (e.diagnostic().line < 1 || e.diagnostic().column < 1) std::abort();
  }
  try {
    constexpr std::array<std::string_view, 2> planners{"decentralized", "centralized"};
    (void)maps::loadExpectFromString(text, "fuzz.yaml", "/nonexistent", planners);
  } catch (const maps::LoadError& e) {
    if (e.diagnostic().line < 1 || e.diagnostic().column < 1) std::abort();
  }
  try {
    (void)maps::loadMapFromString(text, "fuzz.map");
  } catch (const maps::LoadError& e) {
    if (e.diagnostic().line < 1 || e.diagnostic().column < 1) std::abort();
  }
  return 0;
}
