#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/search/pick_walks.hpp"
#include "core/search/sequence_bound.hpp"

namespace lockstep::core::search {

/// Lower bounds on the cost still needed to satisfy a robot's progressed formula.
struct Bound {
  double team = 0.0;  ///< by anyone in the team
  double own = 0.0;   ///< by the robot itself (moves to `at` targets, its own picks and drops)
};

/// Admissible lower bound of formula `f` for robot `robot` in `state`, where only `active`
/// robots may act. Infinite when no run can satisfy it (e.g. an unreachable region).
/// `why`, when given and empty, receives a sentence naming the first atom found that cannot be
/// reached; it is cleared again when the bound is finite.
Bound lowerBound(const Problem& problem, const ltl::FormulaStore& store, ltl::FormulaId f,
                 RobotId robot, const TeamState& state, const std::vector<RobotId>& active,
                 DistanceCache& distances, std::string* why = nullptr);

/// Admissible lower bound of the cost attributable to `object` (its picks, drops and the
/// moves of whoever carries it) that satisfying `f` requires. Costs attributable to distinct
/// objects are disjoint, so these bounds add up over objects.
double objectLowerBound(const Problem& problem, const ltl::FormulaStore& store, ltl::FormulaId f,
                        RobotId robot, const TeamState& state, const std::vector<RobotId>& active,
                        DistanceCache& distances, ObjectId object);

/// The A* heuristic of a joint search: the largest of three admissible bounds on the cost
/// left, robots' own costs summed over robots (lowerBound's `own`), object-attributable costs
/// summed over objects (objectLowerBound) and the largest team bound of a single spec. When a
/// single robot acts and its spec is tracked, its own and team bounds are raised to the
/// SequenceBound of its spec (its goals in their cheapest order); when several act, the object
/// sum is raised by the walks to the objects' first picks (walksToFirstPicks: which robot
/// fetches which object, by assignment). Every reference given to the constructor must outlive
/// the object.
class JointHeuristic {
 public:
  /// `dfas[t]` is the automaton (over `store`) of tracked robot `tracked[t]`; the automata may
  /// grow between calls.
  JointHeuristic(const Problem& problem, ltl::FormulaStore& store,
                 const std::vector<RobotId>& active, DistanceCache& distances,
                 std::vector<RobotId> tracked, std::vector<const ltl::Dfa*> dfas);

  /// The three bounds the heuristic takes the largest of (all infinite when some spec can no
  /// longer be satisfied).
  struct Parts {
    double ownSum = 0.0;     ///< robots' own costs, summed over the tracked robots
    double objectSum = 0.0;  ///< object-attributable costs, summed over objects
    double teamMax = 0.0;    ///< the largest team bound of a single spec
    /// Empty-handed walks to first picks, which add to objectSum (0 unless several robots act)
    double walks = 0.0;
    /// The largest of ownSum, teamMax and objectSum + walks.
    [[nodiscard]] double largest() const;
  };

  /// The bound in team state `s` with tracked robot t's automaton in state `q[t]`; infinite
  /// when some spec can no longer be satisfied.
  double operator()(const TeamState& s, const std::vector<ltl::Dfa::State>& q) {
    return parts(s, q).largest();
  }
  /// The bounds of operator() separately.
  Parts parts(const TeamState& s, const std::vector<ltl::Dfa::State>& q);

 private:
  const Problem& p_;
  ltl::FormulaStore& store_;
  const std::vector<RobotId>& active_;
  DistanceCache& dist_;
  std::vector<RobotId> tracked_;
  std::vector<const ltl::Dfa*> dfas_;  // per tracked robot
  // Per object: the largest bound of any spec, all zeros between calls; only the objects
  // some spec mentions are touched, summed in index order and reset (teams carry many
  // objects, specs mention few).
  std::vector<double> objectNeed_;
  std::vector<std::uint8_t> objectTouched_;  // per object: in touched_
  std::vector<std::size_t> touched_;
  // What a tracked robot's formula in one automaton state asks of objects.
  struct FormulaObjects {
    bool computed = false;
    std::vector<ObjectId> objects;  // the objects it mentions
    std::vector<RegionId> targets;  // per object there: a region it demands it visit, or none
  };
  const FormulaObjects& formulaObjects(std::size_t t, ltl::Dfa::State q);
  // Per tracked robot and automaton state.
  std::vector<std::vector<FormulaObjects>> objectsOf_;
  // Per object: a region some spec demands it visit, invalid between calls.
  std::vector<RegionId> objectTarget_;
  std::vector<ObjectNeed> needs_;  // scratch of the walks
  AssignmentScratch assignment_;
  // The tracked robot that is the only one acting (an index of tracked_), or none: its
  // automaton states' sequence bounds, made on first use.
  std::size_t alone_ = static_cast<std::size_t>(-1);
  std::vector<std::optional<SequenceBound>> sequenceOf_;
};

}  // namespace lockstep::core::search
