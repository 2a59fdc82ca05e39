%YAML 1.2
---
actions:
  - name: "slide"
    number: +3
    category: with_main_support
    roles:
      - main
      - secondary
    pre_main: [alone]
    pre_secondary: n
    post_main: [side]
    same_support: true
    effect: { attach: secondary, detach: none, piece: 0 }
