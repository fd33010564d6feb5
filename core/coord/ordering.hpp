#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/base/ids.hpp"

namespace lockstep::core::coord {

/// Requests on one object with their costs, as a leader receives them (thesis Alg. 2).
struct ObjectRequests {
  /// Per request: the robot and its position in that robot's remaining actions.
  std::vector<std::pair<RobotId, std::size_t>> who;
  std::vector<double> cost0;               ///< per request: cost from the current state
  std::vector<std::vector<double>> after;  ///< after[i][j]: cost of request j right after i
};

/// Alg. 2 (Create sequences) with branch and bound: the cheapest order of all requests that
/// keeps each robot's own order, chosen `horizon` requests at a time (the best sequence of
/// length `horizon` is committed, then the next one is searched from where it ends).
/// Returns request indices in execution order; `cost`, when given, receives its cost.
std::vector<std::size_t> orderRequests(const ObjectRequests& req, std::size_t horizon,
                                       double* cost = nullptr);

/// One robot's remaining actions for deadlock removal (Alg. 3).
struct RobotSchedule {
  std::vector<ObjectId> object;  ///< per action: its object, invalid for a plain move
  /// locks[k]: objects the robot locks after k of these actions (locks.size() == actions + 1).
  std::vector<std::vector<ObjectId>> locks;
};

/// The outcome of deadlock removal.
struct DeadlockResult {
  bool ok = false;
  /// Per object: (robot, action position) in the order the actions can be carried out.
  std::vector<std::vector<std::pair<RobotId, std::size_t>>> sequences;
  std::size_t nodes = 0;  ///< search nodes visited
  std::string reason;     ///< when !ok: why (no order exists, or the search gave up)
};

/// Alg. 3 (Remove deadlocks) as a memoised depth-first search over the robots' progress: finds
/// an order in which every action can be done, where an action on an object waits until no
/// other robot locks it and, preferably, until the actions before it in `sequences` are done;
/// the sequences are permuted only when they would deadlock. In `sequences` (per object) and
/// in the result, RobotId::fromIndex(k) stands for `robots[k]`. Gives up (not ok) after
/// `maxNodes` search nodes.
DeadlockResult removeDeadlocks(
    const std::vector<RobotSchedule>& robots,
    const std::vector<std::vector<std::pair<RobotId, std::size_t>>>& sequences,
    std::size_t maxNodes = 200'000);

}  // namespace lockstep::core::coord
