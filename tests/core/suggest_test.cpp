#include <gtest/gtest.h>

#include "core/base/suggest.hpp"

namespace lockstep::core {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(editDistance("planner", "planner"), 0u);
  EXPECT_EQ(editDistance("planer", "planner"), 1u);    // insertion
  EXPECT_EQ(editDistance("plannner", "planner"), 1u);  // deletion
  EXPECT_EQ(editDistance("plenner", "planner"), 1u);   // substitution
  EXPECT_EQ(editDistance("plna", "plan"), 1u);         // swap of two neighbours
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(NameSuggestion, PicksTheClosestCandidateWithinAThirdOfTheName) {
  NameSuggestion s("--planer");
  for (const char* o : {"--json", "--planner", "--plan"}) s.consider(o);
  ASSERT_TRUE(s.best());
  EXPECT_EQ(*s.best(), "--planner");
}

TEST(NameSuggestion, SuggestsNothingWhenEveryCandidateIsFar) {
  NameSuggestion s("--bogus");
  for (const char* o : {"--json", "--planner", "--seed", "--help"}) s.consider(o);
  EXPECT_FALSE(s.best());
}

TEST(NameSuggestion, TheFirstOfEquallyCloseCandidatesWins) {
  NameSuggestion s("p12");
  for (const char* o : {"p13", "p11", "p2"}) s.consider(o);
  ASSERT_TRUE(s.best());
  EXPECT_EQ(*s.best(), "p13");
}

TEST(NameSuggestion, NeverSuggestsTheTypedNameItself) {
  NameSuggestion s("map");
  s.consider("map");
  EXPECT_FALSE(s.best());
  s.consider("mpa");
  EXPECT_EQ(s.best().value_or(""), "mpa");
}

}  // namespace
}  // namespace lockstep::core
