%YAML:1.0
---
width: 640
height: 480
fx: 500
cx: 300
cy: 200
