#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/ltl/formula.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core::search {

/// Whether every run that satisfies `f` makes atom `a` true at some point (a sufficient,
/// syntactic test on the negation normal form): `a` itself, a conjunction with such a kid, a
/// disjunction of such kids, `F g` and `h U g` with such a g.
bool demands(const ltl::FormulaStore& store, ltl::FormulaId f, ltl::AtomId a);

/// Buffers of cheapestAssignment and walksToFirstPicks, kept between calls.
struct AssignmentScratch {
  std::vector<double> cost, u, v, minv;
  std::vector<double> claimed;
  std::vector<std::size_t> picked;  // indices into the needs
  std::vector<std::size_t> rowOf, way;
  std::vector<std::uint8_t> used;
};

/// The cheapest assignment of rows to distinct columns (rows <= columns; `cost` row-major,
/// `rows` x `columns`), by the Hungarian method with potentials: O(rows^2 columns).
double cheapestAssignment(const std::vector<double>& cost, std::size_t rows, std::size_t columns,
                          AssignmentScratch& scratch);

/// A cheapest assignment itself, by the same method at every size: per row, its column.
std::vector<std::size_t> cheapestColumns(const std::vector<double>& cost, std::size_t rows,
                                         std::size_t columns, AssignmentScratch& scratch);

/// What a state asks of one object, for walksToFirstPicks.
struct ObjectNeed {
  ObjectId object;
  /// A lower bound on the cost attributable to the object (its picks, its drops, the moves of
  /// whoever carries it) in every satisfying run, e.g. objectLowerBound's largest.
  double need = 0.0;
  /// A region it must visit in every satisfying run (`demands`), or invalid.
  RegionId target;
};

/// A lower bound on the empty-handed walks of `active` robots to the first picks, from state
/// `s`, of the objects every satisfying run must pick (those on the floor with a positive
/// need in `needs`, each object at most once there); these walks carry nothing, so the bound
/// adds to the sum of the objects' needs. The proof is in pick_walks.cpp.
double walksToFirstPicks(const Problem& p, const TeamState& s, const std::vector<RobotId>& active,
                         const std::vector<ObjectNeed>& needs, DistanceCache& dist,
                         AssignmentScratch& scratch);

}  // namespace lockstep::core::search
