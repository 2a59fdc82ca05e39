%YAML:1.0
---
objects:
   - table
   - red_apple
   - yellow_pedestal
   - green_apple
supports:
   - table
touching:
   - table red_apple
   - table yellow_pedestal
   - table green_apple
   - yellow_pedestal green_apple
