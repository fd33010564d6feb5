# Full LTL (lasso plan): r1 keeps shuttling the tote o1 between the two ends of the corridor,
# forever: it must lie in p1 again and again, and in p5 again and again.
# Exact optimum (lockstep plan --planner centralized): cycle cost 12, the least any lap can cost
# (o1 must be dropped in p1 and in p5 and picked again after each: 2 drops, 2 picks and at least
# 4 moves each way), prefix cost 2 (r1 moves to p2 and picks o1; the cycle starts there: carry
# o1 to p1, drop, pick, 4 moves to p5, drop, pick, 3 moves back to p2).
name: shuttle
map: corridor.yaml
robots:
  - name: r1
    start: p3
    spec: "G F in(o1, p1) & G F in(o1, p5)"
objects:
  - name: o1
    start: p2
# lockstep check (docs/scenario-format.md, expect:); physics: the prefix and 2 laps.
expect:
  planner: centralized
  satisfied: true
  cost: 2
  cycle_cost: 12
  physics:
    max_time: 90
