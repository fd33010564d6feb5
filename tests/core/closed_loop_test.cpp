#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/coord/action_world.hpp"
#include "core/coord/decentralized.hpp"
#include "maps/scenario_loader.hpp"
#include "tests/support/paths.hpp"
#include "tests/support/replay_checker.hpp"

namespace lockstep {
namespace {

using core::Event;
using core::RobotId;
using core::coord::ActionWorld;
using core::coord::DetourCheck;
using core::coord::WorldProgress;

// A world where every event takes 1 to `maxTicks` ticks (a deterministic function of the
// robot and of how many events it started), so actions of different robots overlap and end
// in another order than they started.
class DelayWorld final : public ActionWorld {
 public:
  explicit DelayWorld(std::uint64_t maxTicks) : maxTicks_(maxTicks) {}

  void start(const Event& e, const core::TeamState&) override {
    const std::uint64_t n = started_[e.robot.value]++;
    const std::uint64_t mix = (e.robot.value * 0x9e3779b97f4a7c15ull) ^ (n * 0xc2b2ae3d27d4eb4full);
    pending_.push_back({e, tick_ + 1 + (mix >> 7) % maxTicks_});
    maxInFlight_ = std::max(maxInFlight_, pending_.size());
  }
  WorldProgress advance(const core::TeamState&, const DetourCheck&) override {
    WorldProgress p;
    if (pending_.empty()) return p;
    std::uint64_t due = pending_.front().due;
    for (const auto& a : pending_) due = std::min(due, a.due);
    tick_ = due;
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->due == due) {
        p.ready.push_back(it->event);
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
    return p;
  }
  void commit(const Event&) override { ++committed_; }
  void reject(const Event&) override { ++rejected_; }
  void disturbed(const core::Disturbance& d, const core::TeamState&) override {
    if (d.kind != core::Disturbance::Kind::Leave) return;
    std::erase_if(pending_, [&](const Pending& a) { return a.event.robot == d.robot; });
  }
  [[nodiscard]] bool busy() const override { return !pending_.empty(); }

  std::size_t committed_ = 0, rejected_ = 0, maxInFlight_ = 0;

 private:
  struct Pending {
    Event event;
    std::uint64_t due;
  };
  std::uint64_t maxTicks_;
  std::uint64_t tick_ = 0;
  std::vector<Pending> pending_;
  std::map<std::uint32_t, std::uint64_t> started_;
};

TEST(ClosedLoop, ThesisExamplesSatisfyEverySpecWhenActionsTakeTime) {
  for (const char* name :
       {"example-1.yaml", "example-2.yaml", "example-3.yaml", "warehouse-small.yaml"}) {
    const auto p = maps::loadScenario(testing::libraryFile(name));
    DelayWorld world(3);
    const auto r = core::coord::runDecentralized(p, world);
    ASSERT_TRUE(r.satisfied) << name << ": " << r.reason;
    testing::expectValidRun(p, r);
    EXPECT_EQ(world.committed_, r.events.size()) << name << ": every event came from the world";
  }
}

TEST(ClosedLoop, ActionsOfDifferentRobotsOverlap) {
  const auto p = maps::loadScenario(testing::libraryFile("example-3.yaml"));
  DelayWorld world(4);
  const auto r = core::coord::runDecentralized(p, world);
  ASSERT_TRUE(r.satisfied) << r.reason;
  EXPECT_GE(world.maxInFlight_, 2u) << "robots act at the same time, not in turns";
}

TEST(ClosedLoop, UnitDelaysGiveAValidRunOnGeneratedScenarios) {
  std::size_t solved = 0;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    const auto p = testing::generatedScenario(".....\n.#.#.\n.....\n.#...\n.....", 2 + seed % 3,
                                              1 + seed % 3, seed);
    const auto d = core::coord::planDecentralized(p);
    if (!d.satisfied) continue;
    for (std::uint64_t ticks : {1u, 3u}) {
      DelayWorld world(ticks);
      const auto r = core::coord::runDecentralized(p, world);
      EXPECT_TRUE(r.satisfied) << "seed " << seed << " ticks " << ticks << ": " << r.reason;
      testing::expectValidRun(p, r);
    }
    ++solved;
  }
  EXPECT_GE(solved, 10u);
}

TEST(ClosedLoop, SameWorldGivesTheSameRun) {
  const auto p = maps::loadScenario(testing::libraryFile("example-3.yaml"));
  DelayWorld a(3), b(3);
  EXPECT_EQ(core::coord::runDecentralized(p, a).events, core::coord::runDecentralized(p, b).events);
}

}  // namespace
}  // namespace lockstep
