%YAML:1.0
---
# Symbolic layer (thesis 3.4.3, Fig. 3.22): rules over object properties, applied before SEC planning.
# on: the role object must lie on an object with the property (else "<via> <object> <first such object>"
#     is planned first); is: the role object must have the property (else no plan).
rules:
   - { action: cut, role: main, on: cutting_surface, via: pick_and_place }
   - { action: chop, role: main, on: cutting_surface, via: pick_and_place }
   - { action: cut, role: secondary, is: tool }
   - { action: stir, role: main, is: liquid }
   - { action: pour, role: secondary, is: container }
