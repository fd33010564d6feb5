#include <gtest/gtest.h>

#include "core/ltl/formula.hpp"

namespace lockstep::core::ltl {
namespace {

Atom at(unsigned r) {
  return {AtomKind::At, ObjectId(), RegionId(r)};
}
Atom in(unsigned o, unsigned r) {
  return {AtomKind::In, ObjectId(o), RegionId(r)};
}
Atom carry(unsigned o) {
  return {AtomKind::Carry, ObjectId(o), RegionId()};
}

TEST(Formula, EqualFormulasShareOneId) {
  FormulaStore s;
  const FormulaId a = s.finally(s.andOf(s.atom(at(1)), s.atom(in(0, 2))));
  const FormulaId b = s.finally(s.andOf(s.atom(in(0, 2)), s.atom(at(1))));
  EXPECT_EQ(a, b);
  EXPECT_EQ(s.atom(at(3)), s.atom(at(3)));
  EXPECT_NE(s.atom(at(3)), s.notAtom(at(3)));
}

TEST(Formula, FlattensSortsAndDeduplicatesJunctions) {
  FormulaStore s;
  const FormulaId x = s.finally(s.atom(at(0))), y = s.finally(s.atom(at(1))),
                  z = s.finally(s.atom(at(2)));
  const FormulaId nested = s.andOf(s.andOf(z, x), s.andOf(y, x));
  ASSERT_EQ(s.op(nested), Op::And);
  auto kids = s.kids(nested);
  ASSERT_EQ(kids.size(), 3u);
  EXPECT_TRUE(std::is_sorted(kids.begin(), kids.end()));
  EXPECT_EQ(s.andOf(x, x), x);
  EXPECT_EQ(s.orOf(s.orOf(x, y), z), s.orOf(x, s.orOf(z, y)));
}

TEST(Formula, FoldsConstants) {
  FormulaStore s;
  const FormulaId p = s.atom(at(0));
  EXPECT_EQ(s.andOf(p, s.trueF()), p);
  EXPECT_EQ(s.andOf(p, s.falseF()), s.falseF());
  EXPECT_EQ(s.orOf(p, s.trueF()), s.trueF());
  EXPECT_EQ(s.orOf(p, s.falseF()), p);
  EXPECT_EQ(s.finally(s.trueF()), s.trueF());
  EXPECT_EQ(s.finally(s.falseF()), s.falseF());
  EXPECT_EQ(s.until(p, s.trueF()), s.trueF());
  EXPECT_EQ(s.until(p, s.falseF()), s.falseF());
  EXPECT_EQ(s.until(s.falseF(), p), p);
  EXPECT_EQ(s.until(s.trueF(), p), s.finally(p));
  EXPECT_EQ(s.finally(s.finally(p)), s.finally(p));
}

TEST(Formula, ComplementaryLiteralsCancel) {
  FormulaStore s;
  EXPECT_EQ(s.andOf(s.atom(at(0)), s.notAtom(at(0))), s.falseF());
  EXPECT_EQ(s.orOf(s.atom(carry(1)), s.notAtom(carry(1))), s.trueF());
}

TEST(Formula, MutuallyExclusiveAtomsMakeConjunctionsFalse) {
  FormulaStore s;
  EXPECT_EQ(s.andOf(s.atom(at(0)), s.atom(at(1))), s.falseF());
  EXPECT_EQ(s.andOf(s.atom(in(0, 1)), s.atom(in(0, 2))), s.falseF());
  EXPECT_EQ(s.andOf(s.atom(carry(0)), s.atom(in(0, 2))), s.falseF());
  EXPECT_EQ(s.andOf(s.atom(carry(0)), s.atom(carry(1))), s.falseF());
  EXPECT_EQ(s.orOf(s.notAtom(at(0)), s.notAtom(at(1))), s.trueF());
  // Different objects may lie in the same region.
  EXPECT_NE(s.andOf(s.atom(in(0, 1)), s.atom(in(1, 1))), s.falseF());
}

TEST(Formula, ProgressionUnfoldsFinallyAndUntil) {
  FormulaStore s;
  const FormulaId a = s.atom(at(0)), b = s.atom(at(1));
  const FormulaId fa = s.finally(a);
  auto none = [](AtomId) { return false; };
  auto all = [](AtomId) { return true; };
  EXPECT_EQ(s.progress(fa, none), fa);
  EXPECT_EQ(s.progress(fa, all), s.trueF());
  const FormulaId u = s.until(a, b);
  const AtomId aid = s.atomOf(a);
  EXPECT_EQ(s.progress(u, [&](AtomId x) { return x == aid; }), u);
  EXPECT_EQ(s.progress(u, none), s.falseF());
  EXPECT_EQ(s.progress(u, [&](AtomId x) { return x != aid; }), s.trueF());
}

TEST(Formula, PrintsInTheContractSyntax) {
  FormulaStore s;
  auto name = [](const Atom& a) {
    return a.kind == AtomKind::At ? "at(p" + std::to_string(a.region.value + 1) + ")" : "x";
  };
  EXPECT_EQ(s.toString(s.until(s.notAtom(at(1)), s.finally(s.atom(at(2)))), name),
            "!at(p2) U F at(p3)");
}

}  // namespace
}  // namespace lockstep::core::ltl
