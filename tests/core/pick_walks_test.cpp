// The walks to the objects' first picks: the assignment is the cheapest one, and the bound lets
// the exact planner solve the 2 x 2 case of a real map in a few thousand states. That the
// joint heuristic with the walks never exceeds what is left is checked in every state of
// Dijkstra's optimal runs from starts where robots carry (sequence_bound_test.cpp, teams) and
// by the exact planner's agreement with an unpruned Dijkstra (planner checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/baseline/centralized.hpp"
#include "core/search/pick_walks.hpp"
#include "maps/generator.hpp"
#include "maps/map_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/planner_checks.hpp"
#include "tests/support/random_scenario.hpp"

namespace lockstep {
namespace {

TEST(CheapestAssignment, EqualsTheBestOfEveryPermutation) {
  testing::SeededChoices c(20261221);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t rows = 1 + c.below(4), columns = rows + c.below(3);
    std::vector<double> cost(rows * columns);
    for (double& x : cost) x = static_cast<double>(c.below(20));
    // Every injective choice of columns, by permuting the columns and taking the first rows.
    std::vector<std::size_t> perm(columns);
    std::iota(perm.begin(), perm.end(), 0);
    double best = 1e300;
    do {
      double total = 0.0;
      for (std::size_t i = 0; i < rows; ++i) total += cost[i * columns + perm[i]];
      best = std::min(best, total);
    } while (std::next_permutation(perm.begin(), perm.end()));
    core::search::AssignmentScratch scratch;
    EXPECT_EQ(core::search::cheapestAssignment(cost, rows, columns, scratch), best)
        << "trial " << trial;
  }
}

// Two robots, two deliveries on MovingAI random-32-32-10 (`lockstep generate --robots 2
// --objects 2 --mix --seed 3`): the optimum 109 has r1 deliver both objects. Without the
// walks the bound at the start was 68 and A* expanded 1.49 M states on its plateaus.
TEST(PickWalks, ExactPlannerSolvesTwoDeliveriesOnARealMapInFewStates) {
  const auto map = testing::dataDir() / "movingai" / "random-32-32-10.map";
  const core::Workspace ws = maps::loadMap(map.string());
  maps::GenerateOptions opt;
  opt.robots = 2;
  opt.objects = 2;
  opt.mix = true;
  opt.seed = 3;
  const core::Problem p = testing::scenarioFromText(maps::generateScenario(ws, map.string(), opt));
  const core::PlanResult r = core::baseline::planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_EQ(r.cost, 109.0);
  EXPECT_LT(r.statesExpanded, 20'000u);
}

}  // namespace
}  // namespace lockstep
