%YAML:1.0
---
objects:
   - table
   - red_apple
   - green_apple
   - cutting_board
   - plate
supports:
   - table
sem:
   - "0 N N T T"
   - N 1 N T N
   - N N 2 T N
   - T T T 3 N
   - T N N N 4
