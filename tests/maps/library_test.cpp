// Every scenario of the project's library loads, and its centralized plan replays legally.
#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/lasso_checker.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

class Library : public ::testing::TestWithParam<const char*> {};

TEST_P(Library, LoadsAndPlansAValidOptimalRun) {
  const core::Problem p = maps::loadScenario(testing::libraryFile(GetParam()));
  const core::PlanResult r = core::baseline::planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  const auto v = testing::checkReplay(p, testing::toNamed(p, r.events));
  EXPECT_TRUE(v.legal) << v.error;
  EXPECT_TRUE(v.allSatisfied());
  const core::PlanResult s = core::baseline::planSelfish(p);
  if (s.satisfied) {
    EXPECT_LE(r.cost, s.cost) << "the optimum is never worse than the selfish run";
    EXPECT_TRUE(testing::checkReplay(p, testing::toNamed(p, s.events)).allSatisfied());
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, Library,
                         ::testing::Values("example-1.yaml", "example-2.yaml", "example-3.yaml",
                                           "warehouse-small.yaml"));

struct LassoCase {
  const char* file;
  double prefixCost;
  double cycleCost;
};

class LassoLibrary : public ::testing::TestWithParam<LassoCase> {};

// The full-LTL scenarios of the library: the exact planner's least lasso has the costs their
// comments derive, replays, closes its cycle and satisfies every spec (independent checker).
TEST_P(LassoLibrary, PlansTheLeastLassoItsCommentDerives) {
  const core::Problem p =
      maps::loadScenario(testing::libraryFile(GetParam().file), {.fullLtl = true});
  const core::PlanResult r = core::baseline::planCentralized(p);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_TRUE(r.lasso);
  EXPECT_EQ(r.cost, GetParam().prefixCost);
  EXPECT_EQ(r.cycleCost, GetParam().cycleCost);
  EXPECT_EQ(testing::checkLasso(p, r), "");
  // The thesis' problem has no such specs: the contract's loader still refuses them.
  EXPECT_THROW(maps::loadScenario(testing::libraryFile(GetParam().file)), maps::LoadError);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, LassoLibrary,
                         ::testing::Values(LassoCase{"patrol.yaml", 4.0, 8.0},
                                           LassoCase{"keepout.yaml", 6.0, 0.0},
                                           LassoCase{"shuttle.yaml", 2.0, 12.0},
                                           LassoCase{"mixed.yaml", 4.0, 8.0}));

}  // namespace
}  // namespace lockstep
