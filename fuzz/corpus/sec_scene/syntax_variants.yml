# every construct of the sec YAML subset (modules/sec/README.md "YAML reader")
objects:
- table   # comment
- 'cup'
-    "b\x6Fx"
supports: [ table,
   ]
touching:
  -  table cup
  - [cup, "box"]
properties: { cup: [container, 'it''s'], box: [] }
...
