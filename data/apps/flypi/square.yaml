%YAML:1.0
---
# A 2 m square at 1.2 m in the office, 1 s hover at each corner. Starts on the floor 0.8 m from the first
# corner (a diagonal climb: the VO needs sideways parallax to initialise) and lands below the first corner.
name: square
speed: 0.5
tolerance: 0.10
waypoints:
  - { x: -1.8, y: -1.0, z: 0.0, yaw: 0 }
  - { x: -1.0, y: -1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: 1.0, y: -1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: 1.0, y: 1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: -1.0, y: 1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: -1.0, y: -1.0, z: 1.2, yaw: 0, hover: 1.0 }
  - { x: -1.0, y: -1.0, z: 0.0, yaw: 0, hover: 0.5 }
