%YAML:1.0
---
objects:
   - table
   - cucumber
   - green_apple
   - cutting_board
   - holder
   - knife
supports:
   - table
sem:
   - "0 T N T T N"
   - T 1 N N N N
   - N N 2 T N N
   - T N T 3 N N
   - T N N N 4 T
   - N N N N T 5
properties:
   cucumber:
      - food
   green_apple:
      - food
   cutting_board:
      - cutting_surface
   knife:
      - tool
