%YAML:1.0
---
waypoints:
  - { x: 0.0, y: 0.0, z: 0 }
  - { x: 1.0, y: 0.0, z: 1.0 }
