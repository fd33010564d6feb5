#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

struct mosquitto;
struct mosquitto_message;

namespace lockstep::net {

/// A broker address: mqtt://[user@]HOST:PORT or mqtts://[user@]HOST:PORT (TLS).
struct BusUrl {
  bool tls = false;
  std::string user;  ///< empty: no user name
  std::string host;
  int port = 1883;
};
/// Parses a broker URL; nothing (and `why`) when it is not one. A password in the URL is
/// refused: it would show in the process list.
std::optional<BusUrl> parseBusUrl(std::string_view url, std::string* why);

/// Client-side fault injection on every message a client sends (`--bus-faults`): each is
/// dropped with probability `drop`, else sent twice with probability `dup`, and held back a
/// uniform delay in [delayMinMs, delayMaxMs] first (so messages overtake each other).
struct BusFaults {
  double drop = 0.0;
  double dup = 0.0;
  int delayMinMs = 0;
  int delayMaxMs = 0;
  std::uint64_t seed = 1;
  /// kill=NAME@N: the agent of robot NAME kills itself (SIGKILL) once it has answered N
  /// requests, as a robot's computer that dies mid-run.
  std::string killRobot;
  std::uint64_t killAfter = 0;
  /// stop=NAME@N: the agent of robot NAME stops itself (SIGSTOP) once it has answered N
  /// requests, as a process that hangs with its connection open.
  std::string stopRobot;
  std::uint64_t stopAfter = 0;
  [[nodiscard]] bool any() const { return drop > 0 || dup > 0 || delayMaxMs > 0; }
};
/// Parses "drop=0.05,dup=0.05,delay=0-50ms,seed=S,kill=NAME@N,stop=NAME@N" (any subset); nothing
/// and `why` when bad.
std::optional<BusFaults> parseBusFaults(std::string_view text, std::string* why);

/// How to reach the broker.
struct BusSettings {
  BusUrl url;
  std::string password;  ///< from a file or LOCKSTEP_BUS_PASSWORD; empty: none
  std::string caFile;    ///< mqtts: the CA certificate file
  BusFaults faults;
  std::string passwordFile;  ///< where the password came from, for children (may be empty)
};

/// A message received from the broker.
struct Incoming {
  std::string topic;
  std::string payload;
};

/// Counters of what one client sent (after fault injection: what went to the broker).
struct ClientStats {
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;    ///< payload bytes
  std::uint64_t dropped = 0;  ///< by fault injection
};

/// An MQTT client on libmosquitto: QoS 1 publications, subscriptions renewed on every
/// (re)connection, an optional last will. The network is served on the caller's thread while
/// it waits in poll() (a message costs one wake-up, not a hand-over between threads), and by
/// a keeper thread once a second while the caller computes (keep-alive pings, reconnection).
/// It reconnects by itself when the broker goes away. Received messages queue up for poll().
class MqttClient {
 public:
  MqttClient(BusSettings settings, std::string clientId);
  ~MqttClient();
  MqttClient(const MqttClient&) = delete;
  MqttClient& operator=(const MqttClient&) = delete;

  /// Sets the last will (before connect()): `payload` retained on `topic` when the broker
  /// loses this client without a clean disconnect.
  void will(const std::string& topic, const std::string& payload);
  /// Connects, waiting up to `timeout` for the broker; false and `why` when it fails.
  bool connect(std::chrono::milliseconds timeout, std::string* why);
  /// Subscribes to `pattern` (QoS 1), now and after every reconnection.
  void subscribe(const std::string& pattern);
  /// Unsubscribes from `pattern`, now and for later reconnections.
  void unsubscribe(const std::string& pattern);
  /// Publishes `payload` on `topic` at QoS 1 (through the fault injection unless `reliable`).
  void publish(const std::string& topic, const std::string& payload, bool retain = false,
               bool reliable = false);
  /// The next received message, waiting up to `timeout`; also sends delayed messages now due.
  std::optional<Incoming> poll(std::chrono::milliseconds timeout);
  /// Sends what is still held back and disconnects cleanly (no last will).
  void disconnect();
  [[nodiscard]] const ClientStats& stats() const { return stats_; }

 private:
  static void onConnect(mosquitto* m, void* self, int rc);
  static void onMessage(mosquitto* m, void* self, const mosquitto_message* msg);
  void send(const std::string& topic, const std::string& payload, bool retain);
  void sendDue();
  /// Serves the network for up to `timeout` (or, `untilMessage`, until a message arrives);
  /// `netMutex_` held. Reconnects when the broker is away.
  void serve(std::chrono::milliseconds timeout, bool untilMessage);
  void keep();

  BusSettings settings_;
  std::string clientId_;
  mosquitto* mosq_ = nullptr;
  std::mutex netMutex_;  // one thread at a time in libmosquitto (the caller or the keeper)
  std::mutex mutex_;     // inbox_, connected_, connectResult_, patterns_
  std::deque<Incoming> inbox_;
  std::vector<std::string> patterns_;
  bool connected_ = false;
  int connectResult_ = -1;
  struct Held {
    std::chrono::steady_clock::time_point due;
    std::string topic, payload;
  };
  std::vector<Held> held_;
  std::mt19937_64 rng_;
  ClientStats stats_;
  bool started_ = false;
  bool closing_ = false;  // disconnecting: no reconnection
  std::chrono::steady_clock::time_point lastReconnect_{};
  std::thread keeper_;
  bool stopKeeper_ = false;  // under mutex_
  std::condition_variable keeperWake_;
};

/// Reads the bus password: the first line of `file` when given, else the environment's
/// LOCKSTEP_BUS_PASSWORD, else empty. False and `why` when the file cannot be read.
bool readBusPassword(const std::string& file, std::string& password, std::string* why);

}  // namespace lockstep::net
