%YAML:1.0
---
# 2 m straight with a 1.5 s stop half way (a waypoint's hover is a stop): the stop smoke test (indoor room).
speed: 0.5
waypoints:
  - { x: 0.0, y: 0.0, z: 0 }
  - { x: -1.0, y: 0.0, z: 0, hover: 1.5 }
  - { x: -2.0, y: 0.0, z: 0 }
