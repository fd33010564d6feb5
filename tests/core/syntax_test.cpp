#include <gtest/gtest.h>

#include "core/ltl/syntax.hpp"
#include "core/ltl/translate.hpp"

namespace lockstep::core::ltl {
namespace {

std::string shape(const SyntaxTree& t, int i) {
  const SyntaxNode& n = t.node(i);
  switch (n.op) {
    case SyntaxOp::True:
      return "true";
    case SyntaxOp::False:
      return "false";
    case SyntaxOp::At:
      return "at(" + n.name1 + ")";
    case SyntaxOp::In:
      return "in(" + n.name1 + "," + n.name2 + ")";
    case SyntaxOp::Carry:
      return "carry(" + n.name1 + ")";
    case SyntaxOp::Not:
    case SyntaxOp::Finally:
    case SyntaxOp::Globally:
    case SyntaxOp::Next:
      return std::string(opName(n.op)) + "(" + shape(t, n.left) + ")";
    default:
      return "(" + shape(t, n.left) + " " + std::string(opName(n.op)) + " " + shape(t, n.right) +
             ")";
  }
}

std::string parsed(std::string_view text) {
  SyntaxTree t = parseLtl(text);
  if (!t.ok()) return "error@" + std::to_string(t.errors[0].offset) + ": " + t.errors[0].message;
  return shape(t, t.root);
}

TEST(Syntax, ParsesAtomsWithNamesContainingDotsAndDashes) {
  EXPECT_EQ(parsed("at(p1)"), "at(p1)");
  EXPECT_EQ(parsed("in( o1 , dock-2.a )"), "in(o1,dock-2.a)");
  EXPECT_EQ(parsed("carry(o_1)"), "carry(o_1)");
}

TEST(Syntax, BindsLoosestFirstImpliesOrAndUntilPrefix) {
  EXPECT_EQ(parsed("at(a) -> at(b) | at(c) & at(d) U at(e)"),
            "(at(a) -> (at(b) | (at(c) & (at(d) U at(e)))))");
  EXPECT_EQ(parsed("F at(a) U at(b)"), "(F(at(a)) U at(b))");
  EXPECT_EQ(parsed("!at(a) U at(b)"), "(!(at(a)) U at(b))");
}

TEST(Syntax, ImpliesAndUntilAreRightAssociative) {
  EXPECT_EQ(parsed("at(a) -> at(b) -> at(c)"), "(at(a) -> (at(b) -> at(c)))");
  EXPECT_EQ(parsed("at(a) U at(b) U at(c)"), "(at(a) U (at(b) U at(c)))");
}

TEST(Syntax, AndAndOrAreLeftAssociative) {
  EXPECT_EQ(parsed("at(a) & at(b) & at(c)"), "((at(a) & at(b)) & at(c))");
  EXPECT_EQ(parsed("at(a) | at(b) | at(c)"), "((at(a) | at(b)) | at(c))");
}

TEST(Syntax, DiamondIsFinallyAndWhitespaceIsFree) {
  EXPECT_EQ(parsed("<>at(p3)"), "F(at(p3))");
  EXPECT_EQ(parsed("  F(  at ( p3 ) )  "), "F(at(p3))");
  EXPECT_EQ(parsed("F(at(p1)&F at(p2))"), "F((at(p1) & F(at(p2))))");
}

TEST(Syntax, ParsesRejectedOperatorsSoTheyCanBeLocated) {
  EXPECT_EQ(parsed("G at(a)"), "G(at(a))");
  EXPECT_EQ(parsed("[] at(a)"), "G(at(a))");
  EXPECT_EQ(parsed("X at(a)"), "X(at(a))");
  EXPECT_EQ(parsed("at(a) R at(b)"), "(at(a) R at(b))");
}

TEST(Syntax, ReportsErrorsWithOffsets) {
  EXPECT_EQ(parsed(""), "error@0: empty formula");
  EXPECT_EQ(parsed("F at(p1"), "error@7: expected ')' to close 'at(', found end of formula");
  EXPECT_EQ(parsed("F goto(p1)"),
            "error@2: unknown word 'goto' (expected at(R), in(O, R), carry(O), true, false, !, F "
            "or '(')");
  EXPECT_EQ(parsed("at(p1) &"), "error@8: unexpected end of formula");
  EXPECT_EQ(parsed("at(p1) at(p2)"), "error@7: unexpected 'at' after the end of the formula");
  EXPECT_EQ(parsed("in(o1 p2)"),
            "error@6: expected ',' between the object and the region of 'in', found 'p2'");
  EXPECT_EQ(parsed("at(1p)"), "error@3: '1p' is not a valid region name");
  EXPECT_EQ(parsed("at(p1) $ at(p2)"),
            "error@7: unexpected character '$' after the end of the formula");
}

TEST(Syntax, RejectsDeepNestingWithoutCrashing) {
  std::string deep(100000, '(');
  SyntaxTree t = parseLtl(deep);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.errors[0].message.find("nested too deeply"), std::string::npos);
}

NameResolver corridor() {
  return {[](std::string_view r) -> std::optional<RegionId> {
            if (r.size() == 2 && r[0] == 'p' && r[1] >= '1' && r[1] <= '5')
              return RegionId(static_cast<unsigned>(r[1] - '1'));
            return std::nullopt;
          },
          [](std::string_view o) -> std::optional<ObjectId> {
            if (o == "o1") return ObjectId(0);
            return std::nullopt;
          }};
}

LtlError compileError(std::string_view text) {
  FormulaStore store;
  auto r = compileSpec(text, store, corridor());
  EXPECT_FALSE(r.ok()) << text;
  return r.ok() ? LtlError{} : r.errors[0];
}

TEST(CoSafety, RejectsGloballyNextReleaseAndWeakUntilAtTheirPosition) {
  EXPECT_EQ(compileError("F at(p1) & G at(p2)").offset, 11u);
  EXPECT_NE(compileError("F at(p1) & G at(p2)").message.find("'G'"), std::string::npos);
  EXPECT_EQ(compileError("[] at(p2)").offset, 0u);
  EXPECT_EQ(compileError("F X at(p2)").offset, 2u);
  EXPECT_NE(compileError("F X at(p2)").message.find("'X'"), std::string::npos);
  EXPECT_EQ(compileError("at(p1) R at(p2)").offset, 7u);
  EXPECT_EQ(compileError("at(p1) W at(p2)").offset, 7u);
}

TEST(CoSafety, RejectsNegatedUntilAndFinallyAtTheOperator) {
  const LtlError u = compileError("!(at(p1) U at(p2))");
  EXPECT_EQ(u.offset, 9u);
  EXPECT_NE(u.message.find("negated 'U'"), std::string::npos);
  const LtlError f = compileError("!F at(p1)");
  EXPECT_EQ(f.offset, 1u);
  EXPECT_NE(f.message.find("negated 'F'"), std::string::npos);
  // Negation reaches F through an implication's left side.
  EXPECT_EQ(compileError("F at(p1) -> at(p2)").offset, 0u);
}

TEST(CoSafety, AcceptsNegationThatEndsOnAtoms) {
  FormulaStore store;
  EXPECT_TRUE(compileSpec("!(at(p1) & !in(o1, p2)) U carry(o1)", store, corridor()).ok());
  EXPECT_FALSE(compileSpec("!(at(p1) -> F at(p2))", store, corridor()).ok());
  EXPECT_TRUE(compileSpec("at(p1) -> F at(p2)", store, corridor()).ok());
}

TEST(CoSafety, ReportsUnknownNamesAtTheName) {
  const LtlError r = compileError("F at(p9)");
  EXPECT_EQ(r.offset, 5u);
  EXPECT_EQ(r.message, "unknown region 'p9'");
  const LtlError o = compileError("F in(o2, p1)");
  EXPECT_EQ(o.offset, 5u);
  EXPECT_EQ(o.message, "unknown object 'o2'");
}

}  // namespace
}  // namespace lockstep::core::ltl
