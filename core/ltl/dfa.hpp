#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "core/ltl/formula.hpp"

namespace lockstep::core::ltl {

/// The deterministic automaton of one co-safe formula, built by progression.
///
/// States are the distinct progressed formulas, numbered in discovery order (state 0 is the
/// formula itself, before any letter). A letter is a bit mask over `atoms()`: bit i set means
/// atom i holds. Transitions are cached per (state, valuation of the atoms that state mentions).
/// When the alphabet of consistent letters is small (see mutuallyExclusive) the automaton is
/// explored completely at construction, which also tells which states can never accept.
/// The store must outlive the automaton.
class Dfa {
 public:
  using State = std::uint32_t;
  static constexpr State kInitial = 0;
  /// More atoms than this in one formula are not supported (letters are 64-bit masks).
  static constexpr std::size_t kMaxAtoms = 64;

  /// Limits of the eager exploration; beyond them states are built lazily and only `false` is
  /// known to be dead.
  struct Limits {
    std::size_t maxLetters = 1u << 12;
    std::size_t maxStates = 1u << 12;
    std::size_t maxTransitions = 1u << 17;
  };

  /// `spec` must mention at most kMaxAtoms atoms.
  Dfa(FormulaStore& store, FormulaId spec);
  Dfa(FormulaStore& store, FormulaId spec, Limits limits);

  /// The atoms of the formula, sorted by id; bit i of a letter is atoms()[i].
  [[nodiscard]] std::span<const AtomId> atoms() const { return atoms_; }
  /// The successor of `s` on `letter`.
  State step(State s, std::uint64_t letter);
  /// The formula is `true`: every continuation satisfies it.
  [[nodiscard]] bool accepting(State s) const { return formulas_[s] == store_->trueF(); }
  /// No continuation can satisfy the formula.
  [[nodiscard]] bool dead(State s) const { return dead_[s] != 0; }
  [[nodiscard]] FormulaId formula(State s) const { return formulas_[s]; }
  [[nodiscard]] std::size_t size() const { return formulas_.size(); }
  /// True when every state reachable on consistent letters has been built.
  [[nodiscard]] bool complete() const { return complete_; }
  /// The consistent letters over atoms() when their number is within the limits, else empty.
  [[nodiscard]] const std::vector<std::uint64_t>& letters() const { return letters_; }

 private:
  struct Key {
    State state;
    std::uint64_t letter;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      return static_cast<std::size_t>((k.letter * 0x9e3779b97f4a7c15ull) ^
                                      (k.state * 0xc2b2ae35ull));
    }
  };

  State stateOf(FormulaId f);
  void enumerateLetters(std::size_t cap);
  void explore(const Limits& limits);

  FormulaStore* store_;
  std::vector<AtomId> atoms_;
  std::vector<FormulaId> formulas_;
  std::vector<std::uint64_t> relevant_;  // per state: bits of the atoms its formula mentions
  std::vector<std::uint8_t> dead_;
  std::unordered_map<std::uint32_t, State> byFormula_;
  std::unordered_map<Key, State, KeyHash> transitions_;
  std::vector<std::uint64_t> letters_;
  bool complete_ = false;
};

}  // namespace lockstep::core::ltl
