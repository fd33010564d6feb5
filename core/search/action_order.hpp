#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/search/key_layout.hpp"
#include "core/search/task_tables.hpp"

namespace lockstep::core::search {

/// Partial-order reduction of the joint search: of the orders in which the robots' independent
/// actions can interleave, the search explores one. Two context fields of the packed key say
/// which robot acted last and what its action touched; `permit` and `dependent` decide which
/// successors the reduced search generates.
///
/// Terms. An action of robot i is a *plain move* when the search steps no automaton for it (a
/// move of an untracked robot, or of a tracked one between two regions its spec does not
/// mention in an `at` atom); every other action is an *event*: a move into or out of such a
/// region (it steps robot i's automaton), a pick or a drop of object o (it steps the automata
/// of the specs that mention o). The *footprint* of an event is the set of objects it picks or
/// drops (none or one) and the set of automata it steps. Events of distinct robots are
/// *dependent* when their footprints share an object or an automaton.
///
/// The reduced search generates, in a state whose last action was
///   - a plain move of robot c: only robot c's actions (c finishes its walk first);
///   - an event e of robot j (or nothing, at the start): every action of a robot i >= j (in
///     the order of SearchTask::active), and an action of a robot i < j only as the start of a
///     walk that ends in an event dependent on e; the walk carries e's footprint until its
///     event, and an independent event there is not generated.
///
/// Proof sketch that the reduced search keeps an optimum (it only drops successors, so it
/// finds nothing cheaper than the full search).
///  1. Swapping. Let a (robot i) and b (robot j != i) be consecutive actions from state s
///     (team state and automaton states) with a plain, or both events and independent. Then b
///     then a is legal from s and ends in the same state at the same cost, and no automaton
///     dies on the way. Team state: a and b change disjoint fields (their robots', and distinct
///     objects' places), and neither enables or disables the other (no collisions; a pick needs
///     the object in the robot's own region and the robot's own hands empty; regions a robot
///     must avoid are its own). Automata: an action leaves the letter of every automaton it does
///     not step unchanged (at atoms read the spec's own robot; in and carry atoms read the
///     objects the spec mentions). An automaton stepped by neither keeps its state; one stepped
///     by a only reads the same letter in both orders (b does not change it), so it ends in the
///     same state, and likewise for b; none is stepped by both. The intermediate automaton
///     states of the new order are the start's or the final ones, so none is dead. Costs add up.
///  2. Blocks. Take an optimal run. Push every plain move later, swapping it with the next
///     action while that action is another robot's (step 1). Every plain move ends up followed
///     by its own robot's next action; none is left at the end, since the automata do not see
///     plain moves and an optimal run ends at its first goal state (costs are positive). The run
///     is now a sequence of blocks: some plain moves of one robot, then its event.
///  3. Order. Blocks of distinct robots with independent events swap as wholes (step 1, action
///     by action). Among the runs so obtained, take the least under the lexicographic order of
///     the blocks' robot indices: two consecutive blocks of robots j then i < j have dependent
///     events, or swapping them would give a smaller one. That run is an optimal run the reduced
///     search generates, action by action: a plain move is followed by its robot's next action;
///     after the event of robot j, a robot i >= j is free and a robot i < j starts a block that
///     ends in an event dependent on j's.
///  4. Search. The context is part of the key, so the successors of a key are a function of it
///     and A* over the reduced graph is A* over an ordinary graph; the heuristic ignores the
///     context, so it stays admissible, and goal keys are those whose automata accept.
class ActionOrder {
 public:
  /// No reduction: permit() allows everything.
  ActionOrder() = default;
  /// The reduction for the movers and tracked robots of `tables`, whose context fields are
  /// `actor` and `footprint` (widths from contextBits()). `objects`: objects of the problem.
  ActionOrder(const TaskTables& tables, std::size_t objects, Field actor, Field footprint);

  /// Widths of the two context fields for `movers` active robots and `objects` objects.
  static std::vector<unsigned> contextBits(std::size_t movers, std::size_t objects);
  /// Whether a search with `movers` active and `tracked` tracked robots can be reduced: two or
  /// more movers, at most 64 automata.
  static bool applies(std::size_t movers, std::size_t tracked) {
    return movers >= 2 && tracked <= 64;
  }

  [[nodiscard]] bool on() const { return on_; }

  /// What the context of `key` allows mover `a`.
  struct Permit {
    bool may = true;         ///< the mover may act
    std::uint32_t need = 0;  ///< footprint its block's event must depend on; 0: none
  };
  [[nodiscard]] Permit permit(const std::uint64_t* key, std::size_t a) const {
    if (!on_) return {};
    const auto actor = static_cast<std::uint32_t>(get(key, actor_));
    const auto me = static_cast<std::uint32_t>(a);
    if (actor > movers_) return {actor - movers_ - 1 == me, footprint(key)};  // a walk
    if (actor == 0 || me + 1 >= actor) return {};  // the start, or after a lower robot's event
    return {true, footprint(key)};                 // after a higher robot's event
  }

  /// The mover whose walk `key` is in (its last action was that mover's plain move), or -1.
  [[nodiscard]] int walker(const std::uint64_t* key) const {
    if (!on_) return -1;
    const auto actor = static_cast<std::uint32_t>(get(key, actor_));
    return actor > movers_ ? static_cast<int>(actor - movers_ - 1) : -1;
  }
  /// The footprint field of `key`: during a walk, what its event must depend on.
  [[nodiscard]] std::uint32_t footprint(const std::uint64_t* key) const {
    return static_cast<std::uint32_t>(get(key, footprint_));
  }

  /// Footprint code of an event of mover `a`: a move that steps its automaton.
  [[nodiscard]] std::uint32_t moveEvent(std::size_t a) const {
    return static_cast<std::uint32_t>(a + 1);
  }
  /// Footprint code of a pick or drop of object `o`.
  [[nodiscard]] std::uint32_t objectEvent(std::size_t o) const {
    return static_cast<std::uint32_t>(movers_ + 1 + o);
  }
  /// Whether an event with footprint code `e` may end a block that needs `need` (0: none).
  [[nodiscard]] bool dependent(std::uint32_t e, std::uint32_t need) const {
    return need == 0 || e == need || (automata_[e] & automata_[need]) != 0;
  }

  /// Marks `key` as reached by a plain move of mover `a` whose block needs `need`.
  void markWalk(std::uint64_t* key, std::size_t a, std::uint32_t need) const {
    if (!on_) return;
    set(key, actor_, movers_ + 1 + a);
    set(key, footprint_, need);
  }
  /// Marks `key` as reached by an event of mover `a` with footprint code `e`.
  void markEvent(std::uint64_t* key, std::size_t a, std::uint32_t e) const {
    if (!on_) return;
    set(key, actor_, a + 1);
    set(key, footprint_, e);
  }

 private:
  bool on_ = false;
  std::uint32_t movers_ = 0;
  // actor: 0 at the start; a + 1 after an event of mover a; movers + 1 + a during its walk.
  Field actor_, footprint_;
  // Per footprint code: the automata (bit t: tracked robot t) the event steps.
  std::vector<std::uint64_t> automata_;
};

}  // namespace lockstep::core::search
