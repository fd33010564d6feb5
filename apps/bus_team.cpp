#include "apps/bus_team.hpp"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "net/remote_team.hpp"

extern char** environ;

namespace lockstep::apps {

const char* const kBusOptionsHelp =
    R"(  --bus URL          decentralized: the agents talk through an MQTT broker,
                     mqtt://[user@]HOST:PORT or mqtts://[user@]HOST:PORT (TLS); each robot's
                     agent runs as a process of its own (default: in-process bus)
  --agents MODE      with --bus: spawn (default: one `lockstep agent` child per robot) or
                     external (wait for agents started elsewhere, e.g. on other machines)
  --join-timeout S   with --bus: how long to wait for every agent to join (default 30)
  --reply-timeout S  with --bus: an agent the executor waits for that sends nothing for S
                     seconds is taken as having left, as a killed one (default 60; 0: wait
                     for ever; more than the longest an agent plans in one call)
  --respawn N        with --bus, spawned agents: an agent process that dies or is given up
                     before the run ends is started again, up to N times per robot
                     (default 0); the new process rejoins the team at the start of the next
                     round, where the robot stood when it left
  --run-id ID        with --bus: the run's topics are lockstep/ID/... (default: made up)
  --bus-password-file FILE  the broker password (else LOCKSTEP_BUS_PASSWORD, never a flag)
  --bus-ca FILE      mqtts: the CA certificate that signed the broker's
  --bus-faults SPEC  inject faults into what every client sends, for tests:
                     drop=P,dup=P,delay=MIN-MAXms,seed=S; kill=ROBOT@N: robot ROBOT's
                     agent SIGKILLs itself after answering N requests (a computer that dies);
                     stop=ROBOT@N: it SIGSTOPs itself instead (a process that hangs);
                     kill and stop act on the robot's first process only (not a respawned one)
)";

std::vector<Option> busOptions(BusArgs& a, bool executor) {
  std::vector<Option> o{
      textOption("--bus", a.url),       textOption("--bus-password-file", a.passwordFile),
      textOption("--bus-ca", a.caFile), textOption("--bus-faults", a.faults),
      textOption("--run-id", a.runId),
  };
  if (!executor) return o;
  o.push_back(valueOption("--agents", [&a](const std::string& v) {
    if (v != "spawn" && v != "external") return std::string("--agents needs spawn or external");
    a.external = v == "external";
    a.agentsOption = true;
    return std::string();
  }));
  o.push_back(numberOption("--join-timeout", 0.1, "seconds (at least 0.1)", [&a](double s) {
    a.joinTimeoutS = s;
    a.agentsOption = true;
  }));
  o.push_back(numberOption("--reply-timeout", 0.0, "seconds (0: wait for ever)", [&a](double s) {
    a.replyTimeoutS = s;
    a.agentsOption = true;
  }));
  o.push_back(integerOption("--respawn", 0, 1000, "a count of restarts from 0 to 1000",
                            QuoteValue::Yes, [&a](long long n) {
                              a.respawn = static_cast<int>(n);
                              a.agentsOption = true;
                            }));
  return o;
}

std::string busSettings(const BusArgs& a, net::BusSettings& s) {
  std::string why;
  if (a.url.empty())
    return a.agentsOption || !a.faults.empty() || !a.runId.empty()
               ? "--agents, --join-timeout, --reply-timeout, --respawn, --run-id and "
                 "--bus-faults need --bus"
               : "";
  if (a.external && a.respawn > 0)
    return "--respawn restarts spawned agents: not with --agents external";
  const auto url = net::parseBusUrl(a.url, &why);
  if (!url) return "--bus: " + why;
  s.url = *url;
  if (!a.faults.empty()) {
    const auto f = net::parseBusFaults(a.faults, &why);
    if (!f) return "--bus-faults: " + why;
    s.faults = *f;
  }
  for (const char c : a.runId)
    if (c == '/' || c == '+' || c == '#') return "--run-id may not contain '/', '+' or '#'";
  if (!net::readBusPassword(a.passwordFile, s.password, &why)) return why;
  s.passwordFile = a.passwordFile;
  s.caFile = a.caFile;
  return {};
}

