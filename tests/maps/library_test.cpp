// Every scenario of the project's library loads, and its centralized plan replays legally.
#include <gtest/gtest.h>

#include "core/baseline/centralized.hpp"
#include "maps/scenario_loader.hpp"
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

}  // namespace
}  // namespace lockstep
