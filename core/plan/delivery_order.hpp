#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/ltl/formula.hpp"
#include "core/model/problem.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core::plan {

/// One stop of a batch spec: bring `object` to `region`, or (object invalid) go to `region`.
struct Visit {
  ObjectId object;
  RegionId region;
  bool operator==(const Visit&) const = default;
};

/// The stops of `f` when it is a batch: `F in(o, r)` (each object at most once) and `F at(r)`,
/// alone or as the kids of one conjunction. Nothing for any other formula.
std::optional<std::vector<Visit>> batchVisits(const ltl::FormulaStore& store, ltl::FormulaId f);

/// The costs of doing a batch's visits in some order, as an asymmetric travelling-salesman
/// path from the robot's region: visit i begins in `begin[i]` (where its object lies), ends in
/// `end[i]` (its target) and costs `inner[i]` whatever the order (the carried moves, the pick
/// and the drop); going from the end of one visit to the begin of the next costs
/// `link(i, j)`, from the start `first(j)`.
class VisitCosts {
 public:
  /// The costs for robot weights `w` in region `robotAt` carrying `carrying` (one of the
  /// visits' objects, or nothing), objects where `objectAt` says. Infinite links where a
  /// region cannot be reached.
  VisitCosts(const std::vector<Visit>& visits, const Costs& w, RegionId robotAt, ObjectId carrying,
             const std::vector<RegionId>& objectAt, DistanceCache& distances);

  [[nodiscard]] std::size_t size() const { return inner_.size(); }
  [[nodiscard]] double first(std::size_t j) const { return first_[j]; }
  [[nodiscard]] double link(std::size_t i, std::size_t j) const { return link_[i * size() + j]; }
  [[nodiscard]] double inner(std::size_t i) const { return inner_[i]; }
  /// The visit that must come first (the robot already carries its object), or size().
  [[nodiscard]] std::size_t forcedFirst() const { return forced_; }
  /// The cost of doing the visits in `order` (a permutation of 0..size()-1).
  [[nodiscard]] double cost(const std::vector<std::size_t>& order) const;

 private:
  std::vector<double> first_, link_, inner_;
  std::size_t forced_;
};

/// A good order of the visits: cheapest insertion, then 2-opt (segment reversal, priced in the
/// asymmetric costs) and or-opt (moving runs of 1-3 visits) until neither improves.
/// Deterministic; O(n^3) time for n visits.
std::vector<std::size_t> heuristicOrder(const VisitCosts& costs);

/// The cheapest order, by dynamic programming over subsets (Held-Karp): O(2^n n^2) time and
/// O(2^n n) memory, so only for n <= kMaxExactVisits.
std::vector<std::size_t> exactOrder(const VisitCosts& costs);
inline constexpr std::size_t kMaxExactVisits = 16;

}  // namespace lockstep::core::plan
