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
