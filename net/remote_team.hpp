#pragma once

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/coord/team.hpp"
#include "net/json.hpp"
#include "net/mqtt_client.hpp"
#include "net/protocol.hpp"
#include "net/wire.hpp"

namespace lockstep::net {

/// What the executor's side of a run sent and received through the broker.
struct TeamTraffic {
  std::uint64_t sent = 0, sentBytes = 0;          ///< the executor's publications
  std::uint64_t received = 0, receivedBytes = 0;  ///< what reached it from agents
  std::uint64_t retransmitted = 0;                ///< requests sent again (no answer in time)
  std::uint64_t ignored = 0;                      ///< malformed, unknown or stale messages
  std::uint64_t transitions = 0;  ///< synchronized transitions on the bus (committed events)
};

/// How the executor's side behaves.
struct RemoteTeamOptions {
  std::string runId;
  /// A request without its answer is sent again after this long at first (lost messages);
  /// then after the measured round trip (see RoundTrip).
  std::chrono::milliseconds retransmit{200};
  /// An agent that the executor waits for and that sends nothing for this long is taken as
  /// having left, as if its last will had come (a hung process keeps its connection); 0: wait
  /// for ever. It must exceed the longest an agent computes in one call (planning).
  std::chrono::milliseconds replyTimeout{60000};
  /// Receives one line per message it ignores and per agent that leaves or joins again
  /// (stderr by default).
  std::function<void(const std::string&)> log;
  /// When set: called once for each robot whose agent is taken as having left (its last will,
  /// or no answer); true when it started a new agent process for the robot, which the team
  /// then waits for at the start of the next round, up to `rejoinTimeout` (see returning()).
  std::function<bool(core::RobotId)> restart;
  std::chrono::milliseconds rejoinTimeout{30000};
};

class RemoteAgent;

/// The executor's side of a team whose agents run in other processes (`lockstep agent`),
/// reached through an MQTT broker. The agents' messages all pass here and are delivered in
/// the in-process bus' order: each flush delivers the pending messages to every receiver at
/// once and takes their answers in a canonical order (per message, receivers in robot
/// order), so the run is the same as in-process whatever the order of arrival. Every request
/// carries a sequence number, is sent again until answered, and is carried out once; an
/// agent whose last will says it left counts as failed from then on (the executor retires it
/// as it does a robot whose spec can no longer hold).
class RemoteTeam final : public core::coord::Team {
 public:
  /// `problem` and `config` outlive the team; `client` is connected.
  RemoteTeam(const core::Problem& problem, const core::coord::AgentConfig& config,
             std::function<void(const core::coord::Message&)> trace,
             std::unique_ptr<MqttClient> client, RemoteTeamOptions options);
  ~RemoteTeam() override;

  /// Waits until every robot of the problem has announced itself on its membership topic;
  /// false and the robots missing in `why` after `timeout`.
  bool awaitMembers(std::chrono::milliseconds timeout, std::string* why);

  core::coord::MessageBus& bus() override { return bus_; }
  void add(core::RobotId r, const core::TeamState& world) override;
  void remove(core::RobotId r) override;
  core::coord::AgentLink* agent(core::RobotId r) override;
  void each(core::coord::Phase phase, const std::vector<core::RobotId>& robots, std::uint32_t epoch,
            const std::vector<core::RobotId>& members) override;
  void closed(core::RegionId b) override;
  /// Robots whose agent process left the run (its last will, or no answer) and for which a
  /// new agent process has joined since (a membership of another process); first waits for
  /// the ones restarted by RemoteTeamOptions::restart. The next add() takes the new process.
  std::vector<core::RobotId> returning() override;

  /// Tells the agents the run is over (they disconnect and exit).
  void finish();
  [[nodiscard]] const TeamTraffic& traffic() const { return traffic_; }
  /// Whether robot `r`'s agent was given up for not answering (its process may still live).
  [[nodiscard]] bool hung(core::RobotId r) const { return hung_.at(r.index()) != 0; }

