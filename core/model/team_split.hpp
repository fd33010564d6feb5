#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"

namespace lockstep::core {

/// Why the spec of robot `r` cannot hold whatever the team does, or an empty string when the
/// check cannot tell. The check is cheap and sound: the spec's automaton over the letters a
/// team state can produce (one region per robot, one carried object, an object in one place)
/// has no path to acceptance, or, for a robot present from the start of a run without
/// disturbances, the initial state already violates it. The reason says why, e.g.
/// "o1 cannot be in p1 and p5 at once". `store` is a copy of `p.formulas` the check may extend.
std::string impossibleSpecReason(const Problem& p, ltl::FormulaStore& store, RobotId r);

/// A team without the robots whose specs cannot hold (impossibleSpecReason): the rest of it
/// is planned as usual, and the result is mapped back to the whole team.
struct TeamSplit {
  /// The team without the robots left out; nullopt when none is (plan the problem itself).
  std::optional<Problem> kept;
  /// Per robot of `kept`: its id in the whole problem.
  std::vector<RobotId> keptIds;
  /// Per robot of the whole problem: why it was left out, or empty.
  std::vector<std::string> leftOut;

  /// The problem to plan: `kept`, or `whole` when nobody is left out. Lives as long as both.
  [[nodiscard]] const Problem& planned(const Problem& whole) const { return kept ? *kept : whole; }
  /// True when at least one robot is left out.
  [[nodiscard]] bool any() const { return kept.has_value(); }
};

/// Checks every robot of `p` (a robot that leaves the team through a disturbance need not hold
/// and is kept).
TeamSplit splitTeam(const Problem& p);

/// `result`, a result for `split.planned(whole)`, as a result for `whole`: robot ids of the
/// events and per-robot values mapped back; robots left out cost 0, are not satisfied and carry
/// their reason in robotReason; the run is then not satisfied, and its reason names them first.
PlanResult widenResult(const Problem& whole, const TeamSplit& split, PlanResult result);

}  // namespace lockstep::core
