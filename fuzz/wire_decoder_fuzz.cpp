// Fuzzes the bus' message decoder (net/wire.hpp) on the problem of example-2: any input must
// parse or be refused, never crash; a message that decodes reads back as itself once written.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "maps/scenario_loader.hpp"
#include "net/json.hpp"
#include "net/wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lockstep;
  static const core::Problem problem =
      maps::loadScenario(std::string(LOCKSTEP_SOURCE_DIR) + "/maps/library/example-2.yaml");
  static const net::WireNames names(problem);
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto v = net::Json::parse(text);
  if (!v) return 0;
  std::string why;
  if (const auto m = net::decodeMessage(names, *v, &why)) {
    const std::string once = net::encodeMessage(names, *m);
    const auto again = net::Json::parse(once);
    if (!again) std::abort();
    const auto back = net::decodeMessage(names, *again, &why);
    if (!back || net::encodeMessage(names, *back) != once) std::abort();
  }
  (void)net::decodeEvent(names, *v);
  (void)net::decodeState(names, *v);
  (void)net::decodeReport(names, *v);
  (void)net::decodeConfig(*v);
  if (const net::Json* messages = v->find("messages"))
    for (const net::Json& item : messages->items()) (void)net::decodeMessage(names, item, &why);
  return 0;
}
