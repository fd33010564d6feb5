# Thesis Example 1 (cooperation): r1 should bring the vacuum cleaner o1 to p1 on its way.
# Exact optimum: 6 (r1 picks o1 in p5, carries it to p1, drops it; p3 is passed on the way).
name: example-1
map: corridor.yaml
robots:
  - name: r1
    start: p5
    spec: "F at(p3)"
  - name: r2
    start: p2
    spec: "F in(o1, p1)"
objects:
  - name: o1
    start: p5

# lockstep check: what the run must give (docs/scenario-format.md, expect:).
expect:
  planner: decentralized
  satisfied: true
  cost: 6
  physics:
    max_time: 10
    min_separation: 0.4  # two robot radii: the discs never overlap
    record: example-1.run  # lockstep check --update rewrites it
    tolerance: 0.01
