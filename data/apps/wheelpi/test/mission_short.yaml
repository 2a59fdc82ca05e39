%YAML:1.0
---
# 2 m out and a turn: the smoke test (indoor room).
speed: 0.5
waypoints:
  - { x: 0.0, y: 0.0, z: 0 }
  - { x: -1.5, y: 0.0, z: 0 }
  - { x: -2.0, y: 0.8, z: 0 }
