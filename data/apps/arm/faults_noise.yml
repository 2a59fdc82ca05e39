%YAML:1.0
---
# The first frame after step 1 has heavy sensor noise; the arm looks again before it believes a difference.
faults:
  - { kind: noise, step: 1 }
