# In the spirit of the thesis' Example 3 (2D, Figure 2): a free 5x5 grid numbered row-major.
# r1 starts in p3 next to o2 (p4); r2 in p18 next to X2 = p17; o1 lies in p22 next to X1 = p21.
# r1 wants o1 in X1, r2 wants o2 in X2. The text's layout survives only in part (see the
# thesis notes), so the costs here are this layout's own, not the thesis' 17 and 19.
name: example-3
map:
  grid: |
    .....
    .....
    .....
    .....
    .....
robots:
  - name: r1
    start: p3
    spec: "F in(o1, p21)"
  - name: r2
    start: p18
    spec: "F in(o2, p17)"
objects:
  - name: o1
    start: p22
  - name: o2
    start: p4

# lockstep check: what the run must give (docs/scenario-format.md, expect:).
expect:
  planner: decentralized
  satisfied: true
  cost: 12
  physics:
    max_time: 10
    min_separation: 0.4  # two robot radii: the discs never overlap
