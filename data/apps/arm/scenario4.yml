%YAML:1.0
---
# Thesis 3.3.3 scenario 4 with the symbolic layer (Fig. 3.22): "cut the cucumber with the knife"; the cucumber
# lies on the table, the green apple on the cutting board, the knife hangs in front of its holder
# (data/sec/scenario4_cut.yml, same object order). Cutting adds cucumber_piece. Colours are BGR.
name: scenario4
goal: "cut cucumber knife"
symbolic: true
objects:
  - { name: cucumber, shape: box, size: [0.06, 0.02, 0.02], x: -0.22, y: -0.08, colour: [60, 140, 30], properties: [food], piece_colour: [200, 230, 120] }
  - { name: green_apple, shape: sphere, size: [0.03, 0, 0], x: 0.02, y: 0.03, on: cutting_board, colour: [40, 200, 150], properties: [food] }
  - { name: cutting_board, shape: box, size: [0.1, 0.08, 0.02], x: 0.0, y: 0.0, colour: [40, 100, 160], properties: [cutting_surface] }
  - { name: holder, shape: box, size: [0.03, 0.03, 0.05], x: 0.22, y: 0.12, colour: [120, 60, 40] }
  - { name: knife, shape: box, size: [0.012, 0.004, 0.06], x: 0.22, y: 0.086, bottom: 0.05, colour: [40, 200, 230], properties: [tool] }
