#include "net/protocol.hpp"

#include "net/json.hpp"
#include "net/wire.hpp"

namespace lockstep::net {

std::string envelope(const std::string& runId, const char* type) {
  return "{\"v\":" + std::to_string(kWireVersion) + ",\"run\":" + jsonQuote(runId) +
         ",\"type\":\"" + type + "\"";
}

}  // namespace lockstep::net
