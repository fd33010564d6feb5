// Property tests: progression (through the DFA) against the direct finite-trace semantics.
#include <gtest/gtest.h>

#include <random>

#include "core/ltl/dfa.hpp"
#include "core/ltl/translate.hpp"
#include "tests/support/numbered_names.hpp"
#include "tests/support/trace_semantics.hpp"

namespace lockstep::core::ltl {
namespace {

constexpr int kRegions = 3;
constexpr int kObjects = 2;

// One robot's view of the world: where it is, where each object lies (-1: carried by this
// robot, -2: carried by someone else).
struct Letter {
  int at = 0;
  int object[kObjects] = {0, 0};
};

class RandomSpecs {
 public:
  explicit RandomSpecs(unsigned seed) : rng_(seed) {}

  std::string formula(int depth) {
    const int pick = depth <= 0 ? uniform(0, 2) : uniform(0, 11);
    switch (pick) {
      case 0:
      case 1:
        return atom();
      case 2:
        return "!" + atom();
      case 3:
        return "(" + formula(depth - 1) + " & " + formula(depth - 1) + ")";
      case 4:
        return "(" + formula(depth - 1) + " | " + formula(depth - 1) + ")";
      case 5:
        return "F " + formula(depth - 1);
      case 6:
      case 7:
        return "(" + formula(depth - 1) + " U " + formula(depth - 1) + ")";
      case 8:
        return "(" + propositional(2) + " -> " + formula(depth - 1) + ")";
      case 9:
        return "!" + propositional(2);
      case 10:
        return "<> (" + formula(depth - 1) + ")";
      default:
        return uniform(0, 5) == 0 ? (uniform(0, 1) ? "true" : "false") : atom();
    }
  }

  std::vector<Letter> word(std::size_t length) {
    std::vector<Letter> w;
    Letter l = randomLetter();
    for (std::size_t i = 0; i < length; ++i) {
      // Mostly small changes, so that stuttering and repeated letters occur.
      if (uniform(0, 2) == 0)
        l = randomLetter();
      else if (uniform(0, 1) == 0)
        l.at = uniform(0, kRegions - 1);
      w.push_back(l);
    }
    return w;
  }

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

