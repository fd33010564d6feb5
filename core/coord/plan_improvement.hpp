#pragma once

#include <chrono>
#include <cstddef>

#include "core/coord/delivery_exchange.hpp"
#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core::coord {

/// Bounds of the improvement pass that follows a finished decentralized plan (see
/// improvePlan). Every bound counts states, never time, so the pass is deterministic.
struct ImproveOptions {
  bool enabled = true;            ///< run the pass (`--no-improve` turns it off)
  std::size_t groupSize = 3;      ///< robots re-solved together (besides the whole team), at most
  std::size_t wholeTeamSize = 6;  ///< the whole team is re-solved first when it is this small
  std::size_t maxGroups = 48;     ///< groups of robots tried per plan
  /// Groups whose part of the plan has more actions than this are not re-solved (an exact
  /// joint search over parts that long does not finish within the bounds below).
  std::size_t maxPartActions = 96;
  /// Joint states one exact re-solve may store; beyond it that re-solve gives up.
  std::size_t statesPerSearch = 250'000;
  /// Joint states all the re-solves of one plan may store together.
  std::size_t totalStates = 1'000'000;
  /// Bytes one exact re-solve may hold (state table, index, open list).
  std::size_t bytesPerSearch = std::size_t{256} << 20;
  /// The exchange of whole deliveries between robots that comes last (exchangeDeliveries; its
  /// deadline is this pass' deadline).
  ExchangeOptions exchange;
  /// The pass stops at this time (a plan's time limit; the default never comes).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// What the pass did.
struct ImproveStats {
  std::size_t searches = 0;  ///< exact re-solves run
  std::size_t accepted = 0;  ///< re-solves that made the plan cheaper
  std::size_t expanded = 0;  ///< states expanded by the re-solves
  std::size_t stored = 0;    ///< states stored by the re-solves
  double saved = 0.0;        ///< team cost saved, by both parts
  ExchangeStats exchange;    ///< what the exchange of deliveries did
};

/// Anytime improvement of a satisfied plan of a co-safe team without disturbances. Takes
/// small groups of robots whose plans interact (they handle or need the same objects; the
/// whole team when it is small), removes the group's events and re-solves the group exactly
/// with the joint search (search::searchJoint, the other robots idle) at a few points of the
/// others' events: before all of them, where the group started acting, after all of them. A
/// candidate is kept only when the whole team run replays legally, every spec holds and the
/// team cost is lower; `plan` is then rescored. Unless the whole team's re-solve proved the
/// plan optimal, then gives whole deliveries to the robots that reach them cheapest
/// (exchangeDeliveries). Leaves `plan` alone otherwise (and when the
/// pass is off, the plan is not satisfied, or the problem has disturbances). `distances` is
/// shared with the searches when given (must outlive the call).
ImproveStats improvePlan(const Problem& problem, PlanResult& plan, const ImproveOptions& options,
                         DistanceCache* distances = nullptr);

}  // namespace lockstep::core::coord
