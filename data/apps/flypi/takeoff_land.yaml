%YAML:1.0
---
# Take-off to 1.2 m, hover 3 s, land at the start.
name: takeoff_land
speed: 0.4
tolerance: 0.10
waypoints:
  - { x: 0.5, y: 0.5, z: 1.2, yaw: 0, hover: 3.0 }
  - { x: 0.5, y: 0.5, z: 0.0, yaw: 0, hover: 0.5 }
