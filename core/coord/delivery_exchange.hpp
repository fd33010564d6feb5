#pragma once

#include <cstddef>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core::coord {

/// Bounds of exchangeDeliveries. Every bound counts work, never time, so the pass is
/// deterministic.
struct ExchangeOptions {
  bool enabled = true;  ///< run the pass (part of the improvement pass, `--no-improve`)
  /// Deliveries beyond this many are not exchanged (the assignment is cubic: about 0.2 s for
  /// 500 deliveries and 500 robots).
  std::size_t maxDeliveries = 1000;
  /// Events all the pass' replays of the whole run may step through together (each candidate
  /// is checked by a replay of the whole run).
  std::size_t replayedEvents = 40'000'000;
};

/// What exchangeDeliveries did.
struct ExchangeStats {
  std::size_t robots = 0;      ///< robots whose plans had the simple shape (see below)
  std::size_t deliveries = 0;  ///< their deliveries, put up for exchange
  std::size_t groups = 0;      ///< groups of robots the cheapest assignment changes
  std::size_t accepted = 0;    ///< groups whose exchange was kept
  std::size_t replays = 0;     ///< candidate runs replayed
  double saved = 0.0;          ///< team cost saved
};

/// Gives the deliveries of a finished plan to the robots that reach them cheapest. A robot
/// whose events are an empty-handed walk, at most one delivery (one pick of an object nobody
/// else handles, the carrying moves, its drop) and an empty-handed walk again, and whose spec
/// mentions no `carry` atom, has the simple shape; the deliveries of those robots are assigned
/// to them anew, by the cheapest assignment (Hungarian method) of the walks from a robot's
/// start to the object, the same carrying moves (by its own move weight) and, when its spec
/// demands a visit of a region (search::demands of an `at` atom), the walk from the drop to
/// the region where its plan ended. A
/// robot that keeps its delivery keeps its events, so the assignment's total is exactly the
/// candidate's cost. Each group of robots the assignment changes is one exchange: their
/// events are taken out of the run and replaced, where the group first acted, by each one's
/// delivery along shortest paths, then each one's walk to its end. A candidate (all exchanges
/// at once, else each in turn, largest saving first) is kept only when the whole run replays
/// legally, every spec holds and the team cost is lower; `plan` is then rescored. The plan
/// must be satisfied, of a co-safe team without disturbances (improvePlan checks).
ExchangeStats exchangeDeliveries(const Problem& problem, PlanResult& plan, DistanceCache& distances,
                                 const ExchangeOptions& options = {});

}  // namespace lockstep::core::coord
