#include "net/mqtt_client.hpp"

#include <mosquitto.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <thread>

namespace lockstep::net {

namespace {

std::once_flag libInit;

std::optional<double> fraction(std::string_view s) {
  double d = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), d);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || d < 0.0 || d > 1.0)
    return std::nullopt;
  return d;
}

std::optional<long long> whole(std::string_view s) {
  long long v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v < 0) return std::nullopt;
  return v;
}

}  // namespace

std::optional<BusUrl> parseBusUrl(std::string_view url, std::string* why) {
  BusUrl u;
  auto bad = [why](std::string what) -> std::optional<BusUrl> {
    if (why) *why = std::move(what);
    return std::nullopt;
  };
  std::string_view rest;
  if (url.starts_with("mqtt://")) {
    rest = url.substr(7);
  } else if (url.starts_with("mqtts://")) {
    rest = url.substr(8);
    u.tls = true;
    u.port = 8883;
  } else {
    return bad("a bus URL starts with mqtt:// or mqtts://");
  }
  if (const auto at = rest.rfind('@'); at != std::string_view::npos) {
    u.user = std::string(rest.substr(0, at));
    if (u.user.find(':') != std::string::npos)
      return bad("no password in the bus URL (use --bus-password-file or LOCKSTEP_BUS_PASSWORD)");
    if (u.user.empty()) return bad("empty user name in the bus URL");
    rest = rest.substr(at + 1);
  }
  if (!rest.empty() && rest.back() == '/') rest.remove_suffix(1);
  const auto colon = rest.rfind(':');
  if (colon != std::string_view::npos) {
    const auto port = whole(rest.substr(colon + 1));
    if (!port || *port < 1 || *port > 65535) return bad("bad port in the bus URL");
    u.port = static_cast<int>(*port);
    rest = rest.substr(0, colon);
  }
  if (rest.empty()) return bad("no host in the bus URL");
  u.host = std::string(rest);
  return u;
}

std::optional<BusFaults> parseBusFaults(std::string_view text, std::string* why) {
  BusFaults f;
  auto bad = [why](std::string what) -> std::optional<BusFaults> {
    if (why) *why = std::move(what);
    return std::nullopt;
  };
  while (!text.empty()) {
    const auto comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
    const auto eq = item.find('=');
    if (eq == std::string_view::npos)
      return bad("expected KEY=VALUE, not '" + std::string(item) + "'");
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    if (key == "drop" || key == "dup") {
      const auto p = fraction(value);
      if (!p) return bad(std::string(key) + " needs a probability in [0, 1]");
      (key == "drop" ? f.drop : f.dup) = *p;
    } else if (key == "delay") {
      std::string_view v = value;
      if (v.ends_with("ms")) v.remove_suffix(2);
      const auto dash = v.find('-');
      const auto lo = whole(v.substr(0, dash));
      const auto hi = dash == std::string_view::npos ? lo : whole(v.substr(dash + 1));
      if (!lo || !hi || *lo > *hi || *hi > 60000) return bad("delay needs MIN-MAXms (e.g. 0-50ms)");
      f.delayMinMs = static_cast<int>(*lo);
      f.delayMaxMs = static_cast<int>(*hi);
    } else if (key == "seed") {
      const auto s = whole(value);
      if (!s) return bad("seed needs a whole number");
      f.seed = static_cast<std::uint64_t>(*s);
    } else if (key == "kill" || key == "stop") {
      const auto at = value.rfind('@');
      const auto n = at == std::string_view::npos ? std::nullopt : whole(value.substr(at + 1));
      if (!n || *n == 0 || at == 0)
        return bad(std::string(key) + " needs ROBOT@N (N requests answered)");
      (key == "kill" ? f.killRobot : f.stopRobot) = std::string(value.substr(0, at));
      (key == "kill" ? f.killAfter : f.stopAfter) = static_cast<std::uint64_t>(*n);
    } else {
      return bad("unknown fault '" + std::string(key) + "' (drop, dup, delay, seed, kill, stop)");
    }
  }
  return f;
}

bool readBusPassword(const std::string& file, std::string& password, std::string* why) {
  if (!file.empty()) {
    std::ifstream in(file);
    if (!in) {
      if (why) *why = "cannot read the bus password file '" + file + "'";
      return false;
    }
    std::getline(in, password);
    if (!password.empty() && password.back() == '\r') password.pop_back();
    return true;
  }
  if (const char* env = std::getenv("LOCKSTEP_BUS_PASSWORD")) password = env;
  return true;
}

