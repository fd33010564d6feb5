#pragma once

#include <span>
#include <vector>

#include "core/ltl/formula.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"

namespace lockstep::core::plan {

/// A part of a team planned on its own: some of its robots, some of its objects, each robot
/// with a spec of its own choosing (its spec, or its spec with constraints of other robots),
/// from a given team state. Ids are renumbered densely; `robots` and `objects` map them back.
struct SubProblem {
  Problem problem;                ///< the part as a problem of its own (no disturbances)
  std::vector<RobotId> robots;    ///< per robot of `problem`: its id in the whole problem
  std::vector<ObjectId> objects;  ///< per object of `problem`: its id in the whole problem

  /// `e`, an event of `problem`, as an event of the whole problem.
  [[nodiscard]] Event widen(const Event& e) const;
};

/// The part of `whole` with `robots` (each with the formula `specs[i]` of `store`, which
/// must use `whole`'s ids) and `objects`, everyone where `from` has them. Objects of `objects`
/// must lie in a region in `from` (none carried); the robots must carry nothing. The specs'
/// atoms may only name objects of `objects`.
SubProblem subProblem(const Problem& whole, const ltl::FormulaStore& store,
                      std::span<const RobotId> robots, std::span<const ltl::FormulaId> specs,
                      std::span<const ObjectId> objects, const TeamState& from);

/// `f` of `from` rebuilt in `to`, with the object of every atom mapped by `object`
/// (an object with an invalid image must not occur).
ltl::FormulaId copyFormula(const ltl::FormulaStore& from, ltl::FormulaId f, ltl::FormulaStore& to,
                           std::span<const ObjectId> object);

/// The objects the atoms of `f` name, sorted, without repeats.
std::vector<ObjectId> objectsOf(const ltl::FormulaStore& store, ltl::FormulaId f);

/// A spec split into what it keeps for the whole team and what its robot does: its place
/// invariants (conjuncts `G p` with p propositional over in(o, R) atoms only, which other
/// robots' moves could break) and the objects its other conjuncts name (those it moves).
struct SpecParts {
  std::vector<ltl::FormulaId> invariants;
  std::vector<ObjectId> moved;  ///< sorted, without repeats
};
SpecParts specParts(const ltl::FormulaStore& store, ltl::FormulaId spec);

}  // namespace lockstep::core::plan
