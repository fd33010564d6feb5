# The corridor of the thesis' Examples 1 and 2 (Figure 1): five regions p1 ... p5.
name: corridor
cell_size: 1.0
grid: |
  .....
