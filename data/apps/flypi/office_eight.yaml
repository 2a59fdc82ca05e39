%YAML:1.0
---
# Office figure-of-eight (thesis 2.3.6, Fig. 2.21): omni_sim's office_eight body path, x = 3.18 sin(2 pi s),
# y = 1.59 sin(4 pi s), z = 1.0 m, as 16 pass-through waypoints. The drone starts on the floor 0.8 m behind the
# crossing and climbs diagonally (the VO needs sideways parallax to initialise), flies the eight, lands at the crossing.
name: office_eight
speed: 0.5
tolerance: 0.10
waypoints:
  - { x: -0.8, y: 0.0, z: 0.0, yaw: 0 }
  - { x: 0.0, y: 0.0, z: 1.0, yaw: 0, hover: 1.0 }
  - { x: 1.217, y: 1.124, z: 1.0, yaw: 0 }
  - { x: 2.249, y: 1.589, z: 1.0, yaw: 0 }
  - { x: 2.939, y: 1.124, z: 1.0, yaw: 0 }
  - { x: 3.181, y: 0.000, z: 1.0, yaw: 0 }
  - { x: 2.939, y: -1.124, z: 1.0, yaw: 0 }
  - { x: 2.249, y: -1.589, z: 1.0, yaw: 0 }
  - { x: 1.217, y: -1.124, z: 1.0, yaw: 0 }
  - { x: 0.000, y: 0.000, z: 1.0, yaw: 0 }
  - { x: -1.217, y: 1.124, z: 1.0, yaw: 0 }
  - { x: -2.249, y: 1.589, z: 1.0, yaw: 0 }
  - { x: -2.939, y: 1.124, z: 1.0, yaw: 0 }
  - { x: -3.181, y: 0.000, z: 1.0, yaw: 0 }
  - { x: -2.939, y: -1.124, z: 1.0, yaw: 0 }
  - { x: -2.249, y: -1.589, z: 1.0, yaw: 0 }
  - { x: -1.217, y: -1.124, z: 1.0, yaw: 0 }
  - { x: 0.000, y: 0.000, z: 1.0, yaw: 0, hover: 1.0 }
  - { x: 0.0, y: 0.0, z: 0.0, yaw: 0, hover: 0.5 }
