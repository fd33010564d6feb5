#include "core/search/action_order.hpp"

namespace lockstep::core::search {

std::vector<unsigned> ActionOrder::contextBits(std::size_t movers, std::size_t objects) {
  return {bitsFor(2 * movers + 1), bitsFor(1 + movers + objects)};
}

ActionOrder::ActionOrder(const TaskTables& tables, std::size_t objects, Field actor,
                         Field footprint)
    : on_(true),
      movers_(static_cast<std::uint32_t>(tables.movers.size())),
      actor_(actor),
      footprint_(footprint),
      automata_(1 + tables.movers.size() + objects, 0) {
  for (std::size_t a = 0; a < tables.movers.size(); ++a)
    if (tables.movers[a].tracked >= 0)
      automata_[moveEvent(a)] = std::uint64_t{1} << tables.movers[a].tracked;
  for (std::size_t t = 0; t < tables.tracked.size(); ++t)
    for (std::size_t o = 0; o < objects; ++o)
      if (tables.tracked[t].objectUse[o]) automata_[objectEvent(o)] |= std::uint64_t{1} << t;
}

}  // namespace lockstep::core::search
