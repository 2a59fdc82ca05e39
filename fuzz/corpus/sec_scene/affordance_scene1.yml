%YAML:1.0
---
objects:
   - table
   - cup
   - box
   - red_pedestal
   - apple
supports:
   - table
touching:
   - table cup
   - table box
   - table red_pedestal
   - cup box
   - red_pedestal apple
