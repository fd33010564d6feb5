// The packed key of the joint search: what is packed is unpacked unchanged, no field straddles
// two words, and the action between two keys is read off their difference.
#include "core/search/key_layout.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <string>

#include "tests/support/paths.hpp"

namespace lockstep {
namespace {

using core::search::KeyLayout;

core::Problem threeRobots() {
  return testing::scenarioFromText(R"yaml(
map: {grid: ".....\n.....\n....."}
robots:
  - {name: r1, start: p1}
  - {name: r2, start: p8}
  - {name: r3, start: p15}
objects:
  - {name: o1, start: p2}
  - {name: o2, start: p14}
)yaml");
}

core::RobotId robot(std::size_t i) {
  return core::RobotId::fromIndex(i);
}

TEST(KeyLayout, UnpackRestoresWhatPackWrote) {
  const core::Problem p = threeRobots();
  const KeyLayout layout(p, {robot(0), robot(2)}, {0, 1}, {3, 16});
  ASSERT_TRUE(layout.fits());
  core::TeamState s = core::TeamState::initial(p);
  s.robotAt[0] = core::RegionId::fromIndex(13);
  s.carrying[0] = core::ObjectId::fromIndex(1);
  s.objectAt[1] = core::RegionId();
  s.robotAt[2] = core::RegionId::fromIndex(4);
  const std::vector<core::ltl::Dfa::State> q{5, 40000};
  std::vector<std::uint64_t> key(layout.words());
  layout.pack(s, q, key.data());

  core::TeamState back = core::TeamState::initial(p);
  std::vector<core::ltl::Dfa::State> backQ(2, 0);
  layout.unpack(key.data(), back, backQ);
  EXPECT_EQ(back, s);  // r2 is not active: it keeps its start region in both
  EXPECT_EQ(backQ, q);
}

TEST(KeyLayout, FieldsNeverStraddleTwoWords) {
  std::string yaml = "map: {grid: \"..........\\n..........\"}\nrobots:\n";
  for (int r = 1; r <= 12; ++r)
    yaml += "  - {name: r" + std::to_string(r) + ", start: p" + std::to_string(r) + "}\n";
  yaml += "objects:\n";
  for (int o = 1; o <= 12; ++o)
    yaml += "  - {name: o" + std::to_string(o) + ", start: p" + std::to_string(o + 5) + "}\n";
  const core::Problem p = testing::scenarioFromText(yaml);
  std::vector<core::RobotId> active;
  for (std::size_t r = 0; r < 12; ++r) active.push_back(robot(r));
  std::vector<std::size_t> movable;
  for (std::size_t o = 0; o < 12; ++o) movable.push_back(o);
  const KeyLayout layout(p, active, movable, {7, 7, 7});
  // 12 x (5 + 4) + 12 x 5 + 3 x 7 bits: more than two words.
  EXPECT_EQ(layout.bits(), 189u);
  EXPECT_GE(layout.words(), 3u);
  auto check = [&](const core::search::Field& f) {
    EXPECT_LT(f.word, layout.words());
    EXPECT_LE(f.shift + std::popcount(f.mask), 64);
  };
  for (std::size_t a = 0; a < active.size(); ++a) {
    check(layout.robot(a));
    check(layout.carry(a));
  }
  for (std::size_t k = 0; k < movable.size(); ++k) check(layout.place(k));
  for (std::size_t t = 0; t < 3; ++t) check(layout.automaton(t));
}

TEST(KeyLayout, StepReadsTheActionBetweenTwoKeys) {
  const core::Problem p = threeRobots();
  const KeyLayout layout(p, {robot(0), robot(1), robot(2)}, {0, 1}, {});
  const std::vector<core::ltl::Dfa::State> none;
  core::TeamState s = core::TeamState::initial(p);
  const core::Event events[] = {
      {robot(0), core::ActionKind::Move, s.robotAt[0], core::RegionId::fromIndex(1), {}},
      {robot(0), core::ActionKind::Pick, core::RegionId::fromIndex(1), core::RegionId::fromIndex(1),
       core::ObjectId::fromIndex(0)},
      {robot(2), core::ActionKind::Move, s.robotAt[2], core::RegionId::fromIndex(13), {}},
      {robot(0), core::ActionKind::Drop, core::RegionId::fromIndex(1), core::RegionId::fromIndex(1),
       core::ObjectId::fromIndex(0)},
  };
  std::vector<std::uint64_t> before(layout.words()), after(layout.words());
  for (const core::Event& e : events) {
    layout.pack(s, none, before.data());
    core::TeamState next = s;
    ASSERT_FALSE(core::applyEvent(p, next, e)) << core::describe(p, e);
    layout.pack(next, none, after.data());
    EXPECT_EQ(layout.step(before.data(), after.data(), s), e) << core::describe(p, e);
    s = next;
  }
}

}  // namespace
}  // namespace lockstep
