#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "core/model/run.hpp"
#include "core/model/workspace.hpp"
#include "core/search/joint_search.hpp"

namespace lockstep::core::coord {

/// How agents behave (the agent part of DecentralizedOptions).
struct AgentConfig {
  /// Reproduce the thesis: a robot whose spec holds shuts down and stops helping, initial
  /// states are not locked, a helper stops trying hand-over regions as soon as the team cost
  /// rises, and none of the cooperation beyond the thesis (exchanges, help after the own
  /// action, hand-overs by idle holders) happens. Off by default.
  bool strictThesis = false;
  bool helping = true;              ///< cooperation (Alg. 5)
  std::size_t horizon = 4;          ///< Alg. 2 horizon (requests ordered at a time)
  std::uint64_t seed = 1;           ///< Alg. 1's choice of the object to lock
  std::size_t helpCandidates = 32;  ///< hand-over regions a helper tries (Alg. 5 iteration limit)
  /// Bounds of each model-checking search of an agent.
  search::SearchOptions search = [] {
    search::SearchOptions o;
    o.maxStates = 2'000'000;
    return o;
  }();
  /// Bound of the search that also completes the own spec; beyond it the robot searches for
  /// its current goals alone (and keeps its spec by the automaton's dead states).
  std::size_t specSearchStates = 200'000;
  /// Bound of the search of a run with several deliveries: the cheapest run may put an object
  /// down on the way and fetch it later, which the search's bound does not price, so beyond
  /// this many states the deliveries are made one after the other, the cheapest order taken
  /// (coord::searchRun); 0: the search alone.
  std::size_t sequencedAfterStates = 30'000;
  /// Distance tables of the map shared by the team's agents (must outlive them); each agent
  /// keeps its own when null. The map is the same for every robot, and so are its distances:
  /// sharing them changes no plan, only how often the same breadth-first search runs.
  DistanceCache* distances = nullptr;
  /// Threads the in-process team's plan searches run on (each agent's search is its own; the
  /// plans are then taken in robot order); 0: one per hardware thread. The run is the same for
  /// any count.
  std::size_t threads = 0;
};

/// What became of an event an agent handed to the world.
struct ActResult {
  enum class Kind : std::uint8_t {
    Done,     ///< it took effect at once
    Started,  ///< it is under way; the agent hears of it by completed() or aborted()
    Refused,  ///< it cannot happen now (`why` says why)
  };
  Kind kind = Kind::Done;
  std::string why;
};

/// Carries out an event in the world, at once or by starting it.
using ActFn = std::function<ActResult(const Event&)>;

}  // namespace lockstep::core::coord
