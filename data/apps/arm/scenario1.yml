%YAML:1.0
---
# Thesis 3.3.3 scenario 1: "push the red apple to the pedestal"; the red apple stands alone on the table, the
# green apple stands beside the yellow pedestal, touching it (data/sec/scenario1_push.yml). Colours are BGR.
name: scenario1
goal: "push_together red_apple yellow_pedestal"
symbolic: false
objects:
  - { name: red_apple, shape: sphere, size: [0.035, 0, 0], x: -0.14, y: -0.02, colour: [40, 40, 200] }
  - { name: yellow_pedestal, shape: box, size: [0.035, 0.035, 0.05], x: 0.06, y: 0.02, colour: [40, 200, 220] }
  - { name: green_apple, shape: sphere, size: [0.03, 0, 0], x: 0.125, y: 0.02, colour: [50, 170, 60] }
