#pragma once

#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::search {

/// The most product states one lasso search stores (see searchLasso).
inline constexpr std::size_t kMaxLassoStates = 1'000'000;

/// A least lasso: `prefix` from the initial state to s_k, then `cycle`, which brings the team
/// back exactly to s_k, repeated forever (empty: the team stays in s_k).
struct LassoResult {
  SearchStatus status = SearchStatus::Exhausted;
  std::vector<Event> prefix;
  std::vector<Event> cycle;
  double prefixCost = 0.0;  ///< team cost of `prefix`
  double cycleCost = 0.0;   ///< team cost of one lap of `cycle`
  SearchStats stats;        ///< product states of both phases
  std::string reason;       ///< why no lasso was found (when not Found)
};

/// The exact least lasso (least cycle cost, then least prefix cost) over the product of the
/// team graph (with a zero-cost stutter step where nobody acts) and one generalized Büchi
/// automaton (ltl::Buchi) per robot of `tracked`, whose specs must all hold on the infinite
/// word of its labels in s0, s1, ... Robot i's word is read in every team state.
///
/// Phase 1 is Dijkstra over (team state, automaton states) from the initial state: the least
/// prefix cost of every product state. Phase 2 is A* over laps (the bound: every robot walks
/// back to its region in s_k), from every s_k at once: (s_k, current team
/// state, and per robot the relation "from automaton state q at the lap's start, state q' is
/// reachable now, having seen acceptance sets M"). A lap that closes at s_k is accepted for a
/// robot that entered s_k in state q when the graph of its lap relation has, reachable from
/// q, a strongly connected part whose laps see every acceptance set: one lap of the team's
/// cycle suffices whatever order the recurrences come in (no counter over acceptance sets,
/// which would need several laps). Exponential in the team: for small problems.
/// No disturbances (status Unsupported). Stops (LimitReached) at options.maxStates or
/// kMaxLassoStates product states, whichever is less (a lap state holds its relations on the
/// heap: about 450 bytes each with its index entry), or at options.deadline.
LassoResult searchLasso(const Problem& problem, const std::vector<RobotId>& tracked,
                        const SearchOptions& options = defaultSearchOptions());

}  // namespace lockstep::core::search
