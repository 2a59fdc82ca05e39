%YAML:1.0
---
wheels:
  track_width: -0.3
