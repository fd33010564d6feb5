name: expect
map: {grid: '.....'}
robots:
  - {name: r1, start: p5, spec: 'F in(o1, p5)'}
  - {name: r2, start: p1, spec: 'F in(o1, p4)'}
objects:
  - {name: o1, start: p3}
expect:
  planner: decentralized
  satisfied: true
  cost: {max: 8}
  physics: {max_time: 30, min_separation: 0.4, record: expect.run, tolerance: 0.01}
