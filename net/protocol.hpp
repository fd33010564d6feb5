#pragma once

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

/// The envelope's common start: {"v":1,"run":"<id>","type":"<type>"
std::string envelope(const std::string& runId, const char* type);

}  // namespace lockstep::net
