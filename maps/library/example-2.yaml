# Thesis Example 2 (competition): both robots want the vacuum cleaner o1, in different places.
# Exact optimum: 8 (one robot does everything); the thesis pipeline reaches 9.
name: example-2
map: corridor.yaml
robots:
  - name: r1
    start: p5
    spec: "F in(o1, p5)"
  - name: r2
    start: p1
    spec: "F in(o1, p4)"
objects:
  - name: o1
    start: p3

# lockstep check: what the run must give (docs/scenario-format.md, expect:).
expect:
  planner: decentralized
  satisfied: true
  cost: 8
  physics:
    max_time: 10
    min_separation: 0.4  # two robot radii: the discs never overlap
    record: example-2.run  # lockstep check --update rewrites it
    tolerance: 0.01
