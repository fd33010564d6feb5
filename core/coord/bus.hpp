#pragma once

#include <deque>
#include <functional>
#include <ostream>
#include <vector>

#include "core/coord/messages.hpp"

namespace lockstep::core::coord {

/// Receives messages: implemented by robot agents.
class Endpoint {
 public:
  virtual ~Endpoint() = default;
  /// Called for every message addressed to this endpoint or broadcast by someone else.
  virtual void onMessage(const Message& m) = 0;
};

/// How agents talk. A networked bus (e.g. over an MQTT broker) can implement the same
/// interface; `flush` then waits for the messages in flight.
class MessageBus {
 public:
  virtual ~MessageBus() = default;
  /// Sends `m` (broadcast when m.to is invalid). Delivery happens at the next flush.
  virtual void publish(Message m) = 0;
  /// Delivers every pending message, including the ones sent while delivering.
  virtual void flush() = 0;
};

/// The in-process bus: a FIFO queue, delivered in publication order to endpoints in robot
/// order. Deterministic: the same publications give the same deliveries.
class InProcessBus final : public MessageBus {
 public:
  /// `endpoint(robot)` returns the endpoint of a robot, or null when it is not in the team.
  /// `trace`, when set, receives every message.
  InProcessBus(std::function<Endpoint*(RobotId)> endpoint, std::size_t robots,
               std::function<void(const Message&)> trace = {});
  void publish(Message m) override;
  void flush() override;

 private:
  std::function<Endpoint*(RobotId)> endpoint_;
  std::size_t robots_;
  std::function<void(const Message&)> trace_;
  std::deque<Message> queue_;
  bool flushing_ = false;
};

}  // namespace lockstep::core::coord
