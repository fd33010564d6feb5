#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/ltl/formula.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::search {

/// Admissible lower bound on the cost a robot pays to satisfy a co-safe formula when it is the
/// only robot that acts: the goals the formula needs (walks to `at` targets, picks, drops) are
/// put in their cheapest order, so goals in sequence add up instead of only the dearest one
/// counting. The goals are read off the formula once; each call prices them in a team state.
/// The argument is in sequence_bound.cpp.
class SequenceBound {
 public:
  /// The goals of `f` (over `store`); `store` need not outlive the object.
  SequenceBound(const ltl::FormulaStore& store, ltl::FormulaId f);

  /// The bound for `robot` acting alone in `s` (every other robot stays idle and carries what it
  /// carries): a cost in the robot's weights; infinite when `f` is false.
  double operator()(const Problem& p, RobotId robot, const TeamState& s, DistanceCache& dist);

  /// A goal: a moment at which `atom` holds. `now`: while the goals are read, the atom holds
  /// at the moment the enclosing subformula is evaluated; `after`: bits of the goals whose
  /// moments come first (`at` goals: the walk there follows those moments; and pickOrder).
  /// `pickOrder`: not a goal but an order: if R picks `atom.object` at all, its first pick
  /// comes after the moments of the `after` goals (from `!carry(o) U g` at the top level).
  struct Goal {
    ltl::Atom atom;
    std::uint32_t after = 0;
    bool now = false;
    bool pickOrder = false;
    bool operator==(const Goal&) const = default;
  };
  /// Goals that must all be met; a formula is a disjunction of these.
  using Goals = std::vector<Goal>;

 private:
  struct Stop {  // a place the robot must stand at some moment, and the stops before it
    RegionId region;
    std::uint32_t after = 0;
    std::uint8_t slot = 0;  // the object picked or dropped there (see price), 0 for a visit
    bool pick = false;
  };
  double price(const Goals& goals, const Problem& p, RobotId robot, const TeamState& s,
               DistanceCache& dist);
  double shortestTour(RobotId robot, RegionId from, std::uint8_t holding, bool hands,
                      const Costs& w, DistanceCache& dist);
  void tourFromStops(std::uint8_t holding, bool hands, const Costs& w, DistanceCache& dist,
                     std::vector<double>& first);

  // The stops and what R holds, packed: the key of a tour's costs after its first leg.
  struct KeyHash {
    std::size_t operator()(const std::vector<std::uint64_t>& key) const;
  };
  std::vector<Goals> alternatives_;
  // Per stops key: per stop j, the cheapest cost of the tour from reaching j first (what
  // reaching j costs beyond the leg there, then the rest), infinite where j cannot be first.
  // Only the first leg depends on where R stands, so a search that walks R around meets the
  // same stops again and again. Cleared when it grows past a bound.
  std::unordered_map<std::vector<std::uint64_t>, std::vector<double>, KeyHash> tours_;
  std::vector<std::uint64_t> key_;
  // Scratch of price() and shortestTour(), kept between calls.
  std::vector<Stop> stops_;
  std::vector<std::uint8_t> met_, hasDrop_;          // per goal; per slot
  std::vector<int> stopOf_;                          // per goal: its stop, or -1
  std::vector<std::pair<ObjectId, int>> pickStops_;  // objects with a pick stop, and the stop
  std::vector<double> legs_, tour_;
};

}  // namespace lockstep::core::search