 private:
  std::string region() { return "p" + std::to_string(uniform(1, kRegions)); }
  std::string object() { return "o" + std::to_string(uniform(1, kObjects)); }
  std::string atom() {
    switch (uniform(0, 3)) {
      case 0:
      case 1:
        return "at(" + region() + ")";
      case 2:
        return "in(" + object() + ", " + region() + ")";
      default:
        return "carry(" + object() + ")";
    }
  }
  std::string propositional(int depth) {
    if (depth <= 0 || uniform(0, 2) == 0) return atom();
    return "(" + propositional(depth - 1) + (uniform(0, 1) ? " & " : " | ") +
           propositional(depth - 1) + ")";
  }
  Letter randomLetter() {
    Letter l;
    l.at = uniform(0, kRegions - 1);
    bool carrying = false;
    for (int& o : l.object) {
      o = uniform(-2, kRegions - 1);
      if (o == -1 && carrying) o = 0;
      if (o == -1) carrying = true;
    }
    return l;
  }
  std::mt19937 rng_;
};

NameResolver names() {
  return testing::numberedNames();
}

bool holdsAtom(const Atom& a, const Letter& l) {
  switch (a.kind) {
    case AtomKind::At:
      return l.at == static_cast<int>(a.region.value);
    case AtomKind::In:
      return l.object[a.object.index()] == static_cast<int>(a.region.value);
    case AtomKind::Carry:
      return l.object[a.object.index()] == -1;
  }
  return false;
}

bool oracle(const SyntaxTree& tree, const std::vector<Letter>& w) {
  return lockstep::testing::holdsOnWord(tree, w.size(), [&](const SyntaxNode& n, std::size_t i) {
    const Letter& l = w[i];
    const int r =
        n.op == SyntaxOp::In ? std::stoi(n.name2.substr(1)) - 1 : std::stoi(n.name1.substr(1)) - 1;
    switch (n.op) {
      case SyntaxOp::At:
        return l.at == r;
      case SyntaxOp::In:
        return l.object[std::stoi(n.name1.substr(1)) - 1] == r;
      default:
        return l.object[r] == -1;  // carry(oK): name1 is the object
    }
  });
}

std::uint64_t letterMask(const FormulaStore& s, const Dfa& d, const Letter& l) {
  std::uint64_t m = 0;
  for (std::size_t i = 0; i < d.atoms().size(); ++i)
    if (holdsAtom(s.atomInfo(d.atoms()[i]), l)) m |= std::uint64_t{1} << i;
  return m;
}

TEST(Progression, AgreesWithFiniteTraceSemanticsOnRandomFormulasAndWords) {
  RandomSpecs gen(20261214);
  int checked = 0, accepted = 0;
  for (int f = 0; f < 10000; ++f) {
    const std::string text = gen.formula(gen.uniform(1, 5));
    FormulaStore store;
    const CompileResult c = compileSpec(text, store, names());
    ASSERT_TRUE(c.ok()) << text << ": " << c.errors[0].message;
    const SyntaxTree tree = parseLtl(text);
    Dfa dfa(store, c.formula);
    for (int k = 0; k < 6; ++k) {
      const auto w = gen.word(static_cast<std::size_t>(gen.uniform(1, 7)));
      Dfa::State q = Dfa::kInitial;
      for (const Letter& l : w) q = dfa.step(q, letterMask(store, dfa, l));
      const bool expected = oracle(tree, w);
      ASSERT_EQ(dfa.accepting(q), expected) << text << " (word length " << w.size() << ")";
      if (dfa.dead(q)) {
        ASSERT_FALSE(expected) << text;
      }
      ++checked;
      accepted += expected ? 1 : 0;
    }
  }
  // Both outcomes must be well represented for the comparison to mean something.
  EXPECT_GT(accepted, checked / 10);
  EXPECT_LT(accepted, checked * 9 / 10);
}

TEST(Progression, RepeatingALetterKeepsTheLanguage) {
  // The search relies on this: a robot whose letter does not change keeps its automaton state.
  // The progressed formula may differ in syntax, but acceptance after any continuation is the
  // same, and so is deadness.
  RandomSpecs gen(7);
  for (int f = 0; f < 1500; ++f) {
    const std::string text = gen.formula(gen.uniform(1, 4));
    FormulaStore store;
    const CompileResult c = compileSpec(text, store, names());
    ASSERT_TRUE(c.ok());
    Dfa dfa(store, c.formula);
    Dfa::State q = Dfa::kInitial;
    for (const Letter& l : gen.word(static_cast<std::size_t>(gen.uniform(1, 4))))
      q = dfa.step(q, letterMask(store, dfa, l));
    const Letter last = gen.word(1)[0];
    const std::uint64_t m = letterMask(store, dfa, last);
    const Dfa::State once = dfa.step(q, m);
    const Dfa::State twice = dfa.step(once, m);
    ASSERT_EQ(dfa.accepting(once), dfa.accepting(twice)) << text;
    if (dfa.complete()) {
      ASSERT_EQ(dfa.dead(once), dfa.dead(twice)) << text;
    }
    for (int k = 0; k < 8; ++k) {
      Dfa::State a = once, b = twice;
      for (const Letter& l : gen.word(static_cast<std::size_t>(gen.uniform(1, 5)))) {
        const std::uint64_t ml = letterMask(store, dfa, l);
        a = dfa.step(a, ml);
        b = dfa.step(b, ml);
        ASSERT_EQ(dfa.accepting(a), dfa.accepting(b)) << text;
      }
    }
  }
}

TEST(Progression, DeadStatesHaveNoSatisfyingExtension) {
  RandomSpecs gen(99);
  int dead = 0;
  for (int f = 0; f < 2000; ++f) {
    const std::string text = gen.formula(gen.uniform(1, 3));
    FormulaStore store;
    const CompileResult c = compileSpec(text, store, names());
    ASSERT_TRUE(c.ok());
    const SyntaxTree tree = parseLtl(text);
    Dfa dfa(store, c.formula);
    auto prefix = gen.word(static_cast<std::size_t>(gen.uniform(1, 4)));
    Dfa::State q = Dfa::kInitial;
    for (const Letter& l : prefix) q = dfa.step(q, letterMask(store, dfa, l));
    if (!dfa.dead(q)) continue;
    ++dead;
    for (int k = 0; k < 20; ++k) {
      auto w = prefix;
      for (const Letter& l : gen.word(static_cast<std::size_t>(gen.uniform(1, 5)))) w.push_back(l);
      ASSERT_FALSE(oracle(tree, w)) << text;
    }
  }
  EXPECT_GT(dead, 50);
}

}  // namespace
}  // namespace lockstep::core::ltl
