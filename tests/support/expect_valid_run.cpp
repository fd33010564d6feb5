#include <gtest/gtest.h>

#include "tests/support/replay_checker.hpp"

namespace lockstep::testing {

void expectValidRun(const core::Problem& p, const core::PlanResult& r) {
  const ReplayVerdict v = checkReplay(p, toNamed(p, r.events));
  ASSERT_TRUE(v.legal) << v.error;
  EXPECT_TRUE(v.allSatisfied()) << "every spec that must hold holds";
  EXPECT_DOUBLE_EQ(v.cost, r.cost);
  for (std::size_t i = 0; i < p.robots.size() && i < r.robotCost.size(); ++i)
    EXPECT_DOUBLE_EQ(v.robotCost[i], r.robotCost[i]) << p.robots[i].name;
}

}  // namespace lockstep::testing
