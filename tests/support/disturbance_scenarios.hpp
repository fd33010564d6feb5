#pragma once

// Scenarios with disturbances shared by the planner, closed-loop and render tests, so that each
// property is checked on the same runs.

namespace lockstep::testing {

/// r1 carries o1 when it leaves after two events; r2 only has to reach p3.
inline constexpr const char* kLeaveWhileCarrying = R"yaml(
map: {grid: "......"}
robots:
  - {name: r1, start: p6, spec: "F in(o1, p1)"}
  - {name: r2, start: p2, spec: "F at(p3)"}
objects:
  - {name: o1, start: p6}
disturbances:
  - {after: 2, leave: r1}
)yaml";

/// r3 joins after one event with a spec about an object nobody else needs.
inline constexpr const char* kJoin = R"yaml(
map: {grid: "....."}
robots:
  - {name: r1, start: p1, spec: "F at(p5)"}
objects:
  - {name: o1, start: p3}
disturbances:
  - {after: 1, join: {name: r3, start: p5, spec: "F in(o1, p1)"}}
)yaml";

/// o1 is moved away from where r1 is heading for it after one event.
inline constexpr const char* kDisplace = R"yaml(
map: {grid: "......"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p6)"}
objects:
  - {name: o1, start: p2}
disturbances:
  - {after: 1, displace: {object: o1, to: p4}}
)yaml";

/// One of each kind on a map with obstacles: r3 leaves, r4 joins, o1 is displaced.
inline constexpr const char* kLeaveJoinDisplace = R"yaml(
map: {grid: "......\n.#..#.\n......"}
robots:
  - {name: r1, start: p1, spec: "F in(o1, p18)"}
  - {name: r2, start: p6, spec: "F at(p13)"}
  - {name: r3, start: p13, spec: "F in(o2, p1)"}
objects:
  - {name: o1, start: p3}
  - {name: o2, start: p16}
disturbances:
  - {after: 2, leave: r3}
  - {after: 3, join: {name: r4, start: p9, spec: "F in(o2, p7)"}}
  - {after: 4, displace: {object: o1, to: p5}}
)yaml";

}  // namespace lockstep::testing
