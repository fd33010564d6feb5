#include <gtest/gtest.h>

#include "core/ltl/dfa.hpp"
#include "core/ltl/translate.hpp"
#include "tests/support/numbered_names.hpp"

namespace lockstep::core::ltl {
namespace {

NameResolver names() {
  return testing::numberedNames();
}

Dfa build(FormulaStore& store, const char* text) {
  const CompileResult c = compileSpec(text, store, names());
  EXPECT_TRUE(c.ok()) << text;
  return Dfa(store, c.formula);
}

TEST(Dfa, FinallyHasTheSpecAndTrue) {
  FormulaStore store;
  Dfa d = build(store, "F at(p3)");
  EXPECT_TRUE(d.complete());
  EXPECT_EQ(d.size(), 2u);
  EXPECT_FALSE(d.dead(Dfa::kInitial));
  EXPECT_FALSE(d.accepting(Dfa::kInitial));
  EXPECT_TRUE(d.accepting(d.step(Dfa::kInitial, 1)));
  EXPECT_EQ(d.step(Dfa::kInitial, 0), Dfa::kInitial);
}

TEST(Dfa, SpecThatIsContradictoryOnlyOverTimeIsDeadFromTheStart) {
  // Until at(p2) the robot must be in p1 and in p3 at once; at(p2) does not hold at first.
  FormulaStore store;
  Dfa d = build(store, "(at(p1) U at(p2)) & (at(p3) U at(p2)) & !at(p2)");
  ASSERT_NE(d.formula(Dfa::kInitial), store.falseF());
  EXPECT_TRUE(d.complete());
  EXPECT_TRUE(d.dead(Dfa::kInitial));
}

TEST(Dfa, UntilDiesWhenTheLeftSideBreaksFirst) {
  FormulaStore store;
  Dfa d = build(store, "!at(p2) U in(o1, p3)");
  // atoms sorted by id: at(p2) is bit 0, in(o1, p3) bit 1
  const Dfa::State q1 = d.step(Dfa::kInitial, 0);
  EXPECT_FALSE(d.dead(q1));
  EXPECT_TRUE(d.dead(d.step(q1, 1)));
  EXPECT_TRUE(d.accepting(d.step(q1, 2)));
}

TEST(Dfa, CachesTransitionsPerRelevantAtoms) {
  FormulaStore store;
  Dfa d = build(store, "F at(p1) & F at(p2)");
  const std::size_t before = d.size();
  // Visiting p1 then p2 in either order reaches the same accepting state.
  EXPECT_EQ(d.step(d.step(Dfa::kInitial, 1), 2), d.step(d.step(Dfa::kInitial, 2), 1));
  EXPECT_EQ(d.size(), before);
}

TEST(Dfa, LettersAreConsistentValuations) {
  FormulaStore store;
  Dfa d = build(store, "F (at(p1) | at(p2)) & F carry(o1) & F in(o1, p3)");
  // at: none/p1/p2 (3) x carry: none/o1 (2) x in(o1,p3): only when not carried.
  EXPECT_EQ(d.letters().size(), 3u * 3u);
}

}  // namespace
}  // namespace lockstep::core::ltl
