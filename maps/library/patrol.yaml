# Full LTL (lasso plan): r1 patrols both ends of the corridor forever, r2 delivers o1 once.
# Exact optimum (lockstep plan --planner centralized): cycle cost 8 (r1: p1 -> p5 -> p1, twice
# the distance 4), prefix cost 4 (r2 picks o1 in p2, carries it to p4 and drops it: 1 + 2 + 1).
name: patrol
map: corridor.yaml
robots:
  - name: r1
    start: p1
    spec: "G F at(p1) & G F at(p5)"
  - name: r2
    start: p2
    spec: "F in(o1, p4)"
objects:
  - name: o1
    start: p2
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
    min_separation: 0.4  # two robot radii: r1 passes r2 in p4 without touching it
