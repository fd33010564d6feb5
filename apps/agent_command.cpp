// `lockstep agent SCENARIO --robot NAME --bus URL [--run-id ID]`: one robot's agent as a process.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "apps/bus_team.hpp"
#include "apps/commands.hpp"
#include "core/model/team_split.hpp"
#include "maps/scenario_loader.hpp"
#include "net/agent_host.hpp"

namespace lockstep::apps {

const char* const kAgentHelp =
    R"(usage: lockstep agent SCENARIO --robot NAME --bus URL --run-id ID [options]

Runs the agent of one robot as a process of its own: it loads SCENARIO (the same file the
executor plans), joins run ID on the broker (retained topic lockstep/ID/members/NAME; its last
will says it left), and serves the executor of `lockstep plan|simulate SCENARIO --bus URL
--agents external --run-id ID` until the run ends. It holds only its robot's agent: its spec,
its plan and what it hears. Start one per robot, on any machine that reaches the broker.

options:
  --robot NAME       the robot (required)
  --bus URL          mqtt://[user@]HOST:PORT or mqtts://[user@]HOST:PORT (required)
  --run-id ID        the run to join (required)
  --bus-password-file FILE  the broker password (else LOCKSTEP_BUS_PASSWORD)
  --bus-ca FILE      mqtts: the CA certificate that signed the broker's
  --join-timeout S   give up (exit 1) when no executor takes this agent within S seconds
                     (default: wait for ever)
  --bus-faults SPEC  inject faults into what this agent sends (drop=P,dup=P,delay=MIN-MAXms,
                     seed=S; kill=ROBOT@N / stop=ROBOT@N: robot ROBOT's agent SIGKILLs /
                     SIGSTOPs itself after N requests)
  -h, --help         show this help

Exit status: 0 the run ended, 1 the executor went away, 2 bad input or no broker.
)";

ExitCode runAgent(const std::vector<std::string>& args) {
  BusArgs bus;
  std::string scenario, robot;
  std::vector<Option> options = busOptions(bus, false);
  options.push_back(textOption("--robot", robot));
  double joinTimeout = 0.0;
  options.push_back(numberOption("--join-timeout", 0.1, "seconds (at least 0.1)",
                                 [&joinTimeout](double s) { joinTimeout = s; }));
  const OptionParser parser(kAgentHelp, options, [&scenario](const std::string& arg) {
    if (!scenario.empty())
      return "more than one scenario given ('" + scenario + "' and '" + arg + "')";
    scenario = arg;
    return std::string();
  });
  if (const auto stop = parser.parse(args)) return *stop;
  if (scenario.empty()) return usageError("agent needs a SCENARIO file", kAgentHelp);
  if (robot.empty()) return usageError("agent needs --robot NAME", kAgentHelp);
  if (bus.url.empty()) return usageError("agent needs --bus URL", kAgentHelp);
  if (bus.runId.empty()) return usageError("agent needs --run-id ID", kAgentHelp);
  net::BusSettings settings;
  if (const std::string why = busSettings(bus, settings); !why.empty())
    return usageError(why, kAgentHelp);
  try {
    std::vector<core::Problem> candidates{maps::loadScenario(scenario)};
    bool known = false;
    for (const auto& r : candidates.front().robots) known = known || r.name == robot;
    if (!known) return inputError("no robot '" + robot + "' in " + scenario);
    // The executor may plan the team without robots whose specs cannot hold.
    core::TeamSplit split = core::splitTeam(candidates.front());
    if (split.kept) candidates.push_back(std::move(*split.kept));
    const std::string process =
        "lockstep-" + bus.runId + "-" + robot + "-" + std::to_string(getpid());
    auto client = std::make_unique<net::MqttClient>(settings, process);
    const net::Topics topics(bus.runId);
    client->will(topics.member(robot), net::membershipMessage(bus.runId, robot, process, "left"));
    std::string why;
    if (!client->connect(std::chrono::seconds(10), &why)) return inputError(why);
    net::AgentHostOptions o;
    o.runId = bus.runId;
    o.robot = robot;
    o.process = process;
    if (joinTimeout > 0)
      o.joinTimeout = std::chrono::milliseconds(static_cast<long long>(joinTimeout * 1000));
    if (settings.faults.killRobot == robot) o.dieAfter = settings.faults.killAfter;
    if (settings.faults.stopRobot == robot) o.hangAfter = settings.faults.stopAfter;
    net::AgentHost host(std::move(candidates), std::move(client), o);
    return host.run() == 0 ? ExitCode::Success : ExitCode::Failure;
  } catch (const maps::LoadError& e) {
    return loadFailure(e);
  }
}

}  // namespace lockstep::apps
