#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/ltl/translate.hpp"

namespace lockstep::testing {

/// Names for LTL tests without a map: region `pK` is RegionId K-1, object `oK` is ObjectId K-1.
inline core::ltl::NameResolver numberedNames() {
  return {[](std::string_view r) -> std::optional<core::RegionId> {
            return core::RegionId(static_cast<unsigned>(std::stoi(std::string(r.substr(1))) - 1));
          },
          [](std::string_view o) -> std::optional<core::ObjectId> {
            return core::ObjectId(static_cast<unsigned>(std::stoi(std::string(o.substr(1))) - 1));
          }};
}

}  // namespace lockstep::testing
