scenarios:
  - scene: affordance_scene3.yml
    main: orange
    primary: board
    secondary: cup
rows:
  - row: 11
    thesis: push
    action: push
    cells: "y"
  - row: 23
    thesis: put on top
    action: put_on_top
    cells: y
