#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace lockstep::net {

/// The topics of one run (docs/bus.md), all under lockstep/<run-id>/.
struct Topics {
  std::string root;  ///< "lockstep/<run-id>"

  explicit Topics(const std::string& runId) : root("lockstep/" + runId) {}
  /// The executor's requests to several agents (phase calls, deliveries, the end of the run).
  [[nodiscard]] std::string team() const { return root + "/team"; }
  /// Requests and answers to one agent.
  [[nodiscard]] std::string agent(const std::string& robot) const { return root + "/to/" + robot; }
  /// Everything agents send to the executor.
  [[nodiscard]] std::string executor() const { return root + "/executor"; }
  /// Retained membership of robot `robot`: {"state":"joined"} or {"state":"left"} (its will).
  [[nodiscard]] std::string member(const std::string& robot) const {
    return root + "/members/" + robot;
  }
  [[nodiscard]] std::string members() const { return root + "/members/+"; }
};

/// When to send an unanswered request again: a round-trip estimate from requests answered
/// without a repeat (as TCP does, RFC 6298: smoothed time plus four deviations, at least
/// `floor`), doubled at every repeat up to two seconds.
class RoundTrip {
 public:
  explicit RoundTrip(std::chrono::milliseconds initial,
                     std::chrono::milliseconds floor = std::chrono::milliseconds(25))
      : rto_(std::chrono::duration<double>(initial).count()),
        floor_(std::chrono::duration<double>(floor).count()) {}
  /// How long to wait after the `repeats`-th sending.
  [[nodiscard]] std::chrono::steady_clock::duration timeout(int repeats) const {
    const double t = std::min(rto_ * static_cast<double>(1 << std::min(repeats, 10)), 2.0);
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(t));
  }
  /// A request sent once was answered after `rtt`.
  void sample(std::chrono::steady_clock::duration rtt) {
    const double r = std::chrono::duration<double>(rtt).count();
    if (srtt_ < 0) {
      srtt_ = r;
      var_ = r / 2;
    } else {
      var_ = 0.75 * var_ + 0.25 * std::abs(srtt_ - r);
      srtt_ = 0.875 * srtt_ + 0.125 * r;
    }
    rto_ = std::clamp(srtt_ + 4 * var_, floor_, 2.0);
  }

 private:
  double rto_, floor_;  // seconds
  double srtt_ = -1, var_ = 0;
};

/// The envelope's common start: {"v":1,"run":"<id>","type":"<type>"
std::string envelope(const std::string& runId, const char* type);

/// A membership message: robot `robot`'s agent process `process` (its client id) is in state
/// `state` ("joined", or "left": its last will).
std::string membershipMessage(const std::string& runId, const std::string& robot,
                              const std::string& process, const char* state);

}  // namespace lockstep::net
