%YAML:1.0
---
# After step 1 someone moves the plate (scenario 2); the arm perceives the new place and carries on.
faults:
  - { kind: displace, step: 1, object: plate, x: 0.2, y: -0.12 }
