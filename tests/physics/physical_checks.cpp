#include "tests/physics/physical_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "tests/support/replay_checker.hpp"

namespace lockstep::physics {

std::uint64_t hashOf(const SimulationResult& r) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  };
  for (const Sample& s : r.samples) {
    mix(s.t);
    for (const Vec& v : s.robots) mix(v.x()), mix(v.y());
    for (const Vec& v : s.objects) mix(v.x()), mix(v.y());
  }
  return h;
}

void expectValidPhysicalRun(const core::Problem& p, const SimulationResult& r) {
  ASSERT_TRUE(r.finished) << r.reason;
  const auto v = testing::checkReplay(p, testing::toNamed(p, r.events));
  ASSERT_TRUE(v.legal) << v.error;
  EXPECT_TRUE(v.allSatisfied());
  expectPhysicallySound(p, r);
}

void expectValidPhysicalLassoRun(const core::Problem& p, const SimulationResult& r) {
  ASSERT_TRUE(r.finished) << r.reason;
  const auto v = testing::checkReplay(p, testing::toNamed(p, r.events));
  ASSERT_TRUE(v.legal) << v.error;
  expectPhysicallySound(p, r);
}

void expectPhysicallySound(const core::Problem& p, const SimulationResult& r) {
  const core::Box b = p.workspace.bounds();
  const double s = p.workspace.cellSize();
  for (const Sample& smp : r.samples) {
    for (std::size_t i = 0; i < smp.robots.size(); ++i) {
      if (!smp.present[i]) continue;  // out of the world
      const double x = smp.robots[i].x(), y = smp.robots[i].y();
      const core::Cell c{static_cast<int>(std::floor((b.maxY - y) / s)),
                         static_cast<int>(std::floor((x - b.minX) / s))};
      EXPECT_TRUE(p.workspace.isFree(c)) << "robot " << i << " centre in a wall at t " << smp.t;
      for (std::size_t j = i + 1; j < smp.robots.size(); ++j) {
        if (!smp.present[j]) continue;
        const double d = std::hypot(x - smp.robots[j].x(), y - smp.robots[j].y());
        EXPECT_GE(d, 0.9 * 2 * p.physics.robotRadius)
            << "robots " << i << ", " << j << " at t " << smp.t;
      }
    }
    for (std::size_t o = 0; o < smp.objects.size(); ++o) {
      if (smp.holder[o] < 0) continue;
      const Vec h = smp.robots[static_cast<std::size_t>(smp.holder[o])];
      EXPECT_LT(std::hypot(h.x() - smp.objects[o].x(), h.y() - smp.objects[o].y()), 0.01)
          << "a carried object stays with its holder";
    }
  }
}

}  // namespace lockstep::physics
