%YAML:1.0
---
# The smoke test's simulation: indoor, small images, a short mission.
simulation:
  scene: indoor
  image_size: 128
  supersample: 1
  camera_rate_hz: 10
  max_duration_s: 60
