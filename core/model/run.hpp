#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/ltl/dfa.hpp"
#include "core/model/problem.hpp"

namespace lockstep::core {

/// What a robot does in one step of a synchronized run.
enum class ActionKind : std::uint8_t { Move, Pick, Drop };

/// One action, in the order in which actions take effect. For a move, `from`/`to` are the two
/// adjacent regions; for a pick or drop, both are the robot's region and `object` is set.
struct Event {
  RobotId robot;
  ActionKind kind = ActionKind::Move;
  RegionId from;
  RegionId to;
  ObjectId object;
  bool operator==(const Event&) const = default;
};

/// The discrete state of the whole team: where robots and objects are, who carries what.
struct TeamState {
  std::vector<RegionId> robotAt;   ///< per robot
  std::vector<ObjectId> carrying;  ///< per robot; invalid when empty-handed
  std::vector<RegionId> objectAt;  ///< per object; invalid while carried
  /// Per robot: 1 while it is part of the team, 0 before it joins and after it left, 2 while it
  /// is leaving (it may only drop what it carries).
  std::vector<std::uint8_t> present;

  /// The initial state of a problem.
  static TeamState initial(const Problem& p);
  /// Who carries `o`, or an invalid id when it lies in a region.
  [[nodiscard]] RobotId holder(ObjectId o) const;
  bool operator==(const TeamState&) const = default;
};

/// Applies `e` to `s` when it is legal; otherwise leaves `s` alone and says why.
std::optional<std::string> applyEvent(const Problem& p, TeamState& s, const Event& e);

/// Applies a disturbance to `s` (a leaving robot that carries something becomes `leaving`
/// until its drop event; see applyEvent).
void applyDisturbance(TeamState& s, const Disturbance& d);

/// Does `atom` hold for `robot` in `s`?
bool holds(const ltl::Atom& atom, RobotId robot, const TeamState& s);

/// The letter of `robot` in `s` over the atoms of `dfa` (bit i: dfa.atoms()[i] holds).
std::uint64_t letterOf(const ltl::FormulaStore& store, const ltl::Dfa& dfa, RobotId robot,
                       const TeamState& s);

/// The contract's name of an action: "move", "pick" or "drop".
const char* actionName(ActionKind k);

/// Cost of one action under a robot's weights.
double actionCost(const Costs& c, ActionKind k);

/// The outcome of replaying an event list.
struct RunReport {
  bool legal = true;
  std::string error;  ///< first illegal event, when !legal
  std::size_t errorIndex = 0;
  std::vector<double> robotCost;     ///< per robot
  std::vector<bool> robotSatisfied;  ///< per robot, by progression of its spec
  std::vector<bool> robotPresent;    ///< per robot: still in the team at the end
  double cost = 0.0;
  [[nodiscard]] bool allSatisfied() const;
};

/// Replays `events` from the initial state and evaluates every spec by progression (a
/// RunReplay, see run_replay.hpp, up to the first illegal event). The problem's disturbances
/// are applied when their event counts are reached; a robot's spec is evaluated from the moment
/// it joins, and only robots still present at the end must hold.
RunReport replay(const Problem& p, const std::vector<Event>& events);

/// Whether `events` replay legally, satisfy every spec and cost less than `cost` (by more
/// than rounding): what a pass that rewrites a finished plan may keep.
bool replaysCheaper(const Problem& p, const std::vector<Event>& events, double cost);

/// Short text of an event, e.g. "r1 move p5 -> p4".
std::string describe(const Problem& p, const Event& e);

}  // namespace lockstep::core