MqttClient::MqttClient(BusSettings settings, std::string clientId)
    : settings_(std::move(settings)), clientId_(std::move(clientId)) {
  std::call_once(libInit, [] { mosquitto_lib_init(); });
  // Each client draws its own faults: the seed and the client's name decide them.
  std::uint64_t h = settings_.faults.seed;
  for (const char c : clientId_) h = h * 1099511628211ull ^ static_cast<unsigned char>(c);
  rng_.seed(h);
  mosq_ = mosquitto_new(clientId_.c_str(), true, this);
  if (mosq_ == nullptr) return;
  mosquitto_int_option(mosq_, MOSQ_OPT_PROTOCOL_VERSION, MQTT_PROTOCOL_V311);
  mosquitto_int_option(mosq_, MOSQ_OPT_TCP_NODELAY, 1);  // small messages, sent at once
  mosquitto_connect_callback_set(mosq_, &MqttClient::onConnect);
  mosquitto_message_callback_set(mosq_, &MqttClient::onMessage);
  mosquitto_max_inflight_messages_set(mosq_, 0);
  if (!settings_.url.user.empty())
    mosquitto_username_pw_set(mosq_, settings_.url.user.c_str(),
                              settings_.password.empty() ? nullptr : settings_.password.c_str());
  if (settings_.url.tls)
    mosquitto_tls_set(mosq_, settings_.caFile.empty() ? nullptr : settings_.caFile.c_str(),
                      settings_.caFile.empty() ? "/etc/ssl/certs" : nullptr, nullptr, nullptr,
                      nullptr);
}

MqttClient::~MqttClient() {
  if (mosq_ == nullptr) return;
  {
    std::lock_guard lock(mutex_);
    stopKeeper_ = true;
  }
  keeperWake_.notify_all();
  if (keeper_.joinable()) keeper_.join();
  if (started_) mosquitto_disconnect(mosq_);
  mosquitto_destroy(mosq_);
}

void MqttClient::will(const std::string& topic, const std::string& payload) {
  if (mosq_)
    mosquitto_will_set(mosq_, topic.c_str(), static_cast<int>(payload.size()), payload.data(), 1,
                       true);
}

bool MqttClient::connect(std::chrono::milliseconds timeout, std::string* why) {
  if (mosq_ == nullptr) {
    if (why) *why = "cannot create an MQTT client";
    return false;
  }
  const auto until = std::chrono::steady_clock::now() + timeout;
  int rc = MOSQ_ERR_UNKNOWN;
  int error = 0;
  {
    std::lock_guard net(netMutex_);
    // A refused TCP connection (no broker yet) is tried again until the timeout.
    for (;;) {
      errno = 0;
      rc = mosquitto_connect(mosq_, settings_.url.host.c_str(), settings_.url.port, 10);
      error = errno;
      if (rc != MOSQ_ERR_ERRNO || error != ECONNREFUSED ||
          std::chrono::steady_clock::now() >= until)
        break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    lastReconnect_ = std::chrono::steady_clock::now();
  }
  const std::string at = settings_.url.host + ":" + std::to_string(settings_.url.port);
  auto failed = [&] {
    return "no connection to the broker at " + at + ": " +
           (rc == MOSQ_ERR_ERRNO ? std::strerror(error) : mosquitto_strerror(rc)) +
           (settings_.url.tls ? " (mqtts: does the broker speak TLS there, and did the CA of "
                                "--bus-ca sign its certificate?)"
                              : "");
  };
  if (rc != MOSQ_ERR_SUCCESS) {
    if (why)
      *why =
          rc == MOSQ_ERR_ERRNO && error == ECONNREFUSED ? "no broker answered at " + at : failed();
    return false;
  }
  started_ = true;
  auto done = [this] {
    std::lock_guard lock(mutex_);
    return connected_ || connectResult_ > 0;
  };
  // The handshake (TLS, then CONNACK): a failure here is not the broker being away.
  while (!done() && std::chrono::steady_clock::now() < until && rc == MOSQ_ERR_SUCCESS) {
    std::lock_guard net(netMutex_);
    errno = 0;
    rc = mosquitto_loop(mosq_, 50, 1);
    error = errno;
  }
  if (done()) keeper_ = std::thread([this] { keep(); });
  std::lock_guard lock(mutex_);
  if (!connected_) {
    if (why)
      *why = connectResult_ > 0 ? std::string("the broker refused the connection: ") +
                                      mosquitto_connack_string(connectResult_)
             : rc != MOSQ_ERR_SUCCESS ? failed()
                                      : "no broker answered at " + at;
    return false;
  }
  return true;
}

void MqttClient::serve(std::chrono::milliseconds timeout, bool untilMessage) {
  if (untilMessage) {
    std::lock_guard lock(mutex_);
    if (!inbox_.empty()) return;  // the keeper took one in meanwhile
  }
  const int rc = mosquitto_loop(mosq_, static_cast<int>(timeout.count()), 1);
  if (rc == MOSQ_ERR_SUCCESS || closing_) return;
  // The broker is away: try again every second (it keeps the last will, QoS 1 messages wait in
  // libmosquitto's queue and go out once connected).
  const auto now = std::chrono::steady_clock::now();
  if (now - lastReconnect_ >= std::chrono::seconds(1)) {
    lastReconnect_ = now;
    if (mosquitto_reconnect(mosq_) == MOSQ_ERR_SUCCESS) return;
  }
  std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(100)));
}

void MqttClient::keep() {
  std::unique_lock lock(mutex_);
  while (!stopKeeper_) {
    keeperWake_.wait_for(lock, std::chrono::seconds(1));
    if (stopKeeper_) break;
    lock.unlock();
    // Only while the caller is busy elsewhere (it serves the network itself while it waits).
    if (std::unique_lock net(netMutex_, std::try_to_lock); net.owns_lock() && started_)
      serve(std::chrono::milliseconds(0), false);
    lock.lock();
  }
}

