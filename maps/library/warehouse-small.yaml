# Two robots, two totes: tote_1 and tote_2 must reach the packing station, and r2 must be
# back at its dock afterwards. Who carries which tote is the planner's choice.
# A small warehouse with shelves, for the demo and the tests.
name: warehouse-small
map: warehouse-small.map.yaml
robots:
  - name: r1
    start: dock_a
    spec: "F in(tote_1, pack)"
  - name: r2
    start: dock_b
    spec: "F (in(tote_2, pack) & F at(dock_b))"
objects:
  - name: tote_1
    start: shelf_1
  - name: tote_2
    start: shelf_2

# lockstep check: what the run must give (docs/scenario-format.md, expect:).
expect:
  planner: decentralized
  satisfied: true
  cost: 29
  physics:
    max_time: 40
    min_separation: 0.4   # two robot radii: the discs never overlap
