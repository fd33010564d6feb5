#include "net/protocol.hpp"

#include "net/json.hpp"
#include "net/wire.hpp"

namespace lockstep::net {

std::string envelope(const std::string& runId, const char* type) {
  return "{\"v\":" + std::to_string(kWireVersion) + ",\"run\":" + jsonQuote(runId) +
         ",\"type\":\"" + type + "\"";
}

std::string membershipMessage(const std::string& runId, const std::string& robot,
                              const std::string& process, const char* state) {
  return envelope(runId, "member") + ",\"robot\":" + jsonQuote(robot) +
         ",\"agent\":" + jsonQuote(process) + ",\"state\":\"" + state + "\"}";
}

}  // namespace lockstep::net
