#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/coord/messages.hpp"
#include "core/coord/team.hpp"
#include "core/model/problem.hpp"
#include "core/model/run.hpp"
#include "net/json.hpp"

namespace lockstep::net {

/// The version of the wire format (docs/bus.md); every envelope carries it as "v".
inline constexpr int kWireVersion = 1;

/// Names of a problem's robots, objects and regions both ways, for the wire's JSON (which
/// names things as `--trace` does). `problem` must outlive it.
class WireNames {
 public:
  explicit WireNames(const core::Problem& problem);
  [[nodiscard]] const core::Problem& problem() const { return p_; }
  [[nodiscard]] std::string robot(core::RobotId r) const;    ///< quoted, or null
  [[nodiscard]] std::string object(core::ObjectId o) const;  ///< quoted, or null
  [[nodiscard]] std::string region(core::RegionId r) const;  ///< quoted, or null
  /// The id named by `v` (a string); invalid for null; nothing for an unknown name or a value
  /// of another type.
  [[nodiscard]] std::optional<core::RobotId> robot(const Json* v) const;
  [[nodiscard]] std::optional<core::ObjectId> object(const Json* v) const;
  [[nodiscard]] std::optional<core::RegionId> region(const Json* v) const;

 private:
  const core::Problem& p_;
  std::unordered_map<std::string, std::uint32_t> robots_, objects_, regions_;
};

/// A message as one JSON object: the fields of its `--trace` line (without seq and step) and
/// what the trace leaves out but the receiver needs (docs/bus.md).
std::string encodeMessage(const WireNames& n, const core::coord::Message& m);
/// The message of a JSON object written by encodeMessage; nothing when anything is missing,
/// of the wrong type or names something the problem does not have (`why` says what).
std::optional<core::coord::Message> decodeMessage(const WireNames& n, const Json& v,
                                                  std::string* why = nullptr);

std::string encodeEvent(const WireNames& n, const core::Event& e);
std::optional<core::Event> decodeEvent(const WireNames& n, const Json& v);

std::string encodeState(const WireNames& n, const core::TeamState& s);
std::optional<core::TeamState> decodeState(const WireNames& n, const Json& v);

/// What an agent reports of itself after each call (the executor's AgentLink queries).
struct AgentReport {
  core::coord::AgentStatus status = core::coord::AgentStatus::Active;
  bool satisfied = false;
  bool wantsReorder = false;
  bool busy = false;
  std::optional<core::Event> inFlight;
  std::string failure;
  std::string waiting;
  std::size_t statesExpanded = 0;
  core::plan::RobotPlan::Order planOrder = core::plan::RobotPlan::Order::Searched;
  /// RobotAgent::settled(): the executor skips the agent's solicit and step calls then.
  std::optional<std::string> settled;
  /// RobotAgent::hearsTransitionsQuietly(): the executor holds transitions back for it, and
  /// the agent listens only on its own topic.
  bool quiet = false;
  bool operator==(const AgentReport&) const = default;
};
std::string encodeReport(const WireNames& n, const AgentReport& r);
std::optional<AgentReport> decodeReport(const WireNames& n, const Json& v);

/// The agent settings the executor hands to each agent (AgentConfig without the distance
/// tables; the search deadline as milliseconds from now, when there is one).
std::string encodeConfig(const core::coord::AgentConfig& c);
std::optional<core::coord::AgentConfig> decodeConfig(const Json& v);

/// A short fingerprint of a problem (robots, objects, regions by name): an agent checks that
/// it loaded the problem the executor plans.
std::string problemFingerprint(const core::Problem& p);

/// Helpers to read members of a JSON object.
std::optional<double> numberAt(const Json& v, std::string_view key);
std::optional<std::uint64_t> countAt(const Json& v, std::string_view key);
std::optional<std::string> stringAt(const Json& v, std::string_view key);
bool flagAt(const Json& v, std::string_view key);  ///< false when absent

}  // namespace lockstep::net
