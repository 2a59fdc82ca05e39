%YAML:1.0
---
# Take-off (a diagonal climb of 0.8 m sideways to 1.2 m: the VO needs sideways parallax), hover 3 s, land there.
name: takeoff_land
speed: 0.4
tolerance: 0.10
waypoints:
  - { x: 0.0, y: 0.0, z: 0.0, yaw: 0 }
  - { x: 0.8, y: 0.0, z: 1.2, yaw: 0, hover: 3.0 }
  - { x: 0.8, y: 0.0, z: 0.0, yaw: 0, hover: 0.5 }
