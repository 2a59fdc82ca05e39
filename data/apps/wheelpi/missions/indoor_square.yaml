%YAML:1.0
---
# A 1.6 m square in the indoor room (omnisim indoor scene, room x in [-6, 3], y in [-4.5, 4.5]), back to the start.
name: indoor_square
speed: 0.4
tolerance: 0.10
waypoints:
  - { x: 0.0, y: 0.0, z: 0 }
  - { x: -1.6, y: 0.0, z: 0 }
  - { x: -1.6, y: 1.6, z: 0 }
  - { x: 0.0, y: 1.6, z: 0 }
  - { x: 0.0, y: 0.0, z: 0 }
