%YAML:1.0
---
# The RGB-D sensor is disconnected after step 1: no frame comes, the arm stops with a reason (exit 1).
faults:
  - { kind: disconnect, step: 1 }
