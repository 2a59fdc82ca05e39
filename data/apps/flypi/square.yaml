%YAML:1.0
---
# A 2 m square at 1.2 m, 1 s hover at each corner, in the office; take-off and landing at the start.
name: square
speed: 0.5
tolerance: 0.10
waypoints:
  - { x: -1.0, y: -1.0, z: 1.2, yaw: 0, hover: 2.0 }   # take-off
  - { x: 1.0, y: -1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: 1.0, y: 1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: -1.0, y: 1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: -1.0, y: -1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: -1.0, y: -1.0, z: 0.0, yaw: 0, hover: 0.5 }   # landing
