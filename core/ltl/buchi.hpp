#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/ltl/formula.hpp"

namespace lockstep::core::ltl {

/// A transition-based generalized Büchi automaton of one LTL formula without next, built by
/// tableau expansion of obligation sets.
///
/// A state is the set of temporal obligations (Until, Finally, Release subformulas of the
/// spec, hash-consed in the store) the rest of the word must satisfy; state 0 is {spec}, and
/// states are numbered in discovery order, so the automaton is the same on every run. Each
/// Until and Finally subformula u owns one acceptance set (bit of `Edge::marks`): an edge is
/// in it unless it postponed u (took `a & X(a U b)` instead of fulfilling b). A run is
/// accepting when every acceptance set is seen infinitely often. No degeneralization: the
/// marks stay separate so that a planner can collect them over one lap in any order.
/// Letters are bit masks over `atoms()` as for Dfa. The store must outlive the automaton.
class Buchi {
 public:
  using State = std::uint32_t;
  static constexpr State kInitial = 0;
  /// More acceptance sets than this (Until/F subformulas) are not supported.
  static constexpr std::size_t kMaxMarks = 64;

  /// One nondeterministic successor: the target state and the acceptance sets of the edge.
  struct Edge {
    State to = 0;
    std::uint64_t marks = 0;
    bool operator==(const Edge&) const = default;
  };

  /// `spec` must have at most 64 atoms and kMaxMarks distinct Until/F subformulas (markCountOf).
  Buchi(FormulaStore& store, FormulaId spec);

  /// The number of acceptance sets the automaton of `spec` would have.
  static std::size_t markCountOf(const FormulaStore& store, FormulaId spec);

  /// The atoms of the formula, sorted by id; bit i of a letter is atoms()[i].
  [[nodiscard]] std::span<const AtomId> atoms() const { return atoms_; }
  /// Number of acceptance sets.
  [[nodiscard]] std::size_t markCount() const { return marked_.size(); }
  /// Every acceptance set.
  [[nodiscard]] std::uint64_t allMarks() const {
    return marked_.size() == 64 ? ~0ull : (1ull << marked_.size()) - 1;
  }
  /// The edges from `s` reading `letter`, sorted by (to, marks); empty when the word is
  /// rejected. The reference stays valid until the next call.
  const std::vector<Edge>& step(State s, std::uint64_t letter);
  /// States built so far.
  [[nodiscard]] std::size_t size() const { return states_.size(); }
  /// The obligations of a state, sorted by id (empty: every continuation is accepted).
  [[nodiscard]] const std::vector<FormulaId>& obligations(State s) const { return states_[s]; }

 private:
  // One way to satisfy a formula in the current letter: what the rest of the word must satisfy
  // and which Until/F obligations were postponed (bits).
  struct Branch {
    std::vector<FormulaId> next;
    std::uint64_t postponed = 0;
  };
  using Branches = std::vector<Branch>;

  Branches expand(FormulaId f, std::uint64_t letter);
  static Branches product(const Branches& x, const Branches& y);
  static void prune(Branches& b);
  void numberMarks(FormulaId f);
  State stateOf(std::vector<FormulaId> obligations);
  bool holds(AtomId a, std::uint64_t letter) const;

  FormulaStore* store_;
  std::vector<AtomId> atoms_;
  std::vector<FormulaId> marked_;                       // Until/F subformulas, by bit
  std::unordered_map<std::uint32_t, std::size_t> bit_;  // formula id -> bit
  std::vector<std::vector<FormulaId>> states_;
  std::map<std::vector<FormulaId>, State> byObligations_;
  std::map<std::pair<State, std::uint64_t>, std::vector<Edge>> edges_;  // by (state, letter)
};

}  // namespace lockstep::core::ltl
