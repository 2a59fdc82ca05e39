%YAML:1.0
---
# Scenario 4 without its knife: the goal is impossible, the arm stops with exit 1 and asks the human.
faults:
  - { kind: missing, object: knife }
