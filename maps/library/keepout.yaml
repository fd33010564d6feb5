# Full LTL (lasso plan): a keep-out delivery. r1 takes the fragile tote o1 from p1 to p3 and
# must never carry it through p2 (G (carry(o1) -> !at(p2))), so it goes around the bottom row;
# then it stays (empty cycle).
# Exact optimum (lockstep plan --planner centralized): prefix cost 6 (pick o1 in p1, p1 -> p4 ->
# p5 -> p6 -> p3, drop: 1 + 4 + 1), cycle cost 0.
name: keepout
map:
  grid: |
    ...
    ...
robots:
  - name: r1
    start: p1
    spec: "F in(o1, p3) & [] (carry(o1) -> !at(p2))"
objects:
  - name: o1
    start: p1
# lockstep check (docs/scenario-format.md, expect:).
expect:
  planner: centralized
  satisfied: true
  cost: 6
  cycle_cost: 0
  physics:
    max_time: 60
