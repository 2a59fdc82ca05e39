%YAML:1.0
---
# The 200 m urban loop (urban_loop.yaml) with three stops of 3 s, at 50, 100 and 150 m along it (what
# wheelpi_bench --stop-every 50 --stop-seconds 3 drives; a street robot waiting at crossings): the
# standstill updates observe the gyro bias at every stop. Start at (0, -3) heading +x, U-turn of 3 m
# radius, back at y = +3, U-turn, end at the start.
name: urban_loop_stops
speed: 1.5
tolerance: 0.10
waypoints:
  - { x: 0.0000, y: -3.0000, z: 0 }
  - { x: 50.0000, y: -3.0000, z: 0, hover: 3.0 }
  - { x: 90.5752, y: -3.0000, z: 0 }
  - { x: 91.3517, y: -2.8978, z: 0 }
  - { x: 92.0752, y: -2.5981, z: 0 }
  - { x: 92.6965, y: -2.1213, z: 0 }
  - { x: 93.1733, y: -1.5000, z: 0 }
  - { x: 93.4730, y: -0.7765, z: 0 }
  - { x: 93.5752, y: 0.0000, z: 0 }
  - { x: 93.4730, y: 0.7765, z: 0 }
  - { x: 93.1733, y: 1.5000, z: 0 }
  - { x: 92.6965, y: 2.1213, z: 0 }
  - { x: 92.0752, y: 2.5981, z: 0 }
  - { x: 91.3517, y: 2.8978, z: 0 }
  - { x: 90.5752, y: 3.0000, z: 0, hover: 3.0 }
  - { x: 40.5752, y: 3.0000, z: 0, hover: 3.0 }
  - { x: 0.0000, y: 3.0000, z: 0 }
  - { x: -0.7765, y: 2.8978, z: 0 }
  - { x: -1.5000, y: 2.5981, z: 0 }
  - { x: -2.1213, y: 2.1213, z: 0 }
  - { x: -2.5981, y: 1.5000, z: 0 }
  - { x: -2.8978, y: 0.7765, z: 0 }
  - { x: -3.0000, y: 0.0000, z: 0 }
  - { x: -2.8978, y: -0.7765, z: 0 }
  - { x: -2.5981, y: -1.5000, z: 0 }
  - { x: -2.1213, y: -2.1213, z: 0 }
  - { x: -1.5000, y: -2.5981, z: 0 }
  - { x: -0.7765, y: -2.8978, z: 0 }
  - { x: -0.0000, y: -3.0000, z: 0 }
