%YAML:1.0
---
sensors: lidar
