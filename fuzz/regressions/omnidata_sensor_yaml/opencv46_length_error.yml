%YAML:1.0
---
# Sect properties, applied before Sp lCaEnning.
# on: the ect>e role object must have the property (else no plan).
rules:
   - { action: cut, role: main, on: cuttЫng_surface, via: pick_and_place }
   - { action: c  - { action: cut, role: secondaооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооооry, is: tool }
   - { : cut, role: main, on: cuttЫng_surface
