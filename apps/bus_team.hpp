#pragma once

#include <string>
#include <vector>

#include "apps/options.hpp"
#include "core/coord/team.hpp"
#include "net/mqtt_client.hpp"

namespace lockstep::apps {

/// The `--bus` options of plan and simulate (and, for the broker part, of `agent`).
struct BusArgs {
  std::string url;  ///< empty: the in-process bus
  std::string passwordFile;
  std::string caFile;
  std::string faults;
  std::string runId;
  bool external = false;        ///< --agents external: wait for agents started elsewhere
  double joinTimeoutS = 30.0;   ///< --join-timeout
  double replyTimeoutS = 60.0;  ///< --reply-timeout (0: wait for ever)
  int respawn = 0;              ///< --respawn: restarts per robot of a spawned agent that left
  bool agentsOption = false;    ///< set when --agents or --join-timeout was given
};

/// The options --bus, --bus-password-file, --bus-ca, --bus-faults, --run-id, and (for plan
/// and simulate, `executor`) --agents, --join-timeout, --reply-timeout and --respawn.
std::vector<Option> busOptions(BusArgs& a, bool executor);
/// The help lines of those options.
extern const char* const kBusOptionsHelp;

/// Checks the options and reads the password; fills `settings`; an error message or "".
std::string busSettings(const BusArgs& a, net::BusSettings& settings);

/// The team factory of `--bus` for `scenario` (the file the agents load): one `lockstep
/// agent` child per robot unless --agents external; prints a summary of the traffic to
/// stderr after each run. Throws std::runtime_error when the team cannot be set up (no
/// broker, agents that do not join in time).
core::coord::TeamFactory busTeamFactory(const BusArgs& a, const net::BusSettings& settings,
                                        const std::string& scenario);

/// `lockstep agent SCENARIO --robot NAME --bus URL [--run-id ID] ...`.
ExitCode runAgent(const std::vector<std::string>& args);
extern const char* const kAgentHelp;

}  // namespace lockstep::apps
