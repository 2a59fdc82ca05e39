%YAML:1.0
---
scenarios:
   - { scene: affordance_scene1.yml, main: apple, primary: red_pedestal, secondary: box }
   - { scene: affordance_scene1.yml, main: cup, primary: box, secondary: red_pedestal }
rows:
   - { row: 1, thesis: punch, action: juggle, cells: "y y" }
   - { row: 2, thesis: flick, action: flick, cells: "y y" }
   - { row: 3, thesis: poke, action: poke, cells: "y y" }
