#pragma once

#include <chrono>
#include <cstddef>

#include "core/model/plan_result.hpp"
#include "core/model/problem.hpp"
#include "core/model/workspace.hpp"

namespace lockstep::core::coord {

/// Bounds of exchangeDeliveries. Every bound but the deadline counts work, never time, so the
/// pass is deterministic unless a time limit is given.
struct ExchangeOptions {
  bool enabled = true;  ///< run the pass (part of the improvement pass, `--no-improve`)
  /// Deliveries beyond this many are not exchanged (the assignment is cubic: about 0.2 s for
  /// 500 deliveries and 500 robots).
  std::size_t maxDeliveries = 1000;
  /// Events all the pass' replays of the whole run may step through together (each candidate
  /// is checked by a replay of the whole run).
  std::size_t replayedEvents = 40'000'000;
  /// No pass starts and no candidate is replayed from this time on (a plan's time limit; the
  /// default never comes).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// What exchangeDeliveries did.
struct ExchangeStats {
  std::size_t robots = 0;      ///< robots whose plans had the simple shape (see below), at most
  std::size_t deliveries = 0;  ///< their deliveries, put up for exchange, at most
  std::size_t groups = 0;      ///< groups of robots the kept distributions change
  std::size_t accepted = 0;    ///< groups whose exchange was kept
  std::size_t replays = 0;     ///< candidate runs replayed
  double saved = 0.0;          ///< team cost saved
};

/// Gives the deliveries of a finished plan to the robots that reach them cheapest. A robot
/// has the simple shape when its spec mentions no `carry` atom and its events are deliveries
/// (each an empty-handed walk, the pick of an object nobody else handles, the carrying moves,
/// the drop) and an empty-handed walk after them. The deliveries of those robots are
/// distributed anew: by the cheapest assignment (Hungarian method) of one delivery per robot
/// at most, and by chains, the cheapest path cover of the deliveries from robots' starts and
/// other deliveries' drops (cycles cut; a robot given more than its plan's rounds can hold,
/// or one that must end somewhere, keeps the head of its chain, the rest going delivery by
/// delivery to the robot it makes dearer by the least). A robot's cost there is its walks
/// from its start, the same carrying moves (by its own move weight) and, when its spec
/// demands a visit of a region (search::demands of an `at` atom), the walk from its last
/// drop to the last such region its plan visited; a robot whose deliveries do not change
/// keeps its events, so the distribution's total is the candidate's cost exactly. Each group
/// of robots a distribution changes is one exchange: their events are replaced by each
/// one's deliveries along shortest paths, one event per round of the plan (a robot that
/// already acted in the round starts the next) from the round where the group first acted,
/// and its walk to its end after the round where its plan ended. A candidate (all exchanges
/// at once, else each in turn, largest saving first) is kept only when the whole run
/// replays legally, every spec holds and the team cost is lower; the cheaper result of the
/// two distributions is kept and `plan` rescored. Two passes: robots of one delivery first
/// (their exchanges seldom break a spec), then robots of any number of deliveries, on the
/// result. The plan must be satisfied, of a co-safe team without disturbances (improvePlan
/// checks).
ExchangeStats exchangeDeliveries(const Problem& problem, PlanResult& plan, DistanceCache& distances,
                                 const ExchangeOptions& options = {});

}  // namespace lockstep::core::coord
