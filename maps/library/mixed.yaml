# Full LTL, a mixed team (lasso plan): r1 patrols p1 and p3 forever but must never enter p2
# (so it goes around the bottom row), r2 delivers o1 to p2 once (co-safe).
# Exact optimum (lockstep plan --planner centralized): cycle cost 8 (r1: p1 -> p4 -> p5 -> p6
# -> p3 and back, the only ways between p1 and p3 without p2), prefix cost 4 (r2 moves to p5,
# picks o1, carries it to p2 and drops it: 1 + 1 + 1 + 1); r1's part of the prefix is empty.
name: mixed
map:
  grid: |
    ...
    ...
robots:
  - name: r1
    start: p1
    spec: "G F at(p1) & G F at(p3) & G !at(p2)"
  - name: r2
    start: p6
    spec: "F in(o1, p2)"
objects:
  - name: o1
    start: p5
# lockstep check (docs/scenario-format.md, expect:); physics: the prefix and 2 laps.
expect:
  planner: centralized
  satisfied: true
  cost: 4
  cycle_cost: 8
  robots:
    r1: {cost: 0, cycle_cost: 8}
    r2: {cost: 4, cycle_cost: 0}
  physics:
    max_time: 60