 private:
  friend class RemoteAgent;
  class RoutingBus final : public core::coord::MessageBus {
   public:
    explicit RoutingBus(RemoteTeam& t) : team_(t) {}
    void publish(core::coord::Message m) override;
    void flush() override;

   private:
    RemoteTeam& team_;
  };

  struct Exchange {
    std::uint64_t seq = 0;
    std::set<core::RobotId> missing;
    std::map<core::RobotId, Json> replies;
  };

  /// Sends request `body` (an envelope without its end) to `robots` and waits for each
  /// one's reply (or its leaving); retransmits the request meanwhile. `topic` empty: to
  /// each robot's own topic.
  std::map<core::RobotId, Json> exchange(const std::string& topic, std::string body,
                                         const std::vector<core::RobotId>& robots);
  /// One call on one agent; its outputs are published; returns its reply (null if it left).
  Json call(core::RobotId r, const std::string& op, const std::string& args = {});
  void handle(const Incoming& in);
  void handleMember(const std::string& robot, const std::string& payload);
  void handleNested(core::RobotId from, const Json& v, const std::string& type);
  void publishOutputs(core::RobotId from, const Json* out);
  void takeReply(core::RobotId from, const Json& reply);
  void markGone(core::RobotId r, const std::string& why);
  /// Gives up the robots of `ex` that have sent nothing for the reply timeout.
  void giveUpSilent(const Exchange& ex);
  void flushQueue();
  /// Holds `batch` back for quiet robots `held`; delivers what is held once it is much.
  void holdBack(const std::vector<core::coord::Message>& batch,
                const std::vector<core::RobotId>& held);
  /// Delivers the transitions held back for quiet robots `robots` (see AgentReport::quiet).
  void catchUp(const std::vector<core::RobotId>& robots);
  void ignore(const std::string& why);
  void send(const std::string& topic, const std::string& payload);
  std::string robotList(const std::vector<core::RobotId>& robots) const;
  [[nodiscard]] bool alive(core::RobotId r) const;

  const core::Problem& problem_;
  const core::coord::AgentConfig& config_;
  std::function<void(const core::coord::Message&)> trace_;
  std::unique_ptr<MqttClient> client_;
  RemoteTeamOptions options_;
  Topics topics_;
  WireNames names_;
  RoutingBus bus_;
  std::vector<std::unique_ptr<RemoteAgent>> agents_;
  std::vector<std::uint8_t> joined_;  // per robot: its membership says it is there
  std::vector<std::uint8_t> hung_;    // per robot: given up for not answering
  // Per robot: the agent process (its client id, as its membership names it) that add() took
  // last, the one that joined last, whether its process left the team while in it, and
  // whether a new process was started for it that has not joined yet.
  std::vector<std::string> current_, latest_;
  std::vector<std::uint8_t> left_, expected_;
  // Per robot: since when the executor waits for it (its last message, or the last request
  // or answer sent to it).
  std::vector<std::chrono::steady_clock::time_point> waitingSince_;
  std::deque<core::coord::Message> queue_;
  // Transitions held back for quiet robots, and per robot the first one it has not heard
  // (npos: none held back).
  std::vector<core::coord::Message> late_;
  std::vector<std::size_t> lateFrom_;
  bool catchingUp_ = false;
  bool flushing_ = false;
  std::uint64_t seq_ = 0;
  std::vector<Exchange*> open_;              // exchanges waiting for replies, innermost last
  const core::coord::ActFn* act_ = nullptr;  // during a step
  // Per robot: the last nested request (act, flush) carried out, its answer, and whether it
  // is still being carried out.
  struct Nested {
    std::uint64_t last = 0;
    std::string answer;
    bool busy = false;
  };
  std::vector<Nested> nested_;
  std::vector<std::optional<core::Event>> unannounced_;  // committed, not yet heard of
  TeamTraffic traffic_;
  RoundTrip roundTrip_{std::chrono::milliseconds(200)};
  bool finished_ = false;
};

}  // namespace lockstep::net
