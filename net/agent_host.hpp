#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/coord/agent.hpp"
#include "core/model/problem.hpp"
#include "net/json.hpp"
#include "net/mqtt_client.hpp"
#include "net/protocol.hpp"
#include "net/wire.hpp"

namespace lockstep::net {

/// How an agent process behaves.
struct AgentHostOptions {
  std::string runId;
  std::string robot;  ///< the robot's name
  /// Names this process in its membership (its client id): a restarted agent is another.
  std::string process;
  /// A request without its answer is sent again after this long.
  std::chrono::milliseconds retransmit{200};
  std::function<void(const std::string&)> log;  ///< diagnostics (stderr by default)
  /// When not 0: the process kills itself (SIGKILL) once it answered this many requests
  /// (fault injection: a robot whose computer dies mid-run).
  std::uint64_t dieAfter = 0;
  /// When not 0: the process stops itself (SIGSTOP) once it answered this many requests
  /// (fault injection: a process that hangs, its connection open).
  std::uint64_t hangAfter = 0;
  /// How long to wait for the executor to create the agent before giving up (exit 1).
  std::chrono::milliseconds joinTimeout{0};  ///< 0: for ever
};

/// One robot's agent in a process of its own (`lockstep agent`): it joins the run's
/// membership (its last will says it left), waits for the executor to create it, then
/// carries out the executor's requests on a RobotAgent and sends back what the agent said.
/// It holds only its own agent: its spec, its plan, what it has heard.
class AgentHost {
 public:
  /// `candidates`: the problems the scenario can stand for (the whole team, or the team
  /// without robots whose specs cannot hold); the executor's fingerprint picks one.
  AgentHost(std::vector<core::Problem> candidates, std::unique_ptr<MqttClient> client,
            AgentHostOptions options);
  ~AgentHost();

  /// Serves the run until the executor ends it (0) or goes away (1).
  int run();

 private:
  class HostBus final : public core::coord::MessageBus {
   public:
    explicit HostBus(AgentHost& h) : host_(h) {}
    void publish(core::coord::Message m) override { host_.outbox_.push_back(std::move(m)); }
    void flush() override;

   private:
    AgentHost& host_;
  };

  void handle(const Incoming& in);
  void request(const Json& v);
  void settle(const Json& v);
  std::string serve(const Json& v, const std::string& type, const std::string& op);
  std::string callOp(const Json& v, const std::string& op);
  /// Sends nested request `body` to the executor and waits for its answer.
  Json ask(const std::string& type, const std::string& extra);
  std::string takeOutbox();
  std::string report();
  void send(const std::string& payload);
  void publishMembership(const char* state);

  std::vector<core::Problem> candidates_;
  std::unique_ptr<MqttClient> client_;
  AgentHostOptions options_;
  Topics topics_;
  std::optional<core::Problem> problem_;  // the chosen candidate (its map closes regions as told)
  std::unique_ptr<WireNames> names_;
  core::RobotId self_;
  core::coord::AgentConfig config_;
  std::unique_ptr<core::DistanceCache> dist_;
  HostBus bus_;
  std::unique_ptr<core::coord::RobotAgent> agent_;
  std::vector<core::coord::Message> outbox_;
  std::uint64_t maxSeen_ = 0;
  std::uint64_t served_ = 0;
  std::map<std::uint64_t, std::string> answered_;  // recent replies by request sequence number
  std::uint64_t aseq_ = 0;
  std::optional<Json> answer_;  // the executor's answer to the nested request aseq_
  std::optional<AgentReport> lastReport_;
  bool quiet_ = false;  // unsubscribed from the team topic (see AgentReport::quiet)
  bool stop_ = false;
  bool executorGone_ = false;
  bool ended_ = false;  // the executor had ended the run before this agent was created
  RoundTrip roundTrip_{std::chrono::milliseconds(200)};
};

}  // namespace lockstep::net
