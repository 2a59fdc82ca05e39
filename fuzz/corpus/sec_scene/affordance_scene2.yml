%YAML:1.0
---
objects:
   - table
   - cutting_board
   - blue_plate
   - green_plate
   - apple
   - yellow_pedestal
   - jar
supports:
   - table
touching:
   - table cutting_board
   - table green_plate
   - cutting_board blue_plate
   - green_plate apple
   - green_plate yellow_pedestal
   - apple yellow_pedestal
   - yellow_pedestal jar
