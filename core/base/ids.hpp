#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <limits>

namespace lockstep::core {

/// An opaque, strongly typed index. `Tag` only distinguishes kinds of ids at compile time:
/// a RegionId cannot be passed where a RobotId is expected. Ids are dense, 0-based.
template <class Tag>
struct Id {
  using Rep = std::uint32_t;
  static constexpr Rep kInvalid = std::numeric_limits<Rep>::max();

  Rep value = kInvalid;

  constexpr Id() = default;
  constexpr explicit Id(Rep v) : value(v) {}
  /// Builds an id from any integer index (asserting nothing: callers index their own tables).
  template <class Int>
  static constexpr Id fromIndex(Int i) {
    return Id(static_cast<Rep>(i));
  }

  [[nodiscard]] constexpr bool valid() const { return value != kInvalid; }
  [[nodiscard]] constexpr std::size_t index() const { return value; }
  constexpr auto operator<=>(const Id&) const = default;
};

struct RegionTag {};
struct RobotTag {};
struct ObjectTag {};

/// A free grid cell of the workspace.
using RegionId = Id<RegionTag>;
/// A robot of the team, in scenario file order.
using RobotId = Id<RobotTag>;
/// A movable object, in scenario file order.
using ObjectId = Id<ObjectTag>;

}  // namespace lockstep::core

template <class Tag>
struct std::hash<lockstep::core::Id<Tag>> {
  std::size_t operator()(lockstep::core::Id<Tag> id) const noexcept {
    return std::hash<std::uint32_t>{}(id.value);
  }
};
