// The long planner campaign: random scenarios against the planners until time runs out.
//   planner_campaign [--seconds N] [--seed S]
// Rotates through tiny scenarios (exact planner against the reference search), small ones
// (every planner's run replayed) and wide ones with disturbances (decentralized planner).
// Prints every finding's scenario (shrunk) and seed, then the counts; exits 1 on a finding.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"

namespace {

int usage() {
  std::fprintf(stderr, "usage: planner_campaign [--seconds N] [--seed S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace lockstep::testing;
  double seconds = 60;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage();
    if (a == "--seconds")
      seconds = std::strtod(argv[++i], nullptr);
    else if (a == "--seed")
      seed = std::strtoull(argv[++i], nullptr, 10);
    else
      return usage();
  }
  const auto dir = campaignLibraryDir();
  const ScenarioShape shapes[] = {tinyShape(), smallShape(), wideShape()};
  CheckOptions options[3];
  options[1].everyPlanner = options[2].everyPlanner = true;
  options[1].referenceStates = options[2].referenceStates = 50'000;
  CampaignStats stats;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  for (std::size_t i = 0; elapsed() < seconds; ++i) {
    const std::uint64_t s = scenarioSeed(seed, i);
    const std::size_t kind = i % 4 == 3 ? 2 : i % 2;  // tiny, small, tiny, wide
    SeededChoices c(s);
    const RandomScenario scenario = randomScenario(c, shapes[kind], dir);
    checkGenerated(scenario, options[kind], dir, s, stats, [](const Finding& f) {
      std::printf("%s\n", describe(f).c_str());
      std::fflush(stdout);
    });
  }
  std::printf(
      "planner_campaign: %zu scenarios in %.0f s (seed %llu): reference decided %zu, exact "
      "decided %zu, reference out of time %zu, loader rejections %zu, findings %zu\n",
      stats.scenarios, elapsed(), static_cast<unsigned long long>(seed), stats.referenceDecided,
      stats.exactDecided, stats.referenceSlow, stats.invalid, stats.findings);
  return stats.findings == 0 ? 0 : 1;
}
