%YAML:1.0
---
# Thesis Table 3.8 as printed (y = check mark, - = not possible, n = needs high-level knowledge), and the
# six scenarios of 3.3.2 on the scenes of Fig. 3.13 (built from the descriptions in 3.3.1).
# Row 27 of the thesis table is a second "grasp" where Table 3.3 has "push apart"; rows 28-30 are shifted
# by one against Table 3.3 and "push from x to y" is missing (see modules/sec/README.md).
scenarios:
   - { scene: affordance_scene1.yml, main: apple, primary: red_pedestal, secondary: box }
   - { scene: affordance_scene1.yml, main: cup, primary: box, secondary: red_pedestal }
   - { scene: affordance_scene2.yml, main: apple, primary: yellow_pedestal, secondary: blue_plate }
   - { scene: affordance_scene2.yml, main: yellow_pedestal, primary: green_plate, secondary: blue_plate }
   - { scene: affordance_scene3.yml, main: orange, primary: board, secondary: cup }
   - { scene: affordance_scene3.yml, main: apple, primary: cup, secondary: board }
rows:
   - { row: 1, thesis: punch, action: punch, cells: "y y y y y y" }
   - { row: 2, thesis: flick, action: flick, cells: "y y y y y y" }
   - { row: 3, thesis: poke, action: poke, cells: "y y y y y y" }
   - { row: 4, thesis: chop, action: chop, cells: "y - - - y -" }
   - { row: 5, thesis: bore, action: bore, cells: "y y y y y y" }
   - { row: 6, thesis: cut, action: cut, cells: "y - - - y -" }
   - { row: 7, thesis: scratch, action: scratch, cells: "y y y y y y" }
   - { row: 8, thesis: scissor-cut, action: scissor_cut, cells: "y - - - y -" }
   - { row: 9, thesis: squash, action: squash, cells: "y y y - y y" }
   - { row: 10, thesis: draw, action: draw, cells: "y y y y y y" }
   - { row: 11, thesis: push, action: push, cells: "y y y - y y" }
   - { row: 12, thesis: stir, action: stir, cells: "n n n n n n" }
   - { row: 13, thesis: knead, action: knead, cells: "y y y - y y" }
   - { row: 14, thesis: rub, action: rub, cells: "y y y y y y" }
   - { row: 15, thesis: lever, action: lever, cells: "n n n n n n" }
   - { row: 16, thesis: scoop, action: scoop, cells: "y y y - y y" }
   - { row: 17, thesis: take down, action: take_down, cells: "y - - - y -" }
   - { row: 18, thesis: push down, action: push_down, cells: "y - - - y -" }
   - { row: 19, thesis: rip off, action: rip_off, cells: "y - - - y -" }
   - { row: 20, thesis: break off, action: break_off, cells: "n n n n n n" }
   - { row: 21, thesis: uncover by pick&place, action: uncover_pick_and_place, cells: "n n n n n n" }
   - { row: 22, thesis: uncover by pushing, action: uncover_push, cells: "n n n n n n" }
   - { row: 23, thesis: put on top, action: put_on_top, cells: "y - y - y -" }
   - { row: 24, thesis: push on top, action: push_on_top, cells: "- - - - - -" }
   - { row: 25, thesis: put over, action: put_over, cells: "n n n n n n" }
   - { row: 26, thesis: push over, action: push_over, cells: "n n n n n n" }
   - { row: 27, thesis: grasp, action: grasp, cells: "y y y - y y" }
   - { row: 28, thesis: push apart, action: push_apart, cells: "- y y - - y" }
   - { row: 29, thesis: push together, action: push_together, cells: "- - - - - -" }
   - { row: 30, thesis: grasp, action: grasp, cells: "y y y - y y" }
