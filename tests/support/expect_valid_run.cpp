#include <gtest/gtest.h>

#include "tests/support/replay_checker.hpp"

namespace lockstep::testing {

void expectValidRun(const core::Problem& p, const core::PlanResult& r) {
  // A physical run may have noticed changes by itself (faults): they are part of the run.
  const core::Problem seen = core::withNoticed(p, r.noticed);
  const ReplayVerdict v = checkReplay(seen, toNamed(seen, r.events));
  ASSERT_TRUE(v.legal) << v.error;
  EXPECT_TRUE(v.allSatisfied()) << "every spec that must hold holds";
  EXPECT_DOUBLE_EQ(v.cost, r.cost);
  for (std::size_t i = 0; i < p.robots.size() && i < r.robotCost.size(); ++i)
    EXPECT_DOUBLE_EQ(v.robotCost[i], r.robotCost[i]) << p.robots[i].name;
}

}  // namespace lockstep::testing
