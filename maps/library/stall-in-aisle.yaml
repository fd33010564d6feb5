# A physical fault: r3's drive fails at 1.5 s in the aisle of column 3 (shelf_1). Nobody tells
# the team: the closed loop notices that r3 no longer responds, r3 leaves the team, the cells
# under its body close to everyone, and r1, whose shortest way to p37 was that aisle, goes
# around. `lockstep plan` ignores the fault (it plans the discrete run); `simulate` and
# `render` carry it out on Box2D.
name: stall-in-aisle
map: warehouse-small.map.yaml
robots:
  - {name: r1, start: p5, spec: "F at(p37)"}
  - {name: r2, start: dock_b, spec: "F in(tote_2, pack)"}
  - {name: r3, start: p4, spec: "F at(p70)"}
objects:
  - {name: tote_1, start: shelf_1}
  - {name: tote_2, start: shelf_2}
disturbances:
  - {time: 1.5, stall: r3}
# lockstep check: what the run must give (docs/scenario-format.md, expect:).
expect:
  planner: decentralized
  satisfied: true
  cost: 22
  physics:
    max_time: 60
    min_separation: 0.38
