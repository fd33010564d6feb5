#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/ltl/buchi.hpp"
#include "core/ltl/translate.hpp"
#include "tests/support/lasso_eval.hpp"
#include "tests/support/numbered_names.hpp"

namespace lockstep::core::ltl {
namespace {

NameResolver names() {
  return testing::numberedNames();
}

// A letter of one robot: the region it is in (p1..p3) and whether it carries o1.
struct Letter {
  unsigned region = 0;
  bool carry = false;
};

bool atomHolds(const Atom& a, const Letter& l) {
  if (a.kind == AtomKind::At) return a.region.index() == l.region;
  return a.kind == AtomKind::Carry && l.carry;
}

std::uint64_t maskOf(const Buchi& b, const FormulaStore& store, const Letter& l) {
  std::uint64_t m = 0;
  for (std::size_t i = 0; i < b.atoms().size(); ++i)
    if (atomHolds(store.atomInfo(b.atoms()[i]), l)) m |= 1ull << i;
  return m;
}

// Acceptance of prefix (cycle)^omega by the automaton, decided on the product of the automaton
// with the lasso's positions: some reachable strongly connected part has an internal edge of
// every acceptance set. Brute-force reachability: the products here are tiny.
bool accepts(Buchi& b, const FormulaStore& store, const std::vector<Letter>& word,
             std::size_t prefix) {
  const std::size_t n = word.size();
  struct E {
    std::size_t from, to;
    std::uint64_t marks;
  };
  std::vector<std::pair<Buchi::State, std::size_t>> nodes{{Buchi::kInitial, 0}};
  std::map<std::pair<Buchi::State, std::size_t>, std::size_t> index{{nodes[0], 0}};
  std::vector<E> edges;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const auto [q, i] = nodes[k];
    const std::size_t next = i + 1 < n ? i + 1 : prefix;
    for (const Buchi::Edge& e : b.step(q, maskOf(b, store, word[i]))) {
      const auto key = std::make_pair(e.to, next);
      auto [it, fresh] = index.emplace(key, nodes.size());
      if (fresh) nodes.push_back(key);
      edges.push_back({k, it->second, e.marks});
    }
  }
  const std::size_t m = nodes.size();
  std::vector<std::vector<bool>> reach(m, std::vector<bool>(m, false));
  for (std::size_t s = 0; s < m; ++s) {
    std::vector<std::size_t> stack{s};
    while (!stack.empty()) {
      const std::size_t v = stack.back();
      stack.pop_back();
      for (const E& e : edges)
        if (e.from == v && !reach[s][e.to]) {
          reach[s][e.to] = true;
          stack.push_back(e.to);
        }
    }
  }
  for (std::size_t v = 0; v < m; ++v) {
    std::uint64_t seen = 0;
    bool internal = false;
    for (const E& e : edges)
      if (reach[v][e.from] && reach[e.from][v] && reach[v][e.to] && reach[e.to][v]) {
        seen |= e.marks;
        internal = true;
      }
    if (internal && (seen & b.allMarks()) == b.allMarks()) return true;
  }
  return false;
}

std::string randomFormula(std::mt19937& rng, int depth) {
  static const char* atoms[] = {"at(p1)", "at(p2)", "at(p3)", "carry(o1)", "true", "false"};
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  if (depth == 0 || pick(4) == 0) return atoms[pick(depth == 0 ? 4 : 6)];
  static const char* unary[] = {"!", "F ", "G ", "<> ", "[] "};
  static const char* binary[] = {" & ", " | ", " -> ", " U ", " W ", " R "};
  if (pick(2) == 0) return std::string(unary[pick(5)]) + "(" + randomFormula(rng, depth - 1) + ")";
  return "(" + randomFormula(rng, depth - 1) + ")" + binary[pick(6)] + "(" +
         randomFormula(rng, depth - 1) + ")";
}

TEST(Buchi, AgreesWithDirectLassoSemanticsOnRandomFormulasAndWords) {
  std::mt19937 rng(20261215);
  std::size_t checked = 0, accepted = 0, mismatches = 0;
  for (int f = 0; f < 400; ++f) {
    const std::string text = randomFormula(rng, 4);
    FormulaStore store;
    const CompileResult c = compileSpec(text, store, names(), {.fullLtl = true});
    ASSERT_TRUE(c.ok()) << text << ": " << c.errors.front().message;
    const SyntaxTree tree = parseLtl(text);
    Buchi b(store, c.formula);
    for (int w = 0; w < 30; ++w) {
      const std::size_t prefix = rng() % 4, cycle = 1 + rng() % 4;
      std::vector<Letter> word(prefix + cycle);
      for (Letter& l : word) l = {static_cast<unsigned>(rng() % 3), rng() % 2 == 0};
      const bool direct =
          testing::holdsOnLasso(tree, prefix, cycle, [&](const SyntaxNode& a, std::size_t i) {
            if (a.op == SyntaxOp::At) return "p" + std::to_string(word[i].region + 1) == a.name1;
            return a.op == SyntaxOp::Carry && word[i].carry;
          });
      const bool automaton = accepts(b, store, word, prefix);
      ++checked;
      accepted += direct ? 1 : 0;
      if (direct != automaton) {
        ++mismatches;
        ADD_FAILURE() << text << " prefix " << prefix << " cycle " << cycle << ": direct " << direct
                      << ", automaton " << automaton;
      }
    }
  }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_EQ(checked, 12000u);
  // Both outcomes are well represented, so agreement is not trivial.
  EXPECT_GT(accepted, checked / 5);
  EXPECT_LT(accepted, checked * 4 / 5);
}

TEST(Buchi, PatrolHasOneAcceptanceSetPerRecurrenceAndIsDeterministic) {
  FormulaStore s1, s2;
  const auto f1 = compileSpec("G F at(p1) & G F at(p2)", s1, names(), {.fullLtl = true});
  const auto f2 = compileSpec("G F at(p1) & G F at(p2)", s2, names(), {.fullLtl = true});
  Buchi b1(s1, f1.formula), b2(s2, f2.formula);
  EXPECT_EQ(b1.markCount(), 2u);
  for (std::uint64_t l = 0; l < 4; ++l) {
    if (l == 3) continue;  // at(p1) & at(p2) cannot hold together
    EXPECT_EQ(b1.step(Buchi::kInitial, l), b2.step(Buchi::kInitial, l));
  }
  EXPECT_EQ(b1.size(), b2.size());
}

TEST(Buchi, FalseHasNoEdgeAndTrueAcceptsEverything) {
  FormulaStore store;
  Buchi no(store, store.falseF());
  EXPECT_TRUE(no.step(Buchi::kInitial, 0).empty());
  Buchi yes(store, store.trueF());
  ASSERT_EQ(yes.step(Buchi::kInitial, 0).size(), 1u);
  EXPECT_EQ(yes.step(Buchi::kInitial, 0)[0].to, Buchi::kInitial);
}

TEST(FullLtlSyntax, AcceptsWeakUntilReleaseAndBoxDiamondOnlyWhenAsked) {
  FormulaStore store;
  for (const char* text : {"at(p1) W at(p2)", "at(p1) R at(p2)", "[] <> at(p1)", "G !at(p3)",
                           "!(at(p1) U at(p2))", "!F at(p2)"}) {
    EXPECT_TRUE(compileSpec(text, store, names(), {.fullLtl = true}).ok()) << text;
    EXPECT_FALSE(compileSpec(text, store, names()).ok()) << text;
    EXPECT_FALSE(store.coSafe(compileSpec(text, store, names(), {.fullLtl = true}).formula))
        << text;
  }
  // [] and <> are G and F: the same hash-consed formula.
  EXPECT_EQ(compileSpec("[] <> at(p1)", store, names(), {.fullLtl = true}).formula,
            compileSpec("G F at(p1)", store, names(), {.fullLtl = true}).formula);
  EXPECT_TRUE(store.coSafe(compileSpec("F at(p1) & at(p2) U at(p3)", store, names()).formula));
}

TEST(FullLtlSyntax, RejectsNextWithItsPositionAndTheReason) {
  FormulaStore store;
  const auto r = compileSpec("G F at(p1) & X at(p2)", store, names(), {.fullLtl = true});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.errors.front().offset, 13u);
  EXPECT_EQ(r.errors.front().message,
            "'X' (next) is not allowed: the team's run serializes robots, so 'next' has no "
            "meaning that survives stuttering (specifications are LTL without next)");
}

}  // namespace
}  // namespace lockstep::core::ltl
