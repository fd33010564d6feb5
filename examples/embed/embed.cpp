// Loads a scenario, plans it with the decentralized planner and prints the team cost.
// usage: embed SCENARIO
#include <cstdio>
#include <exception>

#include "core/coord/decentralized.hpp"
#include "maps/diagnostic.hpp"
#include "maps/scenario_loader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: embed SCENARIO\n");
    return 2;
  }
  try {
    const lockstep::core::Problem problem = lockstep::maps::loadScenario(argv[1]);
    const lockstep::core::PlanResult plan = lockstep::core::coord::planDecentralized(problem);
    std::printf("%s: %s, team cost %g\n", problem.name.c_str(),
                plan.satisfied ? "satisfied" : "NOT satisfied", plan.cost);
    return plan.satisfied ? 0 : 1;
  } catch (const lockstep::maps::LoadError& e) {
    std::fprintf(stderr, "%s\n", e.diagnostic().str().c_str());
    return 2;
  }
}