namespace {

pid_t spawnAgent(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& s : args) argv.push_back(const_cast<char*>(s.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start an agent process");
  return pid;
}

// `spec` without its kill= and stop= entries (they act on a robot's first process only).
std::string withoutProcessFaults(const std::string& spec) {
  std::string out, item;
  std::istringstream in(spec);
  while (std::getline(in, item, ','))
    if (!item.starts_with("kill=") && !item.starts_with("stop="))
      out += (out.empty() ? "" : ",") + item;
  return out;
}

// The agent processes a run started (per robot, the latest), and how to start one again.
struct Children {
  std::vector<std::vector<std::string>> args;  // per robot: its command line
  std::vector<pid_t> pids;                     // per robot: its latest process
  std::vector<int> restartsLeft;               // per robot (--respawn)

  // Robot r's agent left the team: its process is ended (it may only hang) and, while
  // restarts are left, a new one started without the fault injection of its first.
  bool restart(std::size_t r) {
    if (r >= pids.size() || restartsLeft[r] <= 0) return false;
    --restartsLeft[r];
    kill(pids[r], SIGKILL);
    waitpid(pids[r], nullptr, 0);
    std::vector<std::string> again = args[r];
    const auto f = std::find(again.begin(), again.end(), "--bus-faults");
    if (f != again.end() && std::next(f) != again.end()) {
      const std::string rest = withoutProcessFaults(*std::next(f));
      if (rest.empty())
        again.erase(f, f + 2);
      else
        *std::next(f) = rest;
    }
    pids[r] = spawnAgent(again);
    return true;
  }
};

// The team of one run plus the agent processes it started.
class BusTeam final : public core::coord::Team {
 public:
  BusTeam(std::unique_ptr<net::RemoteTeam> team, std::shared_ptr<Children> children,
          std::string url)
      : team_(std::move(team)), children_(std::move(children)), url_(std::move(url)) {}
  ~BusTeam() override {
    team_->finish();
    reap();
    const net::TeamTraffic& t = team_->traffic();
    const std::uint64_t messages = t.sent + t.received;
    const std::uint64_t bytes = t.sentBytes + t.receivedBytes;
    std::fprintf(
        stderr,
        "bus: %s, %zu agents as processes; %llu messages (executor sent %llu, "
        "received %llu), %llu bytes (%.0f per message), %llu committed events (%.1f "
        "messages each), %llu sent again, %llu ignored\n",
        url_.c_str(), agents_, static_cast<unsigned long long>(messages),
        static_cast<unsigned long long>(t.sent), static_cast<unsigned long long>(t.received),
        static_cast<unsigned long long>(bytes),
        messages ? static_cast<double>(bytes) / static_cast<double>(messages) : 0.0,
        static_cast<unsigned long long>(t.transitions),
        t.transitions ? static_cast<double>(messages) / static_cast<double>(t.transitions) : 0.0,
        static_cast<unsigned long long>(t.retransmitted),
        static_cast<unsigned long long>(t.ignored));
  }
  core::coord::MessageBus& bus() override { return team_->bus(); }
  void add(core::RobotId r, const core::TeamState& world) override { team_->add(r, world); }
  void remove(core::RobotId r) override { team_->remove(r); }
  core::coord::AgentLink* agent(core::RobotId r) override { return team_->agent(r); }
  void each(core::coord::Phase phase, const std::vector<core::RobotId>& robots, std::uint32_t epoch,
            const std::vector<core::RobotId>& members) override {
    team_->each(phase, robots, epoch, members);
  }
  void closed(core::RegionId b) override { team_->closed(b); }
  std::vector<core::RobotId> returning() override { return team_->returning(); }
  std::size_t agents_ = 0;

 private:
  void reap() {
    // A hung agent (stopped, say) does not exit by itself.
    const std::vector<pid_t>& pids = children_->pids;
    for (std::size_t r = 0; r < pids.size(); ++r)
      if (team_->hung(core::RobotId::fromIndex(r))) kill(pids[r], SIGKILL);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    for (pid_t pid : pids) {
      int status = 0;
      while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() >= until) {
          kill(pid, SIGKILL);
          waitpid(pid, &status, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    }
  }

  std::unique_ptr<net::RemoteTeam> team_;
  std::shared_ptr<Children> children_;
  std::string url_;
};

std::string madeUpRunId() {
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return "run-" + std::to_string(getpid()) + "-" +
         std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now).count() %
                        100000000);
}

}  // namespace

