%YAML:1.0
---
objects:
   - table
   - apple
   - cup
   - spoon_holder
   - spoon_1
   - spoon_2
   - board
   - orange
   - knife_holder
   - knife
   - red_pedestal
supports:
   - table
touching:
   - table apple
   - table cup
   - table spoon_holder
   - table board
   - table knife_holder
   - table red_pedestal
   - apple cup
   - spoon_holder spoon_1
   - spoon_holder spoon_2
   - board orange
   - knife_holder knife
