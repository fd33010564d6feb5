#pragma once

#include <string>
#include <vector>

#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "core/plan/robot_lasso.hpp"

namespace lockstep::core::plan {

/// The lassos of a team's robots planned one after the other (lassosInTurn).
struct LassosInTurn {
  bool found = false;
  std::vector<Event> prefix;  ///< the robots' prefixes, one after the other
  std::vector<Event> cycle;   ///< the robots' cycles, in turn
  std::size_t expanded = 0, stored = 0;
  /// When not found: why the robot `failed` could not plan (its lasso search's reason, or
  /// that an object its spec names is still carried by an earlier robot).
  std::string reason;
  std::size_t failed = 0;
  bool carried = false;  ///< the reason is an object still carried by an earlier robot
};

/// In file order, each robot of `problem` plans its own lasso alone (planRobotLasso over the
/// objects its spec names, moving those outside its place invariants, see specParts; others'
/// specs ignored) from where the earlier robots' prefixes
/// left the team. The result is not scored: the robots' lassos may break each other's.
LassosInTurn lassosInTurn(const Problem& problem, const RobotLassoOptions& options);

}  // namespace lockstep::core::plan
