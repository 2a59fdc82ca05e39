%YAML:1.0
---
# The object carried in step 2 falls half way (scenario 2: the green apple); the arm replans and picks it up again.
faults:
  - { kind: drop, step: 2 }
