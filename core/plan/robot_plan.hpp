#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::plan {

/// The three kinds of transitions of the extended transition system T' (thesis Def. 12), which
/// are also the three forms of an action (Def. 15).
enum class StepKind : std::uint8_t {
  Go,       ///< pi_a: the robot goes to `region`, keeping what it carries
  Deliver,  ///< pi_{a,b}: the robot brings `object` to `region` and puts it down there
  Pick,     ///< pi^o_a: the robot takes `object` and keeps it
};

/// An action (Def. 15): what robot `robot` does in transition `index` (1-based) of its plan.
struct Action {
  RobotId robot;
  StepKind kind = StepKind::Go;
  ObjectId object;          ///< invalid for Go (the thesis' o0)
  RegionId region;          ///< invalid for Pick (the thesis' p0)
  std::uint32_t index = 0;  ///< transition index in the robot plan, 1-based
  bool operator==(const Action&) const = default;
  /// True for Deliver and Pick: the actions the per-object ordering sorts.
  [[nodiscard]] bool onObject() const { return kind != StepKind::Go; }
};

/// One robot's view of the world in a plan state of T': its region, what it carries, where
/// every object lies (invalid while carried, by it or by another robot).
struct PlanState {
  RegionId robotAt;
  ObjectId carrying;
  std::vector<RegionId> objectAt;
  bool operator==(const PlanState&) const = default;
};

/// A locked robot plan (Def. 13): plan states q0..qa, the actions between them (Def. 16) and
/// the objects the robot locks while it is in each state.
struct RobotPlan {
  RobotId robot;
  bool found = false;
  std::string reason;                        ///< when !found
  std::vector<PlanState> states;             ///< q0 (the current state) .. qa
  std::vector<Action> actions;               ///< actions[i] brings states[i] to states[i+1]
  std::vector<std::vector<ObjectId>> locks;  ///< per state, sorted; locks.back() is empty
  double cost = 0.0;                         ///< cost of the run of T' (Def. 12 weights)
  std::size_t nodes = 0;                     ///< T' states stored by the search
  /// How the run was found: the search of T' (a cheapest run), or, for a batch spec (see
  /// planBatch) whose search would explode, an order of its visits: the cheapest one by
  /// dynamic programming over subsets (the same cost as the search), or a heuristic one.
  enum class Order : std::uint8_t { Searched, Subsets, Heuristic } order = Order::Searched;
};

/// The plan state of robot `r` in the team state `s`.
PlanState planStateOf(const TeamState& s, RobotId r);

/// The letter of `dfa` (over `store`) in a plan state.
std::uint64_t letterOf(const ltl::FormulaStore& store, const ltl::Dfa& dfa, const PlanState& q);

/// Tuning of plan creation.
struct PlanOptions {
  std::size_t maxNodes = 200'000;  ///< bound on the T' states stored by one plan search
  bool lockInitialState = true;    ///< Alg. 1 also locks what state q0 needs (the thesis does not)
  std::uint64_t seed = 1;          ///< seeds Alg. 1's choice of the object to lock
  /// Batch specs (see planBatch) with more visits than this are not searched: the search of
  /// T' stores about 3^n (n + 1) states for n deliveries (every delivered object may also be
  /// moved out of the way again), beyond maxNodes from 10 deliveries on.
  std::size_t maxSearchedVisits = 8;
};

/// A robot plan by model checking on T' (Def. 12, Prop. 3): a cheapest run of T' from the
/// robot's state in `s`, automaton state `q` (after the letter of `s`), to acceptance.
/// Transitions are restricted to the targets the automaton mentions (plus one region out of
/// the way of a negated atom), so the search hardly depends on the size of the map.
RobotPlan planRobot(const Problem& problem, const ltl::FormulaStore& store, ltl::Dfa& dfa,
                    RobotId robot, const TeamState& s, ltl::Dfa::State q, DistanceCache& distances,
                    const PlanOptions& options = {});

/// The plan of a batch spec (plan::batchVisits: deliveries `F in(o, r)` and visits `F at(r)`)
/// as a run of T' that does the visits one after the other: in the cheapest order when there
/// are at most `maxSubsetVisits` of them, else in plan::heuristicOrder's order. Not found when
/// the formula of `q` is no batch, the robot carries an object the batch does not deliver, or
/// a visit cannot be reached.
RobotPlan planBatch(const Problem& problem, const ltl::FormulaStore& store, ltl::Dfa& dfa,
                    RobotId robot, const TeamState& s, ltl::Dfa::State q, DistanceCache& distances,
                    std::size_t maxSubsetVisits = 12);

/// Alg. 1 (Synchronize): fills `plan.locks`. For every plan state it tries the states another
/// robot could make of it by moving objects the plan does not move there; when the plan's word
/// with that state no longer satisfies the spec, one of the moved objects (chosen by a seeded
/// generator) is locked in that state. `qBefore` is the automaton state before the letter of
/// q0 (used only when options.lockInitialState).
void lockPlan(RobotPlan& plan, const Problem& problem, const ltl::FormulaStore& store,
              ltl::Dfa& dfa, ltl::Dfa::State qBefore, ltl::Dfa::State q,
              const PlanOptions& options = {});

/// The cost of an action (Def. 17) for a robot with weights `w` in region `robotAt` carrying
/// `carrying`, with the action's object in `objectAt` (invalid when the robot carries it): the
/// cheapest path of T-hat that makes the action's proposition true. Infinite when unreachable.
double actionCost(const Costs& w, DistanceCache& distances, RegionId robotAt, ObjectId carrying,
                  RegionId objectAt, const Action& action);

/// Short text of an action, e.g. "r1: o1 -> p3 (#1)".
std::string describe(const Problem& problem, const Action& action);

}  // namespace lockstep::core::plan
