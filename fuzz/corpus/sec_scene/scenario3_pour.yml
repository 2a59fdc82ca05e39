%YAML:1.0
---
objects:
   - table
   - bowl
   - red_apple
   - bottle
   - sauce
supports:
   - table
sem:
   - "0 T N T A"
   - T 1 T N A
   - N T 2 N A
   - T N N 3 A
   - A A A A 4
properties:
   bowl:
      - container
   bottle:
      - container
   sauce:
      - liquid
