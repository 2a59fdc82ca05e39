%YAML:1.0
---
# Action ontology of cv::sec (thesis 3.2.1, Tables 3.1-3.4, 3.2.6). Data, not code: add actions here.
# Fields: number (row of Table 3.1/3.3/3.4; 27-30 are the thesis additions, 0 = not in the tables),
#   type (Table 3.1: 1 hand-only, 2 separation, 3 release determined), goal (Table 3.1: r d t b c h),
#   category (Table 3.2), roles (3.2.1: main, primary, secondary), pre_main / pre_secondary
#   (Table 3.3: allowed Fig. 3.9 structures alone = a, side = b, tower = c; n = secondary not relevant),
#   post_main (Table 3.4), changes_structure (3.2.6 flag: only these expand the plan tree),
#   high_level (the n entries of Table 3.8: undecidable on the SEC level), same_support (actions with
#   main support and a secondary: secondary stands on main's support), priority (tie-break between
#   actions giving the same step, lower first), effect (relation changes used by the simulator:
#   detach none|all|primary, attach none|secondary, piece: a new object next to main, load: the absent
#   load appears touching secondary).
actions:
   - { name: punch, number: 1, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side, tower ], pre_secondary: n, post_main: [ alone, side, tower ],
       changes_structure: false }
   - { name: flick, number: 2, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side, tower ], pre_secondary: n, post_main: [ alone, side, tower ],
       changes_structure: false }
   - { name: poke, number: 3, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side, tower ], pre_secondary: n, post_main: [ alone, side, tower ],
       changes_structure: false }
   # a piece appears next to main
   - { name: chop, number: 4, type: 1, goal: "d", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: true, effect: { detach: none, attach: none, piece: true, load: false } }
   # Table 3.1: turn = bore
   - { name: bore, number: 5, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side, tower ], pre_secondary: n, post_main: [ alone, side, tower ],
       changes_structure: false }
   # secondary: the tool (knife)
   - { name: cut, number: 6, type: 1, goal: "d", category: with_main_support,
       roles: [ main, secondary ], pre_main: [ alone ], pre_secondary: [ alone, side ], post_main: [ side ],
       changes_structure: true, effect: { detach: none, attach: none, piece: true, load: false } }
   - { name: scratch, number: 7, type: 1, goal: "d/r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side, tower ], pre_secondary: n, post_main: [ alone, side, tower ],
       changes_structure: false }
   # scissor-cut / pinch
   - { name: scissor_cut, number: 8, type: 1, goal: "d", category: with_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false }
   # squash, squeeze
   - { name: squash, number: 9, type: 1, goal: "d/r", category: with_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false }
   - { name: draw, number: 10, type: 1, goal: "d", category: with_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false }
   # push / pull without grasp: main stays on its support
   - { name: push, number: 11, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: false }
   # Table 3.8: n (needs a liquid)
   - { name: stir, number: 12, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ side ], pre_secondary: n, post_main: [ side ],
       changes_structure: false, high_level: true }
   - { name: knead, number: 13, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: false }
   # rub / massage
   - { name: rub, number: 14, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false }
   # Table 3.8: n
   - { name: lever, number: 15, type: 1, goal: "r", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side, tower ], pre_secondary: n, post_main: [ alone, side, tower ],
       changes_structure: false, high_level: true }
   # scoop / ladle
   - { name: scoop, number: 16, type: 1, goal: "d", category: with_main_support,
       roles: [ main ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: false }
   # take down / pick apart by pick & place; secondary: where main is put
   - { name: take_down, number: 17, type: 2, goal: "t", category: without_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: true, priority: 20, effect: { detach: all, attach: secondary, piece: false, load: false } }
   # push down / push apart one block of a group or a pile by pushing; secondary: where main lands
   - { name: push_down, number: 18, type: 2, goal: "t", category: without_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: true, priority: 30, effect: { detach: all, attach: secondary, piece: false, load: false } }
   # effect (piece leaves with the hand) not simulated
   - { name: rip_off, number: 19, type: 2, goal: "b", category: without_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false }
   # Table 3.8: n
   - { name: break_off, number: 20, type: 2, goal: "b", category: without_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false, high_level: true }
   # Table 3.8: n
   - { name: uncover_pick_and_place, number: 21, type: 2, goal: "b", category: without_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false, high_level: true }
   # Table 3.8: n
   - { name: uncover_push, number: 22, type: 2, goal: "b", category: with_main_support,
       roles: [ main ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: false, high_level: true }
   # put on top / put together by pick & place
   - { name: put_on_top, number: 23, type: 3, goal: "c", category: without_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: [ alone, side ], post_main: [ alone, side ],
       changes_structure: true, priority: 10, effect: { detach: all, attach: secondary, piece: false, load: false } }
   # push on top by pushing: secondary stands on main's support
   - { name: push_on_top, number: 24, type: 3, goal: "c", category: with_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: [ alone, side ], post_main: [ alone, side ],
       changes_structure: true, same_support: true, priority: 40, effect: { detach: all, attach: secondary, piece: false, load: false } }
   # Table 3.8: n
   - { name: put_over, number: 25, type: 3, goal: "h", category: without_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: [ alone ], post_main: [ alone, side ],
       changes_structure: false, high_level: true }
   # Table 3.8: n
   - { name: push_over, number: 26, type: 3, goal: "h", category: with_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: [ alone ], post_main: [ alone, side ],
       changes_structure: false, high_level: true }
   # Table 3.3 secondary columns all allowed: no constraint
   - { name: push_apart, number: 27, type: 2, goal: "t", category: with_main_support,
       roles: [ main, primary ], pre_main: [ side ], pre_secondary: n, post_main: [ alone ],
       changes_structure: true, priority: 30, effect: { detach: primary, attach: none, piece: false, load: false } }
   - { name: push_together, number: 28, type: 3, goal: "c", category: with_main_support,
       roles: [ main, secondary ], pre_main: [ alone ], pre_secondary: [ alone, side, tower ], post_main: [ side ],
       changes_structure: true, same_support: true, priority: 30, effect: { detach: none, attach: secondary, piece: false, load: false } }
   # push from x (primary) to y (secondary)
   - { name: push_from_to, number: 29, type: 1, goal: "r", category: with_main_support,
       roles: [ main, primary, secondary ], pre_main: [ alone ], pre_secondary: n, post_main: [ alone ],
       changes_structure: true, same_support: true, priority: 30, effect: { detach: primary, attach: secondary, piece: false, load: false } }
   - { name: grasp, number: 30, type: 1, goal: "r", category: without_main_support,
       roles: [ main ], pre_main: [ alone, side ], pre_secondary: n, post_main: [ alone, side ],
       changes_structure: false }
   # not in Table 3.1; Table 3.2: without main support, primary = secondary support
   - { name: pick_and_place, number: 0, type: 2, goal: "r", category: without_main_support,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: [ alone, side ], post_main: [ alone ],
       changes_structure: true, priority: 0, effect: { detach: all, attach: secondary, piece: false, load: false } }
   # not in Table 3.1; Table 3.2: load and container, unloading; main: the vessel, secondary: the container
   - { name: pour, number: 0, type: 3, goal: "r", category: load_container,
       roles: [ main, secondary ], pre_main: [ alone, side ], pre_secondary: [ alone, side ], post_main: [ alone, side ],
       changes_structure: true, priority: 0, effect: { detach: none, attach: none, piece: false, load: true } }