core::coord::TeamFactory busTeamFactory(const BusArgs& a, const net::BusSettings& settings,
                                        const std::string& scenario) {
  auto runs = std::make_shared<int>(0);
  const std::string baseRun = a.runId.empty() ? madeUpRunId() : a.runId;
  return [a, settings, scenario, runs, baseRun](
             const core::Problem& problem, const core::coord::AgentConfig& config,
             std::function<void(const core::coord::Message&)> trace)
             -> std::unique_ptr<core::coord::Team> {
    // A second run in the same command (simulate's fall-back plan) gets topics of its own.
    const std::string runId = ++*runs == 1 ? baseRun : baseRun + "-" + std::to_string(*runs);
    auto client = std::make_unique<net::MqttClient>(
        settings, "lockstep-" + runId + "-executor-" + std::to_string(getpid()));
    const net::Topics topics(runId);
    client->will(topics.member("executor"),
                 net::envelope(runId, "member") + ",\"robot\":\"executor\",\"state\":\"left\"}");
    std::string why;
    if (!client->connect(std::chrono::seconds(10), &why)) throw std::runtime_error(why);
    net::RemoteTeamOptions options;
    options.runId = runId;
    options.replyTimeout =
        std::chrono::milliseconds(static_cast<long long>(a.replyTimeoutS * 1000));
    const auto timeout = std::chrono::milliseconds(static_cast<long long>(a.joinTimeoutS * 1000));
    auto children = std::make_shared<Children>();
    if (a.respawn > 0) {
      options.restart = [children](core::RobotId r) { return children->restart(r.index()); };
      options.rejoinTimeout = timeout;
    }
    auto team = std::make_unique<net::RemoteTeam>(problem, config, std::move(trace),
                                                  std::move(client), options);
    if (!a.external || *runs > 1) {
      for (const auto& robot : problem.robots) {
        std::vector<std::string> args{"lockstep", "agent", scenario,   "--robot", robot.name,
                                      "--bus",    a.url,   "--run-id", runId};
        if (!a.passwordFile.empty())
          args.insert(args.end(), {"--bus-password-file", a.passwordFile});
        if (!a.caFile.empty()) args.insert(args.end(), {"--bus-ca", a.caFile});
        if (!a.faults.empty()) args.insert(args.end(), {"--bus-faults", a.faults});
        children->pids.push_back(spawnAgent(args));
        children->args.push_back(std::move(args));
        children->restartsLeft.push_back(a.respawn);
      }
    } else {
      std::fprintf(stderr,
                   "bus: run %s waits up to %g s for %zu agents (lockstep agent %s "
                   "--robot NAME --bus %s --run-id %s)\n",
                   runId.c_str(), a.joinTimeoutS, problem.robots.size(), scenario.c_str(),
                   a.url.c_str(), runId.c_str());
    }
    if (!team->awaitMembers(timeout, &why)) {
      for (pid_t pid : children->pids) kill(pid, SIGKILL);
      for (pid_t pid : children->pids) waitpid(pid, nullptr, 0);
      throw std::runtime_error(why + " within " + std::to_string(a.joinTimeoutS) + " s");
    }
    auto out = std::make_unique<BusTeam>(std::move(team), std::move(children), a.url);
    out->agents_ = problem.robots.size();
    return out;
  };
}

}  // namespace lockstep::apps
