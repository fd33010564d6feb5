// The `lockstep` command line. See `lockstep --help` and docs/cli.md.
#include <array>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "apps/bus_team.hpp"
#include "apps/commands.hpp"
#include "apps/options.hpp"
#include "core/base/suggest.hpp"

namespace {

using namespace lockstep::apps;

constexpr const char* kMainHelp =
    R"(lockstep — multi-robot pick-up and delivery under LTL specifications (co-safe, or full LTL
as lasso plans)

usage: lockstep <command> [options]

commands:
  plan SCENARIO         plan a synchronized run of the team (discrete layer only)
  map info|show FILE    describe a map, or draw it to a PNG
  generate --map FILE   write a random scenario (--robots N --objects K [--mix] --seed S)
  import-kiva MAP TASKS turn MAPD benchmark tasks into a scenario
  simulate SCENARIO     plan, then carry the plan out with Box2D bodies (events, trajectory)
  render SCENARIO       plan and render the run: PNG frames, MP4 (--video), figures
  check PATH...         run regression scenarios (their expect: blocks), --junit FILE
  agent SCENARIO        one robot's agent as a process, for plan/simulate --bus URL
  help [COMMAND]        show help for a command

options:
  -h, --help        show this help
  --version         print the version

Exit status: 0 every spec satisfied, 1 no satisfying run found, 2 bad input.
See docs/ for the scenario format and the planners.
)";

struct Command {
  std::string_view name;
  ExitCode (*run)(const std::vector<std::string>& args);
  std::string_view help;
};

const std::array<Command, 8>& commands() {
  static const std::array<Command, 8> table{{
      {"plan", runPlan, planHelp()},
      {"map", runMap, kMapHelp},
      {"generate", runGenerate, kGenerateHelp},
      {"import-kiva", runImportKiva, kImportKivaHelp},
      {"simulate", runSimulate, simulateHelp()},
      {"render", runRender, kRenderHelp},
      {"check", runCheck, kCheckHelp},
      {"agent", runAgent, kAgentHelp},
  }};
  return table;
}

const Command* findCommand(std::string_view name) {
  for (const Command& c : commands())
    if (c.name == name) return &c;
  return nullptr;
}

// Exit 2 with "unknown command 'NAME'", the closest command when one is close, and a hint.
ExitCode unknownCommand(const std::string& name) {
  lockstep::core::NameSuggestion suggestion(name);
  for (const Command& c : commands()) suggestion.consider(c.name);
  for (const char* other : {"help", "--help", "--version"}) suggestion.consider(other);
  std::string msg = "unknown command '" + name + "'";
  if (suggestion.best()) msg += "; did you mean " + *suggestion.best() + "?";
  return usageError(msg, kMainHelp);
}

ExitCode runMain(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::cerr << kMainHelp;
    return ExitCode::BadInput;
  }
  const std::string& cmd = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (cmd == "-h" || cmd == "--help") {
    std::cout << kMainHelp;
    return ExitCode::Success;
  }
  if (cmd == "--version") {
    std::cout << "lockstep 0.1.0\n";
    return ExitCode::Success;
  }
  if (cmd == "help") {
    if (rest.empty() || rest[0] == "help") {
      std::cout << kMainHelp;
      return ExitCode::Success;
    }
    const Command* c = findCommand(rest[0]);
    if (!c) return unknownCommand(rest[0]);
    std::cout << c->help;
    return ExitCode::Success;
  }
  if (const Command* c = findCommand(cmd)) return c->run(rest);
  return unknownCommand(cmd);
}

}  // namespace

int main(int argc, char** argv) {
  return exitStatus(runMain(std::vector<std::string>(argv + 1, argv + argc)));
}