void MqttClient::onConnect(mosquitto* m, void* self, int rc) {
  auto* c = static_cast<MqttClient*>(self);
  std::vector<std::string> patterns;
  {
    std::lock_guard lock(c->mutex_);
    c->connectResult_ = rc;
    c->connected_ = rc == 0 || c->connected_;
    patterns = c->patterns_;
  }
  if (rc == 0)
    for (const std::string& p : patterns) mosquitto_subscribe(m, nullptr, p.c_str(), 1);
}

void MqttClient::onMessage(mosquitto*, void* self, const mosquitto_message* msg) {
  auto* c = static_cast<MqttClient*>(self);
  Incoming in;
  in.topic = msg->topic ? msg->topic : "";
  if (msg->payloadlen > 0)
    in.payload.assign(static_cast<const char*>(msg->payload),
                      static_cast<std::size_t>(msg->payloadlen));
  {
    std::lock_guard lock(c->mutex_);
    c->inbox_.push_back(std::move(in));
  }
}

void MqttClient::subscribe(const std::string& pattern) {
  std::lock_guard net(netMutex_);
  bool now = false;
  {
    std::lock_guard lock(mutex_);
    patterns_.push_back(pattern);
    now = connected_;
  }
  if (now) mosquitto_subscribe(mosq_, nullptr, pattern.c_str(), 1);
}

void MqttClient::unsubscribe(const std::string& pattern) {
  std::lock_guard net(netMutex_);
  bool now = false;
  {
    std::lock_guard lock(mutex_);
    std::erase(patterns_, pattern);
    now = connected_;
  }
  if (now) mosquitto_unsubscribe(mosq_, nullptr, pattern.c_str());
}

void MqttClient::send(const std::string& topic, const std::string& payload, bool retain) {
  ++stats_.messages;
  stats_.bytes += payload.size();
  // Sent while the broker is away, a QoS 1 message waits in libmosquitto's queue.
  std::lock_guard net(netMutex_);
  mosquitto_publish(mosq_, nullptr, topic.c_str(), static_cast<int>(payload.size()), payload.data(),
                    1, retain);
}

void MqttClient::publish(const std::string& topic, const std::string& payload, bool retain,
                         bool reliable) {
  const BusFaults& f = settings_.faults;
  if (reliable || !f.any()) {
    send(topic, payload, retain);
    return;
  }
  std::uniform_real_distribution<double> u(0.0, 1.0);
  if (u(rng_) < f.drop) {
    ++stats_.dropped;
    return;
  }
  const int copies = u(rng_) < f.dup ? 2 : 1;
  for (int k = 0; k < copies; ++k) {
    std::uniform_int_distribution<int> d(f.delayMinMs, f.delayMaxMs);
    const int ms = f.delayMaxMs > 0 ? d(rng_) : 0;
    if (ms == 0) {
      send(topic, payload, retain);
      continue;
    }
    held_.push_back(
        {std::chrono::steady_clock::now() + std::chrono::milliseconds(ms), topic, payload});
  }
}

void MqttClient::sendDue() {
  const auto now = std::chrono::steady_clock::now();
  std::stable_sort(held_.begin(), held_.end(),
                   [](const Held& a, const Held& b) { return a.due < b.due; });
  std::size_t k = 0;
  while (k < held_.size() && held_[k].due <= now) {
    send(held_[k].topic, held_[k].payload, false);
    ++k;
  }
  held_.erase(held_.begin(), held_.begin() + static_cast<std::ptrdiff_t>(k));
}

std::optional<Incoming> MqttClient::poll(std::chrono::milliseconds timeout) {
  sendDue();
  auto until = std::chrono::steady_clock::now() + timeout;
  if (!held_.empty()) until = std::min(until, held_.front().due);
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (!inbox_.empty()) {
        Incoming in = std::move(inbox_.front());
        inbox_.pop_front();
        return in;
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= until || !started_) return std::nullopt;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - now);
    std::lock_guard net(netMutex_);
    serve(std::clamp(left, std::chrono::milliseconds(1), std::chrono::milliseconds(1000)), true);
  }
}

void MqttClient::disconnect() {
  for (const Held& h : held_) send(h.topic, h.payload, false);
  held_.clear();
  if (!started_) return;
  std::lock_guard net(netMutex_);
  // Let the queue drain (QoS 1 acknowledgements) before the clean disconnect.
  const auto ms = [](int n) { return std::chrono::milliseconds(n); };
  for (int k = 0; k < 50 && mosquitto_want_write(mosq_); ++k) serve(ms(10), false);
  const auto until = std::chrono::steady_clock::now() + ms(20);
  while (std::chrono::steady_clock::now() < until) serve(ms(5), false);
  closing_ = true;
  mosquitto_disconnect(mosq_);
  for (int k = 0; k < 10 && mosquitto_want_write(mosq_); ++k) serve(ms(5), false);
  started_ = false;
}

}  // namespace lockstep::net
