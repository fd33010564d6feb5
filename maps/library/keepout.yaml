# Full LTL (lasso plan): r1 must reach p3 and never enter the keep-out cell p2, so it goes
# around the bottom row; then it stays (empty cycle).
# Exact optimum (lockstep plan --planner centralized): prefix cost 4 (p1 -> p4 -> p5 -> p6 ->
# p3), cycle cost 0.
name: keepout
map:
  grid: |
    ...
    ...
robots:
  - name: r1
    start: p1
    spec: "F at(p3) & [] !at(p2)"
