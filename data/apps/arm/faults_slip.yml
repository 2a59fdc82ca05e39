%YAML:1.0
---
# The grasp of step 1 slips: the object stays where it was; the monitor sees no change and replans.
faults:
  - { kind: slip, step: 1 }
