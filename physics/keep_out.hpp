#pragma once

#include <cstdint>
#include <vector>

#include "core/ltl/buchi.hpp"
#include "core/ltl/formula.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::physics {

/// The safety parts of the full-LTL specs (those that are not co-safe) during a physical run:
/// which moves the world may make on its own (a robot stepping aside or backing off) without
/// breaking a spec. The guard follows the run's team states with, per robot whose spec is not
/// co-safe, the set of its Büchi automaton's states (ltl::Buchi) after the letters read so far.
/// A move is refused when, in the state it leads to or in the state after the robot came back
/// (the letters a detour adds to the word), some such robot's automaton has no state left: the
/// region is a keep-out region for it then (`G !at(p2)`, `G (carry(o1) -> !at(p7))`,
/// `!at(p2) U at(p3)` before p3). Co-safe specs are not followed (their robots' own checks
/// stay as they are): with none that is not co-safe the guard allows every move.
class KeepOutGuard {
 public:
  /// Starts in `start` (its letters read). `problem` must outlive the guard.
  KeepOutGuard(const core::Problem& problem, const core::TeamState& start);
  KeepOutGuard(const KeepOutGuard&) = delete;  // the automata point into store_
  KeepOutGuard& operator=(const KeepOutGuard&) = delete;

  /// Whether any spec is followed (some spec is not co-safe).
  [[nodiscard]] bool active() const { return !followed_.empty(); }
  /// The run moved on to `now` (after an event or a disturbance): every followed automaton
  /// reads its letter.
  void advance(const core::TeamState& now);
  /// May robot `r` move from its region in `now` to the neighbouring region `to` and back
  /// without any followed automaton dying? (`now` is the run's current state, as advanced.)
  [[nodiscard]] bool allows(const core::TeamState& now, core::RobotId r, core::RegionId to);
  /// Whether the robot `r` is followed and its automaton is dead (the run broke its spec).
  [[nodiscard]] bool broken(core::RobotId r) const;

 private:
  struct Followed {
    core::RobotId robot;
    core::ltl::Buchi buchi;
    std::vector<core::ltl::Buchi::State> states;  // sorted, after the letters so far
  };
  std::uint64_t letter(const Followed& f, const core::TeamState& s) const;
  std::vector<core::ltl::Buchi::State> step(Followed& f,
                                            const std::vector<core::ltl::Buchi::State>& from,
                                            const core::TeamState& s);

  const core::Problem& p_;
  core::ltl::FormulaStore store_;  // a copy: the automata grow it lazily
  std::vector<Followed> followed_;
};

}  // namespace lockstep::physics
