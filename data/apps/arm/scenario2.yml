%YAML:1.0
---
# Thesis 3.3.3 scenario 2: "put the cutting board on the plate"; two apples lie on the board
# (data/sec/scenario2_pick_and_place.yml, same object order): three pick-and-place steps. Colours are BGR.
name: scenario2
goal: "pick_and_place cutting_board plate"
symbolic: false
objects:
  - { name: red_apple, shape: sphere, size: [0.03, 0, 0], x: -0.195, y: 0.03, on: cutting_board, colour: [40, 40, 200] }
  - { name: green_apple, shape: sphere, size: [0.03, 0, 0], x: -0.105, y: 0.03, on: cutting_board, colour: [50, 170, 60] }
  - { name: cutting_board, shape: box, size: [0.08, 0.06, 0.02], x: -0.15, y: 0.03, colour: [40, 100, 160] }
  - { name: plate, shape: cylinder, size: [0.1, 0, 0.02], x: 0.14, y: 0.0, colour: [200, 120, 60] }
