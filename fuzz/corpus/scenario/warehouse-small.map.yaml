# A small warehouse: three aisles between shelf blocks (#), a cross aisle in the middle,
# docks on the left and a packing station on the right.
name: warehouse-small
cell_size: 1.0
grid: |
  ...........
  .##.##.##..
  .##.##.##..
  ...........
  .##.##.##..
  .##.##.##..
  ...........
names:
  dock_a: [0, 0]
  dock_b: [6, 0]
  pack: [3, 10]
  shelf_1: [1, 3]
  shelf_2: [5, 6]
